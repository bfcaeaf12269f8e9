#include "sim/plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swiftlet::sim {

namespace {

// Longest dt_s one step() accepts: beyond it a caller has lost its clock, not asked for a step.
constexpr double kMaxStep_s = 1.0;

bool finite(const PlantState& s) {
  return s.p_WB.allFinite() && s.v_WB_W.allFinite() && s.q_WB.coeffs().allFinite() && s.w_WB_B.allFinite() &&
         s.rotor_speed_radps.allFinite();
}

Eigen::Quaterniond yaw_only(const Eigen::Quaterniond& q_WB) {
  const Eigen::Matrix3d R_WB = q_WB.toRotationMatrix();
  const double yaw = std::atan2(R_WB(1, 0), R_WB(0, 0));
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

}  // namespace

Plant::Plant(const VehicleParams& params) : params_(params), inertia_inv_(params.inertia_kgm2.cwiseInverse()) {
  for (int i = 0; i < 4; ++i) rotor_position_B_m_[i] = params_.rotor_position_B_m(i);
  reset(PlantState{});
}

void Plant::reset(const PlantState& state) {
  if (!finite(state) || state.q_WB.norm() < 0.5) throw std::invalid_argument("Plant::reset: state is not finite");
  state_ = state;
  state_.q_WB.normalize();
  state_.rotor_speed_radps = state_.rotor_speed_radps.cwiseMax(0.0).cwiseMin(params_.rotor_speed_max_radps);
  cmd_radps_ = state_.rotor_speed_radps.cwiseMax(params_.rotor_speed_min_radps);
  on_ground_ = state_.p_WB.z() >= 0.0;  // starting on the ground is not a touchdown
  last_touchdown_speed_mps_ = 0.0;
  max_touchdown_speed_mps_ = 0.0;
  touchdown_count_ = 0;
  if (on_ground_) resolve_contact();
  const Vec17 x_dot = derivative((Vec17() << state_.p_WB, state_.v_WB_W, state_.q_WB.w(), state_.q_WB.vec(),
                                  state_.w_WB_B, state_.rotor_speed_radps)
                                     .finished());
  a_WB_W_ = on_ground_ ? Eigen::Vector3d::Zero() : Eigen::Vector3d(x_dot.segment<3>(3));
  wdot_WB_B_ = on_ground_ ? Eigen::Vector3d::Zero() : Eigen::Vector3d(x_dot.segment<3>(10));
}

void Plant::set_disturbance(const Eigen::Vector3d& f_W_N, const Eigen::Vector3d& tau_B_Nm) {
  f_dist_W_ = f_W_N.allFinite() ? f_W_N : Eigen::Vector3d::Zero();
  tau_dist_B_ = tau_B_Nm.allFinite() ? tau_B_Nm : Eigen::Vector3d::Zero();
}

double Plant::thrust_n() const {
  return params_.rotor_thrust_coefficient * state_.rotor_speed_radps.squaredNorm();
}

Plant::Vec17 Plant::derivative(const Vec17& x) const {
  const Eigen::Vector3d v_WB_W = x.segment<3>(3);
  const Eigen::Quaterniond q_WB = Eigen::Quaterniond(x[6], x[7], x[8], x[9]).normalized();
  const Eigen::Vector3d w_WB_B = x.segment<3>(10);
  const Eigen::Vector4d rotor_w = x.segment<4>(13);

  const Eigen::Vector4d rotor_wdot = (cmd_radps_ - rotor_w) / params_.rotor_time_constant_s;
  const Eigen::Vector4d rotor_T = params_.rotor_thrust_coefficient * rotor_w.cwiseAbs2();

  Eigen::Vector3d tau_B = tau_dist_B_;
  double h_rotors_z = 0.0;  // angular momentum of the rotors relative to the body, along z_B
  for (int i = 0; i < 4; ++i) {
    const double s = params_.rotor_spin[i];
    tau_B += rotor_position_B_m_[i].cross(Eigen::Vector3d(0.0, 0.0, -rotor_T[i]));
    tau_B.z() -= s * (params_.rotor_torque_coefficient * rotor_w[i] * rotor_w[i] +
                      params_.rotor_inertia_kgm2 * rotor_wdot[i]);
    h_rotors_z += s * params_.rotor_inertia_kgm2 * rotor_w[i];
  }
  const Eigen::Vector3d h_B = params_.inertia_kgm2.cwiseProduct(w_WB_B) + Eigen::Vector3d(0.0, 0.0, h_rotors_z);
  tau_B -= w_WB_B.cross(h_B);

  const Eigen::Vector3d f_W = q_WB * Eigen::Vector3d(0.0, 0.0, -rotor_T.sum()) -
                              params_.drag_coefficient_kgps * v_WB_W +
                              Eigen::Vector3d(0.0, 0.0, params_.mass_kg * params_.gravity_mps2) + f_dist_W_;

  // q_dot = 1/2 q (x) (0, w), Hamilton product written out in (w, x, y, z).
  const double qw = x[6], qx = x[7], qy = x[8], qz = x[9];
  const double p = w_WB_B.x(), q = w_WB_B.y(), r = w_WB_B.z();
  Vec17 dx;
  dx.segment<3>(0) = v_WB_W;
  dx.segment<3>(3) = f_W / params_.mass_kg;
  dx[6] = 0.5 * (-qx * p - qy * q - qz * r);
  dx[7] = 0.5 * (qw * p + qy * r - qz * q);
  dx[8] = 0.5 * (qw * q + qz * p - qx * r);
  dx[9] = 0.5 * (qw * r + qx * q - qy * p);
  dx.segment<3>(10) = inertia_inv_.cwiseProduct(tau_B);
  dx.segment<4>(13) = rotor_wdot;
  return dx;
}

void Plant::step(double dt_s, const Eigen::Vector4d& rotor_speed_cmd_radps) {
  if (rotor_speed_cmd_radps.allFinite()) {
    cmd_radps_ = rotor_speed_cmd_radps.cwiseMax(params_.rotor_speed_min_radps).cwiseMin(params_.rotor_speed_max_radps);
  } else {
    ++rejected_commands_;
  }
  if (!std::isfinite(dt_s) || dt_s <= 0.0 || dt_s > kMaxStep_s) {
    ++rejected_steps_;
    return;
  }
  const int n = static_cast<int>(std::ceil(dt_s / kMaxSubstep_s - 1e-9));
  for (int i = 0; i < n; ++i) substep(dt_s / n);

  const Vec17 x_dot = derivative((Vec17() << state_.p_WB, state_.v_WB_W, state_.q_WB.w(), state_.q_WB.vec(),
                                  state_.w_WB_B, state_.rotor_speed_radps)
                                     .finished());
  a_WB_W_ = on_ground_ ? Eigen::Vector3d::Zero() : Eigen::Vector3d(x_dot.segment<3>(3));
  wdot_WB_B_ = on_ground_ ? Eigen::Vector3d::Zero() : Eigen::Vector3d(x_dot.segment<3>(10));
}

void Plant::substep(double h) {
  const bool resting = on_ground_;
  const Eigen::Vector3d p_rest = state_.p_WB;
  const Eigen::Quaterniond q_rest = state_.q_WB;
  Vec17 x;
  x << state_.p_WB, state_.v_WB_W, state_.q_WB.w(), state_.q_WB.vec(), state_.w_WB_B, state_.rotor_speed_radps;
  const Vec17 k1 = derivative(x);
  const Vec17 k2 = derivative(x + 0.5 * h * k1);
  const Vec17 k3 = derivative(x + 0.5 * h * k2);
  const Vec17 k4 = derivative(x + h * k3);
  x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);

  state_.p_WB = x.segment<3>(0);
  state_.v_WB_W = x.segment<3>(3);
  state_.q_WB = Eigen::Quaterniond(x[6], x[7], x[8], x[9]).normalized();
  state_.w_WB_B = x.segment<3>(10);
  state_.rotor_speed_radps = x.segment<4>(13).cwiseMax(0.0).cwiseMin(params_.rotor_speed_max_radps);
  resolve_contact();
  if (resting && on_ground_) {
    // Still held by the ground: whatever the free dynamics did within the step is undone.
    state_.p_WB = p_rest;
    state_.q_WB = q_rest;
  }
}

void Plant::resolve_contact() {
  if (state_.p_WB.z() < 0.0) {
    on_ground_ = false;
    return;
  }
  if (!on_ground_ && state_.v_WB_W.z() > 0.0) {
    last_touchdown_speed_mps_ = state_.v_WB_W.norm();
    max_touchdown_speed_mps_ = std::max(max_touchdown_speed_mps_, last_touchdown_speed_mps_);
    ++touchdown_count_;
  }
  state_.p_WB.z() = 0.0;
  // Net vertical force on the legs (down positive): the ground pushes back only while it is >= 0.
  const double thrust_z_W = (state_.q_WB * Eigen::Vector3d(0.0, 0.0, -thrust_n())).z();
  const bool pressed = thrust_z_W + params_.weight_n() >= 0.0;
  if (pressed) {
    // Legs on a flat floor: no sinking, bouncing, sliding or tipping.
    state_.v_WB_W.setZero();
    state_.w_WB_B.setZero();
    state_.q_WB = yaw_only(state_.q_WB);
    on_ground_ = true;
  } else {
    state_.v_WB_W.z() = std::min(state_.v_WB_W.z(), 0.0);
    on_ground_ = false;
  }
}

}  // namespace swiftlet::sim
