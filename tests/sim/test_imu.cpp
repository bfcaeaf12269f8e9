#include "sim/imu.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace swiftlet::sim {
namespace {

constexpr double kDt = 1.0 / 512.0;  // s

TEST(Imu, AtRestLevelReadsMinusGOnZWithinNoise) {
  const VehicleParams vp;
  Plant plant(vp);
  plant.reset(PlantState{});  // on the ground, level
  ImuParams ip;
  ip.gyro_bias_radps = Eigen::Vector3d(0.01, -0.02, 0.005);
  Imu imu(ip);
  const int n = 4096;
  const double sigma_a = ip.accel_noise_density / std::sqrt(kDt);
  const double sigma_g = ip.gyro_noise_density / std::sqrt(kDt);
  Eigen::Vector3d f_sum = Eigen::Vector3d::Zero(), w_sum = Eigen::Vector3d::Zero();
  double f_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const ImuSample s = imu.sample(plant, kDt);
    ASSERT_LT((s.f_B - Eigen::Vector3d(0.0, 0.0, -vp.gravity_mps2)).cwiseAbs().maxCoeff(), 6.0 * sigma_a);
    f_sum += s.f_B;
    w_sum += s.w_WB_B;
    f_sq += (s.f_B.z() + vp.gravity_mps2) * (s.f_B.z() + vp.gravity_mps2);
  }
  const double tol_a = 5.0 * sigma_a / std::sqrt(n), tol_g = 5.0 * sigma_g / std::sqrt(n);
  EXPECT_NEAR(f_sum.z() / n, -vp.gravity_mps2, tol_a);
  EXPECT_NEAR(f_sum.x() / n, 0.0, tol_a);
  EXPECT_LT((w_sum / n - ip.gyro_bias_radps).cwiseAbs().maxCoeff(), tol_g);
  // The noise is there and has the density-derived size.
  EXPECT_NEAR(std::sqrt(f_sq / n), sigma_a, 0.1 * sigma_a);
}

TEST(Imu, SameSeedIsBitIdenticalOtherSeedIsNot) {
  ImuParams ip;
  PlantState st;
  st.w_WB_B = Eigen::Vector3d(0.1, 0.2, 0.3);
  auto run = [&](std::uint64_t seed) {
    ip.seed = seed;
    Imu imu(ip);
    std::vector<double> out;
    for (int i = 0; i < 1000; ++i) {
      const ImuSample s = imu.sample(st, Eigen::Vector3d::Zero(), 9.81, kDt);
      out.insert(out.end(), {s.w_WB_B.x(), s.w_WB_B.y(), s.w_WB_B.z(), s.f_B.x(), s.f_B.y(), s.f_B.z()});
    }
    return out;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
  Imu imu(ip);
  const ImuSample first = imu.sample(st, Eigen::Vector3d::Zero(), 9.81, kDt);
  imu.reset();
  EXPECT_EQ(imu.sample(st, Eigen::Vector3d::Zero(), 9.81, kDt).f_B, first.f_B);
}

TEST(Imu, SpecificForceIsRotatedAccelerationMinusGravity) {
  ImuParams ip;
  ip.gyro_noise_density = 0.0;
  ip.accel_noise_density = 0.0;
  ip.accel_bias_mps2 = Eigen::Vector3d(0.1, 0.0, -0.2);
  Imu imu(ip);
  PlantState st;
  const double roll = 0.3;
  st.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  const ImuSample tilted = imu.sample(st, Eigen::Vector3d::Zero(), 9.81, kDt);
  EXPECT_LT((tilted.f_B - ip.accel_bias_mps2 -
             Eigen::Vector3d(0.0, -9.81 * std::sin(roll), -9.81 * std::cos(roll)))
                .norm(),
            1e-12);
  // Free fall reads only the bias.
  const ImuSample falling = imu.sample(st, Eigen::Vector3d(0.0, 0.0, 9.81), 9.81, kDt);
  EXPECT_LT((falling.f_B - ip.accel_bias_mps2).norm(), 1e-12);
}

}  // namespace
}  // namespace swiftlet::sim
