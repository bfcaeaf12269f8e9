#pragma once
// IMU model: rate gyro and accelerometer at the centre of mass, constant bias plus white noise.
// No DDS: Eigen and the standard library only; components/plant/ does the topics.

#include "sim/plant.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <random>

namespace swiftlet::sim {

struct ImuParams {
  double gyro_noise_density = 3.0e-4;                          // rad/s/sqrt(Hz)
  double accel_noise_density = 4.0e-3;                         // m/s^2/sqrt(Hz)
  Eigen::Vector3d gyro_bias_radps{Eigen::Vector3d::Zero()};    // rad/s, body FRD
  Eigen::Vector3d accel_bias_mps2{Eigen::Vector3d::Zero()};    // m/s^2, body FRD
  std::uint64_t seed = 1;                                      // noise generator seed

  template <class V>
  void visit(V& v) {
    v.number("gyro_noise_density", gyro_noise_density, 0.0, 1.0, "rad/s/sqrt(Hz), gyro white-noise density");
    v.number("accel_noise_density", accel_noise_density, 0.0, 10.0,
             "m/s^2/sqrt(Hz), accelerometer white-noise density");
    v.vector("gyro_bias_radps", gyro_bias_radps, -1.0, 1.0, "rad/s, constant gyro bias, body FRD");
    v.vector("accel_bias_mps2", accel_bias_mps2, -5.0, 5.0, "m/s^2, constant accelerometer bias, body FRD");
    v.number("seed", seed, std::uint64_t{0}, std::uint64_t{1} << 62, "-, seed of the noise generator");
  }
};

struct ImuSample {
  Eigen::Vector3d w_WB_B{Eigen::Vector3d::Zero()};  // rad/s, measured body rate, body FRD
  Eigen::Vector3d f_B{Eigen::Vector3d::Zero()};     // m/s^2, measured specific force, body FRD
};

class Imu {
 public:
  explicit Imu(const ImuParams& params);

  /// Restarts the noise sequence from the seed.
  void reset();

  /// One sample of the current plant state. dt_s is the sample period, which sets the discrete
  /// noise standard deviation density / sqrt(dt_s); a non-positive or non-finite dt_s gives a
  /// noise-free sample. Specific force is R_BW (a_WB_W - g_W): (0, 0, -g) at rest level.
  ImuSample sample(const PlantState& state, const Eigen::Vector3d& a_WB_W, double gravity_mps2, double dt_s);
  /// The same for the plant's current state, acceleration and gravity.
  ImuSample sample(const Plant& plant, double dt_s) {
    return sample(plant.state(), plant.a_WB_W(), plant.params().gravity_mps2, dt_s);
  }

 private:
  Eigen::Vector3d noise(double stddev);

  ImuParams params_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace swiftlet::sim
