#include "tools/recorded_transitions.hpp"

#include <algorithm>
#include <cmath>

#include "common/eigen_msg.hpp"
#include "common/rotations.hpp"
#include "components/guidance/mode_msg.hpp"

namespace swiftlet::tools {
namespace {

namespace g = swiftlet::guidance;

// The sample of `v` (sorted by stamp) nearest to t_ns; v must not be empty.
template <class T>
const T& nearest(const std::vector<report::Stamped<T>>& v, std::int64_t t_ns) {
  auto it = std::lower_bound(v.begin(), v.end(), t_ns,
                             [](const report::Stamped<T>& s, std::int64_t t) { return s.stamp_ns < t; });
  if (it == v.end()) return v.back().msg;
  if (it != v.begin() && t_ns - std::prev(it)->stamp_ns < it->stamp_ns - t_ns) --it;
  return it->msg;
}

FlightSample tick(const report::RunData& run, const report::Stamped<msg::GuidanceStatus>& st,
                  const msg::AttitudeSetpoint& sp) {
  const msg::GroundTruth& x = nearest(run.truth, st.stamp_ns);
  FlightSample f;
  f.t_s = static_cast<double>(st.stamp_ns - run.t0_ns) * 1e-9;
  f.p_WB = to_eigen(x.p_WB());
  f.v_WB_W = to_eigen(x.v_WB_W());
  const Eigen::Vector3d rpy = rpy_from_quaternion(to_quat(x.q_WB()));
  f.roll_rad = rpy.x();
  f.pitch_rad = rpy.y();
  f.yaw_rad = rpy.z();
  const Eigen::Vector3d rpy_sp = rpy_from_quaternion(to_quat(sp.q_WB()));
  f.command.roll_rad = rpy_sp.x();
  f.command.pitch_rad = rpy_sp.y();
  f.command.yaw_rad = rpy_sp.z();
  f.command.thrust_n = sp.thrust_n();
  f.command.status.mode = g::mode_from_msg(st.msg.mode());
  f.command.status.axis = st.msg.saturated_axis() == 'y' ? g::Axis::Y : g::Axis::X;
  f.command.status.saturation_angle_rad = st.msg.saturation_angle_rad();
  return f;
}

}  // namespace

std::vector<std::vector<FlightSample>> recorded_legs(const report::RunData& run) {
  std::vector<std::vector<FlightSample>> legs;
  if (run.truth.empty()) return legs;
  // Setpoints by stamp: guidance publishes the setpoint and the status of one tick with one stamp.
  std::vector<const report::Stamped<msg::AttitudeSetpoint>*> sp;
  for (const auto& s : run.setpoints) sp.push_back(&s);
  std::stable_sort(sp.begin(), sp.end(), [](auto* a, auto* b) { return a->stamp_ns < b->stamp_ns; });
  std::uint32_t waypoint = 0, lap = 0;
  for (const auto& st : run.status) {
    auto it = std::lower_bound(sp.begin(), sp.end(), st.stamp_ns, [](auto* s, std::int64_t t) { return s->stamp_ns < t; });
    if (it == sp.end() || (*it)->stamp_ns != st.stamp_ns) continue;
    if (legs.empty() || st.msg.waypoint_index() != waypoint || st.msg.lap() != lap) {
      legs.emplace_back();
      waypoint = st.msg.waypoint_index();
      lap = st.msg.lap();
    }
    legs.back().push_back(tick(run, st, (*it)->msg));
  }
  return legs;
}

RecordedTransitions recorded_transitions(const report::RunData& run, const sim::VehicleParams& vehicle) {
  RecordedTransitions out;
  const auto legs = recorded_legs(run);
  out.legs = static_cast<int>(legs.size());
  for (std::size_t i = 0; i < legs.size(); ++i) {
    double tilt_rad = 0.0;
    for (const FlightSample& f : legs[i]) {
      if (f.command.status.mode == g::Mode::Accelerate && std::isfinite(f.command.status.saturation_angle_rad)) {
        tilt_rad = std::max(tilt_rad, std::abs(f.command.status.saturation_angle_rad));
      }
    }
    if (tilt_rad <= 0.0) {
      out.skipped.push_back("leg " + std::to_string(i) + ": no bang-bang acceleration");
      continue;
    }
    sim::VehicleParams model = vehicle;
    model.max_tilt_deg = std::min(vehicle.max_tilt_deg, tilt_rad / g::kDegToRad);
    std::string why;
    if (auto s = measure_transition(legs[i], g::VehicleParams::of(model), &why)) {
      out.samples.push_back(*s);
      out.sample_legs.push_back(static_cast<int>(i));
    } else {
      out.skipped.push_back("leg " + std::to_string(i) + ": " + why);
    }
  }
  return out;
}

}  // namespace swiftlet::tools
