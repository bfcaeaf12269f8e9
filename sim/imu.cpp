#include "sim/imu.hpp"

#include <cmath>

namespace swiftlet::sim {

Imu::Imu(const ImuParams& params) : params_(params), rng_(params.seed) {}

void Imu::reset() {
  rng_.seed(params_.seed);
  normal_.reset();
}

Eigen::Vector3d Imu::noise(double stddev) {
  Eigen::Vector3d n;
  for (int i = 0; i < 3; ++i) n[i] = stddev * normal_(rng_);
  return n;
}

ImuSample Imu::sample(const PlantState& state, const Eigen::Vector3d& a_WB_W, double gravity_mps2, double dt_s) {
  const bool noisy = std::isfinite(dt_s) && dt_s > 0.0;
  const double inv_sqrt_dt = noisy ? 1.0 / std::sqrt(dt_s) : 0.0;
  ImuSample s;
  // Draw gyro then accel every time so the sequence for a seed does not depend on the densities.
  const Eigen::Vector3d n_gyro = noise(params_.gyro_noise_density * inv_sqrt_dt);
  const Eigen::Vector3d n_accel = noise(params_.accel_noise_density * inv_sqrt_dt);
  s.w_WB_B = state.w_WB_B + params_.gyro_bias_radps + n_gyro;
  s.f_B = state.q_WB.conjugate() * (a_WB_W - Eigen::Vector3d(0.0, 0.0, gravity_mps2)) + params_.accel_bias_mps2 +
          n_accel;
  return s;
}

}  // namespace swiftlet::sim
