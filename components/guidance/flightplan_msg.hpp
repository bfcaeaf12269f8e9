#pragma once
// guidance::Flightplan on the wire (msg::Flightplan on mission/flightplan) and back: the launcher
// and `swiftlet mission send` publish it, the guidance node takes it back.
// For the node and the tools: the guidance libraries themselves never include it (no DDS types).

#include "common/eigen_msg.hpp"
#include "common/messages.hpp"
#include "components/guidance/mission.hpp"

namespace swiftlet::guidance {

/// The plan as published; at most kMaxWaypoints waypoints fit the message (check it first).
inline msg::Flightplan to_msg(const Flightplan& plan) {
  msg::Flightplan m;
  m.plan_id(plan.id);
  m.laps(plan.laps);
  m.loop_start(plan.loop_start);
  for (const auto& w : plan.waypoints) {
    msg::Waypoint x;
    x.p_W(to_array(w.p_W));
    x.speed_mps(w.speed_mps);
    x.acceptance_radius_m(w.acceptance_radius_m);
    x.heading_rad(w.heading_rad);
    x.controller(w.controller);
    m.waypoints().push_back(x);
  }
  return m;
}

inline Flightplan from_msg(const msg::Flightplan& m) {
  Flightplan p;
  p.id = m.plan_id();
  p.laps = m.laps();
  p.loop_start = m.loop_start();
  for (const auto& w : m.waypoints()) {
    Waypoint wp;
    wp.p_W = to_eigen(w.p_W());
    wp.speed_mps = w.speed_mps();
    wp.acceptance_radius_m = w.acceptance_radius_m();
    wp.heading_rad = w.heading_rad();
    wp.controller = w.controller();
    p.waypoints.push_back(wp);
  }
  return p;
}

}  // namespace swiftlet::guidance
