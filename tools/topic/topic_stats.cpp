#include "tools/topic/topic_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace swiftlet::tools {

void HzStats::add(std::int64_t t_ns, const WriterKey& writer, std::uint64_t seq) {
  std::uint64_t lost = 0;
  auto it = last_seq_.find(writer);
  if (it == last_seq_.end()) {
    // Joined mid-stream: what came before this tool started is not lost.
    last_seq_.emplace(writer, seq);
  } else {
    if (seq > it->second + 1) lost = seq - it->second - 1;
    // An older or repeated seq (reordering) reveals no gap and must not move the mark back.
    if (seq > it->second) it->second = seq;
  }
  lost_total_ += lost;
  arrivals_.push_back({t_ns, writer, lost});
}

HzReport HzStats::report(std::int64_t now_ns) {
  while (!arrivals_.empty() && arrivals_.front().t_ns <= now_ns - window_ns_) arrivals_.pop_front();
  HzReport r;
  r.samples = arrivals_.size();
  r.lost_total = lost_total_;
  std::vector<WriterKey> writers;
  for (const auto& a : arrivals_) {
    r.lost += a.lost_before;
    if (std::find(writers.begin(), writers.end(), a.writer) == writers.end()) writers.push_back(a.writer);
  }
  r.writers = writers.size();
  if (arrivals_.size() < 2) return r;
  double sum = 0, sum2 = 0;
  r.min_interval_s = INFINITY;
  for (std::size_t i = 1; i < arrivals_.size(); ++i) {
    const double dt = static_cast<double>(arrivals_[i].t_ns - arrivals_[i - 1].t_ns) * 1e-9;
    sum += dt;
    sum2 += dt * dt;
    r.min_interval_s = std::min(r.min_interval_s, dt);
    r.max_interval_s = std::max(r.max_interval_s, dt);
  }
  const double n = static_cast<double>(arrivals_.size() - 1);
  const double mean = sum / n;
  r.rate_hz = mean > 0 ? 1.0 / mean : 0.0;
  r.std_interval_s = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  return r;
}

void DelayStats::add(std::int64_t t_ns, std::int64_t stamp_delay_ns, std::optional<std::int64_t> origin_delay_ns) {
  entries_.push_back({t_ns, stamp_delay_ns, origin_delay_ns});
}

namespace {

Percentiles percentiles(std::vector<std::int64_t>& v) {
  std::sort(v.begin(), v.end());
  // Nearest rank: the value at or below which the fraction of samples lies.
  auto rank = [&](double p) {
    const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
    return static_cast<double>(v[std::clamp<std::size_t>(k, 1, v.size()) - 1]) * 1e-9;
  };
  return {rank(0.50), rank(0.99), static_cast<double>(v.back()) * 1e-9};
}

}  // namespace

DelayReport DelayStats::report(std::int64_t now_ns) {
  while (!entries_.empty() && entries_.front().t_ns <= now_ns - window_ns_) entries_.pop_front();
  DelayReport r;
  r.samples = entries_.size();
  r.has_origin_field = has_origin_;
  std::vector<std::int64_t> stamp, origin;
  for (const auto& e : entries_) {
    stamp.push_back(e.stamp_delay_ns);
    if (e.origin_delay_ns) origin.push_back(*e.origin_delay_ns);
  }
  if (!stamp.empty()) r.stamp = percentiles(stamp);
  if (!origin.empty()) r.origin = percentiles(origin);
  return r;
}

namespace {

std::string none_line(const std::string& topic, double window_s, int matched_writers) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: no samples in the last %g s (writers matched: %d)", topic.c_str(), window_s,
                matched_writers);
  return buf;
}

std::string ms3(const Percentiles& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "p50 %.3f p99 %.3f max %.3f ms", p.p50_s * 1e3, p.p99_s * 1e3, p.max_s * 1e3);
  return buf;
}

}  // namespace

std::string format_hz(const std::string& topic, const HzReport& r, double window_s, int matched_writers) {
  if (r.samples < 2) return none_line(topic, window_s, matched_writers);
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%s: rate %.1f Hz  interval min %.3f max %.3f std %.3f ms  samples %zu  lost %llu (total %llu)  "
                "writers %zu",
                topic.c_str(), r.rate_hz, r.min_interval_s * 1e3, r.max_interval_s * 1e3, r.std_interval_s * 1e3,
                r.samples, static_cast<unsigned long long>(r.lost), static_cast<unsigned long long>(r.lost_total),
                r.writers);
  return buf;
}

std::string format_delay(const std::string& topic, const DelayReport& r, double window_s, int matched_writers) {
  if (!r.stamp) return none_line(topic, window_s, matched_writers);
  std::string s = topic + ": now-stamp " + ms3(*r.stamp);
  if (r.has_origin_field) {
    s += "  now-origin (mocap to here) ";
    s += r.origin ? ms3(*r.origin) : "n/a (origin_ns 0: no mocap sample used yet)";
  }
  return s + "  samples " + std::to_string(r.samples);
}

}  // namespace swiftlet::tools
