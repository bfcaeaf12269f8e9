#pragma once
// The guidance cases bench_guidance.cpp and bench_p99.cpp both time, set up once so that their
// figures stay comparable. Set-ups only: no timing, no DDS.

#include "components/guidance/bangbang.hpp"
#include "components/guidance/pid.hpp"

namespace swiftlet::guidance::bench {

// A forward-sideways leg of the thesis's Fig. 1 (10 m ahead, 5 m right), mid-flight.
inline LegState forward_sideways_leg() {
  LegState l;
  l.p_BT_L = {10.0, 2.0};
  l.v_WB_L = {3.0, 0.5};
  return l;
}

inline PlanSettings plan_settings(bool compensate) {
  PlanSettings s;
  s.vehicle = VehicleParams::of(swiftlet::vehicle::VehicleParams{});
  if (compensate) s.compensation = TransitionCompensationParams{};
  return s;
}

// A PID update mid-leg: the default gains, 2 m/s north, the target 4 m north, 1 m east, 1 m up.
struct PidCase {
  PidController controller{PidParams{}, AltitudeParams{}, VehicleParams::of(swiftlet::vehicle::VehicleParams{})};
  GuidanceState state = [] {
    GuidanceState s;
    s.v_WB_W = {2.0, 0.1, 0.0};
    return s;
  }();
  Target target = [] {
    Target t;
    t.p_WT = {4.0, 1.0, -1.0};
    return t;
  }();
};

}  // namespace swiftlet::guidance::bench
