#include "common/params.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "components/guidance/axis.hpp"
#include "components/guidance/bangbang.hpp"
#include "components/guidance/controller.hpp"
#include "components/guidance/pid.hpp"
#include "random_count.hpp"

namespace swiftlet::guidance {
namespace {

GuidanceState at(double x, double y, double vx = 0.0, double vy = 0.0) {
  GuidanceState s;
  s.p_WB = {x, y, -1.0};
  s.v_WB_W = {vx, vy, 0.0};
  return s;
}

Target rest_target(double x, double y, double heading = 0.0) {
  Target t;
  t.p_WT = {x, y, -1.0};
  t.desired_speed_mps = 0.0;
  t.heading_rad = heading;
  return t;
}

VehicleParams bebop() { return VehicleParams::of(vehicle::VehicleParams{}); }

bool finite(const GuidanceOutput& o) {
  return std::isfinite(o.roll_rad) && std::isfinite(o.pitch_rad) && std::isfinite(o.yaw_rad) &&
         std::isfinite(o.thrust_n) && o.thrust_n >= 0.0;
}

// The Bebop of the thesis (the vehicle description's reference values) at its 70 deg limit, with
// its transition fit for bangbang-comp.
GuidanceParams params(const char* variant = "bangbang") {
  GuidanceParams p;
  p.controller = variant;
  p.vehicle = bebop();
  params::load_file(p.compensation, std::string(SWIFTLET_DEPLOY_DIR) + "/vehicles/bebop.transition.yaml");
  return p;
}

TEST(CriticalAxis, HysteresisKeepsTheAxisWhileErrorsAreClose) {
  EXPECT_EQ(select_critical_axis(10.0, 5.0, std::nullopt, 0.3), Axis::X);
  EXPECT_EQ(select_critical_axis(5.0, -10.0, std::nullopt, 0.3), Axis::Y);
  EXPECT_EQ(select_critical_axis(10.0, 10.2, Axis::X, 0.3), Axis::X);
  EXPECT_EQ(select_critical_axis(10.0, -10.4, Axis::X, 0.3), Axis::Y);
  EXPECT_EQ(select_critical_axis(10.2, 10.0, Axis::Y, 0.3), Axis::Y);
  EXPECT_EQ(select_critical_axis(10.4, 10.0, Axis::Y, 0.3), Axis::X);

  // In the controller: errors that alternate which one is larger by 0.1 m never flip the axis.
  BangBangController c(params());
  const Target t = rest_target(10.0, 10.0);
  int flips = 0;
  Axis last = Axis::X;
  for (int i = 0; i < 50; ++i) {
    const double d = (i % 2) ? 0.05 : -0.05;
    const GuidanceOutput o = c.update(at(d, -d), t, i * 0.002);
    if (i > 0 && o.status.axis != last) ++flips;
    last = o.status.axis;
    ASSERT_EQ(o.status.mode, Mode::Accelerate);
  }
  EXPECT_EQ(flips, 0);
}

TEST(BangBang, FirstUpdateOfAForwardLegAcceleratesAtFullPitch) {
  BangBangController c(params());
  const GuidanceOutput o = c.update(at(0, 0), rest_target(30.0, 0.0), 0.0);
  EXPECT_EQ(o.status.mode, Mode::Accelerate);
  EXPECT_EQ(o.status.reason, Reason::Nominal);
  EXPECT_EQ(o.status.axis, Axis::X);
  EXPECT_NEAR(o.pitch_rad, -70.0 * kDegToRad, 1e-12);  // nose down: forward in FRD/NED
  EXPECT_NEAR(o.roll_rad, 0.0, 1e-12);
  EXPECT_NEAR(o.status.switch_time_s, 1.9171377, 1e-6);
  EXPECT_NEAR(o.thrust_n, 0.452 * 9.81, 1e-9);  // measured attitude level, at altitude
  EXPECT_EQ(o.status.evaluations, 7);
}

TEST(BangBang, SidewaysLegSaturatesRoll) {
  BangBangController c(params());
  const GuidanceOutput o = c.update(at(0, 0), rest_target(2.0, -12.0), 0.0);
  EXPECT_EQ(o.status.axis, Axis::Y);
  EXPECT_NEAR(o.roll_rad, -70.0 * kDegToRad, 1e-12);  // target to the left
  EXPECT_LT(o.pitch_rad, 0.0);                          // and a little ahead
  EXPECT_TRUE(finite(o));
}

TEST(BangBang, HandsOverToPidWithinTheRadiusOfARestTarget) {
  BangBangController c(params());
  const Target t = rest_target(4.0, 0.0);
  GuidanceOutput o = c.update(at(3.0, 0.0, 2.0), t, 0.0);
  EXPECT_NE(o.status.mode, Mode::Pid);
  o = c.update(at(3.6, 0.0, 1.0), t, 0.01);
  EXPECT_EQ(o.status.mode, Mode::Pid);
  EXPECT_EQ(o.status.reason, Reason::PidHandover);
  // Latched: an overshoot out of the radius stays with PID.
  o = c.update(at(4.8, 0.0, 1.0), t, 0.02);
  EXPECT_EQ(o.status.mode, Mode::Pid);
  EXPECT_GT(o.pitch_rad, 0.0);  // pulling back
  // A non-rest target is not handed over.
  Target through = t;
  through.desired_speed_mps = 2.0;
  o = c.update(at(3.6, 0.0, 1.0), through, 0.03);
  EXPECT_NE(o.status.mode, Mode::Pid);
}

TEST(BangBang, EdgeCasesGiveDefinedCommandsAndReasons) {
  const GuidanceParams p = params();
  {  // target behind the direction of flight
    BangBangController c(p);
    const GuidanceOutput o = c.update(at(0, 0, 5.0), rest_target(-10.0, 0.0, 0.0), 0.0);
    EXPECT_EQ(o.status.reason, Reason::MovingAway);
    EXPECT_NEAR(o.pitch_rad, 70.0 * kDegToRad, 1e-12);  // nose up: accelerate backward
    EXPECT_TRUE(finite(o));
  }
  {  // too fast to stop: brake at full angle and say so
    BangBangController c(p);
    const GuidanceOutput o = c.update(at(0, 0, 15.0), rest_target(2.5, 0.0), 0.0);
    EXPECT_EQ(o.status.reason, Reason::TooFastToStop);
    EXPECT_EQ(o.status.mode, Mode::Brake);
    EXPECT_NEAR(o.pitch_rad, 70.0 * kDegToRad, 1e-12);
    EXPECT_TRUE(finite(o));
  }
  {  // desired speed above what 70 deg sustains against drag: clamped
    BangBangController c(p);
    Target t = rest_target(200.0, 0.0);
    t.desired_speed_mps = 50.0;
    const GuidanceOutput o = c.update(at(0, 0), t, 0.0);
    EXPECT_EQ(o.status.reason, Reason::DesiredSpeedClamped);
    EXPECT_LT(o.status.desired_speed_mps, 50.0);
    EXPECT_TRUE(finite(o));
  }
  {  // desired speed not reachable within the leg: accelerate through
    BangBangController c(p);
    Target t = rest_target(2.0, 0.0);
    t.desired_speed_mps = 15.0;
    const GuidanceOutput o = c.update(at(0, 0), t, 0.0);
    EXPECT_EQ(o.status.reason, Reason::DesiredSpeedUnreachable);
    EXPECT_NEAR(o.pitch_rad, -70.0 * kDegToRad, 1e-12);
    EXPECT_TRUE(finite(o));
  }
  {  // zero-length leg
    BangBangController c(p);
    const GuidanceOutput o = c.update(at(1.0, 2.0), rest_target(1.0, 2.0), 0.0);
    EXPECT_EQ(o.status.reason, Reason::ZeroLengthLeg);
    EXPECT_EQ(o.status.mode, Mode::Pid);
    EXPECT_TRUE(finite(o));
  }
  {  // NaN state, NaN target: hold level at hover thrust
    BangBangController c(p);
    GuidanceState s = at(0, 0);
    s.v_WB_W.x() = NAN;
    GuidanceOutput o = c.update(s, rest_target(5.0, 0.0), 0.0);
    EXPECT_EQ(o.status.reason, Reason::InvalidState);
    EXPECT_EQ(o.status.mode, Mode::Hold);
    EXPECT_TRUE(finite(o));
    EXPECT_NEAR(o.thrust_n, 0.452 * 9.81, 1e-12);
    Target t = rest_target(NAN, 0.0);
    o = c.update(at(0, 0), t, 0.01);
    EXPECT_EQ(o.status.reason, Reason::InvalidTarget);
    EXPECT_TRUE(finite(o));
    o = c.update(at(0, 0), rest_target(5.0, 0.0), NAN);  // NaN time: dt 0, still defined
    EXPECT_TRUE(finite(o));
    EXPECT_EQ(o.status.mode, Mode::Accelerate);
  }
  EXPECT_EQ(to_string(Reason::TooFastToStop), "too_fast_to_stop");
  EXPECT_EQ(to_string(Mode::Transition), "transition");
}

TEST(BangBang, RandomStatesNeverGiveNaN) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int count = test::random_count();
  for (const char* variant : {"bangbang", "bangbang-comp", "pid"}) {
    auto c = make_controller(params(variant));
    for (int i = 0; i < count; ++i) {
      GuidanceState s = at(30.0 * u(rng), 30.0 * u(rng), 20.0 * u(rng), 20.0 * u(rng));
      s.roll_rad = 1.2 * u(rng);
      s.pitch_rad = 1.2 * u(rng);
      s.yaw_rad = 3.0 * u(rng);
      Target t = rest_target(30.0 * u(rng), 30.0 * u(rng), (i % 4) ? 3.0 * u(rng) : NAN);
      t.desired_speed_mps = (i % 3) ? 0.0 : 10.0 * (1.0 + u(rng));
      const GuidanceOutput o = c->update(s, t, 0.002 * i);
      ASSERT_TRUE(finite(o)) << variant << " " << i;
      ASSERT_LE(std::abs(o.roll_rad), 70.0 * kDegToRad + 1e-12);
      ASSERT_LE(std::abs(o.pitch_rad), 70.0 * kDegToRad + 1e-12);
      ASSERT_LE(o.thrust_n, 3.0 * 0.452 * 9.81 + 1e-9);
    }
  }
}

TEST(BangBang, CompensatedSwitchPausesThePredictionForTheModelledTransition) {
  GuidanceParams p = params("bangbang-comp");
  BangBangController c(p);
  const Target t = rest_target(15.0, 0.0);
  // Fly the predicted first bang with the model itself until the controller switches.
  const double k = p.vehicle.decay_rate_per_s();
  const double a = 9.81 * std::tan(70.0 * kDegToRad);
  double x = 0.0, v = 0.0, time = 0.0;
  const double dt = 1.0 / 512.0;
  GuidanceOutput o = c.update(at(x, 0, v), t, time);
  const double predicted_switch = o.status.switch_time_s;
  while (o.status.mode == Mode::Accelerate && time < 5.0) {
    const double ex = std::exp(-k * dt);
    x += (a / k) * dt + (v - a / k) * (1.0 - ex) / k;
    v = a / k + (v - a / k) * ex;
    time += dt;
    o = c.update(at(x, 0, v), t, time);
  }
  ASSERT_EQ(o.status.mode, Mode::Transition);
  EXPECT_NEAR(time, predicted_switch, 0.02);
  const auto& m = p.compensation.pitch_forward;
  const double expected_dt = m.dt_s.at(v, 2.0 * 70.0 * kDegToRad);
  EXPECT_NEAR(o.status.transition_remaining_s, expected_dt, 0.01);
  EXPECT_NEAR(o.pitch_rad, 70.0 * kDegToRad, 1e-12);  // full brake
  // The next updates must not re-solve, whatever the state says, until the transition ends.
  o = c.update(at(x + 0.1, 0, v), t, time + 0.01);
  EXPECT_EQ(o.status.mode, Mode::Transition);
  EXPECT_EQ(o.status.evaluations, 0) << "the switch must not be re-solved while transitioning";
  o = c.update(at(x + 0.5, 0, v), t, time + expected_dt - 0.005);
  EXPECT_EQ(o.status.mode, Mode::Transition);
  EXPECT_EQ(o.status.evaluations, 0);
  o = c.update(at(x + 1.0, 0, v * 0.8), t, time + expected_dt + 0.005);
  EXPECT_EQ(o.status.mode, Mode::Brake);
  EXPECT_GT(o.status.evaluations, 0);

  // The uncompensated variant switches later and goes straight to Brake.
  BangBangController plain(params());
  const GuidanceOutput o0 = plain.update(at(0, 0), t, 0.0);
  EXPECT_GT(o0.status.switch_time_s, predicted_switch + 0.05);
}

TEST(Pid, PositionVelocityAttitudeCascade) {
  PidController c(PidParams{}, AltitudeParams{}, bebop());
  // Far ahead at rest: saturated forward pitch within the shared envelope.
  GuidanceOutput o = c.update(at(0, 0), rest_target(50.0, 0.0), 0.0);
  EXPECT_NEAR(o.pitch_rad, -tilt_limit_rad(bebop(), 0.0), 1e-12);
  EXPECT_EQ(o.status.mode, Mode::Pid);
  // Far ahead at the 10 m/s limit: no more acceleration than drag needs (none in this law).
  PidController c2(PidParams{}, AltitudeParams{}, bebop());
  o = c2.update(at(0, 0, 10.0), rest_target(50.0, 0.0), 0.0);
  EXPECT_NEAR(o.pitch_rad, 0.0, 1e-9);
  // Target to the right: positive roll.
  PidController c3(PidParams{}, AltitudeParams{}, bebop());
  o = c3.update(at(0, 0), rest_target(0.0, 1.0), 0.0);
  EXPECT_GT(o.roll_rad, 0.0);
  EXPECT_NEAR(o.pitch_rad, 0.0, 1e-12);
}

TEST(Altitude, FeedforwardCompensatesTilt) {
  AltitudeController a(AltitudeParams{}, bebop());
  const double w = 0.452 * 9.81;
  EXPECT_NEAR(a.update(-1.0, -1.0, 0.0, 0.0, 0.0, 0.01), w, 1e-12);
  EXPECT_NEAR(a.update(-1.0, -1.0, 0.0, 0.0, 60.0 * kDegToRad, 0.0), 2.0 * w, 1e-9);
  EXPECT_NEAR(a.update(-1.0, -1.0, 0.0, 0.3, 0.4, 0.0), w / (std::cos(0.3) * std::cos(0.4)), 1e-9);
  // Below the target (NED z larger): more thrust.
  EXPECT_GT(a.update(-2.0, -1.0, 0.0, 0.0, 0.0, 0.01), w);
  EXPECT_LE(a.update(-100.0, 0.0, 5.0, 1.2, 1.2, 0.01), 3.0 * w + 1e-12);
}

// A point-mass plant with the prediction model's forces plus first-order, rate-limited attitude
// (360 deg/s, thesis Table I): the bang-bang state machine must complete a rest-to-rest leg.
struct ToyPlant {
  Eigen::Vector3d p{0, 0, -1}, v{0, 0, 0};
  double roll = 0, pitch = 0, yaw = 0;
  void step(const GuidanceOutput& o, double dt) {
    const double tau = 0.04, rate = 2.0 * M_PI;
    auto track = [&](double& x, double cmd) {
      const double d = std::clamp((cmd - x) / tau, -rate, rate);
      x += d * dt;
    };
    track(roll, o.roll_rad);
    track(pitch, o.pitch_rad);
    yaw = o.yaw_rad;
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    const double m = 0.452, cd = 0.57;
    const Eigen::Vector3d f = R * Eigen::Vector3d(0, 0, -o.thrust_n) + Eigen::Vector3d(0, 0, m * 9.81) - cd * v;
    v += f / m * dt;
    p += v * dt;
  }
  GuidanceState state() const {
    GuidanceState s;
    s.p_WB = p;
    s.v_WB_W = v;
    s.roll_rad = roll;
    s.pitch_rad = pitch;
    s.yaw_rad = yaw;
    return s;
  }
};

struct LegMetrics {
  double arrival_s = NAN;
  double overshoot_m = 0.0;
  double final_error_m = 0.0;
  double final_speed_mps = 0.0;
};

LegMetrics fly(const char* variant, double distance) {
  auto c = make_controller(params(variant));
  ToyPlant plant;
  const Target t = rest_target(distance, 0.0);
  LegMetrics m;
  const double dt = 1.0 / 512.0;
  for (int i = 0; i < 8 * 512; ++i) {
    const GuidanceOutput o = c->update(plant.state(), t, i * dt);
    plant.step(o, dt);
    if (std::isnan(m.arrival_s) && plant.p.x() >= distance) m.arrival_s = (i + 1) * dt;
    m.overshoot_m = std::max(m.overshoot_m, plant.p.x() - distance);
  }
  m.final_error_m = (plant.p - t.p_WT).norm();
  m.final_speed_mps = plant.v.norm();
  return m;
}

TEST(ClosedLoopToyPlant, FourMetreForwardLegEndsInRest) {
  const LegMetrics bb = fly("bangbang", 4.0);
  const LegMetrics comp = fly("bangbang-comp", 4.0);
  const LegMetrics pid = fly("pid", 4.0);
  for (const LegMetrics* m : {&bb, &comp, &pid}) {
    EXPECT_LT(m->final_error_m, 0.1);
    EXPECT_LT(m->final_speed_mps, 0.1);
    EXPECT_TRUE(std::isfinite(m->arrival_s));
  }
  // Thesis Table III in kind: bang-bang arrives first, compensation overshoots less.
  EXPECT_LT(bb.arrival_s, pid.arrival_s);
  EXPECT_LT(comp.overshoot_m, bb.overshoot_m);
  RecordProperty("bangbang_arrival_s", std::to_string(bb.arrival_s));
  std::printf("toy plant 4 m: arrival bb %.3f comp %.3f pid %.3f s; overshoot bb %.3f comp %.3f pid %.3f m\n",
              bb.arrival_s, comp.arrival_s, pid.arrival_s, bb.overshoot_m, comp.overshoot_m, pid.overshoot_m);
}

}  // namespace
}  // namespace swiftlet::guidance
