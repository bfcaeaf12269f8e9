#include "components/guidance/pid.hpp"

#include <algorithm>
#include <cmath>

namespace swiftlet::guidance {

GuidanceOutput hold_output(const VehicleParams& v, double yaw_rad, Reason reason) {
  GuidanceOutput out;
  out.yaw_rad = std::isfinite(yaw_rad) ? yaw_rad : 0.0;
  out.thrust_n = v.weight_n();
  out.status.mode = Mode::Hold;
  out.status.reason = reason;
  return out;
}

double clamp_dt(double t_s, double& last_t_s, bool& have_t, double max_dt_s) {
  if (!std::isfinite(t_s)) return 0.0;
  const double dt = have_t ? std::clamp(t_s - last_t_s, 0.0, max_dt_s) : 0.0;
  last_t_s = t_s;
  have_t = true;
  return dt;
}

PidController::PidController(const PidParams& pid, const AltitudeParams& altitude, const VehicleParams& vehicle,
                             double max_dt_s)
    : p_(pid), v_(vehicle), max_dt_s_(max_dt_s), altitude_(altitude, vehicle) {}

void PidController::reset() {
  altitude_.reset();
  leg_.reset();
  integral_.setZero();
  last_error_.setZero();
  have_last_ = false;
  have_t_ = false;
}

GuidanceOutput PidController::update(const GuidanceState& state, const Target& target, double t_s) {
  const double dt = clamp_dt(t_s, last_t_s_, have_t_, max_dt_s_);
  if (!state.finite()) return hold_output(v_, leg_.heading_rad(), Reason::InvalidState);
  if (!target.valid()) return hold_output(v_, state.yaw_rad, Reason::InvalidTarget);
  if (leg_.update(target, state)) {
    integral_.setZero();
    have_last_ = false;
  }
  GuidanceOutput out = step(state, target, leg_.heading_rad(), dt);
  out.status.reason = Reason::Nominal;
  return out;
}

GuidanceOutput PidController::step(const GuidanceState& state, const Target& target, double heading_rad,
                                   double dt_s) {
  const double g = v_.gravity_mps2;
  const Eigen::Vector2d e_L = world_to_leg((target.p_WT - state.p_WB).head<2>(), heading_rad);
  const Eigen::Vector2d v_L = world_to_leg(state.v_WB_W.head<2>(), heading_rad);
  Eigen::Vector2d v_cmd = p_.kp_pos_per_s * e_L;
  if (v_cmd.norm() > p_.max_speed_mps) v_cmd *= p_.max_speed_mps / v_cmd.norm();
  const Eigen::Vector2d ev = v_cmd - v_L;
  Eigen::Vector2d dev = Eigen::Vector2d::Zero();
  if (have_last_ && dt_s > 0.0) dev = (ev - last_error_) / dt_s;
  last_error_ = ev;
  have_last_ = true;
  const Eigen::Vector2d a = p_.kp_vel_per_s * ev + p_.ki_vel_per_s2 * integral_ + p_.kd_vel * dev;

  // Acceleration to attitude with the model's own mapping (a_x = g tan(-pitch), a_y = g
  // tan(roll) / cos(pitch)), inside the same thrust-limited envelope as bang-bang.
  const double lim_x = tilt_limit_rad(v_, 0.0);
  const double alpha_x = std::clamp(std::atan(a.x() / g), -lim_x, lim_x);
  const double lim_y = tilt_limit_rad(v_, alpha_x);
  const double roll_unsat = std::atan(a.y() * std::cos(alpha_x) / g);
  const double roll = std::clamp(roll_unsat, -lim_y, lim_y);
  // Integrate only on axes that are not saturated (anti-windup).
  if (p_.ki_vel_per_s2 > 0.0) {
    const double lim = p_.integral_limit_mps2 / p_.ki_vel_per_s2;
    if (std::abs(std::atan(a.x() / g)) < lim_x) integral_.x() = std::clamp(integral_.x() + ev.x() * dt_s, -lim, lim);
    if (std::abs(roll_unsat) < lim_y) integral_.y() = std::clamp(integral_.y() + ev.y() * dt_s, -lim, lim);
  }

  GuidanceOutput out;
  out.pitch_rad = -alpha_x;
  out.roll_rad = roll;
  out.yaw_rad = heading_rad;
  out.thrust_n = altitude_.update(target.p_WT.z(), state.p_WB.z(), state.v_WB_W.z(), state.roll_rad, state.pitch_rad,
                                  dt_s);
  GuidanceStatus& st = out.status;
  st.mode = Mode::Pid;
  st.reason = Reason::Nominal;
  st.axis = std::abs(e_L.y()) > std::abs(e_L.x()) ? Axis::Y : Axis::X;
  st.saturation_angle_rad = st.axis == Axis::X ? out.pitch_rad : out.roll_rad;
  st.lateral_angle_rad = st.axis == Axis::X ? out.roll_rad : out.pitch_rad;
  st.lateral_clamped = roll != roll_unsat;
  st.distance_m = e_L.norm();
  st.within_acceptance = st.distance_m <= target.acceptance_radius_m;
  st.desired_speed_mps = target.desired_speed_mps;
  return out;
}

}  // namespace swiftlet::guidance
