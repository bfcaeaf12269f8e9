// The mocap process: feeds every sim/truth sample to the Optitrack-like source and publishes
// mocap/pose when each sample's delivery time (latency + jitter) has come.

#include "components/entries.hpp"
#include "common/component.hpp"
#include "common/eigen_msg.hpp"
#include "common/time.hpp"
#include "components/mocap/mocap_node_params.hpp"
#include "components/mocap/mocap_source.hpp"

#include <spdlog/fmt/fmt.h>

namespace swiftlet::mocap {
namespace {

class MocapNode {
 public:
  MocapNode(ComponentContext& ctx, const MocapNodeParams& p) : ctx_(ctx), p_(p), source_(p.mocap) {
    truth_sub_ = ctx.node.subscriber(topics::kTruth, 256);
    pose_pub_ = ctx.node.publisher(topics::kMocapPose);
    ctx.executor.add_periodic("mocap", p.loop_rate_hz, [this](std::int64_t t) { tick(t); });
    ctx.log->info("mocap at {} Hz, noise {} m / {} rad, latency {} s + [0, {}] s, dropout {}, outages '{}' ({})",
                  p.mocap.rate_hz, p.mocap.position_noise_m, p.mocap.heading_noise_rad, p.mocap.latency_s,
                  p.mocap.jitter_s, p.mocap.dropout_probability, p.mocap.outages, p.mocap.outage_mode);
  }

  /// Runtime parameter changes (ParamService): the source model changes from the next sample on.
  std::string set_params(const MocapNodeParams& p) {
    if (p.loop_rate_hz != p_.loop_rate_hz) return "loop_rate_hz applies at start-up only";
    p_ = p;
    source_.set_params(p.mocap);
    ctx_.log->info("mocap now at {} Hz, latency {} s + [0, {}] s, dropout {}", p.mocap.rate_hz, p.mocap.latency_s,
                   p.mocap.jitter_s, p.mocap.dropout_probability);
    return {};
  }

 private:
  void take_truth() {
    truth_sub_->drain([&](const msg::GroundTruth& g) {
      if (!all_finite(g.p_WB()) || !is_unit_quaternion(g.q_WB())) {
        ctx_.node.drops().add(topics::kTruth, "nan");
        return;
      }
      const auto stamp = static_cast<std::int64_t>(g.stamp_ns());
      if (have_truth_ && stamp <= last_truth_ns_) {
        ctx_.node.drops().add(topics::kTruth, "stale");
        return;
      }
      have_truth_ = true;
      last_truth_ns_ = stamp;
      source_.add_truth(TruthPose{stamp, to_eigen(g.p_WB()), to_quat(g.q_WB()).normalized()});
    });
  }

  void count_losses() {
    const MocapStats& s = source_.stats();
    if (s.dropout > counted_.dropout) ctx_.node.drops().add(topics::kMocapPose, to_string(LossReason::Dropout), s.dropout - counted_.dropout);
    if (s.outage > counted_.outage) ctx_.node.drops().add(topics::kMocapPose, to_string(LossReason::Outage), s.outage - counted_.outage);
    counted_ = s;
  }

  void tick(std::int64_t now_ns) {
    take_truth();
    for (const PoseSample& s : source_.release(now_ns)) {
      msg::MocapPose m;
      m.stamp_ns(static_cast<std::uint64_t>(s.stamp_ns));
      m.origin_ns(static_cast<std::uint64_t>(s.stamp_ns));
      m.rigid_body_id(s.rigid_body_id);
      m.p_WB(to_array(s.p_WB));
      m.q_WB(to_array(s.q_WB));
      m.tracked(s.tracked);
      pose_pub_->publish(m);
      ++window_published_;
      if (!s.tracked) ++window_untracked_;
    }
    count_losses();
    report(now_ns);
  }

  // Health: the achieved rate over about one second, and whether the body is tracked.
  void report(std::int64_t now_ns) {
    if (window_start_ns_ < 0) window_start_ns_ = now_ns;
    const double window_s = ns_to_s(now_ns - window_start_ns_);
    if (window_s < 1.0) return;
    const double rate_hz = double(window_published_) / window_s;
    const std::uint64_t untracked = window_untracked_;
    window_published_ = 0;
    window_untracked_ = 0;
    window_start_ns_ = now_ns;
    if (!have_truth_) {
      ctx_.health.set(msg::HEALTH_STARTING, "waiting for sim/truth");
    } else if (untracked > 0) {
      ctx_.health.set(msg::HEALTH_DEGRADED, fmt::format("publishing {:.1f} Hz, {} samples untracked in the last {:.1f} s",
                                                        rate_hz, untracked, window_s));
    } else if (rate_hz < 0.5 * p_.mocap.rate_hz) {
      ctx_.health.set(msg::HEALTH_DEGRADED, fmt::format("publishing {:.1f} Hz of {:.1f} Hz (losses: {} dropout, {} outage)",
                                                        rate_hz, p_.mocap.rate_hz, source_.stats().dropout,
                                                        source_.stats().outage + source_.stats().untracked));
    } else {
      ctx_.health.set(msg::HEALTH_OK, fmt::format("publishing {:.1f} Hz of {:.1f} Hz", rate_hz, p_.mocap.rate_hz));
    }
  }

  ComponentContext& ctx_;
  MocapNodeParams p_;
  MocapSource source_;
  MocapStats counted_;
  bool have_truth_ = false;
  std::int64_t last_truth_ns_ = 0;
  std::int64_t window_start_ns_ = -1;
  std::uint64_t window_published_ = 0;
  std::uint64_t window_untracked_ = 0;
  std::unique_ptr<Subscriber<msg::GroundTruth>> truth_sub_;
  std::unique_ptr<Publisher<msg::MocapPose>> pose_pub_;
};

}  // namespace
}  // namespace swiftlet::mocap

namespace swiftlet {

int mocap_main(int argc, char** argv, Hosted* hosted) {
  return component_main<mocap::MocapNode, mocap::MocapNodeParams>(argc, argv, hosted, "mocap",
                                                                  "swiftlet Optitrack-like mocap source");
}

}  // namespace swiftlet
