#pragma once
// What the guidance controllers read and write: GuidanceState in, Target in, GuidanceOutput
// (attitude setpoint, collective thrust and the status the thesis plots) out.
// No DDS: Eigen and the standard library only; the node does the topics.

#include "common/rotations.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

namespace swiftlet::guidance {

/// The critical (saturated) axis of the leg frame L: x forward (pitch), y right (roll).
enum class Axis { X, Y };
std::string_view to_string(Axis a);

enum class Mode {
  Accelerate,  // first bang: full tilt toward the target, switching time re-solved every update
  Transition,  // compensated switch in progress: prediction paused, full brake commanded
  Brake,       // second bang: braking angle re-optimized every update
  Pid,         // PID position control (the pid variant, rest-target handover, zero-length legs)
  Hold,        // invalid input: level attitude and hover thrust
};
std::string_view to_string(Mode m);

enum class Reason {
  Nominal,                  // planned without any limit active
  MovingAway,               // velocity points away from the target along the critical axis
  TooFastToStop,            // braking at the full angle now still arrives too fast
  DesiredSpeedClamped,      // desired speed above what the tilt limit sustains; clamped
  DesiredSpeedUnreachable,  // accelerating through the whole leg still arrives too slow
  BrakingEarly,             // braked too early: drag alone reaches the desired speed, brake angle 0
  TransitionPaused,         // compensated transition in progress, prediction paused
  PidHandover,              // rest target within the handover radius: PID holds it
  ZeroLengthLeg,            // target closer than the minimum leg length: PID holds it
  InvalidState,             // non-finite state: holding level
  InvalidTarget,            // non-finite or negative target fields: holding level
  SolverFailed,             // iteration limit reached; best estimate used
};
std::string_view to_string(Reason r);

/// The estimator's state as guidance needs it.
struct GuidanceState {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();    // m, position of the body in world (NED)
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();  // m/s, velocity in world (NED)
  double roll_rad = 0.0;                             // rad, ZYX Euler angles of R_WB
  double pitch_rad = 0.0;                            // rad
  double yaw_rad = 0.0;                              // rad

  /// From a Hamilton quaternion rotating body (FRD) to world (NED).
  static GuidanceState from_quaternion(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB_W,
                                       const Eigen::Quaterniond& q_WB) {
    GuidanceState s;
    s.p_WB = p_WB;
    s.v_WB_W = v_WB_W;
    const Eigen::Vector3d rpy = rpy_from_quaternion(q_WB);
    s.roll_rad = rpy.x();
    s.pitch_rad = rpy.y();
    s.yaw_rad = rpy.z();
    return s;
  }
  bool finite() const {
    return p_WB.allFinite() && v_WB_W.allFinite() && std::isfinite(roll_rad) && std::isfinite(pitch_rad) &&
           std::isfinite(yaw_rad);
  }
};

/// One waypoint of the flight plan.
struct Target {
  Eigen::Vector3d p_WT = Eigen::Vector3d::Zero();  // m, target position in world (NED)
  double desired_speed_mps = 0.0;                  // m/s, speed at the target along the critical axis, >= 0
  double acceptance_radius_m = 0.5;                // m, the target counts as reached within this distance
  double heading_rad = std::numeric_limits<double>::quiet_NaN();  // rad, yaw of the leg frame; NaN: face
                                                                  // the target as seen at leg start
  bool valid() const {
    return p_WT.allFinite() && std::isfinite(desired_speed_mps) && desired_speed_mps >= 0.0 &&
           std::isfinite(acceptance_radius_m) && acceptance_radius_m >= 0.0 && !std::isinf(heading_rad);
  }
};

/// What the thesis plots (Fig. 2, 5, 15), published on guidance/status.
struct GuidanceStatus {
  Mode mode = Mode::Hold;
  Reason reason = Reason::InvalidState;
  Axis axis = Axis::X;                    // critical axis (meaningful in Accelerate/Transition/Brake)
  double switch_time_s = std::numeric_limits<double>::quiet_NaN();   // s from now until braking
  double arrival_time_s = std::numeric_limits<double>::quiet_NaN();  // s from now until the target
  double saturation_angle_rad = 0.0;      // rad, commanded critical-axis tilt (pitch for x, roll for y)
  double lateral_angle_rad = 0.0;         // rad, commanded other-axis tilt (roll for x, pitch for y)
  double desired_speed_mps = 0.0;         // m/s, desired speed used (after clamping)
  double distance_m = 0.0;                // m, horizontal distance to the target
  double transition_remaining_s = 0.0;    // s, left of a paused (compensated) transition
  bool lateral_clamped = false;           // the lateral angle hit its limit
  bool within_acceptance = false;         // inside the target's acceptance radius
  int iterations = 0;                     // -, solver iterations of this update
  int evaluations = 0;                    // -, closed-form model evaluations of this update
};

/// The attitude setpoint and collective thrust for the attitude loop.
struct GuidanceOutput {
  double roll_rad = 0.0;   // rad, desired ZYX Euler roll
  double pitch_rad = 0.0;  // rad, desired pitch
  double yaw_rad = 0.0;    // rad, desired yaw
  double thrust_n = 0.0;   // N, collective thrust magnitude (along -z body)
  GuidanceStatus status;
};

}  // namespace swiftlet::guidance
