// The flightplan rules (components/guidance/flightplan_check.hpp) at each boundary, the limits a
// guidance derives from its vehicle (plan_limits.hpp) against answers computed here, and the
// flightplan file reader handing an overlong or empty plan to the rules.

#include "components/guidance/flightplan_check.hpp"
#include "components/guidance/flightplan_file.hpp"
#include "components/guidance/plan_limits.hpp"
#include "common/params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace swiftlet::guidance {
namespace {

Waypoint at(double north, double east = 0.0, double down = -1.0, double speed_mps = 0.0) {
  Waypoint w;
  w.p_W = {north, east, down};
  w.speed_mps = speed_mps;
  return w;
}

Flightplan plan_of(std::vector<Waypoint> wps) {
  Flightplan p;
  p.id = 3;
  p.waypoints = std::move(wps);
  return p;
}

// A 10 x 8 x 3 m room, ground at down 0, and 6 m/s at most.
PlanLimits room() {
  PlanLimits l;
  l.fence = GeofenceBox{{-5.0, -4.0, -3.0}, {5.0, 4.0, 0.5}};
  l.ground_down_m = 0.0;
  l.max_speed_mps = 6.0;
  return l;
}

PlanCheck check_one(const Waypoint& w) { return check_flightplan(plan_of({at(0.0), w}), room()); }

TEST(FlightplanCheck, InsideEveryLimitIsAccepted) {
  const PlanCheck c = check_flightplan(plan_of({at(0.0), at(5.0, 4.0, 0.0, 6.0), at(-5.0, -4.0, -3.0)}), room());
  EXPECT_TRUE(c.ok()) << c.message;
  EXPECT_EQ(c.message, "");
}

TEST(FlightplanCheck, BelowGroundAtTheBoundary) {
  EXPECT_TRUE(check_one(at(1.0, 0.0, 0.0)).ok());  // on the ground
  const PlanCheck c = check_one(at(1.0, 0.0, 0.001));
  EXPECT_EQ(c.rule, PlanRule::BelowGround);
  EXPECT_EQ(c.waypoint, 1u);
  EXPECT_EQ(c.message.rfind("below-ground at waypoint 1: p_W [1, 0, 0.001] is 0.001 m below the ground", 0), 0u)
      << c.message;
  EXPECT_NE(c.message.find("allowed: down <= 0"), std::string::npos) << c.message;
  // The plan: 5 m below the ground.
  EXPECT_EQ(check_one(at(1.0, 0.0, 5.0)).rule, PlanRule::BelowGround);
}

TEST(FlightplanCheck, OutsideTheGeofenceOnEveryWall) {
  EXPECT_TRUE(check_one(at(5.0)).ok());
  for (const Waypoint& w : {at(5.001), at(-5.001), at(0.0, 4.001), at(0.0, -4.001), at(0.0, 0.0, -3.001), at(1e9)}) {
    const PlanCheck c = check_one(w);
    EXPECT_EQ(c.rule, PlanRule::OutsideGeofence) << c.message;
    EXPECT_EQ(c.waypoint, 1u);
    EXPECT_NE(c.message.find("outside-geofence at waypoint 1: "), std::string::npos) << c.message;
    EXPECT_NE(c.message.find("allowed: from [-5, -4, -3] to [5, 4, 0.5] m (NED)"), std::string::npos) << c.message;
  }
}

TEST(FlightplanCheck, TooFastAtTheBoundary) {
  EXPECT_TRUE(check_one(at(1.0, 0.0, -1.0, 6.0)).ok());
  const PlanCheck c = check_one(at(1.0, 0.0, -1.0, 6.001));
  EXPECT_EQ(c.rule, PlanRule::TooFast);
  EXPECT_EQ(c.message, "too-fast at waypoint 1: speed_mps 6.001 is above what the vehicle reaches; allowed: 0 to 6 m/s");
}

TEST(FlightplanCheck, NotFiniteFields) {
  Waypoint w = at(1.0);
  w.p_W.y() = std::nan("");
  EXPECT_EQ(check_one(w).rule, PlanRule::NotFinite);
  w = at(1.0);
  w.p_W.x() = INFINITY;
  EXPECT_EQ(check_one(w).rule, PlanRule::NotFinite);  // not-finite before outside-geofence
  w = at(1.0);
  w.speed_mps = std::nan("");
  EXPECT_EQ(check_one(w).message, "not-finite at waypoint 1: speed_mps nan is not finite");
  w = at(1.0);
  w.acceptance_radius_m = INFINITY;
  EXPECT_EQ(check_one(w).rule, PlanRule::NotFinite);
  w = at(1.0);
  w.heading_rad = std::nan("");  // NaN heading means "keep": allowed
  EXPECT_TRUE(check_one(w).ok());
}

TEST(FlightplanCheck, EmptyAndTooManyWaypoints) {
  PlanCheck c = check_flightplan(plan_of({}), room());
  EXPECT_EQ(c.rule, PlanRule::Empty);
  EXPECT_EQ(c.waypoint, PlanCheck::npos);
  EXPECT_EQ(c.message, "empty: the flightplan has no waypoints; allowed: 1 to 64");
  EXPECT_TRUE(check_flightplan(plan_of(std::vector<Waypoint>(64, at(1.0))), room()).ok());
  c = check_flightplan(plan_of(std::vector<Waypoint>(65, at(1.0))), room());
  EXPECT_EQ(c.rule, PlanRule::TooManyWaypoints);
  c = check_flightplan(plan_of(std::vector<Waypoint>(10000, at(1.0))), room());
  EXPECT_EQ(c.rule, PlanRule::TooManyWaypoints);
  EXPECT_EQ(c.message, "too-many-waypoints: 10000 waypoints; allowed: 1 to 64");
}

TEST(FlightplanCheck, TheFirstBrokenRuleInFlightOrderIsNamed) {
  const PlanCheck c = check_flightplan(plan_of({at(0.0), at(1.0, 0.0, -1.0, 7.0), at(1.0, 0.0, 2.0)}), room());
  EXPECT_EQ(c.rule, PlanRule::TooFast);
  EXPECT_EQ(c.waypoint, 1u);
}

TEST(FlightplanCheck, RuleNames) {
  EXPECT_EQ(to_string(PlanRule::BelowGround), "below-ground");
  EXPECT_EQ(to_string(PlanRule::OutsideGeofence), "outside-geofence");
  EXPECT_EQ(to_string(PlanRule::TooFast), "too-fast");
  EXPECT_EQ(to_string(PlanRule::NotFinite), "not-finite");
  EXPECT_EQ(to_string(PlanRule::Empty), "empty");
  EXPECT_EQ(to_string(PlanRule::TooManyWaypoints), "too-many-waypoints");
}

TEST(GeofenceParams, MaxMustExceedMinOnEveryAxis) {
  GeofenceParams g;
  EXPECT_EQ(params::check(g), "");
  g.max_m.y() = g.min_m.y();
  EXPECT_EQ(params::check(g),
            "key 'max_m': element 1 = -50 is not above min_m's -50; allowed: max_m > min_m on every axis");
}

// m 0.5 kg, Cd 0.4 kg/s, 30 deg: k = 0.8 1/s, a = 9.81 tan(30 deg) m/s^2.
GuidanceParams model() {
  GuidanceParams g;
  g.vehicle.mass_kg = 0.5;
  g.vehicle.drag_coefficient_kgps = 0.4;
  g.vehicle.gravity_mps2 = 9.81;
  g.vehicle.max_thrust_to_weight = 2.0;
  g.vehicle.max_tilt_deg = 30.0;
  g.vehicle.max_tilt_rate_degps = 360.0;
  return g;
}

TEST(PlanLimits, TheFastestSpeedIsTheClampOfTheTerminalSpeed) {
  const double terminal = 9.81 * std::tan(std::numbers::pi / 6.0) / 0.8;  // 7.0798 m/s
  EXPECT_NEAR(max_reachable_speed_mps(model()), 0.95 * terminal, 1e-12);
  GeofenceParams f;
  f.ground_down_m = 0.25;
  const PlanLimits l = plan_limits(model(), f);
  EXPECT_NEAR(l.max_speed_mps, 0.95 * terminal, 1e-12);
  EXPECT_EQ(l.ground_down_m, 0.25);
  EXPECT_EQ(l.fence.max_W, f.max_m);
  EXPECT_EQ(l.fence.min_W, f.min_m);
  GuidanceParams light = model();
  light.vehicle.drag_coefficient_kgps = 0.01;  // terminal 283 m/s: the 30 m/s of every plan holds
  EXPECT_EQ(plan_limits(light, f).max_speed_mps, 30.0);
}

// The brake of m v' = -F - Cd v integrated here with RK4 on (x, v) until rest: the distance.
double rk4_braking_distance(double v0, double a, double k) {
  double x = 0.0, v = v0;
  const double h = 1e-4;  // s
  auto dv = [&](double vv) { return -a - k * vv; };
  while (v + h * dv(v) > 0.0) {
    const double k1v = dv(v), k2v = dv(v + 0.5 * h * k1v), k3v = dv(v + 0.5 * h * k2v), k4v = dv(v + h * k3v);
    const double k1x = v, k2x = v + 0.5 * h * k1v, k3x = v + 0.5 * h * k2v, k4x = v + h * k3v;
    x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return x + v * v / (2.0 * (a + k * v));  // the last sliver, under a nearly constant deceleration
}

TEST(PlanLimits, StopPointIsReactionThenTheFullBrake) {
  const GuidanceParams g = model();
  GeofenceParams f;
  f.reaction_s = 0.1;
  const double a = 9.81 * std::tan(std::numbers::pi / 6.0);
  const Eigen::Vector3d p(1.0, 2.0, -1.0);
  const Eigen::Vector3d v(3.0, 4.0, -0.5);  // 5 m/s horizontally
  const double d = 5.0 * 0.1 + rk4_braking_distance(5.0, a, 0.8);
  const Eigen::Vector3d stop = stop_point_W(p, v, g, f.reaction_s);
  EXPECT_NEAR(stop.x(), 1.0 + 0.6 * d, 1e-4);
  EXPECT_NEAR(stop.y(), 2.0 + 0.8 * d, 1e-4);
  EXPECT_EQ(stop.z(), -1.0);
  EXPECT_NEAR(stop_point_W(p, v, g, 0.0).x(), 1.0 + 0.6 * (d - 0.5), 1e-4);  // the brake alone
  EXPECT_EQ(stop_point_W(p, Eigen::Vector3d(0.01, 0.0, 1.0), g, f.reaction_s), p);  // at rest
}

// Thrust tilted `deg` toward north (a pitch of -deg at heading north), in world NED.
Eigen::Vector3d thrust_north(double deg) {
  const double r = deg * std::numbers::pi / 180.0;
  return {std::sin(r), 0.0, -std::cos(r)};
}

TEST(PlanLimits, TheReactionAllowanceIsWhatIsLeftOfTheTiltReversal) {
  GuidanceParams g = model();
  GeofenceParams f;
  f.reaction_s = 0.1;
  const Eigen::Vector3d north(4.0, 0.0, 0.0);
  EXPECT_NEAR(tilt_along_motion_deg(north, thrust_north(30.0)), 30.0, 1e-9);
  EXPECT_NEAR(tilt_along_motion_deg(-north, thrust_north(30.0)), -30.0, 1e-9);
  EXPECT_NEAR(tilt_along_motion_deg(Eigen::Vector3d(0.0, 4.0, 0.0), thrust_north(30.0)), 0.0, 1e-9);
  EXPECT_NEAR(reaction_allowance_s(g, f, 30.0), 0.1 + 60.0 / 360.0, 1e-12);  // -30 to +30 deg at 360 deg/s
  EXPECT_NEAR(reaction_allowance_s(g, f, 0.0), 0.1 + 30.0 / 360.0, 1e-12);   // level
  EXPECT_NEAR(reaction_allowance_s(g, f, -30.0), 0.1, 1e-12);                // braking already
  g.vehicle.max_tilt_deg = 70.0;  // thesis Table I: 140 deg to reverse
  EXPECT_NEAR(reaction_allowance_s(g, f, 70.0), 0.1 + 140.0 / 360.0, 1e-12);
}

TEST(PlanLimits, HeadingThroughTheFenceOnlyTowardAWall) {
  const GuidanceParams g = model();
  GeofenceParams f;
  f.min_m = {-10.0, -10.0, -5.0};
  f.max_m = {10.0, 10.0, 0.5};
  f.margin_m = 0.2;
  f.reaction_s = 0.1;
  const double a = 9.81 * std::tan(std::numbers::pi / 6.0);
  // Accelerating north at the full 30 deg: the whole reversal to the brake is ahead.
  const double reach = 4.0 * (0.1 + 60.0 / 360.0) + rk4_braking_distance(4.0, a, 0.8);
  const double trigger = 10.0 - 0.2 - reach;  // north at which the stop point reaches the margin
  const Eigen::Vector3d v(4.0, 0.0, 0.0);
  const Eigen::Vector3d fwd = thrust_north(30.0);
  EXPECT_FALSE(heading_through_fence({trigger - 1e-3, 0.0, -1.0}, v, fwd, g, f));
  EXPECT_TRUE(heading_through_fence({trigger + 1e-3, 0.0, -1.0}, v, fwd, g, f));
  // Braking already at -30 deg: only reaction_s is left, 4 m/s x 1/6 s = 0.667 m later.
  EXPECT_FALSE(heading_through_fence({trigger + 0.66, 0.0, -1.0}, v, thrust_north(-30.0), g, f));
  EXPECT_TRUE(heading_through_fence({trigger + 0.67, 0.0, -1.0}, v, thrust_north(-30.0), g, f));
  EXPECT_FALSE(heading_through_fence({trigger + 1e-3, 0.0, -1.0}, -v, fwd, g, f));  // moving away
  EXPECT_TRUE(heading_through_fence({0.0, -trigger - 1e-3, -1.0}, Eigen::Vector3d(0.0, -4.0, 0.0),
                                    Eigen::Vector3d(0.0, -0.5, -std::sqrt(0.75)), g, f));
  EXPECT_FALSE(heading_through_fence({9.9, 0.0, -1.0}, Eigen::Vector3d::Zero(), fwd, g, f));  // at rest in the margin
  const Eigen::Vector3d hold = hold_point_inside_W({12.0, -11.0, -1.0}, f);
  EXPECT_EQ(hold, Eigen::Vector3d(9.8, -9.8, -1.0));
}

TEST(FlightplanFile, TenThousandWaypointsAreRefusedByTheRule) {
  const std::string path = (std::filesystem::temp_directory_path() / "swiftlet_10000_waypoints.yaml").string();
  {
    std::ofstream out(path);
    out << "id: 9\nwaypoints:\n";
    for (int i = 0; i < 10000; ++i) out << "  - {p_W: [0, 0, -1]}\n";
  }
  try {
    load_flightplan(path);
    FAIL() << "accepted";
  } catch (const params::ParamError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": refused: too-many-waypoints: 10000 waypoints; allowed: 1 to 64");
  }
  {
    std::ofstream out(path);
    out << "id: 9\nwaypoints: []\n";
  }
  try {
    load_flightplan(path);
    FAIL() << "accepted";
  } catch (const params::ParamError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": refused: empty: the flightplan has no waypoints; allowed: 1 to 64");
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace swiftlet::guidance
