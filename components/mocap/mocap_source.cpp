#include "components/mocap/mocap_source.hpp"

#include "components/natnet/optitrack_frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swiftlet::mocap {

using natnet::ned_to_optitrack;
using natnet::optitrack_to_ned;

const char* to_string(LossReason r) {
  switch (r) {
    case LossReason::Dropout:
      return "dropout";
    case LossReason::Outage:
      return "outage";
  }
  return "unknown";
}

MocapSource::MocapSource(const MocapParams& params)
    : params_(params), outages_(parse_outages(params.outages).value_or(std::vector<Outage>{})), rng_(params.seed) {}

void MocapSource::reset() {
  rng_.seed(params_.seed);
  normal_.reset();
  uniform_.reset();
  have_truth_ = false;
  next_k_ = 0;
  last_deliver_ns_ = 0;
  queue_.clear();
  stats_ = MocapStats{};
  ignored_truth_ = 0;
}

std::int64_t MocapSource::grid_ns(std::uint64_t k) const {
  // From the index, not by accumulating a rounded period, so the rate has no drift.
  return grid_origin_ns_ + static_cast<std::int64_t>(std::llround(double(k) * 1e9 / params_.rate_hz));
}

void MocapSource::set_params(const MocapParams& params) {
  if (have_truth_ && next_k_ > 0 && params.rate_hz != params_.rate_hz) {
    grid_origin_ns_ = grid_ns(next_k_ - 1);
    next_k_ = 1;
  }
  const std::uint64_t seed = params_.seed;
  params_ = params;
  params_.seed = seed;
  outages_ = parse_outages(params.outages).value_or(outages_);
}

bool MocapSource::in_outage(std::int64_t stamp_ns) const {
  const double t = double(stamp_ns - t0_ns_) * 1e-9;
  for (const auto& o : outages_) {
    if (t >= o.start_s && t < o.start_s + o.length_s) return true;
  }
  return false;
}

void MocapSource::add_truth(const TruthPose& truth) {
  if (!truth.p_WB.allFinite() || !truth.q_WB.coeffs().allFinite() || truth.q_WB.norm() < 0.5) {
    ++ignored_truth_;
    return;
  }
  if (!have_truth_) {
    have_truth_ = true;
    t0_ns_ = truth.stamp_ns;
    grid_origin_ns_ = truth.stamp_ns;
    last_truth_ = truth;
    next_k_ = 0;
    make_sample(truth.stamp_ns, truth.p_WB, truth.q_WB.normalized());
    next_k_ = 1;
    return;
  }
  if (truth.stamp_ns <= last_truth_.stamp_ns) {
    ++ignored_truth_;
    return;
  }
  const TruthPose prev = last_truth_;
  last_truth_ = truth;
  const Eigen::Quaterniond q0 = prev.q_WB.normalized();
  const Eigen::Quaterniond q1 = truth.q_WB.normalized();
  for (std::int64_t t = grid_ns(next_k_); t <= truth.stamp_ns; t = grid_ns(next_k_)) {
    if (t < prev.stamp_ns) {
      // The truth stream had a hole around this instant: there is nothing honest to sample.
      ++stats_.skipped;
      ++next_k_;
      continue;
    }
    const double s = double(t - prev.stamp_ns) / double(truth.stamp_ns - prev.stamp_ns);
    make_sample(t, prev.p_WB + s * (truth.p_WB - prev.p_WB), q0.slerp(s, q1));
    ++next_k_;
  }
}

void MocapSource::make_sample(std::int64_t stamp_ns, const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& q_WB) {
  ++stats_.sampled;
  // Every draw happens for every sample, so one seed gives the same sequence whatever the
  // noise, jitter or dropout settings.
  const Eigen::Vector3d n_p(normal_(rng_), normal_(rng_), normal_(rng_));
  const double n_heading = normal_(rng_);
  const double u_jitter = uniform_(rng_);
  const double u_drop = uniform_(rng_);

  PoseSample s;
  s.stamp_ns = stamp_ns;
  s.index = next_k_;
  s.rigid_body_id = params_.rigid_body_id;
  if (in_outage(stamp_ns)) {
    if (params_.outage_mode == "silent") {
      ++stats_.outage;
      return;
    }
    s.tracked = false;
    s.p_WB.setConstant(std::numeric_limits<double>::quiet_NaN());
    s.q_WB.coeffs().setConstant(std::numeric_limits<double>::quiet_NaN());
  } else {
    // What the cameras see, in their own axes; heading noise is a rotation about their up axis.
    const Eigen::Vector3d p_O = ned_to_optitrack(p_WB) + params_.position_noise_m * n_p;
    const Eigen::Quaterniond q_OR =
        Eigen::Quaterniond(Eigen::AngleAxisd(params_.heading_noise_rad * n_heading, Eigen::Vector3d::UnitY())) *
        ned_to_optitrack(q_WB);
    s.p_WB = optitrack_to_ned(p_O);
    s.q_WB = optitrack_to_ned(q_OR);
  }
  if (u_drop < params_.dropout_probability) {
    ++stats_.dropout;
    return;
  }
  if (!s.tracked) ++stats_.untracked;
  const auto delay_ns = static_cast<std::int64_t>(std::llround((params_.latency_s + params_.jitter_s * u_jitter) * 1e9));
  // A link delivers in order: a sample never overtakes the one before it.
  s.deliver_ns = std::max(stamp_ns + delay_ns, last_deliver_ns_);
  last_deliver_ns_ = s.deliver_ns;
  queue_.push_back(s);
}

std::vector<PoseSample> MocapSource::release(std::int64_t now_ns) {
  std::vector<PoseSample> out;
  while (!queue_.empty() && queue_.front().deliver_ns <= now_ns) {
    out.push_back(queue_.front());
    queue_.pop_front();
  }
  stats_.delivered += out.size();
  return out;
}

}  // namespace swiftlet::mocap
