#include "components/mocap/motive_frame.hpp"

#include "components/natnet/optitrack_frame.hpp"

namespace swiftlet::mocap {

natnet::Frame motive_frame(const PoseSample& s, std::int64_t epoch_ns, std::int64_t transmit_ns) {
  natnet::Frame f;
  f.frame_number = static_cast<std::int32_t>(s.index & 0x7fffffff);
  natnet::RigidBody b;
  b.id = static_cast<std::int32_t>(s.rigid_body_id);
  if (s.tracked) {
    const Eigen::Vector3d p_O = natnet::ned_to_optitrack(s.p_WB);
    const Eigen::Quaterniond q_OR = natnet::ned_to_optitrack(s.q_WB);
    b.x = float(p_O.x());
    b.y = float(p_O.y());
    b.z = float(p_O.z());
    b.qx = float(q_OR.x());
    b.qy = float(q_OR.y());
    b.qz = float(q_OR.z());
    b.qw = float(q_OR.w());
    b.params = natnet::kTrackingValid;
  }
  f.rigid_bodies.push_back(b);
  f.suffix.timestamp_s = double(s.stamp_ns - epoch_ns) * 1e-9;
  f.suffix.mid_exposure_ticks = static_cast<std::uint64_t>(s.stamp_ns);
  f.suffix.data_received_ticks = static_cast<std::uint64_t>(s.stamp_ns);
  f.suffix.transmit_ticks = static_cast<std::uint64_t>(transmit_ns);
  return f;
}

}  // namespace swiftlet::mocap
