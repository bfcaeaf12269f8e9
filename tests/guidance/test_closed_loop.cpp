// The guidance controllers in closed loop with the real plant, IMU and INDI libraries (no DDS,
// guidance on the true state; tools/sim_flight.hpp): the thesis's Table III in kind.
#include "vehicle/vehicle_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "common/params.hpp"
#include "tools/sim_flight.hpp"

namespace swiftlet::tools {
namespace {

const std::string kDeploy = SWIFTLET_DEPLOY_DIR;
// The thesis's indoor flights used 25-35 deg.
constexpr double kMaxTiltDeg = 30.0;

SimFlightConfig config(const char* controller) {
  const sim::VehicleParams vehicle = vehicle::load_vehicle_file(kDeploy + "/vehicles/bebop.yaml");
  SimFlightConfig c = make_sim_flight_config(vehicle, kMaxTiltDeg, controller);
  // The Bebop's shipped transition fit.
  params::load_file(c.guidance.compensation, kDeploy + "/vehicles/bebop.transition.yaml");
  return c;
}

// A rest-to-rest leg from hover; heading NaN faces the target, 0 keeps the nose north.
LegMetrics fly(const char* controller, const Eigen::Vector3d& leg_W, double heading_rad = NAN) {
  const SimFlightConfig c = config(controller);
  SimFlight sim(c);
  guidance::Target t;
  t.p_WT = c.p_start_WB + leg_W;
  t.desired_speed_mps = 0.0;
  t.heading_rad = heading_rad;
  return measure_leg(sim.fly(t, 6.0), c.p_start_WB, t);
}

void print_table(const char* title, const std::initializer_list<std::pair<const char*, const LegMetrics*>>& rows) {
  std::printf("%s (max tilt %.0f deg; plant RK4 2048 Hz, INDI and guidance 512 Hz, true state):\n", title,
              kMaxTiltDeg);
  std::printf("  %-14s %10s %12s %19s %12s\n", "controller", "arrival s", "overshoot m", "velocity error m/s",
              "final err m");
  for (const auto& [name, m] : rows) {
    std::printf("  %-14s %10.3f %12.3f %19.3f %12.3f\n", name, m->arrival_s, m->overshoot_m, m->velocity_error_mps,
                m->final_error_m);
  }
}

TEST(ClosedLoopFlight, FourMetreForwardLegInTheSeedsOrder) {
  const Eigen::Vector3d leg(4.0, 0.0, 0.0);
  const LegMetrics bb = fly("bangbang", leg);
  const LegMetrics comp = fly("bangbang-comp", leg);
  const LegMetrics pid = fly("pid", leg);
  print_table("4 m forward leg, rest to rest", {{"bangbang", &bb}, {"bangbang-comp", &comp}, {"pid", &pid}});
  for (const LegMetrics* m : {&bb, &comp, &pid}) {
    ASSERT_TRUE(std::isfinite(m->arrival_s)) << "every controller must reach the target plane";
    EXPECT_LT(m->final_error_m, 0.05);
    EXPECT_LT(m->final_speed_mps, 0.05);
  }
  // Thesis Table III: bang-bang arrives before PID ...
  EXPECT_LT(bb.arrival_s, pid.arrival_s);
  EXPECT_LT(comp.arrival_s, pid.arrival_s);
  // ... compensation takes most of the overshoot and of the velocity error at the target ...
  EXPECT_LT(comp.overshoot_m, 0.5 * bb.overshoot_m);
  EXPECT_LT(comp.velocity_error_mps, 0.5 * bb.velocity_error_mps);
  // ... and the high-gain PID overshoots least, but does cross the target.
  EXPECT_LT(pid.overshoot_m, comp.overshoot_m);
  EXPECT_LT(pid.overshoot_m, 0.05);
  EXPECT_LT(pid.arrival_s, 3.0);
  RecordProperty("arrival_s", std::to_string(bb.arrival_s) + " " + std::to_string(comp.arrival_s) + " " +
                                  std::to_string(pid.arrival_s));
}

// The thesis: compensation reduces overshoot and velocity error for every manoeuvre; the backward
// and sideways legs use the pitch-backward and roll models.
TEST(ClosedLoopFlight, CompensationHelpsBackwardAndSideways) {
  for (const auto& [name, leg] : {std::pair{"4 m backward leg", Eigen::Vector3d(-4.0, 0.0, 0.0)},
                                  std::pair{"4 m sideways leg", Eigen::Vector3d(0.0, 4.0, 0.0)}}) {
    const LegMetrics bb = fly("bangbang", leg, 0.0);
    const LegMetrics comp = fly("bangbang-comp", leg, 0.0);
    print_table(name, {{"bangbang", &bb}, {"bangbang-comp", &comp}});
    ASSERT_TRUE(std::isfinite(bb.arrival_s) && std::isfinite(comp.arrival_s)) << name;
    EXPECT_LT(comp.overshoot_m, 0.5 * bb.overshoot_m) << name;
    EXPECT_LT(comp.velocity_error_mps, 0.5 * bb.velocity_error_mps) << name;
    EXPECT_LT(comp.final_error_m, 0.05) << name;
  }
}

}  // namespace
}  // namespace swiftlet::tools
