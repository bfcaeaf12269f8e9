#include "tests/attitude/closed_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

namespace swiftlet::attitude {
namespace {

using testing::ClosedLoop;
using testing::scaled_params;
using testing::step_metrics;
constexpr double kDeg = M_PI / 180.0;

AttitudeSetpoint attitude(double yaw, double pitch, double roll, double thrust_n) {
  AttitudeSetpoint sp;
  sp.q_sp_WB = quaternion_from_rpy(roll, pitch, yaw);
  sp.thrust_n = thrust_n;
  return sp;
}

void report(const char* name, const testing::StepMetrics& m) {
  std::printf("[ metrics  ] %s: settling %.3f s, overshoot %.1f %%, final error %.2f %%\n", name, m.settling_time_s,
              100.0 * m.overshoot, 100.0 * m.final_error);
}

testing::StepMetrics roll_step(const IndiParams& ip, double thrust_scale = 1.0, std::uint64_t seed = 42) {
  ClosedLoop loop(ip, sim::VehicleParams{}, seed);
  const double W = loop.vehicle().weight_n();
  loop.run(0.2, [&](double) { return attitude(0.0, 0.0, 0.0, W); });
  const auto tr = loop.run(1.0, [&](double) { return attitude(0.0, 0.0, 30.0 * kDeg, thrust_scale * W); });
  // Pitch and yaw stay put while rolling.
  for (const auto& rpy : tr.rpy) EXPECT_LT(std::max(std::abs(rpy[1]), std::abs(rpy[2])), 2.0 * kDeg);
  return step_metrics(tr, 0, 0.0, 30.0 * kDeg);
}

TEST(IndiClosedLoop, RollStepSettlesFastWithSmallOvershoot) {
  const auto m = roll_step(IndiParams{});
  report("roll 30 deg", m);
  EXPECT_LT(m.settling_time_s, 0.3);
  EXPECT_LT(m.overshoot, 0.10);
  EXPECT_LT(m.final_error, 0.02);
}

TEST(IndiClosedLoop, RollStepIsTheSameForOtherNoiseSeeds) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto m = roll_step(IndiParams{}, 1.0, seed);
    EXPECT_LT(m.settling_time_s, 0.3) << seed;
    EXPECT_LT(m.overshoot, 0.10) << seed;
  }
}

TEST(IndiClosedLoop, ConvergesWithEffectivenessMisSetByThirtyPercent) {
  for (double scale : {1.3, 0.7}) {
    const auto m = roll_step(scaled_params(scale));
    report(scale > 1.0 ? "roll 30 deg, G +30 %" : "roll 30 deg, G -30 %", m);
    EXPECT_LT(m.settling_time_s, 0.5) << scale;
    EXPECT_LT(m.overshoot, 0.20) << scale;
    EXPECT_LT(m.final_error, 0.02) << scale;
  }
}

TEST(IndiClosedLoop, PitchStepTracks) {
  ClosedLoop loop;
  const double W = loop.vehicle().weight_n();
  const auto tr = loop.run(1.0, [&](double) { return attitude(0.0, -20.0 * kDeg, 0.0, W); });
  const auto m = step_metrics(tr, 1, 0.0, -20.0 * kDeg);
  report("pitch -20 deg", m);
  EXPECT_LT(m.settling_time_s, 0.3);
  EXPECT_LT(m.overshoot, 0.10);
  for (const auto& rpy : tr.rpy) EXPECT_LT(std::max(std::abs(rpy[0]), std::abs(rpy[2])), 2.0 * kDeg);
}

TEST(IndiClosedLoop, YawStepTracksWithinItsRateLimit) {
  ClosedLoop loop;
  const double W = loop.vehicle().weight_n();
  const auto tr = loop.run(2.0, [&](double) { return attitude(90.0 * kDeg, 0.0, 0.0, W); });
  const auto m = step_metrics(tr, 2, 0.0, 90.0 * kDeg);
  report("yaw 90 deg", m);
  EXPECT_LT(m.settling_time_s, 1.2);
  EXPECT_LT(m.overshoot, 0.10);
  // Never faster than the 180 deg/s yaw limit (with a little for noise and overshoot of the rate loop).
  for (std::size_t i = 1; i < tr.rpy.size(); ++i) {
    const double rate = (tr.rpy[i][2] - tr.rpy[i - 1][2]) / testing::kControlDt;
    EXPECT_LT(std::abs(rate), 1.1 * M_PI);
  }
  for (const auto& rpy : tr.rpy) EXPECT_LT(std::max(std::abs(rpy[0]), std::abs(rpy[1])), 2.0 * kDeg);
}

TEST(IndiClosedLoop, HoldsHoverAltitudeAndAttitude) {
  ClosedLoop loop;
  const double W = loop.vehicle().weight_n();
  const auto tr = loop.run(3.0, [&](double) { return attitude(0.0, 0.0, 0.0, W); });
  for (const auto& rpy : tr.rpy) EXPECT_LT(rpy.norm(), 0.5 * kDeg);
  EXPECT_NEAR(loop.plant().state().v_WB_W.z(), 0.0, 0.05);
}

TEST(IndiClosedLoop, RejectsAnUnmodelledTorqueWithoutIntegrator) {
  // 0.02 N m about roll (a 4.5 mm centre-of-mass offset): the measured angular acceleration
  // carries it into the increment, so the attitude returns to level with no integral term.
  ClosedLoop loop;
  const double W = loop.vehicle().weight_n();
  loop.plant().set_disturbance(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.02, -0.01, 0.002));
  const auto tr = loop.run(1.5, [&](double) { return attitude(0.0, 0.0, 0.0, W); });
  double worst = 0.0;
  for (const auto& rpy : tr.rpy) worst = std::max(worst, rpy.head<2>().norm());
  std::printf("[ metrics  ] 0.02 N m roll disturbance: worst tilt %.2f deg, final %.3f deg\n", worst / kDeg,
              tr.rpy.back().head<2>().norm() / kDeg);
  EXPECT_GT(worst, 0.05 * kDeg);  // the disturbance did act
  EXPECT_LT(worst, 3.0 * kDeg);
  EXPECT_LT(tr.rpy.back().head<2>().norm(), 0.2 * kDeg);
  EXPECT_LT(std::abs(tr.rpy.back()[2]), 0.5 * kDeg);
}

TEST(IndiClosedLoop, NonFiniteInputsGiveTheLastCommandAndFlightGoesOn) {
  ClosedLoop loop;
  const double W = loop.vehicle().weight_n();
  loop.run(0.5, [&](double) { return attitude(0.0, 0.0, 10.0 * kDeg, W); });
  IndiController& c = loop.controller();
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d gyro = loop.plant().state().w_WB_B;
  const Eigen::Quaterniond q = loop.plant().state().q_WB;
  const AttitudeSetpoint good = attitude(0.0, 0.0, 10.0 * kDeg, W);
  const IndiOutput ref = c.update(good, gyro, q, testing::kControlDt);
  AttitudeSetpoint nan_q = good, zero_q = good, nan_thrust = good, inf_ff = good;
  nan_q.q_sp_WB.w() = nan;
  zero_q.q_sp_WB = Eigen::Quaterniond(0.0, 0.0, 0.0, 0.0);
  nan_thrust.thrust_n = nan;
  inf_ff.w_ff_WB_B.x() = inf;
  for (const IndiOutput& out :
       {c.update(nan_q, gyro, q, testing::kControlDt), c.update(zero_q, gyro, q, testing::kControlDt),
        c.update(nan_thrust, gyro, q, testing::kControlDt), c.update(inf_ff, gyro, q, testing::kControlDt),
        c.update(good, Eigen::Vector3d(nan, 0.0, 0.0), q, testing::kControlDt),
        c.update(good, gyro, Eigen::Quaterniond(nan, 0.0, 0.0, 0.0), testing::kControlDt),
        c.update(good, gyro, q, nan)}) {
    EXPECT_EQ(out.status, IndiStatus::InputRejected);
    EXPECT_EQ(out.rotor_speed_cmd_radps, ref.rotor_speed_cmd_radps);
  }
  EXPECT_EQ(c.rejected_inputs(), 7u);
  // Degenerate but finite dt is clamped, not rejected.
  for (double dt : {0.0, -1.0, 10.0, inf}) {
    const IndiOutput out = c.update(good, gyro, q, dt);
    EXPECT_NE(out.status, IndiStatus::InputRejected) << dt;
    EXPECT_TRUE(out.rotor_speed_cmd_radps.allFinite()) << dt;
  }
  // An unrealistic thrust demand is clamped to what the rotors can give.
  EXPECT_TRUE(c.update(attitude(0.0, 0.0, 0.0, 1e12), gyro, q, testing::kControlDt).rotor_speed_cmd_radps.allFinite());
  c.reset(Eigen::Vector4d::Constant(loop.vehicle().hover_rotor_speed_radps()));
  const auto tr = loop.run(1.0, [&](double) { return attitude(0.0, 0.0, 10.0 * kDeg, W); });
  EXPECT_NEAR(tr.rpy.back()[0], 10.0 * kDeg, 0.5 * kDeg);
}

TEST(IndiClosedLoop, SaturationKeepsRollAndPitchFirst) {
  // Full thrust, a roll step and the largest yaw rate at once: the rotors cannot give everything.
  ClosedLoop loop;
  const double W = loop.vehicle().weight_n(), T_max = loop.vehicle().max_collective_thrust_n();
  const double k = loop.vehicle().rotor_thrust_coefficient;
  loop.run(0.2, [&](double) { return attitude(0.0, 0.0, 0.0, W); });
  AttitudeSetpoint greedy = attitude(0.0, 0.0, 30.0 * kDeg, T_max);
  greedy.w_ff_WB_B.z() = M_PI;
  // The thrust axis is what the roll/pitch priority protects; heading is allowed to lag.
  const Eigen::Vector3d z_start = loop.plant().state().q_WB * Eigen::Vector3d::UnitZ();
  const auto tr = loop.run(1.0, [&](double) { return greedy; });
  std::size_t saturated = 0;
  for (const auto s : tr.status) saturated += s == IndiStatus::Saturated;
  EXPECT_GT(saturated, 100u);
  const auto m = testing::tilt_metrics(tr, z_start, greedy.q_sp_WB);
  report("thrust axis 30 deg at full thrust with max yaw rate", m);
  EXPECT_LT(m.settling_time_s, 0.35);
  EXPECT_LT(m.overshoot, 0.10);
  EXPECT_LT(m.final_error, 0.03);

  // First command of the same tilt demand from hover, with and without saturation: the roll/pitch
  // differential is identical, thrust and then yaw give way.
  auto first = [&](double thrust, double yaw_rate) {
    ClosedLoop l;
    l.run(0.1, [&](double) { return attitude(0.0, 0.0, 0.0, W); });
    AttitudeSetpoint sp = attitude(0.0, 0.0, 8.0 * kDeg, thrust);
    sp.w_ff_WB_B.z() = yaw_rate;
    return l.controller().update(sp, l.plant().state().w_WB_B, l.plant().state().q_WB, testing::kControlDt);
  };
  const IndiOutput free = first(W, M_PI), full = first(T_max, M_PI);
  ASSERT_EQ(free.status, IndiStatus::Ok);
  ASSERT_EQ(full.status, IndiStatus::Saturated);
  const auto roll_diff = [](const Eigen::Vector4d& u) { return u[0] + u[3] - u[1] - u[2]; };
  const auto pitch_diff = [](const Eigen::Vector4d& u) { return u[0] + u[1] - u[2] - u[3]; };
  const auto yaw_diff = [](const Eigen::Vector4d& u) { return u[1] + u[3] - u[0] - u[2]; };
  EXPECT_GT(roll_diff(free.rotor_speed_cmd_radps), 100.0);
  EXPECT_NEAR(roll_diff(full.rotor_speed_cmd_radps), roll_diff(free.rotor_speed_cmd_radps), 1.0);
  EXPECT_NEAR(pitch_diff(full.rotor_speed_cmd_radps), pitch_diff(free.rotor_speed_cmd_radps), 1.0);
  EXPECT_LT(yaw_diff(full.rotor_speed_cmd_radps), 0.5 * yaw_diff(free.rotor_speed_cmd_radps));
  EXPECT_LE(full.rotor_speed_cmd_radps.maxCoeff(), loop.vehicle().rotor_speed_max_radps);
  EXPECT_LT(k * full.rotor_speed_cmd_radps.squaredNorm(), T_max);
  EXPECT_GT(k * full.rotor_speed_cmd_radps.squaredNorm(), 0.8 * T_max);
}

}  // namespace
}  // namespace swiftlet::attitude
