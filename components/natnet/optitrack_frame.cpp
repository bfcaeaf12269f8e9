#include "components/natnet/optitrack_frame.hpp"

namespace swiftlet::natnet {

namespace {
const Eigen::Quaterniond& q_ned_from_optitrack() {
  static const Eigen::Quaterniond q(Eigen::AngleAxisd(-M_PI / 2.0, Eigen::Vector3d::UnitX()));
  return q;
}
}  // namespace

Eigen::Matrix3d R_ned_from_optitrack() {
  Eigen::Matrix3d R;
  R << 1.0, 0.0, 0.0,  //
      0.0, 0.0, 1.0,   //
      0.0, -1.0, 0.0;
  return R;
}

Eigen::Vector3d optitrack_to_ned(const Eigen::Vector3d& p_O) { return {p_O.x(), p_O.z(), -p_O.y()}; }

Eigen::Vector3d ned_to_optitrack(const Eigen::Vector3d& p_W) { return {p_W.x(), -p_W.z(), p_W.y()}; }

Eigen::Quaterniond optitrack_to_ned(const Eigen::Quaterniond& q_OR) {
  // q_WB = q_WO q_OR q_RB with q_RB = q_BR^-1 = q_WO^-1 (the body carries the same axes).
  const Eigen::Quaterniond& q_WO = q_ned_from_optitrack();
  return (q_WO * q_OR * q_WO.conjugate()).normalized();
}

Eigen::Quaterniond ned_to_optitrack(const Eigen::Quaterniond& q_WB) {
  const Eigen::Quaterniond& q_WO = q_ned_from_optitrack();
  return (q_WO.conjugate() * q_WB * q_WO).normalized();
}

}  // namespace swiftlet::natnet
