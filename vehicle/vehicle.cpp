#include "vehicle/vehicle.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

namespace swiftlet::vehicle {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// (cos a, sin a) of an angle in degrees, exact at multiples of 45 deg: there the values are
// those of an exactly symmetric layout, so equal rotor speeds give exactly zero roll and pitch
// torque (std::cos(pi/4) and std::sin(pi/4) differ in the last bit).
Eigen::Vector2d cos_sin_deg(double a_deg) {
  const double q = a_deg / 45.0;
  if (q == std::round(q)) {
    constexpr double h = std::numbers::sqrt2 / 2.0;
    static constexpr std::array<std::array<double, 2>, 8> kOctant{
        {{1.0, 0.0}, {h, h}, {0.0, 1.0}, {-h, h}, {-1.0, 0.0}, {-h, -h}, {0.0, -1.0}, {h, -h}}};
    const long n = ((static_cast<long>(std::round(q)) % 8) + 8) % 8;
    return {kOctant[static_cast<std::size_t>(n)][0], kOctant[static_cast<std::size_t>(n)][1]};
  }
  return {std::cos(a_deg * kDegToRad), std::sin(a_deg * kDegToRad)};
}

template <class T>
std::string str(const T& v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace

std::string VehicleParams::validate() const {
  if (!(rotor_speed_min_radps < rotor_speed_max_radps)) {
    return "key 'rotor_speed_min_radps': " + str(rotor_speed_min_radps) + " rad/s must be below rotor_speed_max_radps (" +
           str(rotor_speed_max_radps) + " rad/s)";
  }
  for (int i = 0; i < 4; ++i) {
    if (std::abs(rotor_spin[i]) != 1.0) {
      return "key 'rotor_spin': element " + std::to_string(i) + " = " + str(rotor_spin[i]) +
             "; allowed: +1 (clockwise seen from above) or -1 (counter-clockwise)";
    }
  }
  // A principal inertia larger than the sum of the other two belongs to no rigid body: the
  // tensor of point masses m (y^2 + z^2), ... always satisfies Ixx <= Iyy + Izz and its cyclic forms.
  const Eigen::Vector3d& J = inertia_kgm2;
  for (int i = 0; i < 3; ++i) {
    if (J[i] > J[(i + 1) % 3] + J[(i + 2) % 3]) {
      return "key 'inertia_kgm2': [" + str(J.x()) + ", " + str(J.y()) + ", " + str(J.z()) +
             "] is not the inertia of a rigid body; allowed: positive moments, each at most the sum of the other two";
    }
  }
  const double tw = max_thrust_to_weight();
  if (tw < 1.0) {
    return "keys 'rotor_thrust_coefficient', 'rotor_speed_max_radps', 'mass_kg': max thrust-to-weight " + str(tw) +
           " is below 1: the vehicle cannot hover; allowed: 4 k w_max^2 >= 1.2 m g";
  }
  // Below this margin the vehicle could hover only with no authority left to steer.
  if (tw < 1.2) {
    return "keys 'rotor_thrust_coefficient', 'rotor_speed_max_radps', 'mass_kg': max thrust-to-weight " + str(tw) +
           " leaves no margin to steer; allowed: 4 k w_max^2 >= 1.2 m g";
  }
  if (4.0 * rotor_thrust_coefficient * rotor_speed_min_radps * rotor_speed_min_radps >= weight_n()) {
    return "key 'rotor_speed_min_radps': idle thrust of four rotors (" +
           str(4.0 * rotor_thrust_coefficient * rotor_speed_min_radps * rotor_speed_min_radps) +
           " N) must stay below the weight (" + str(weight_n()) + " N)";
  }
  if (max_tilt_rad() > max_level_tilt_rad()) {
    return "key 'max_tilt_deg': " + str(max_tilt_deg) + " deg cannot be held at constant altitude with max thrust-to-weight " +
           str(tw) + "; allowed: at most acos(1 / (T/W)) = " + str(max_level_tilt_rad() / kDegToRad) + " deg";
  }
  Eigen::Vector3d sum_r = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) sum_r += rotor_position_B_m(i);
  if (sum_r.norm() > 1e-9 * arm_length_m) {
    return "key 'rotor_azimuth_deg': the rotors are not balanced about the centre of mass (equal speeds give a roll or "
           "pitch torque); allowed: azimuths whose unit vectors sum to zero, e.g. [-45, 45, 135, -135]";
  }
  if (rotor_spin.sum() != 0.0) {
    return "key 'rotor_spin': " + str(rotor_spin.sum()) +
           " = sum of spins; the layout cannot hover without yawing; allowed: two +1 (CW) and two -1 (CCW)";
  }
  if (!(rotor_torque_coefficient > 0.0)) {
    return "key 'rotor_torque_coefficient': 0 gives no drag torque, so the layout cannot produce yaw; allowed: > 0";
  }
  // Thrust, roll, pitch and yaw must be independent for the allocation (plant and INDI).
  const Eigen::Matrix4d B = effectiveness();
  double row_norms = 1.0;
  for (int i = 0; i < 4; ++i) row_norms *= B.row(i).norm();
  if (!(std::abs(B.determinant()) > 1e-6 * row_norms)) {
    return "keys 'rotor_azimuth_deg', 'rotor_spin': thrust, roll, pitch and yaw are not independent, so the layout "
           "cannot produce yaw on its own; allowed: diagonal rotors spinning the same way, e.g. spins [1, -1, 1, -1] "
           "for azimuths [-45, 45, 135, -135]";
  }
  return {};
}

double VehicleParams::max_tilt_rad() const { return max_tilt_deg * kDegToRad; }
double VehicleParams::max_roll_pitch_rate_radps() const { return max_roll_pitch_rate_degps * kDegToRad; }
double VehicleParams::max_yaw_rate_radps() const { return max_yaw_rate_degps * kDegToRad; }

double VehicleParams::hover_rotor_speed_radps() const {
  return std::sqrt(weight_n() / (4.0 * rotor_thrust_coefficient));
}

double VehicleParams::max_collective_thrust_n() const {
  return 4.0 * rotor_thrust_coefficient * rotor_speed_max_radps * rotor_speed_max_radps;
}

double VehicleParams::max_level_tilt_rad() const {
  return std::acos(std::min(1.0, 1.0 / max_thrust_to_weight()));
}

Eigen::Vector3d VehicleParams::rotor_position_B_m(int i) const {
  const Eigen::Vector2d cs = cos_sin_deg(rotor_azimuth_deg[i]);
  return {arm_length_m * cs.x(), arm_length_m * cs.y(), 0.0};
}

Eigen::Matrix4d VehicleParams::effectiveness() const {
  Eigen::Matrix4d B;
  const double c_over_k = rotor_torque_coefficient / rotor_thrust_coefficient;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d r = rotor_position_B_m(i);
    // r x (0, 0, -T) = (-y T, x T, 0).
    B.col(i) << 1.0, -r.y(), r.x(), -rotor_spin[i] * c_over_k;
  }
  return B;
}

Eigen::Matrix4d VehicleParams::indi_g1() const {
  // d/dw_i of the rows of effectiveness() times k w_i^2, at w_i = w_h, over the inertia:
  //   roll  : -y_i * 2 k w_h / Ixx      [rad/s^2 per rad/s]
  //   pitch :  x_i * 2 k w_h / Iyy
  //   yaw   : -s_i * 2 c w_h / Izz
  //   thrust:        2 k w_h            [N per rad/s]
  const double w_h = hover_rotor_speed_radps();
  Eigen::Matrix4d G;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d r = rotor_position_B_m(i);
    const double dT = 2.0 * rotor_thrust_coefficient * w_h;  // N per rad/s
    G(0, i) = -r.y() * dT / inertia_kgm2.x();
    G(1, i) = r.x() * dT / inertia_kgm2.y();
    G(2, i) = -rotor_spin[i] * 2.0 * rotor_torque_coefficient * w_h / inertia_kgm2.z();
    G(3, i) = dT;
  }
  return G;
}

Eigen::Vector4d VehicleParams::indi_g2_yaw() const {
  // The reaction torque -s_i I_r dw_i/dt about z_B over Izz.
  return -rotor_spin * (rotor_inertia_kgm2 / inertia_kgm2.z());
}

Eigen::Vector4d VehicleParams::rotor_speeds_for(double thrust_n, const Eigen::Vector3d& torque_B_Nm) const {
  const Eigen::Vector4d wrench(thrust_n, torque_B_Nm.x(), torque_B_Nm.y(), torque_B_Nm.z());
  const Eigen::Vector4d thrusts = effectiveness().inverse() * wrench;
  Eigen::Vector4d w;
  for (int i = 0; i < 4; ++i) {
    const double speed = std::sqrt(std::max(thrusts[i], 0.0) / rotor_thrust_coefficient);
    w[i] = std::clamp(speed, rotor_speed_min_radps, rotor_speed_max_radps);
  }
  return w;
}

}  // namespace swiftlet::vehicle
