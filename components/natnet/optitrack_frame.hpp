#pragma once
// Optitrack's axes and the one place they are converted to NED.
//
// Convention (Motive's default "Y up", ground plane calibrated with its long arm pointing north):
//   Optitrack world O:  X_O = north, Y_O = up, Z_O = east        (right-handed: X_O x Y_O = Z_O)
//   rigid-body frame R: X_R = forward, Y_R = up, Z_R = right     (the same axes, carried by the body,
//                                                                  as Motive defines a rigid body
//                                                                  created level and facing north)
// so, with NED world W and FRD body B,
//   p_W = (x_O, z_O, -y_O),     R_WO = R_BR = [[1, 0, 0], [0, 0, 1], [0, -1, 0]] (-90 deg about X),
//   R_WB = R_WO R_OR R_BR^T.
// A vehicle yawed +90 deg in NED (nose east) is rotated -90 deg about Y_O (up) in Optitrack.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace swiftlet::natnet {

/// R_WO: rotates Optitrack world coordinates into NED (also R_BR, rigid-body axes into FRD).
Eigen::Matrix3d R_ned_from_optitrack();

/// Position in Optitrack world axes (m) to NED (m).
Eigen::Vector3d optitrack_to_ned(const Eigen::Vector3d& p_O);
/// Position in NED (m) to Optitrack world axes (m).
Eigen::Vector3d ned_to_optitrack(const Eigen::Vector3d& p_W);
/// Rigid-body orientation q_OR (rigid body -> Optitrack world) to q_WB (FRD body -> NED world).
Eigen::Quaterniond optitrack_to_ned(const Eigen::Quaterniond& q_OR);
/// q_WB (FRD body -> NED world) to q_OR (rigid body -> Optitrack world).
Eigen::Quaterniond ned_to_optitrack(const Eigen::Quaterniond& q_WB);

}  // namespace swiftlet::natnet
