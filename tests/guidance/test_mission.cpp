// Waypoint sequencing (components/guidance/mission.cpp) by unit, with exact answers: the rest and
// the fly-through rules at their boundaries, one waypoint per update, laps from loop_start, the
// leg start of each leg, a hot standby's resume and the flightplan's validation messages.

#include "components/guidance/mission.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace swiftlet::guidance {
namespace {

Waypoint wp(double north, double speed_mps, double radius_m = 0.5) {
  Waypoint w;
  w.p_W = {north, 0.0, -1.0};
  w.speed_mps = speed_mps;
  w.acceptance_radius_m = radius_m;
  return w;
}

const Eigen::Vector3d kStill = Eigen::Vector3d::Zero();

Eigen::Vector3d at(double north, double east = 0.0) { return {north, east, -1.0}; }

// Take-off at 1 m, then a lap of two fly-through waypoints and a rest waypoint, three laps.
Flightplan three_laps() {
  Flightplan p;
  p.id = 7;
  p.laps = 3;
  p.loop_start = 1;
  p.waypoints = {wp(0.0, 0.0), wp(4.0, 2.0), wp(8.0, 2.0), wp(12.0, 0.0)};
  return p;
}

TEST(Mission, RestWaypointNeedsRadiusAndRestSpeed) {
  MissionParams mp;  // rest_speed_mps 0.3
  Flightplan p;
  p.waypoints = {wp(2.0, 0.0, 0.5), wp(6.0, 0.0)};
  Mission m(p, mp, at(0.0));
  EXPECT_FALSE(m.update(at(2.5), kStill));                             // on the radius: not inside
  EXPECT_FALSE(m.update(at(2.4), Eigen::Vector3d(0.3, 0.0, 0.0)));     // at the rest speed: not below
  EXPECT_FALSE(m.update(at(2.4), Eigen::Vector3d(0.0, 0.0, -0.31)));   // climbing counts as speed
  EXPECT_EQ(m.index(), 0u);
  EXPECT_TRUE(m.update(at(2.4), Eigen::Vector3d(0.29, 0.0, 0.0)));
  EXPECT_EQ(m.index(), 1u);
  EXPECT_EQ(m.leg_start(), Eigen::Vector3d(2.0, 0.0, -1.0));  // the reached waypoint, not the vehicle
}

TEST(Mission, RestWaypointIsNotReachedByFlyingPast) {
  Flightplan p;
  p.waypoints = {wp(2.0, 0.0, 0.5), wp(6.0, 0.0)};
  Mission m(p, MissionParams{}, at(0.0));
  EXPECT_FALSE(m.update(at(5.0), kStill));  // far past the plane: a rest waypoint must be reached
  EXPECT_EQ(m.index(), 0u);
}

TEST(Mission, FlyThroughWaypointByRadiusOrPlane) {
  Flightplan p;
  p.waypoints = {wp(4.0, 2.0, 0.5), wp(8.0, 0.0)};
  {
    Mission m(p, MissionParams{}, at(0.0));
    // Beside the waypoint, 1 m east, before its plane: not reached; at any speed.
    EXPECT_FALSE(m.update(at(3.99, 1.0), Eigen::Vector3d(9.0, 0.0, 0.0)));
    // On the plane exactly: not past it yet.
    EXPECT_FALSE(m.update(at(4.0, 1.0), kStill));
    EXPECT_TRUE(m.update(at(4.001, 1.0), kStill));  // past the plane, a near miss: reached
    EXPECT_EQ(m.index(), 1u);
  }
  {
    Mission m(p, MissionParams{}, at(0.0));
    EXPECT_TRUE(m.update(at(3.6), Eigen::Vector3d(9.0, 0.0, 0.0)));  // inside the radius at speed
  }
}

TEST(Mission, OneWaypointPerUpdate) {
  Mission m(three_laps(), MissionParams{}, at(0.0));
  EXPECT_TRUE(m.update(at(0.0), kStill));  // take-off reached
  EXPECT_EQ(m.index(), 1u);
  // The vehicle is past both fly-through waypoints at once: each update takes one of them.
  EXPECT_TRUE(m.update(at(9.0), kStill));
  EXPECT_EQ(m.index(), 2u);
  EXPECT_EQ(m.leg_start(), Eigen::Vector3d(4.0, 0.0, -1.0));
  EXPECT_TRUE(m.update(at(9.0), kStill));
  EXPECT_EQ(m.index(), 3u);
  EXPECT_EQ(m.leg_start(), Eigen::Vector3d(8.0, 0.0, -1.0));
  EXPECT_FALSE(m.update(at(9.0), kStill));  // the rest waypoint at 12 m is 3 m away
  EXPECT_EQ(m.index(), 3u);
}

TEST(Mission, LapsRestartAtLoopStartAndEndDone) {
  Mission m(three_laps(), MissionParams{}, at(0.0));
  ASSERT_TRUE(m.update(at(0.0), kStill));
  // Index and lap after each waypoint reached, in order: the take-off is flown once.
  const std::size_t index[] = {2, 3, 1, 2, 3, 1, 2, 3};
  const std::uint32_t lap[] = {0, 0, 1, 1, 1, 2, 2, 2};
  const double north[] = {4.0, 8.0, 12.0, 4.0, 8.0, 12.0, 4.0, 8.0};
  for (int i = 0; i < 8; ++i) {
    // Fly-through waypoints inside their radius (so the crossing plane does not matter), the
    // rest waypoint at rest.
    ASSERT_TRUE(m.update(at(north[i]), kStill)) << i;
    EXPECT_EQ(m.index(), index[i]) << i;
    EXPECT_EQ(m.lap(), lap[i]) << i;
    EXPECT_FALSE(m.done()) << i;
  }
  EXPECT_FALSE(m.update(at(12.0), kStill));  // the last waypoint of the last lap: done, no change
  EXPECT_TRUE(m.done());
  EXPECT_EQ(m.index(), 3u);
  EXPECT_EQ(m.lap(), 2u);
  EXPECT_EQ(m.active().p_W, Eigen::Vector3d(12.0, 0.0, -1.0));  // stays the target
  EXPECT_FALSE(m.update(at(0.0), kStill));
  EXPECT_TRUE(m.done());
}

TEST(Mission, NewLapLegStartsAtTheLastWaypoint) {
  Mission m(three_laps(), MissionParams{}, at(0.0));
  for (double north : {0.0, 4.0, 8.0, 12.0}) ASSERT_TRUE(m.update(at(north), kStill));
  EXPECT_EQ(m.index(), 1u);
  EXPECT_EQ(m.lap(), 1u);
  EXPECT_EQ(m.leg_start(), Eigen::Vector3d(12.0, 0.0, -1.0));
  // The leg from 12 m back to 4 m runs south: 4.6 m is before its plane, 3.9 m past it.
  EXPECT_FALSE(m.update(at(4.6, 3.0), kStill));
  EXPECT_TRUE(m.update(at(3.9, 3.0), kStill));
}

TEST(Mission, ResumeWhereAPeerIs) {
  Mission m(three_laps(), MissionParams{}, at(0.0));
  EXPECT_TRUE(m.resume(2, 1, false));
  EXPECT_EQ(m.index(), 2u);
  EXPECT_EQ(m.lap(), 1u);
  EXPECT_EQ(m.leg_start(), Eigen::Vector3d(4.0, 0.0, -1.0));
  EXPECT_TRUE(m.resume(1, 2, false));  // a later lap's first leg comes from the last waypoint
  EXPECT_EQ(m.leg_start(), Eigen::Vector3d(12.0, 0.0, -1.0));
  EXPECT_TRUE(m.resume(3, 2, true));
  EXPECT_TRUE(m.done());
}

TEST(Mission, ResumeRefusesProgressOutsideThePlan) {
  Mission m(three_laps(), MissionParams{}, at(0.0));
  EXPECT_FALSE(m.resume(4, 0, false));  // no waypoint 4
  EXPECT_FALSE(m.resume(1, 3, false));  // no lap 3 of 3
  EXPECT_FALSE(m.resume(0, 1, false));  // the take-off is flown in lap 0 only
  EXPECT_EQ(m.index(), 0u);
  EXPECT_EQ(m.lap(), 0u);
  EXPECT_EQ(m.leg_start(), at(0.0));
}

// validate() is check_flightplan without limits (its rules at their boundaries:
// test_flightplan_check.cpp): the message names the rule, the waypoint and what is allowed.
TEST(Flightplan, ValidateNamesTheProblem) {
  Flightplan p = three_laps();
  EXPECT_EQ(p.validate(), "");
  p.laps = 0;
  EXPECT_EQ(p.validate(), "bad-field: laps is 0; allowed: at least 1");
  p = three_laps();
  p.loop_start = 4;
  EXPECT_EQ(p.validate(), "bad-field: loop_start 4 is not a waypoint; allowed: 0 to 3");
  p = three_laps();
  p.waypoints[2].speed_mps = 30.5;
  EXPECT_EQ(p.validate(), "too-fast at waypoint 2: speed_mps 30.5 is above what the vehicle reaches; allowed: 0 to 30 m/s");
  p = three_laps();
  p.waypoints[1].acceptance_radius_m = 0.0;
  EXPECT_EQ(p.validate(), "bad-field at waypoint 1: acceptance_radius_m 0; allowed: (0, 10]");
  p = three_laps();
  p.waypoints[3].p_W.z() = std::nan("");
  EXPECT_EQ(p.validate().rfind("not-finite at waypoint 3: p_W [", 0), 0u) << p.validate();
  p = three_laps();
  p.waypoints[0].heading_rad = INFINITY;
  EXPECT_EQ(p.validate(), "not-finite at waypoint 0: heading is infinite; allowed: finite, or NaN (keep)");
  p = three_laps();
  p.waypoints[0].controller = "lqr";
  EXPECT_EQ(p.validate(), "bad-field at waypoint 0: controller 'lqr' is not allowed; allowed: bangbang, bangbang-comp, pid");
  p.waypoints.clear();
  EXPECT_EQ(p.validate(), "empty: the flightplan has no waypoints; allowed: 1 to 64");
}

}  // namespace
}  // namespace swiftlet::guidance
