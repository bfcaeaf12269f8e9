#include "components/estimator/complementary_filter.hpp"

#include <algorithm>
#include <cmath>

namespace swiftlet::estimator {

ComplementaryFilter::ComplementaryFilter(const ComplementaryParams& params, const VehicleModel& model)
    : params_(params),
      model_(model),
      k_drag_(model.drag_coefficient_kgps / model.mass_kg),
      min_cos_tilt_(std::cos(params.max_tilt_deg * M_PI / 180.0)),
      attitude_(params.attitude) {}

Eigen::Vector3d ComplementaryFilter::model_acceleration(const Eigen::Quaterniond& q_WB,
                                                        const Eigen::Vector3d& v_WB_W) const {
  const Eigen::Vector3d z_B = q_WB * Eigen::Vector3d::UnitZ();
  const double cos_tilt = std::max(z_B.z(), min_cos_tilt_);
  const double g = model_.gravity_mps2;
  return -(g / cos_tilt) * z_B + Eigen::Vector3d(0.0, 0.0, g) - k_drag_ * v_WB_W;
}

void ComplementaryFilter::predict(const ImuInput& imu, double dt_s) {
  if (!s_.attitude_initialized) {
    attitude_.initialize(imu.f_B, 0.0);
    s_.attitude_initialized = true;
    s_.stamp_ns = imu.stamp_ns;
    s_.q_WB = attitude_.q_WB();
    push_history();
    return;
  }
  const Eigen::Vector3d f_ref_W = a_ref_W_ - Eigen::Vector3d(0.0, 0.0, model_.gravity_mps2);
  attitude_.update(imu.w_WB_B, imu.f_B, f_ref_W, dt_s);
  s_.q_WB = attitude_.q_WB();
  s_.w_WB_B = attitude_.w_WB_B();
  s_.gyro_bias_B = attitude_.gyro_bias_B();
  s_.stamp_ns = imu.stamp_ns;
  if (s_.position_initialized) {
    s_.a_WB_W = model_acceleration(s_.q_WB, s_.v_WB_W);
    s_.v_WB_W += s_.a_WB_W * dt_s;
    s_.p_WB += s_.v_WB_W * dt_s;  // eq. 4c uses the velocity just updated by eq. 4b
    if (params_.accel_reference_tau_s > 0.0) {
      // The estimate's own dv/dt, mocap corrections included, is what the body really did.
      const Eigen::Vector3d a_est = (s_.v_WB_W - v_prev_) / dt_s;
      a_ref_W_ += (a_est - a_ref_W_) * (dt_s / (params_.accel_reference_tau_s + dt_s));
    }
    v_prev_ = s_.v_WB_W;
  }
  push_history();
}

void ComplementaryFilter::push_history() {
  history_.push_back(Entry{s_.stamp_ns, s_.p_WB, s_.v_WB_W, yaw_of(s_.q_WB)});
  const auto horizon_ns = static_cast<std::int64_t>(params_.history_s * 1e9);
  while (history_.size() > 2 && history_.front().stamp_ns < s_.stamp_ns - horizon_ns) history_.pop_front();
}

ComplementaryFilter::Entry ComplementaryFilter::at(std::int64_t stamp_ns) const {
  if (history_.empty() || stamp_ns >= history_.back().stamp_ns) {
    return Entry{stamp_ns, s_.p_WB, s_.v_WB_W, yaw_of(s_.q_WB)};
  }
  const auto it = std::lower_bound(history_.begin(), history_.end(), stamp_ns,
                                   [](const Entry& e, std::int64_t t) { return e.stamp_ns < t; });
  if (it == history_.begin()) return *it;
  const Entry& b = *it;
  const Entry& a = *(it - 1);
  const double s = double(stamp_ns - a.stamp_ns) / double(b.stamp_ns - a.stamp_ns);
  return Entry{stamp_ns, a.p_WB + s * (b.p_WB - a.p_WB), a.v_WB_W + s * (b.v_WB_W - a.v_WB_W),
               wrap_pi(a.yaw_rad + s * wrap_pi(b.yaw_rad - a.yaw_rad))};
}

void ComplementaryFilter::apply(std::int64_t stamp_ns, const Eigen::Vector3d& dp, const Eigen::Vector3d& dv,
                                double dyaw) {
  // The model is linear in v with rate -k: a correction made at stamp_ns evolves in closed form.
  auto carried = [&](std::int64_t t_ns, Eigen::Vector3d& p, Eigen::Vector3d& v) {
    const double tau = std::max(0.0, double(t_ns - stamp_ns) * 1e-9);
    const double decay = std::exp(-k_drag_ * tau);
    const double gain = k_drag_ > 1e-9 ? (1.0 - decay) / k_drag_ : tau;
    v += dv * decay;
    p += dp + dv * gain;
  };
  for (auto it = history_.rbegin(); it != history_.rend() && it->stamp_ns >= stamp_ns; ++it) {
    carried(it->stamp_ns, it->p_WB, it->v_WB_W);
    it->yaw_rad = wrap_pi(it->yaw_rad + dyaw);
  }
  carried(s_.stamp_ns, s_.p_WB, s_.v_WB_W);
  if (dyaw != 0.0) {
    attitude_.rotate_heading(dyaw);
    s_.q_WB = attitude_.q_WB();
  }
}

void ComplementaryFilter::reinitialize(const MocapInput& m) {
  if (!s_.position_initialized) {
    // First fix: every stored state takes the sample's position and rest.
    s_.position_initialized = true;
    s_.p_WB = m.p_WB;
    s_.v_WB_W.setZero();
    v_prev_.setZero();
    a_ref_W_.setZero();
    for (auto& e : history_) {
      e.p_WB = m.p_WB;
      e.v_WB_W.setZero();
    }
    const double dyaw = wrap_pi(yaw_of(m.q_WB) - yaw_of(s_.q_WB));
    for (auto& e : history_) e.yaw_rad = wrap_pi(e.yaw_rad + dyaw);
    attitude_.rotate_heading(dyaw);
    s_.q_WB = attitude_.q_WB();
  } else {
    // After an outage: position and heading jump to the sample; the dead-reckoned velocity stays.
    const Entry e = at(m.stamp_ns);
    apply(m.stamp_ns, m.p_WB - e.p_WB, Eigen::Vector3d::Zero(), wrap_pi(yaw_of(m.q_WB) - e.yaw_rad));
  }
  have_prev_sample_ = true;
  prev_sample_ns_ = m.stamp_ns;
  prev_sample_p_ = m.p_WB;
}

void ComplementaryFilter::correct(const MocapInput& m) {
  if (!s_.position_initialized) {
    reinitialize(m);
    return;
  }
  const Entry e = at(m.stamp_ns);
  const Eigen::Vector3d dp = (1.0 - params_.alpha_position) * (m.p_WB - e.p_WB);
  Eigen::Vector3d dv = Eigen::Vector3d::Zero();
  const double gap_s = double(m.stamp_ns - prev_sample_ns_) * 1e-9;
  if (have_prev_sample_ && gap_s > 0.0 && gap_s <= params_.velocity_max_gap_s) {
    const Eigen::Vector3d v_mocap = (m.p_WB - prev_sample_p_) / gap_s;
    const std::int64_t t_ref =
        params_.velocity_at_midpoint ? m.stamp_ns - static_cast<std::int64_t>(gap_s * 0.5e9) : m.stamp_ns;
    dv = (1.0 - params_.alpha_velocity) * (v_mocap - at(t_ref).v_WB_W);
  }
  const double dyaw = (1.0 - params_.attitude.alpha_heading) * wrap_pi(yaw_of(m.q_WB) - e.yaw_rad);
  apply(m.stamp_ns, dp, dv, dyaw);
  have_prev_sample_ = true;
  prev_sample_ns_ = m.stamp_ns;
  prev_sample_p_ = m.p_WB;
}

FilterState ComplementaryFilter::state() const {
  FilterState s = s_;
  if (s.position_initialized) s.a_WB_W = model_acceleration(s.q_WB, s.v_WB_W);
  return s;
}

}  // namespace swiftlet::estimator
