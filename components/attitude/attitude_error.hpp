#pragma once
// Attitude error to body-rate setpoint with yaw at lower priority, tilt limiting, and the
// level/hover failsafe setpoint.
// No DDS: Eigen and the standard library only; the node does the topics.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace swiftlet::attitude {

/// Rotates q_sp_WB towards level, about the horizontal axis of its tilt, so that the angle
/// between its z_B and the world's down axis is at most max_tilt_rad; heading is kept.
Eigen::Quaterniond limit_tilt(const Eigen::Quaterniond& q_sp_WB, double max_tilt_rad);

/// Body-rate setpoint (rad/s, body FRD) that drives q_WB to q_sp_WB. The thrust axis is
/// aligned first (gain_roll_pitch, 1/s); yaw follows with gain_yaw (1/s) and only as far as
/// gain_yaw / gain_roll_pitch of its error is blended into the reference, so a large heading
/// error never steals authority from the tilt (the reduced-attitude scheme of PX4's mc_att_control).
Eigen::Vector3d rate_setpoint(const Eigen::Quaterniond& q_WB, const Eigen::Quaterniond& q_sp_WB,
                              double gain_roll_pitch, double gain_yaw);

/// Heading (rad, about world down) of q_WB's x_B projected on the horizontal plane.
double heading_rad(const Eigen::Quaterniond& q_WB);

}  // namespace swiftlet::attitude
