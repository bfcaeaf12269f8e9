#pragma once
// Transition compensation (thesis Part I sections V and VI-B): the time, distance and speed lost
// while the vehicle rotates from the accelerating to the braking attitude, one linear model
// each for pitch forward, pitch backward and roll.
// No DDS: Eigen and the standard library only; the node does the topics.

#include "components/guidance/params.hpp"
#include "components/guidance/switching.hpp"
#include "components/guidance/types.hpp"

namespace swiftlet::guidance {

/// The model for a manoeuvre on `axis` toward +axis (forward = true) or -axis.
inline const TransitionModelParams& select_transition_model(const TransitionCompensationParams& p, Axis axis,
                                                            bool forward) {
  if (axis == Axis::Y) return p.roll;
  return forward ? p.pitch_forward : p.pitch_backward;
}

/// The losses of one switch through rotation_rad (rad), still linear in the switch speed.
inline TransitionLoss make_transition_loss(const TransitionModelParams& m, double rotation_rad) {
  TransitionLoss l;
  l.dt0_s = m.dt_s.intercept + m.dt_s.per_angle * rotation_rad;
  l.dt_per_mps = m.dt_s.per_speed;
  l.dp0_m = m.dp_m.intercept + m.dp_m.per_angle * rotation_rad;
  l.dp_per_mps = m.dp_m.per_speed;
  l.dv0_mps = m.dv_mps.intercept + m.dv_mps.per_angle * rotation_rad;
  l.dv_per_mps = m.dv_mps.per_speed;
  return l;
}

}  // namespace swiftlet::guidance
