#include "components/attitude/indi_controller.hpp"

#include "components/attitude/attitude_error.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swiftlet::attitude {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

bool usable(const Eigen::Quaterniond& q) {
  const double n = q.norm();
  return q.coeffs().allFinite() && n > 0.5 && n < 2.0;
}

// Largest lambda in [0, 1] with lo <= u + lambda d <= hi, for u inside the box.
double feasible_fraction(const Eigen::Vector4d& u, const Eigen::Vector4d& d, double lo, double hi) {
  double lambda = 1.0;
  for (int i = 0; i < 4; ++i) {
    if (d[i] > 0.0) lambda = std::min(lambda, (hi - u[i]) / d[i]);
    if (d[i] < 0.0) lambda = std::min(lambda, (lo - u[i]) / d[i]);
  }
  return std::max(lambda, 0.0);
}

double spread(const Eigen::Vector4d& u) { return u.maxCoeff() - u.minCoeff(); }

}  // namespace

AttitudeSetpoint level_hover_setpoint(const Eigen::Quaterniond& q_WB, double hover_thrust_n) {
  AttitudeSetpoint sp;
  const double yaw = usable(q_WB) ? heading_rad(q_WB.normalized()) : 0.0;
  sp.q_sp_WB = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  sp.thrust_n = hover_thrust_n;
  return sp;
}

IndiController::IndiController(const IndiParams& p, const vehicle::VehicleParams& v)
    : params_(p.with_vehicle(v)),
      max_tilt_rad_(params_.max_tilt_deg * kDegToRad),
      max_rate_radps_(params_.max_roll_pitch_rate_degps * kDegToRad, params_.max_roll_pitch_rate_degps * kDegToRad,
                      params_.max_yaw_rate_degps * kDegToRad),
      gyro_filter_(params_.filter_cutoff_hz),
      actuator_filter_(params_.filter_cutoff_hz) {
  g1_ << params_.g1_roll.transpose(), params_.g1_pitch.transpose(), params_.g1_yaw.transpose();
  g2_yaw_ = params_.g2_yaw;
  reset();
}

void IndiController::reset(const Eigen::Vector4d& rotor_speed_radps) {
  const Eigen::Vector4d u = rotor_speed_radps.allFinite() ? rotor_speed_radps
                                                          : Eigen::Vector4d::Constant(params_.rotor_speed_min_radps);
  u_act_ = u.cwiseMax(params_.rotor_speed_min_radps).cwiseMin(params_.rotor_speed_max_radps);
  u_cmd_ = u_act_;
  du_prev_.setZero();
  du_before_.setZero();
  actuator_filter_.reset(u_act_);
  initialised_ = false;  // the gyro filter starts on the first gyro sample
}

bool IndiController::inputs_usable(const AttitudeSetpoint& setpoint, const Eigen::Vector3d& gyro_w_WB_B,
                                   const Eigen::Quaterniond& q_WB) {
  if (usable(setpoint.q_sp_WB) && std::isfinite(setpoint.thrust_n) && setpoint.w_ff_WB_B.allFinite() &&
      gyro_w_WB_B.allFinite() && usable(q_WB)) {
    return true;
  }
  ++rejected_inputs_;
  return false;
}

IndiOutput IndiController::rejected() const {
  IndiOutput out;
  out.rotor_speed_cmd_radps = u_cmd_;
  out.status = IndiStatus::InputRejected;
  return out;
}

IndiOutput IndiController::update(const AttitudeSetpoint& setpoint, const Eigen::Vector3d& gyro_w_WB_B,
                                  const Eigen::Quaterniond& q_WB, double dt_s) {
  if (std::isnan(dt_s)) {
    ++rejected_inputs_;
    return rejected();
  }
  if (!inputs_usable(setpoint, gyro_w_WB_B, q_WB)) return rejected();
  const double dt = std::clamp(dt_s, kDtMin_s, kDtMax_s);

  // Actuator model over the interval that has just passed, under the command sent before it.
  u_act_ += (1.0 - std::exp(-dt / params_.actuator_time_constant_s)) * (u_cmd_ - u_act_);
  if (!initialised_) {
    gyro_filter_.reset(gyro_w_WB_B);
    initialised_ = true;
  }
  gyro_filter_.update(gyro_w_WB_B, dt);
  actuator_filter_.update(u_act_, dt);
  dt_ = dt;
  du_before_ = du_prev_;
  return solve(setpoint, gyro_w_WB_B, q_WB);
}

IndiOutput IndiController::resolve(const AttitudeSetpoint& setpoint, const Eigen::Vector3d& gyro_w_WB_B,
                                   const Eigen::Quaterniond& q_WB) {
  if (!initialised_ || !inputs_usable(setpoint, gyro_w_WB_B, q_WB)) return rejected();
  du_prev_ = du_before_;  // the increment replaces the last one, so it follows the same one
  return solve(setpoint, gyro_w_WB_B, q_WB);
}

IndiOutput IndiController::solve(const AttitudeSetpoint& setpoint, const Eigen::Vector3d& gyro_w_WB_B,
                                 const Eigen::Quaterniond& q_WB) {
  const double dt = dt_;
  const double u_max = params_.rotor_speed_max_radps;
  const double k = params_.rotor_thrust_coefficient;
  const Eigen::Vector3d& wdot_f = gyro_filter_.derivative();
  const Eigen::Vector4d& u_f = actuator_filter_.value();

  // Outer loops: attitude -> rate -> angular acceleration.
  const Eigen::Quaterniond q = q_WB.normalized();
  const Eigen::Quaterniond q_sp = limit_tilt(setpoint.q_sp_WB.normalized(), max_tilt_rad_);
  Eigen::Vector3d w_sp =
      rate_setpoint(q, q_sp, params_.attitude_gain_roll_pitch, params_.attitude_gain_yaw) + setpoint.w_ff_WB_B;
  w_sp = w_sp.cwiseMax(-max_rate_radps_).cwiseMin(max_rate_radps_);
  const Eigen::Vector3d gains(params_.rate_gain_roll_pitch, params_.rate_gain_roll_pitch, params_.rate_gain_yaw);
  const Eigen::Vector3d nu = gains.cwiseProduct(w_sp - gyro_w_WB_B);

  // Incremental inversion. The thrust row is linearised no lower than a fifth of full speed so
  // that B stays invertible with the rotors (nearly) stopped.
  const double thrust_sp = std::clamp(setpoint.thrust_n, 0.0, 4.0 * k * u_max * u_max);
  Eigen::Matrix4d B;
  B.topRows<3>() = g1_;
  B.row(2) += g2_yaw_.transpose() / dt;
  B.row(3) = 2.0 * k * u_f.cwiseMax(0.2 * u_max).transpose();
  Eigen::Vector4d rhs;
  rhs.head<3>() = nu - wdot_f;
  rhs[2] += g2_yaw_.dot(du_prev_) / dt;
  rhs[3] = thrust_sp - k * u_f.squaredNorm();

  bool saturated = false;
  u_cmd_ = allocate(B, rhs, u_f, saturated);
  du_prev_ = u_cmd_ - u_f;
  if (saturated) ++saturated_updates_;

  IndiOutput out;
  out.rotor_speed_cmd_radps = u_cmd_;
  out.status = saturated ? IndiStatus::Saturated : IndiStatus::Ok;
  out.w_sp_WB_B = w_sp;
  out.nu_B = nu;
  out.wdot_f_B = wdot_f;
  return out;
}

Eigen::Vector4d IndiController::allocate(const Eigen::Matrix4d& B, const Eigen::Vector4d& rhs,
                                         const Eigen::Vector4d& u_f, bool& saturated) const {
  const double lo = params_.rotor_speed_min_radps, hi = params_.rotor_speed_max_radps;
  const Eigen::Matrix4d B_inv = B.inverse();
  const Eigen::Vector4d d_rp = B_inv.leftCols<2>() * rhs.head<2>();
  const Eigen::Vector4d d_yaw = B_inv.col(2) * rhs[2];
  const Eigen::Vector4d d_thrust = B_inv.col(3) * rhs[3];
  const Eigen::Vector4d u_free = u_f + d_rp + d_yaw + d_thrust;
  if ((u_free.array() >= lo).all() && (u_free.array() <= hi).all()) return u_free;
  saturated = true;

  const Eigen::Vector4d u0 = u_f.cwiseMax(lo).cwiseMin(hi);
  // 1. Roll/pitch: scale down only if the differential alone exceeds the speed range, then
  //    shift all rotors together (a uniform shift changes thrust only) to fit the box.
  double lambda = 1.0;
  if (spread(u0 + d_rp) > hi - lo) {
    double a = 0.0, b = 1.0;
    for (int i = 0; i < 30; ++i) ((spread(u0 + 0.5 * (a + b) * d_rp) <= hi - lo) ? a : b) = 0.5 * (a + b);
    lambda = a;
  }
  Eigen::Vector4d u = u0 + lambda * d_rp;
  const double shift = std::clamp(0.0, lo - u.minCoeff(), hi - u.maxCoeff());
  u.array() += shift;
  // 2. Thrust, net of what the shift already changed. 3. Yaw with what is left.
  const Eigen::Vector4d d_t = d_thrust - Eigen::Vector4d::Constant(shift);
  u += feasible_fraction(u, d_t, lo, hi) * d_t;
  u += feasible_fraction(u, d_yaw, lo, hi) * d_yaw;
  return u.cwiseMax(lo).cwiseMin(hi);
}

}  // namespace swiftlet::attitude
