// The time-optimal reference against what is known in closed form (docs/optimal.md, Checks).
#include <gtest/gtest.h>

#include <cmath>

#include "components/guidance/params.hpp"
#include "components/guidance/switching.hpp"
#include "tools/optimal/flightplan_problems.hpp"
#include "tools/optimal/problem.hpp"

namespace swiftlet::optimal {
namespace {

Problem rest_to_rest(ModelLevel level, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  Problem p;
  p.level = level;
  p.points = {{a, 0.0}, {b, 0.0}};
  p.v_start_W = Eigen::Vector3d::Zero();
  p.v_end_W = Eigen::Vector3d::Zero();
  return p;
}

// The accelerating tilt of the point-mass model: the tilt limit, unless the thrust limit is lower.
double max_accel_mps2(const vehicle::VehicleParams& v) {
  return v.gravity_mps2 * std::tan(std::min(v.max_tilt_rad(), v.max_level_tilt_rad()));
}

TEST(Optimal, WithoutDragRestToRestIsTheAnalyticBangBang) {
  vehicle::VehicleParams v;
  v.drag_coefficient_kgps = 1e-7;  // kg/s: k = 2e-7 1/s, a relative effect below 1e-7 on a 0.6 s leg
  const double d = 2.5;
  const Solution s = solve(rest_to_rest(ModelLevel::PointMass, {0, 0, -1}, {d, 0, -1}), v);
  ASSERT_EQ(s.status, Status::Optimal) << s.message;
  const double analytic_s = 2.0 * std::sqrt(d / max_accel_mps2(v));  // 0.609 s
  // Trapezoidal collocation with the switch on a knot (a symmetric problem, an even mesh).
  EXPECT_NEAR(s.time_s, analytic_s, 1e-3 * analytic_s);
  EXPECT_NEAR(s.first_switch_s, 0.5 * analytic_s, 0.02 * analytic_s);
}

TEST(Optimal, ThirtyMetreLegWithDragMatchesTheSwitchingSolution) {
  const vehicle::VehicleParams v;  // the thesis's Table I vehicle
  const guidance::VehicleParams m = guidance::VehicleParams::of(v);
  guidance::SwitchProblem sp;
  sp.distance_m = 30.0;
  sp.accel_mps2 = max_accel_mps2(v);
  sp.k_per_s = m.decay_rate_per_s();
  const guidance::SwitchResult closed = guidance::solve_switch(sp);
  ASSERT_EQ(closed.status, guidance::SwitchStatus::Solved);
  ASSERT_NEAR(closed.switch_time_s, 1.917, 1e-3);

  const Solution s = solve(rest_to_rest(ModelLevel::PointMass, {0, 0, -1}, {30, 0, -1}), v);
  ASSERT_EQ(s.status, Status::Optimal) << s.message;
  EXPECT_NEAR(s.time_s, closed.arrival_time_s, 2e-3 * closed.arrival_time_s);
  // The switch lies inside one of the 80 fine intervals (0.03 s each).
  EXPECT_NEAR(s.first_switch_s, closed.switch_time_s, 0.03);
}

TEST(Optimal, DoublingTheMeshMovesTheOptimumLessThanTheTolerance) {
  const vehicle::VehicleParams v;
  OptimalParams o;
  for (ModelLevel level : {ModelLevel::PointMass, ModelLevel::RigidBody}) {
    const Solution s = solve(rest_to_rest(level, {0, 0, -1}, {2.5, 1.0, -1}), v, o);
    ASSERT_EQ(s.status, Status::Optimal) << to_string(level) << ": " << s.message;
    EXPECT_LT(s.mesh_change(), o.mesh_tolerance) << to_string(level);
    EXPECT_GT(s.coarse_time_s, 0.0);
  }
  // A mesh too coarse for the tolerance says so instead of presenting a number.
  o.intervals_per_leg = 4;
  o.mesh_tolerance = 1e-5;
  const Solution coarse = solve(rest_to_rest(ModelLevel::PointMass, {0, 0, -1}, {2.5, 1.0, -1}), v, o);
  EXPECT_EQ(coarse.status, Status::MeshNotConverged);
  EXPECT_EQ(exit_code(coarse.status), 5);
  EXPECT_NE(coarse.message.find("intervals_per_leg"), std::string::npos) << coarse.message;
}

TEST(Optimal, RigidBodyIsSlowerThanThePointMassAndEndsInAHover) {
  const vehicle::VehicleParams v;
  const Solution a = solve(rest_to_rest(ModelLevel::PointMass, {0, 0, -1}, {2.5, 0, -1}), v);
  const Solution b = solve(rest_to_rest(ModelLevel::RigidBody, {0, 0, -1}, {2.5, 0, -1}), v);
  ASSERT_EQ(a.status, Status::Optimal) << a.message;
  ASSERT_EQ(b.status, Status::Optimal) << b.message;
  // Tilting to 70 deg at 360 deg/s takes 0.19 s at each of the three reversals of the bang-bang.
  EXPECT_GT(b.time_s, a.time_s + 0.1);
  const Sample& end = b.samples.back();
  EXPECT_NEAR(end.x(0), 2.5, 1e-6);
  EXPECT_NEAR(end.x(3), 0.0, 1e-9);
  EXPECT_NEAR(end.x(7), 0.0, 1e-9);  // level
  for (const Sample& smp : b.samples) {
    EXPECT_LE(std::abs(smp.u(2) * std::cos(smp.x(6))), v.max_roll_pitch_rate_radps() + 1e-6);
    EXPECT_LE(smp.u(0), v.max_collective_thrust_n() + 1e-6);
  }
}

TEST(Optimal, LapPassesEveryCornerWithinItsRadius) {
  const vehicle::VehicleParams v;
  Problem p;
  const std::vector<Eigen::Vector3d> corners{{0, 0, -1}, {3, 0, -1}, {3, 4, -1}, {0, 4, -1}, {0, 0, -1}};
  for (const auto& c : corners) p.points.push_back({c, 0.7});
  p.periodic = true;
  for (ModelLevel level : {ModelLevel::PointMass, ModelLevel::RigidBody}) {
    p.level = level;
    const Solution s = solve(p, v);
    ASSERT_EQ(s.status, Status::Optimal) << to_string(level) << ": " << s.message;
    ASSERT_EQ(s.leg_times_s.size(), 4u);
    const int per_leg = static_cast<int>(s.samples.size() - 1) / 4;
    for (int i = 1; i <= 4; ++i) {
      const Sample& pass = s.samples[static_cast<std::size_t>(i * per_leg)];
      Eigen::Vector3d pos = corners[static_cast<std::size_t>(i)];
      pos.head<2>() = pass.x.head<2>();
      if (level == ModelLevel::RigidBody) pos.z() = pass.x(2);
      EXPECT_LE((pos - corners[static_cast<std::size_t>(i)]).norm(), 0.7 + 1e-6);
    }
    // Periodic: the end state is the start state.
    EXPECT_NEAR((s.samples.back().x - s.samples.front().x).norm(), 0.0, 1e-6);
    // Free passing speeds beat stopping at each corner: a lap is faster than 4 rest-to-rest legs
    // (on the point mass: the rigid body's rest-to-rest solves take minutes on a shared machine).
    if (level == ModelLevel::RigidBody) continue;
    double rests = 0.0;
    for (int i = 0; i < 4; ++i) {
      Problem r = rest_to_rest(level, corners[static_cast<std::size_t>(i)], corners[static_cast<std::size_t>(i + 1)]);
      rests += solve(r, v).time_s;
    }
    EXPECT_LT(s.time_s, rests);
  }
}

TEST(Optimal, BadProblemsGiveAStatusAndNoOptimum) {
  const vehicle::VehicleParams v;
  // Exit speed beyond what the tilt sustains against drag.
  Problem fast = rest_to_rest(ModelLevel::PointMass, {0, 0, -1}, {30, 0, -1});
  fast.v_end_W = Eigen::Vector3d(30.0, 0.0, 0.0);
  const Solution a = solve(fast, v);
  EXPECT_EQ(a.status, Status::InvalidProblem);
  EXPECT_NE(a.message.find("unreachable"), std::string::npos) << a.message;
  EXPECT_EQ(exit_code(a.status), 2);
  // A zero-length leg and a negative radius.
  EXPECT_EQ(solve(rest_to_rest(ModelLevel::PointMass, {1, 1, -1}, {1, 1, -1}), v).status, Status::InvalidProblem);
  Problem neg = rest_to_rest(ModelLevel::PointMass, {0, 0, -1}, {1, 0, -1});
  neg.points[1].acceptance_radius_m = -0.1;
  EXPECT_EQ(solve(neg, v).status, Status::InvalidProblem);
  // A tilt limit beyond the vehicle's.
  Problem steep = rest_to_rest(ModelLevel::PointMass, {0, 0, -1}, {1, 0, -1});
  steep.max_tilt_deg = 75.0;
  const Solution b = solve(steep, v);
  EXPECT_EQ(b.status, Status::InvalidProblem);
  EXPECT_NE(b.message.find("max_tilt_deg"), std::string::npos) << b.message;
  // IPOPT stopped by its iteration limit: no optimum, a status that says so.
  OptimalParams few;
  few.max_iterations = 10;
  const Solution c = solve(rest_to_rest(ModelLevel::RigidBody, {0, 0, -1}, {2.5, 0, -1}), v, few);
  EXPECT_EQ(c.status, Status::NotConverged) << c.time_s;
  EXPECT_EQ(exit_code(c.status), 4);
  EXPECT_NE(c.message.find("Maximum_Iterations_Exceeded"), std::string::npos) << c.message;
}

TEST(Optimal, SuggestedSpeedsAreTheLapsPassingSpeedsAlongEachLeg) {
  const vehicle::VehicleParams v;
  guidance::Flightplan plan;
  plan.laps = 3;
  plan.loop_start = 1;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(3, 0, -1), Eigen::Vector3d(3, 4, -1),
                                   Eigen::Vector3d(0, 4, -1), Eigen::Vector3d(0, 0, -1)}) {
    guidance::Waypoint w;
    w.p_W = p;
    w.speed_mps = 2.0;
    w.acceptance_radius_m = 0.7;
    plan.waypoints.push_back(w);
  }
  plan.waypoints[0].speed_mps = 0.0;
  ASSERT_TRUE(has_lap(plan));
  Problem lap = lap_problem(plan, ModelLevel::PointMass);
  lap.max_tilt_deg = 30.0;
  ASSERT_EQ(lap.points.size(), 5u);
  const Solution s = solve(lap, v);
  ASSERT_EQ(s.status, Status::Optimal) << s.message;
  const std::vector<double> speeds = suggested_speeds(plan, s);
  ASSERT_EQ(speeds.size(), 5u);
  EXPECT_EQ(speeds[0], 0.0);  // the take-off flies once and keeps its speed
  // Corner 2 is entered along +east from corner 1.
  EXPECT_NEAR(speeds[2], s.pass_velocity_W[2].y(), 0.005 + 1e-9);
  // The rectangle is symmetric under a half turn: corners 1 and 3, 2 and 4 alike.
  EXPECT_NEAR(speeds[1], speeds[3], 0.02);
  EXPECT_NEAR(speeds[2], speeds[4], 0.02);
  // Below the top speed the 30 deg tilt sustains against drag.
  const double top_mps = v.gravity_mps2 * std::tan(30.0 * M_PI / 180.0) * v.mass_kg / v.drag_coefficient_kgps;
  for (std::size_t i = 1; i < 5; ++i) {
    EXPECT_GT(speeds[i], 0.5);
    EXPECT_LT(speeds[i], top_mps);
  }
}

}  // namespace
}  // namespace swiftlet::optimal
