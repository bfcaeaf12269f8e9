#include "sim/vehicle_params.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

namespace swiftlet::sim {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
}

std::string VehicleParams::validate() const {
  if (!(rotor_speed_min_radps < rotor_speed_max_radps)) {
    return "key 'rotor_speed_min_radps': must be below rotor_speed_max_radps";
  }
  // Below this margin the vehicle could hover only with no authority left to steer.
  if (max_thrust_to_weight() < 1.2) {
    std::ostringstream s;
    s << "keys 'rotor_thrust_coefficient' and 'rotor_speed_max_radps': max thrust-to-weight "
      << max_thrust_to_weight() << " is below 1.2 for mass_kg " << mass_kg;
    return s.str();
  }
  if (4.0 * rotor_thrust_coefficient * rotor_speed_min_radps * rotor_speed_min_radps >= weight_N()) {
    return "key 'rotor_speed_min_radps': idle thrust of four rotors must stay below the weight";
  }
  return {};
}

double VehicleParams::max_tilt_rad() const { return max_tilt_deg * kDegToRad; }
double VehicleParams::max_roll_pitch_rate_radps() const { return max_roll_pitch_rate_degps * kDegToRad; }
double VehicleParams::max_yaw_rate_radps() const { return max_yaw_rate_degps * kDegToRad; }

double VehicleParams::hover_rotor_speed_radps() const {
  return std::sqrt(weight_N() / (4.0 * rotor_thrust_coefficient));
}

double VehicleParams::max_collective_thrust_N() const {
  return 4.0 * rotor_thrust_coefficient * rotor_speed_max_radps * rotor_speed_max_radps;
}

Eigen::Vector3d VehicleParams::rotor_position_B_m(int i) const {
  const double a = arm_length_m * std::numbers::sqrt2 / 2.0;
  static constexpr std::array<double, 4> kX{+1.0, +1.0, -1.0, -1.0};
  static constexpr std::array<double, 4> kY{-1.0, +1.0, +1.0, -1.0};
  return {kX[static_cast<std::size_t>(i)] * a, kY[static_cast<std::size_t>(i)] * a, 0.0};
}

Eigen::Matrix4d VehicleParams::effectiveness() const {
  Eigen::Matrix4d B;
  const double c_over_k = rotor_torque_coefficient / rotor_thrust_coefficient;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d r = rotor_position_B_m(i);
    // r x (0, 0, -T) = (-y T, x T, 0).
    B.col(i) << 1.0, -r.y(), r.x(), -kRotorSpin[static_cast<std::size_t>(i)] * c_over_k;
  }
  return B;
}

Eigen::Vector4d VehicleParams::rotor_speeds_for(double thrust_N, const Eigen::Vector3d& torque_B_Nm) const {
  const Eigen::Vector4d wrench(thrust_N, torque_B_Nm.x(), torque_B_Nm.y(), torque_B_Nm.z());
  const Eigen::Vector4d thrusts = effectiveness().inverse() * wrench;
  Eigen::Vector4d w;
  for (int i = 0; i < 4; ++i) {
    const double speed = std::sqrt(std::max(thrusts[i], 0.0) / rotor_thrust_coefficient);
    w[i] = std::clamp(speed, rotor_speed_min_radps, rotor_speed_max_radps);
  }
  return w;
}

}  // namespace swiftlet::sim
