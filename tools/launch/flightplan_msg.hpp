#pragma once
// The flightplan as the launcher publishes it on mission/flightplan (and an `--inproc` run
// records it). Message conversion only.
#include "common/eigen_msg.hpp"
#include "common/messages.hpp"
#include "components/guidance/mission.hpp"

namespace swiftlet::launch {

inline msg::Flightplan to_msg(const guidance::Flightplan& plan) {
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

}  // namespace swiftlet::launch
