#include "components/estimator/state_estimator.hpp"

#include "components/estimator/complementary_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace swiftlet::estimator {

const char* to_string(MocapResult r) {
  switch (r) {
    case MocapResult::Accepted: return "accepted";
    case MocapResult::Untracked: return "untracked";
    case MocapResult::Nan: return "nan";
    case MocapResult::NoImu: return "no-imu";
    case MocapResult::SeqRepeat: return "seq-repeat";
    case MocapResult::Stale: return "stale";
    case MocapResult::TooLate: return "too-late";
    case MocapResult::Jump: return "jump";
  }
  return "unknown";
}

const char* to_string(ImuResult r) {
  switch (r) {
    case ImuResult::Accepted: return "accepted";
    case ImuResult::First: return "first";
    case ImuResult::Nan: return "nan";
    case ImuResult::Stale: return "stale";
    case ImuResult::Clamped: return "dt-clamped";
  }
  return "unknown";
}

std::string EstimatorParams::validate() const {
  if (dt_min_s >= dt_max_s) return "key 'dt_min_s' must be below 'dt_max_s'";
  if (complementary.history_s < gate.max_delay_s + 0.5 * complementary.velocity_max_gap_s) {
    return "key 'complementary.history_s' must cover gate.max_delay_s + complementary.velocity_max_gap_s / 2 (a "
           "sample that the gate lets through must find its stamp and its velocity midpoint in the history)";
  }
  return {};
}

std::unique_ptr<Estimator> make_estimator(const EstimatorParams& p, const VehicleModel& model) {
  if (p.type == "complementary") return std::make_unique<ComplementaryFilter>(p.complementary, model);
  throw std::invalid_argument("unknown estimator type '" + p.type + "'");
}

StateEstimator::StateEstimator(const EstimatorParams& params, const VehicleModel& model)
    : params_(params), filter_(make_estimator(params, model)), gate_(params.gate), outage_(params.outage) {}

ImuResult StateEstimator::add_imu(const ImuInput& imu) {
  auto done = [&](ImuResult r) {
    ++imu_counts_[static_cast<std::size_t>(r)];
    return r;
  };
  if (!imu.w_WB_B.allFinite() || !imu.f_B.allFinite()) return done(ImuResult::Nan);
  if (!have_imu_) {
    have_imu_ = true;
    last_imu_ns_ = imu.stamp_ns;
    filter_->predict(imu, 0.0);
    return done(ImuResult::First);
  }
  if (imu.stamp_ns <= last_imu_ns_) return done(ImuResult::Stale);
  const double raw_dt_s = double(imu.stamp_ns - last_imu_ns_) * 1e-9;
  const double dt_s = std::clamp(raw_dt_s, params_.dt_min_s, params_.dt_max_s);
  last_imu_ns_ = imu.stamp_ns;
  filter_->predict(imu, dt_s);
  outage_.update(imu.stamp_ns);
  return done(dt_s == raw_dt_s ? ImuResult::Accepted : ImuResult::Clamped);
}

MocapResult StateEstimator::add_mocap(const MocapInput& m) {
  const MocapResult r = gate_.check(m, have_imu_, last_imu_ns_);
  ++mocap_counts_[static_cast<std::size_t>(r)];
  if (r != MocapResult::Accepted) {
    outage_.on_rejected();
    return r;
  }
  gate_.accept(m);
  MocapInput unit = m;
  unit.q_WB.normalize();
  if (outage_.on_accepted(m.stamp_ns)) {
    filter_->reinitialize(unit);
  } else {
    filter_->correct(unit);
  }
  return r;
}

Estimate StateEstimator::estimate() const {
  Estimate e;
  e.filter = filter_->state();
  e.origin_ns = outage_.any() ? outage_.last_accepted_ns() : 0;
  e.mocap_age_s = outage_.any() ? double(e.filter.stamp_ns - e.origin_ns) * 1e-9
                                : std::numeric_limits<double>::quiet_NaN();
  // Also checked here so that the flag is right between IMU samples.
  e.position_trusted = e.filter.position_initialized && outage_.trusted() &&
                       e.mocap_age_s <= params_.outage.outage_s;
  return e;
}

}  // namespace swiftlet::estimator
