// The complementary filter alone: the eq. 4a model, a late sample applied at its stamp, the
// attitude filter's convergence, and determinism of a whole flight for a seed.

#include "components/estimator/attitude_filter.hpp"
#include "components/estimator/complementary_filter.hpp"
#include "tests/estimator/flight.hpp"

#include <gtest/gtest.h>

namespace swiftlet::estimator {
namespace {

constexpr std::int64_t kMs = 1'000'000;

TEST(ComplementaryModel, LevelHoverHasNoAccelerationAndPitchGivesGTanTheta) {
  ComplementaryFilter f(ComplementaryParams{}, VehicleModel::of(vehicle::VehicleParams{}));
  EXPECT_LT(f.model_acceleration(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero()).norm(), 1e-12);
  const double theta = -0.3;  // nose down: accelerates north
  const Eigen::Vector3d a =
      f.model_acceleration(Eigen::Quaterniond(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY())), Eigen::Vector3d::Zero());
  EXPECT_NEAR(a.x(), 9.81 * std::tan(-theta), 1e-9);
  EXPECT_NEAR(a.y(), 0.0, 1e-12);
  EXPECT_NEAR(a.z(), 0.0, 1e-12);
  // Drag: -Cd/m v.
  const Eigen::Vector3d ad = f.model_acceleration(Eigen::Quaterniond::Identity(), Eigen::Vector3d(2.0, 0.0, -1.0));
  EXPECT_TRUE(ad.isApprox(-(0.57 / 0.452) * Eigen::Vector3d(2.0, 0.0, -1.0)));
}

TEST(ComplementaryLatency, LateSampleIsAppliedAtItsStamp) {
  // Two filters see the same samples; one gets them at once, one 30 ms late. Their estimates
  // must agree after the late one has caught up (the correction is carried forward exactly).
  ComplementaryParams p;
  ComplementaryFilter prompt(p, VehicleModel::of(vehicle::VehicleParams{})), late(p, VehicleModel::of(vehicle::VehicleParams{}));
  const Eigen::Vector3d f(0.0, 0.0, -9.81);
  const Eigen::Quaterniond pitched(Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()));
  std::uint64_t seq = 0;
  std::vector<MocapInput> pending;
  for (std::int64_t t = 0; t <= 400 * kMs; t += kMs) {
    // A steady nose-down attitude: the accelerometer and gyro agree with it.
    const ImuInput imu{t, Eigen::Vector3d::Zero(), pitched.conjugate() * f};
    prompt.predict(imu, 1e-3);
    late.predict(imu, 1e-3);
    if (t == 0) continue;
    if (t % (8 * kMs) == 0) {
      const double ts = double(t) * 1e-9;
      const MocapInput m{t, seq++, Eigen::Vector3d(0.5 * ts * ts, 0.1 * ts, 0.0), Eigen::Quaterniond::Identity(), true};
      prompt.correct(m);
      pending.push_back(m);
    }
    while (!pending.empty() && pending.front().stamp_ns + 30 * kMs <= t) {
      late.correct(pending.front());
      pending.erase(pending.begin());
    }
  }
  for (const auto& m : pending) late.correct(m);
  EXPECT_LT((prompt.state().p_WB - late.state().p_WB).norm(), 1e-3);
  EXPECT_LT((prompt.state().v_WB_W - late.state().v_WB_W).norm(), 1e-2);
}

TEST(AttitudeFilter, ConvergesToTheAccelerometerTiltAndLeavesHeading) {
  AttitudeFilterParams p;
  p.gyro_bias_gain = 0.0;
  AttitudeFilter a(p);
  a.initialize(Eigen::Vector3d(0.0, 0.0, -9.81), 0.4);
  const Eigen::Quaterniond truth = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(-0.15, Eigen::Vector3d::UnitX());
  const Eigen::Vector3d f_ref_W(0.0, 0.0, -9.81);
  const Eigen::Vector3d f_B = truth.conjugate() * f_ref_W;
  for (int i = 0; i < 20 * 512; ++i) a.update(Eigen::Vector3d::Zero(), f_B, f_ref_W, 1.0 / 512.0);
  // Roll and pitch: where the world's down lies in the body.
  const Eigen::Vector3d down_est = a.q_WB().conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d down_true = truth.conjugate() * Eigen::Vector3d::UnitZ();
  EXPECT_LT(std::acos(std::min(1.0, down_est.dot(down_true))), 1e-4);
  // Body-axis corrections move the ZYX yaw a little; mocap owns heading.
  EXPECT_NEAR(yaw_of(a.q_WB()), 0.4, 0.03);
}

TEST(AttitudeFilter, LearnsAGyroBias) {
  AttitudeFilter a(AttitudeFilterParams{});
  const Eigen::Vector3d f(0.0, 0.0, -9.81), bias(0.02, -0.03, 0.0);
  a.initialize(f, 0.0);
  for (int i = 0; i < 60 * 512; ++i) a.update(bias, f, f, 1.0 / 512.0);
  EXPECT_LT((a.gyro_bias_B() - bias).norm(), 2e-3);
}

TEST(AttitudeFilter, WrapAndYaw) {
  EXPECT_NEAR(wrap_pi(3.0 * M_PI / 2.0), -M_PI / 2.0, 1e-12);
  EXPECT_NEAR(wrap_pi(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(yaw_of(Eigen::Quaterniond(Eigen::AngleAxisd(-2.5, Eigen::Vector3d::UnitZ()))), -2.5, 1e-12);
}

TEST(EstimatorDeterminism, SameSeedSameFlightDifferentSeedDifferent) {
  auto run = [](std::uint64_t seed) {
    testing::FlightConfig c;
    c.mocap.seed = seed;
    c.mocap.dropout_probability = 0.2;
    c.imu.seed = seed;
    c.duration_s = 4.0;
    std::vector<Eigen::Vector3d> trace;
    c.observe = [&](double, const Estimate& e, const sim::PlantState&) { trace.push_back(e.filter.p_WB); };
    testing::fly(c);
    return trace;
  };
  const auto a = run(3), b = run(3), c = run(4);
  ASSERT_EQ(a.size(), b.size());
  bool identical = true, differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    identical = identical && a[i] == b[i];
    differs = differs || a[i] != c[i];
  }
  EXPECT_TRUE(identical);
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace swiftlet::estimator
