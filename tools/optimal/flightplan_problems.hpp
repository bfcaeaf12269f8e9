#pragma once
// Minimum-time problems made from a flightplan (deploy/flightplans/), and the waypoint speeds a
// lap's solution suggests for it.
// No DDS and no flight: the solver, Eigen and the standard library only.

#include <vector>

#include "components/guidance/mission.hpp"
#include "tools/optimal/problem.hpp"

namespace swiftlet::optimal {

/// True when the plan repeats a loop (laps > 1 or loop_start > 0).
bool has_lap(const guidance::Flightplan& plan);

/// One lap of the loop (waypoints loop_start..last), periodic: it starts and ends at the last
/// waypoint, and passes each within its acceptance radius at a free speed. Needs has_lap(plan).
Problem lap_problem(const guidance::Flightplan& plan, ModelLevel level);

/// The plan flown once from rest at waypoint 0: every later waypoint passed within its radius at
/// a free speed, a rest waypoint (speed 0) exactly, at rest.
Problem chain_problem(const guidance::Flightplan& plan, ModelLevel level);

/// Rest to rest from waypoint i to waypoint i + 1 (a Table III primitive is leg 0 -> 1).
Problem rest_leg_problem(const guidance::Flightplan& plan, std::size_t i, ModelLevel level);

/// The desired speed at each waypoint (m/s, as the guidance reads speed_mps: toward the target
/// along the leg into it) from a lap's solution, rounded to 0.01 m/s; the waypoints before
/// loop_start keep theirs. Needs the Solution of lap_problem(plan, ...).
std::vector<double> suggested_speeds(const guidance::Flightplan& plan, const Solution& lap);

}  // namespace swiftlet::optimal
