#include "common/lockstep.hpp"

#include <algorithm>
#include <set>
#include <thread>
#include <stdexcept>

namespace swiftlet {

namespace {

bool is_clock_topic(const std::string& topic) { return topic == topics::kClock || topic == topics::kStepDone; }

// Per topic, the fewest matches any of the endpoints on it has (readers: writers matched;
// writers: readers matched).
template <class Endpoints, class Matched>
std::map<std::string, std::uint64_t> fewest_matched(const Endpoints& endpoints, Matched matched) {
  std::map<std::string, std::uint64_t> m;
  for (const auto* e : endpoints) {
    if (is_clock_topic(e->topic())) continue;
    const auto n = static_cast<std::uint64_t>(matched(*e));
    const auto it = m.find(e->topic());
    m[e->topic()] = it == m.end() ? n : std::min(it->second, n);
  }
  return m;
}

std::map<std::string, std::uint64_t> matched_counts(const Node& node) {
  return fewest_matched(node.readers(), [](const GatedReader& r) { return r.matched_writers(); });
}

std::map<std::string, std::uint64_t> readers_matched(const Node& node) {
  return fewest_matched(node.writers(), [](const CountedWriter& w) { return w.matched_readers(); });
}

std::map<std::string, std::uint64_t> own_counts(const Node& node) {
  auto counts = node.published_counts();
  counts.erase(topics::kClock);
  counts.erase(topics::kStepDone);
  return counts;
}

template <class Seq>
std::map<std::string, std::uint64_t> to_map(const Seq& seq) {
  std::map<std::string, std::uint64_t> m;
  for (const auto& c : seq) m[c.topic().to_string()] = c.published();
  return m;
}

template <class Seq>
void fill(Seq& seq, const std::map<std::string, std::uint64_t>& counts, std::size_t max) {
  for (const auto& [topic, n] : counts) {
    if (seq.size() >= max) throw LockstepError("lockstep: more than " + std::to_string(max) + " topics to count");
    msg::TopicCount c;
    c.topic(topic);
    c.published(n);
    seq.push_back(c);
  }
}

}  // namespace

void LockstepLoops::add(const std::string& name, double rate_hz, LoopFn fn) {
  if (!(rate_hz > 0.0 && rate_hz <= 100000.0)) {
    throw std::invalid_argument("loop '" + name + "': rate " + std::to_string(rate_hz) +
                                " Hz is out of range; allowed: (0, 100000]");
  }
  loops_.push_back(Loop{std::move(fn), static_cast<std::int64_t>(1e9 / rate_hz), -1, LoopStats(name, rate_hz)});
}

void LockstepLoops::run_due(std::int64_t t_ns) {
  for (auto& l : loops_) {
    if (l.next_ns < 0) l.next_ns = t_ns;
    if (t_ns < l.next_ns) continue;
    l.stats.record_start(t_ns);
    l.fn(t_ns);
    l.next_ns += l.period_ns;
    // A loop slower than the tick runs at the first tick at or after each due time; one faster
    // than the tick runs once per tick (its missed runs are counted as overruns).
    if (l.next_ns <= t_ns) {
      const std::int64_t behind = (t_ns - l.next_ns) / l.period_ns + 1;
      l.stats.record_overrun(static_cast<std::uint64_t>(behind));
      l.next_ns += behind * l.period_ns;
    }
  }
}

std::int64_t LockstepLoops::min_period_ns() const {
  if (loops_.empty()) throw LockstepError("lockstep: the clock master has no loop to set the tick");
  std::int64_t p = loops_.front().period_ns;
  for (const auto& l : loops_) p = std::min(p, l.period_ns);
  return p;
}

std::vector<LoopReport> LockstepLoops::take_reports(std::int64_t t_ns) {
  std::vector<LoopReport> out;
  for (auto& l : loops_) out.push_back(l.stats.take(t_ns));
  return out;
}

bool release_inputs(Node& node, const std::map<std::string, std::uint64_t>& counts, std::chrono::nanoseconds timeout,
                    const std::atomic<bool>& stop) {
  const auto readers = node.readers();
  auto reached = [&](const GatedReader* r) {
    const auto it = counts.find(r->topic());
    return it == counts.end() || r->arrived() >= it->second;
  };
  const bool ok = node.wait_for_arrival(
      [&] {
        if (stop.load()) return true;
        for (const auto* r : readers) {
          if (!is_clock_topic(r->topic()) && !reached(r)) return false;
        }
        return true;
      },
      timeout);
  if (stop.load()) return false;
  if (!ok) {
    for (const auto* r : readers) {
      if (!is_clock_topic(r->topic()) && !reached(r)) {
        throw LockstepError("lockstep: topic '" + r->topic() + "': received " + std::to_string(r->arrived()) + " of " +
                            std::to_string(counts.at(r->topic())) + " samples published before this tick (lost?)");
      }
    }
  }
  for (auto* r : readers) {
    if (is_clock_topic(r->topic())) continue;
    const auto it = counts.find(r->topic());
    r->release(it == counts.end() ? std::nullopt : std::optional<std::uint64_t>(it->second));
  }
  return true;
}

LockstepFollower::LockstepFollower(Node& node, LockstepOptions options) : LockstepExecutor(node, options) {
  clock_sub_ = node.subscriber<msg::Clock>(topics::kClock, "lockstep", 1024);
  done_pub_ = node.publisher<msg::StepDone>(topics::kStepDone, "lockstep");
}

LockstepFollower::~LockstepFollower() = default;

// Until the first tick: tell the master which topics this node writes and how many writers its
// readers have matched, so the master starts only when no sample can be lost to discovery.
void LockstepFollower::say_hello() {
  msg::StepDone hello;
  hello.stamp_ns(0);
  hello.participant(node_.name().substr(0, 31));
  fill(hello.counts(), own_counts(node_), 16);
  fill(hello.matched(), matched_counts(node_), 32);
  fill(hello.readers_matched(), readers_matched(node_), 16);
  done_pub_->publish(hello);
}

void LockstepFollower::spin() {
  while (!stop_.load() && clock_sub_->received() == 0) {
    say_hello();
    node_.wait_for_arrival([&] { return stop_.load() || clock_sub_->received() > 0; }, std::chrono::milliseconds(20));
  }
  while (!stop_.load()) {
    node_.wait_for_arrival([&] { return stop_.load() || clock_sub_->received() > ticks_; }, std::chrono::milliseconds(200));
    bool more = true;
    while (more && !stop_.load()) {
      more = false;
      std::optional<msg::Clock> tick;
      clock_sub_->drain([&](const msg::Clock& c) {
        if (tick) throw LockstepError("lockstep: two ticks pending at once; the master did not wait for StepDone");
        tick = c;
      });
      if (!tick) break;
      ++ticks_;
      // Samples released at this tick are received at its time.
      now_ns_.store(static_cast<std::int64_t>(tick->stamp_ns()));
      if (!release_inputs(node_, to_map(tick->counts()), options_.timeout, stop_)) return;
      loops_.run_due(now_ns_.load());
      msg::StepDone done;
      done.stamp_ns(tick->stamp_ns());
      done.participant(node_.name().substr(0, 31));
      fill(done.counts(), own_counts(node_), 16);
      done.request_stop(stop_requested_);
      done_pub_->publish(done);
      more = true;
    }
  }
}

LockstepMaster::LockstepMaster(Node& node, int followers, std::int64_t end_ns, LockstepOptions options)
    : LockstepExecutor(node, options), followers_(followers), end_ns_(end_ns) {
  if (followers < 0) throw std::invalid_argument("lockstep: follower count must be >= 0");
  clock_pub_ = node.publisher<msg::Clock>(topics::kClock, "lockstep");
  done_sub_ = node.subscriber<msg::StepDone>(topics::kStepDone, "lockstep", 1024);
}

LockstepMaster::~LockstepMaster() = default;

std::map<std::string, std::map<std::string, std::uint64_t>> LockstepMaster::wait_for_followers() {
  // Start-up handshake: every follower repeats a hello (StepDone at stamp 0) with, per topic it
  // writes, the readers its writer has matched and, per topic it reads, the writers its reader
  // has matched. Discovery is matched from both ends separately, and a sample written before
  // its writer knows a reader is not delivered to it, so ticking starts only when both ends of
  // every writer-reader pair have matched.
  struct Hello {
    std::map<std::string, std::uint64_t> writes;     // topic -> readers matched
    std::map<std::string, std::uint64_t> matched;    // topic -> writers matched
    std::map<std::string, std::uint64_t> published;  // topic -> samples published (0 before the first tick)
  };
  std::map<std::string, Hello> hellos;
  std::string waiting_for;  // the first unmatched pair, for the timeout message
  auto ready = [&] {
    if (static_cast<int>(hellos.size()) < followers_) {
      waiting_for = "hellos from every follower";
      return false;
    }
    std::map<std::string, Hello> all = hellos;
    all[node_.name()] = Hello{readers_matched(node_), matched_counts(node_), {}};
    std::map<std::string, std::uint64_t> writers, readers;
    for (const auto& [name, h] : all) {
      for (const auto& [topic, n] : h.writes) ++writers[topic];
      for (const auto& [topic, n] : h.matched) ++readers[topic];
    }
    for (const auto& [name, h] : all) {
      for (const auto& [topic, n] : h.matched) {
        const auto it = writers.find(topic);
        if (it != writers.end() && n < it->second) {
          waiting_for = name + " reading '" + topic + "' (" + std::to_string(n) + " of " + std::to_string(it->second) +
                        " writers matched)";
          return false;
        }
      }
      for (const auto& [topic, n] : h.writes) {
        const auto it = readers.find(topic);
        if (it != readers.end() && n < it->second) {
          waiting_for = name + " writing '" + topic + "' (" + std::to_string(n) + " of " + std::to_string(it->second) +
                        " readers matched)";
          return false;
        }
      }
    }
    return true;
  };
  const auto deadline = std::chrono::steady_clock::now() + options_.discovery_timeout;
  while (!stop_.load()) {
    done_sub_->drain([&](const msg::StepDone& d) {
      if (d.stamp_ns() == 0) {
        hellos[d.participant().to_string()] = Hello{to_map(d.readers_matched()), to_map(d.matched()), to_map(d.counts())};
      }
    });
    if (ready()) {
      // Every topic a follower writes is counted from the first tick on, so not even its first
      // sample reaches a reader before the clock says it was published.
      std::map<std::string, std::map<std::string, std::uint64_t>> counts;
      for (const auto& [name, h] : hellos) counts[name] = h.published;
      return counts;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      std::string names;
      for (const auto& [name, h] : hellos) names += (names.empty() ? "" : ", ") + name;
      throw LockstepError("lockstep: " + std::to_string(hellos.size()) + " of " + std::to_string(followers_) +
                          " followers said hello within the discovery timeout (" + names + "); still waiting for " +
                          waiting_for);
    }
    node_.wait_for_arrival([&] { return stop_.load(); }, std::chrono::milliseconds(10));
  }
  return {};
}

void LockstepMaster::spin() {
  // The tick is the fastest loop's period (the plant's rate), so every loop runs on time.
  const std::int64_t period_ns = loops_.min_period_ns();
  std::map<std::string, std::map<std::string, std::uint64_t>> follower_counts = wait_for_followers();
  std::map<std::string, std::uint64_t> totals;
  for (const auto& [name, c] : follower_counts) {
    for (const auto& [topic, n] : c) totals[topic] += n;
  }
  for (std::uint64_t k = 1; !stop_.load(); ++k) {
    const std::int64_t t = static_cast<std::int64_t>(k) * period_ns;
    now_ns_.store(t);
    if (!release_inputs(node_, totals, options_.timeout, stop_)) return;
    loops_.run_due(t);

    std::map<std::string, std::uint64_t> counts = totals;
    for (const auto& [topic, n] : own_counts(node_)) counts[topic] += n;
    msg::Clock clock;
    clock.stamp_ns(static_cast<std::uint64_t>(t));
    fill(clock.counts(), counts, 32);
    clock_pub_->publish(clock);  // seq = k - 1

    std::set<std::string> acked;
    bool stop_requested = false;
    const bool complete = node_.wait_for_arrival(
        [&] {
          done_sub_->drain([&](const msg::StepDone& d) {
            if (d.stamp_ns() != static_cast<std::uint64_t>(t)) return;  // a start-up hello still in flight
            acked.insert(d.participant().to_string());
            follower_counts[d.participant().to_string()] = to_map(d.counts());
            stop_requested = stop_requested || d.request_stop();
          });
          return stop_.load() || static_cast<int>(acked.size()) >= followers_;
        },
        options_.timeout);
    if (stop_.load()) return;
    if (!complete) {
      std::string missing;
      for (const auto& [name, c] : follower_counts) {
        if (!acked.count(name)) missing += (missing.empty() ? "" : ", ") + name;
      }
      throw LockstepError("lockstep: tick " + std::to_string(k) + ": " + std::to_string(acked.size()) + " of " +
                          std::to_string(followers_) + " followers answered" +
                          (missing.empty() ? std::string() : "; silent: " + missing));
    }
    totals.clear();
    for (const auto& [name, c] : follower_counts) {
      for (const auto& [topic, n] : c) totals[topic] += n;
    }
    if (stop_requested || (end_ns_ > 0 && t >= end_ns_)) break;
  }
}

}  // namespace swiftlet
