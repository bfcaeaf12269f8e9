#include "common/health.hpp"

namespace swiftlet {

const char* to_string(HealthState s) {
  switch (s) {
    case msg::HEALTH_STARTING: return "starting";
    case msg::HEALTH_OK: return "ok";
    case msg::HEALTH_DEGRADED: return "degraded";
    case msg::HEALTH_FAILSAFE: return "failsafe";
    case msg::HEALTH_ERROR: return "error";
  }
  return "unknown";
}

HealthReporter::HealthReporter(Node& node, Executor& executor, std::shared_ptr<spdlog::logger> log, double rate_hz)
    : node_(node), executor_(executor), log_(std::move(log)) {
  pub_ = node_.publisher<msg::Health>(topics::health(node_.name()), topics::kHealth.profile);
  executor_.add_periodic("health", rate_hz, [this](std::int64_t stamp_ns) { publish(stamp_ns); });
}

void HealthReporter::set(HealthState state, const std::string& detail) {
  std::lock_guard lock(mutex_);
  if (state == state_ && detail == detail_) return;
  if (state != state_) {
    const auto level = state == msg::HEALTH_OK || state == msg::HEALTH_STARTING ? spdlog::level::info
                                                                                 : spdlog::level::warn;
    log_->log(level, "health {} -> {}: {}", to_string(state_), to_string(state), detail);
  }
  state_ = state;
  detail_ = detail.substr(0, 127);
}

HealthState HealthReporter::state() const {
  std::lock_guard lock(mutex_);
  return state_;
}

void HealthReporter::publish(std::int64_t stamp_ns) {
  msg::Health h;
  h.stamp_ns(static_cast<std::uint64_t>(stamp_ns));
  h.name(node_.name().substr(0, 31));
  {
    std::lock_guard lock(mutex_);
    h.state(state_);
    h.detail(detail_);
  }
  for (const auto& r : executor_.take_loop_reports()) {
    if (h.loops().size() >= 8) break;
    msg::LoopRate l;
    l.name(r.name.substr(0, 23));
    l.target_hz(r.target_hz);
    l.achieved_hz(r.achieved_hz);
    l.period_error_p99_us(r.period_error_p99_us);
    h.loops().push_back(l);
  }
  for (const auto& d : node_.drops().entries()) {
    if (h.drops().size() >= 32) break;
    msg::DropCount c;
    c.topic(d.topic.substr(0, 47));
    c.reason(d.reason.substr(0, 23));
    c.count(d.count);
    h.drops().push_back(c);
  }
  // In lockstep the names would change at wall-clock moments (a killed participant's lease
  // ending), and a recording must not depend on those.
  if (!node_.gated()) {
    for (const auto& peer : node_.peers()) {
      if (h.peers().size() >= 32) break;
      h.peers().push_back(peer.substr(0, 31));
    }
  }
  pub_->publish(h);
}

}  // namespace swiftlet
