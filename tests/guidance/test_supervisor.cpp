// Guidance supervision (components/guidance/supervisor.hpp) by unit, with exact answers: fresh
// and new estimates, the untrusted hold and landing with its timeout and open-loop thrust,
// trust returning, controller choice, flightplans offered, and a hot standby's resume.

#include "components/guidance/supervisor.hpp"

#include "components/guidance/plan_limits.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace swiftlet::guidance {
namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;
constexpr std::int64_t kMs = 1'000'000;  // ns

// A vehicle with round numbers: weight 0.5 kg * 9.81 m/s^2 = 4.905 N, drag 0.4 kg/s.
SupervisorParams params() {
  SupervisorParams p;
  p.guidance.vehicle.mass_kg = 0.5;
  p.guidance.vehicle.drag_coefficient_kgps = 0.4;
  p.guidance.vehicle.gravity_mps2 = 9.81;
  p.guidance.vehicle.max_thrust_to_weight = 2.0;
  p.guidance.vehicle.max_tilt_deg = 30.0;
  p.guidance.vehicle.max_tilt_rate_degps = 360.0;
  return p;
}

Waypoint wp(double north, double speed_mps = 0.0, const std::string& controller = "") {
  Waypoint w;
  w.p_W = {north, 0.0, -1.0};
  w.speed_mps = speed_mps;
  w.controller = controller;
  return w;
}

// Hover at the origin, then 10 m north to rest.
Flightplan plan(std::uint32_t id = 1) {
  Flightplan p;
  p.id = id;
  p.waypoints = {wp(0.0), wp(10.0)};
  return p;
}

SupervisedEstimate estimate(std::int64_t stamp_ns, std::uint64_t seq, double north = 0.0, bool trusted = true,
                            double yaw_rad = 0.0) {
  SupervisedEstimate e;
  e.stamp_ns = stamp_ns;
  e.seq = seq;
  e.writer = "estimator";
  e.p_WB = {north, 0.0, -1.0};
  e.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  e.position_trusted = trusted;
  return e;
}

// Steps at the estimate's own stamp (no transport delay).
class Fly {
 public:
  explicit Fly(const SupervisorParams& p) : s(p) {}
  Step at(std::int64_t t_ns, double north = 0.0, bool trusted = true, double yaw_rad = 0.0,
          const std::optional<PeerProgress>& peer = std::nullopt) {
    return s.step(t_ns, estimate(t_ns, ++seq, north, trusted, yaw_rad), peer);
  }
  Supervisor s;
  std::uint64_t seq = 0;
};

TEST(Supervisor, WaitsForAFlightplan) {
  Fly f(params());
  EXPECT_EQ(f.at(kNsPerS).result, StepResult::WaitingForPlan);
  ASSERT_EQ(f.s.offer_plan(plan()).message, "");
  const Step s = f.at(kNsPerS + 2 * kMs);
  EXPECT_EQ(s.result, StepResult::Command);
  EXPECT_TRUE(s.events.started_plan);
  EXPECT_EQ(s.controller, "bangbang");
  EXPECT_EQ(s.supervision, Supervision::Flying);
}

TEST(Supervisor, StaleEstimateGivesNoCommand) {
  SupervisorParams p = params();  // state_timeout_s 0.1
  Supervisor s(p);
  s.offer_plan(plan());
  const std::int64_t stamp = 5 * kNsPerS;
  EXPECT_EQ(s.step(stamp + 100 * kMs + 1000, estimate(stamp, 1), std::nullopt).result, StepResult::Stale);
  EXPECT_EQ(s.step(stamp + 99 * kMs, estimate(stamp, 1), std::nullopt).result, StepResult::Command);
}

TEST(Supervisor, EachEstimateOnce) {
  Supervisor s(params());
  s.offer_plan(plan());
  const std::int64_t t = 5 * kNsPerS;
  EXPECT_EQ(s.step(t, estimate(t, 1), std::nullopt).result, StepResult::Command);
  EXPECT_EQ(s.step(t + kMs, estimate(t, 1), std::nullopt).result, StepResult::Repeated);
  SupervisedEstimate standby = estimate(t, 1);
  standby.writer = "estimator_standby";  // the same seq from another estimator is new
  EXPECT_EQ(s.step(t + kMs, standby, std::nullopt).result, StepResult::Command);
  EXPECT_EQ(s.step(t + 2 * kMs, estimate(t + 2 * kMs, 2), std::nullopt).result, StepResult::Command);
}

TEST(Supervisor, InvalidEstimateIsDropped) {
  Supervisor s(params());
  s.offer_plan(plan());
  const std::int64_t t = 5 * kNsPerS;
  SupervisedEstimate e = estimate(t, 1);
  e.v_WB_W.y() = std::nan("");
  EXPECT_EQ(s.step(t, e, std::nullopt).result, StepResult::InvalidState);
  // A quaternion counts as unit while |w^2 + x^2 + y^2 + z^2 - 1| < 2e-3.
  e = estimate(t, 2);
  e.q_WB = Eigen::Quaterniond(std::sqrt(1.0021), 0.0, 0.0, 0.0);
  EXPECT_EQ(s.step(t, e, std::nullopt).result, StepResult::InvalidState);
  e = estimate(t, 3);
  e.q_WB = Eigen::Quaterniond(std::sqrt(1.0019), 0.0, 0.0, 0.0);
  EXPECT_EQ(s.step(t, e, std::nullopt).result, StepResult::Command);
}

TEST(Supervisor, HoldsThenLandsAfterLandAfterS) {
  SupervisorParams p = params();  // land_after_s 2, land_rate_mps 0.5
  Fly f(p);
  f.s.offer_plan(plan());
  EXPECT_EQ(f.at(7 * kNsPerS, 0.0).supervision, Supervision::Flying);
  // Trust lost at 8 s at 0.2 m north facing yaw 0.3 rad.
  Step s = f.at(8 * kNsPerS, 0.2, false, 0.3);
  EXPECT_EQ(s.result, StepResult::Command);
  EXPECT_EQ(s.supervision, Supervision::Holding);
  EXPECT_TRUE(s.events.hold_started);
  EXPECT_EQ(s.controller, "pid");
  EXPECT_EQ(f.s.hold_p_W(), Eigen::Vector3d(0.2, 0.0, -1.0));
  // The estimate drifts; the hold stays where trust was lost.
  s = f.at(9 * kNsPerS, 1.5, false, 0.3);
  EXPECT_FALSE(s.events.hold_started);
  EXPECT_EQ(f.s.hold_p_W(), Eigen::Vector3d(0.2, 0.0, -1.0));
  s = f.at(10 * kNsPerS - kMs, 1.5, false, 0.3);
  EXPECT_EQ(s.supervision, Supervision::Holding);
  EXPECT_NE(s.out.thrust_n, f.s.landing_thrust_n());
  s = f.at(10 * kNsPerS, 1.5, false, 0.3);
  EXPECT_EQ(s.supervision, Supervision::Landing);
  EXPECT_TRUE(s.events.landing_started);
  EXPECT_DOUBLE_EQ(s.events.held_s, 2.0);
  EXPECT_EQ(s.controller, "pid");
}

TEST(Supervisor, LandingIsLevelAtTheDragLimitedThrust) {
  for (const double rate_mps : {0.5, 1.0}) {
    SupervisorParams p = params();
    p.untrusted.land_rate_mps = rate_mps;
    p.untrusted.land_after_s = 0.0;
    Fly f(p);
    f.s.offer_plan(plan());
    const Step s = f.at(8 * kNsPerS, 0.0, false, 0.3);
    ASSERT_EQ(s.supervision, Supervision::Landing);
    EXPECT_EQ(s.out.roll_rad, 0.0);
    EXPECT_EQ(s.out.pitch_rad, 0.0);
    EXPECT_NEAR(s.out.yaw_rad, 0.3, 1e-12);
    // W - Cd v: 4.905 N - 0.4 kg/s * 0.5 m/s = 4.705 N; at 1 m/s 4.505 N.
    EXPECT_NEAR(s.out.thrust_n, rate_mps == 0.5 ? 4.705 : 4.505, 1e-12) << rate_mps;
  }
}

TEST(Supervisor, LandingIsNeverUndone) {
  SupervisorParams p = params();
  p.untrusted.land_after_s = 0.5;
  Fly f(p);
  f.s.offer_plan(plan());
  f.at(8 * kNsPerS, 0.0, false);
  ASSERT_EQ(f.at(8 * kNsPerS + 500 * kMs, 0.0, false).supervision, Supervision::Landing);
  const Step s = f.at(9 * kNsPerS, 0.0, true);  // trust is back: the landing goes on
  EXPECT_EQ(s.supervision, Supervision::Landing);
  EXPECT_FALSE(s.events.trust_returned);
  EXPECT_NEAR(s.out.thrust_n, 4.705, 1e-12);
}

TEST(Supervisor, TrustBeforeTheLandingResumesAndRestartsTheTimeout) {
  Fly f(params());
  f.s.offer_plan(plan());
  f.at(7 * kNsPerS);
  f.at(8 * kNsPerS, 0.0, false);
  Step s = f.at(9 * kNsPerS + 500 * kMs, 0.0, true);
  EXPECT_EQ(s.supervision, Supervision::Flying);
  EXPECT_TRUE(s.events.trust_returned);
  EXPECT_DOUBLE_EQ(s.events.held_s, 1.5);
  EXPECT_EQ(s.controller, "bangbang");
  // Lost again at 9.6 s: the 2 s count from there, not from 8 s.
  s = f.at(9 * kNsPerS + 600 * kMs, 0.1, false);
  EXPECT_TRUE(s.events.hold_started);
  EXPECT_EQ(f.at(11 * kNsPerS + 500 * kMs, 0.1, false).supervision, Supervision::Holding);
  EXPECT_EQ(f.at(11 * kNsPerS + 600 * kMs, 0.1, false).supervision, Supervision::Landing);
}

TEST(Supervisor, EachLegFliesItsController) {
  SupervisorParams p = params();
  p.guidance.controller = "pid";
  Fly f(p);
  Flightplan fp;
  fp.id = 3;
  fp.waypoints = {wp(0.0), wp(10.0, 0.0, "bangbang"), wp(0.0)};
  f.s.offer_plan(fp);
  Step s = f.at(kNsPerS, 0.0);  // waypoint 0 (the default controller) reached at once
  EXPECT_TRUE(s.events.waypoint_changed);
  EXPECT_EQ(f.s.mission()->index(), 1u);
  EXPECT_EQ(s.controller, "bangbang");
  s = f.at(kNsPerS + 2 * kMs, 5.0);
  EXPECT_FALSE(s.events.waypoint_changed);
  EXPECT_EQ(s.controller, "bangbang");
  s = f.at(kNsPerS + 4 * kMs, 10.0);
  EXPECT_TRUE(s.events.waypoint_changed);
  EXPECT_EQ(f.s.mission()->index(), 2u);
  EXPECT_EQ(s.controller, "pid");
}

TEST(Supervisor, OfferedPlans) {
  Fly f(params());
  Flightplan bad = plan();
  bad.laps = 0;
  EXPECT_EQ(f.s.offer_plan(bad).message, "bad-field: laps is 0; allowed: at least 1");
  EXPECT_EQ(f.at(kNsPerS).result, StepResult::WaitingForPlan);
  ASSERT_EQ(f.s.offer_plan(plan(1)).message, "");
  f.at(kNsPerS + 2 * kMs);
  ASSERT_EQ(f.s.mission()->index(), 1u);  // the hover waypoint was reached at once
  // The plan flown, offered again (a transient-local resend): no restart.
  EXPECT_EQ(f.s.offer_plan(plan(1)).message, "");
  EXPECT_FALSE(f.at(kNsPerS + 4 * kMs, 1.0).events.started_plan);
  EXPECT_EQ(f.s.mission()->index(), 1u);
  // A new plan replaces it at the next estimate.
  EXPECT_EQ(f.s.offer_plan(plan(2)).message, "");
  const Step s = f.at(kNsPerS + 6 * kMs, 1.0);
  EXPECT_TRUE(s.events.started_plan);
  EXPECT_EQ(f.s.mission()->plan().id, 2u);
  EXPECT_EQ(f.s.mission()->index(), 0u);
}

TEST(Supervisor, AStandbyWaitsPeerWaitSWithoutAPeer) {
  SupervisorParams p = params();
  p.peer_wait_s = 0.5;
  Fly f(p);
  EXPECT_TRUE(f.s.listening());
  f.s.offer_plan(plan());
  EXPECT_EQ(f.at(kNsPerS).result, StepResult::WaitingForPlan);
  EXPECT_EQ(f.at(kNsPerS + 499 * kMs).result, StepResult::WaitingForPlan);
  const Step s = f.at(kNsPerS + 500 * kMs);
  EXPECT_EQ(s.result, StepResult::Command);
  EXPECT_TRUE(s.events.started_plan);
  EXPECT_FALSE(s.events.resumed_from_peer);
  EXPECT_FALSE(f.s.listening());
}

TEST(Supervisor, AStandbyContinuesWhereThePeerIs) {
  SupervisorParams p = params();
  p.peer_wait_s = 0.5;
  Fly f(p);
  f.s.offer_plan(plan(4));
  EXPECT_EQ(f.at(kNsPerS).result, StepResult::WaitingForPlan);
  const Step s = f.at(kNsPerS + 2 * kMs, 0.0, true, 0.0, PeerProgress{4, 1, 0, false, "guidance"});
  EXPECT_TRUE(s.events.started_plan);
  EXPECT_TRUE(s.events.resumed_from_peer);
  EXPECT_EQ(s.events.peer_writer, "guidance");
  EXPECT_EQ(f.s.mission()->index(), 1u);
  EXPECT_FALSE(f.s.listening());
  // Heard after the start: ignored.
  f.at(kNsPerS + 4 * kMs, 0.0, true, 0.0, PeerProgress{4, 0, 0, false, "guidance"});
  EXPECT_EQ(f.s.mission()->index(), 1u);
}

TEST(Supervisor, APeerOfAnotherPlanOrOutsideItIsNotFollowed) {
  SupervisorParams p = params();
  p.peer_wait_s = 0.5;
  {
    Fly f(p);
    f.s.offer_plan(plan(4));
    const Step s = f.at(kNsPerS, 0.0, true, 0.0, PeerProgress{5, 1, 0, false, "guidance"});
    EXPECT_TRUE(s.events.started_plan);  // a peer was heard: no more waiting
    EXPECT_FALSE(s.events.resumed_from_peer);
    EXPECT_FALSE(s.events.peer_out_of_plan);
    EXPECT_EQ(f.s.mission()->plan().id, 4u);
  }
  {
    Fly f(p);
    f.s.offer_plan(plan(4));
    const Step s = f.at(kNsPerS, 5.0, true, 0.0, PeerProgress{4, 9, 0, false, "guidance"});
    EXPECT_TRUE(s.events.peer_out_of_plan);
    EXPECT_FALSE(s.events.resumed_from_peer);
    EXPECT_EQ(f.s.mission()->index(), 0u);
  }
}

// A refused flightplan changes nothing: the plan flown stays, at its waypoint.
TEST(Supervisor, RefusedPlanKeepsTheCurrentOne) {
  SupervisorParams p = params();
  p.geofence.min_m = {-20.0, -20.0, -10.0};
  p.geofence.max_m = {20.0, 20.0, 0.5};
  Fly f(p);
  ASSERT_TRUE(f.s.offer_plan(plan(1)).ok());
  f.at(kNsPerS);
  f.at(kNsPerS + 2 * kMs);
  ASSERT_EQ(f.s.mission()->index(), 1u);
  Flightplan away = plan(2);
  away.waypoints[1].p_W.x() = 1e9;  // the plan, out of the arena
  const PlanCheck c = f.s.offer_plan(away);
  EXPECT_EQ(c.rule, PlanRule::OutsideGeofence);
  EXPECT_EQ(c.waypoint, 1u);
  Flightplan under = plan(3);
  under.waypoints[1].p_W.z() = 5.0;  // 5 m below the ground
  EXPECT_EQ(f.s.offer_plan(under).rule, PlanRule::BelowGround);
  Flightplan fast = plan(4);
  fast.waypoints[1].speed_mps = 7.0;  // above 0.95 of the 7.08 m/s terminal speed
  EXPECT_EQ(f.s.offer_plan(fast).rule, PlanRule::TooFast);
  const Step s = f.at(kNsPerS + 4 * kMs, 1.0);
  EXPECT_FALSE(s.events.started_plan);
  EXPECT_EQ(f.s.mission()->plan().id, 1u);
  EXPECT_EQ(f.s.mission()->index(), 1u);
  EXPECT_EQ(f.s.mission()->active().p_W.x(), 10.0);
}

// In flight toward a wall: the hold starts when the stop point reaches the margin, bang-bang
// brakes to it, the mission waits, and only a new flightplan ends it.
TEST(Supervisor, GeofenceHoldBeforeTheWall) {
  SupervisorParams p = params();
  p.geofence.min_m = {-20.0, -20.0, -10.0};
  p.geofence.max_m = {12.0, 20.0, 0.5};
  Supervisor sup(p);
  Flightplan fp = plan(1);
  fp.waypoints[1].p_W.x() = 11.9;  // inside the fence, but 4 m/s there does not stop in time
  fp.waypoints[1].speed_mps = 4.0;
  ASSERT_TRUE(sup.offer_plan(fp).ok());
  std::uint64_t seq = 0;
  auto at = [&](std::int64_t t_ns, double north, double v_north) {
    SupervisedEstimate e = estimate(t_ns, ++seq, north);
    e.v_WB_W = {v_north, 0.0, 0.0};
    return sup.step(t_ns, e, std::nullopt);
  };
  const Eigen::Vector3d v(4.0, 0.0, 0.0);
  const double allowance_s = reaction_allowance_s(p.guidance, p.geofence, 0.0);  // level: 0.1 s + 30 deg at 360 deg/s
  const Eigen::Vector3d stop = stop_point_W({8.0, 0.0, -1.0}, v, p.guidance, allowance_s);
  const double trigger = 8.0 + (12.0 - 0.2 - stop.x());  // the stop point reaches 11.8 m
  const double brake_m = stop_point_W({0.0, 0.0, -1.0}, v, p.guidance, 0.0).x();  // 1.035 m
  Step s = at(kNsPerS, trigger - 1e-3, 4.0);
  EXPECT_EQ(s.supervision, Supervision::Flying);
  EXPECT_FALSE(s.events.geofence_hold_started);
  s = at(kNsPerS + 2 * kMs, trigger + 1e-3, 4.0);
  EXPECT_TRUE(s.events.geofence_hold_started);
  EXPECT_EQ(s.supervision, Supervision::GeofenceHold);
  EXPECT_EQ(s.controller, "bangbang");
  // Held where the brake from here stops, the allowance x 4 m/s short of the margin: room for the reversal.
  EXPECT_NEAR(sup.hold_p_W().x(), trigger + 1e-3 + brake_m, 1e-9);
  EXPECT_NEAR(sup.hold_p_W().x(), 11.8 - 4.0 * (0.1 + 30.0 / 360.0) + 1e-3, 1e-9);
  EXPECT_GT(s.out.pitch_rad, 0.0);  // nose up (FRD): braking the northward motion
  s = at(kNsPerS + 4 * kMs, 11.9, 0.0);  // at the waypoint: the mission does not advance
  EXPECT_EQ(s.supervision, Supervision::GeofenceHold);
  EXPECT_FALSE(sup.mission()->done());
  ASSERT_TRUE(sup.offer_plan(plan(2)).ok());
  s = at(kNsPerS + 6 * kMs, 11.7, 0.0);
  EXPECT_TRUE(s.events.started_plan);
  EXPECT_EQ(s.supervision, Supervision::Flying);
}

TEST(Supervisor, GeofenceNotEnforcedFliesOn) {
  SupervisorParams p = params();
  p.geofence.max_m = {12.0, 20.0, 0.5};
  p.geofence.enforce = false;
  Supervisor sup(p);
  ASSERT_TRUE(sup.offer_plan(plan(1)).ok());
  SupervisedEstimate e = estimate(kNsPerS, 1, 11.5);
  e.v_WB_W = {6.0, 0.0, 0.0};
  EXPECT_EQ(sup.step(kNsPerS, e, std::nullopt).supervision, Supervision::Flying);
}

}  // namespace
}  // namespace swiftlet::guidance
