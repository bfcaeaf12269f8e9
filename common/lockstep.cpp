#include "common/lockstep.hpp"

#include "common/tick_board.hpp"

#include <algorithm>
#include <cstring>
#include <exception>
#include <utility>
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

// Adds own_counts() to seq (merged by topic) without a map in between: the master and every
// follower do this every tick.
template <class Seq>
void fill_own_counts(Seq& seq, const Node& node, std::size_t max) {
  for (const auto* w : node.writers()) {
    if (is_clock_topic(w->topic())) continue;
    const auto same = std::find_if(seq.begin(), seq.end(), [&](const msg::TopicCount& c) {
      return std::strcmp(c.topic().c_str(), w->topic().c_str()) == 0;
    });
    if (same != seq.end()) {
      same->published(same->published() + w->published());
      continue;
    }
    if (seq.size() >= max) throw LockstepError("lockstep: more than " + std::to_string(max) + " topics to count");
    msg::TopicCount c;
    c.topic(w->topic());
    c.published(w->published());
    seq.push_back(c);
  }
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

namespace {

bool arrived(const TickInput& in) { return !in.count || in.reader->arrived_before(in.written_before_ns) >= *in.count; }

bool inputs_in(const std::vector<TickInput>& inputs) { return std::all_of(inputs.begin(), inputs.end(), arrived); }

}  // namespace

std::vector<TickInput> tick_inputs(const Node& node,
                                   const std::function<std::optional<std::uint64_t>(const std::string&)>& count_of,
                                   std::int64_t written_before_ns) {
  std::vector<TickInput> inputs;
  for (auto* r : node.readers()) {
    if (!is_clock_topic(r->topic())) inputs.push_back({r, count_of(r->topic()), written_before_ns});
  }
  return inputs;
}

bool release_inputs(Node& node, const std::vector<TickInput>& inputs, std::chrono::nanoseconds timeout,
                    const std::atomic<bool>& stop) {
  // Waiting registers with the node and builds a predicate; in one process the inputs are in.
  const bool ok =
      inputs_in(inputs) || node.wait_for_arrival([&] { return stop.load() || inputs_in(inputs); }, timeout);
  if (stop.load()) return false;
  if (!ok) {
    const auto& in = *std::find_if_not(inputs.begin(), inputs.end(), arrived);
    throw LockstepError("lockstep: topic '" + in.reader->topic() + "': received " +
                        std::to_string(in.reader->arrived_before(in.written_before_ns)) + " of " +
                        std::to_string(*in.count) + " samples published before this tick (lost?)");
  }
  for (const auto& in : inputs) in.reader->release(in.count);
  return true;
}

void LockstepExecutor::stop() {
  stop_.store(true);
  node_.notify_arrival();
  if (options_.board) options_.board->wake_all();
}

LockstepFollower::LockstepFollower(Node& node, LockstepOptions options) : LockstepExecutor(node, options) {
  if (options.board) {
    board_slot_ = options.board->claim(node.name().substr(0, 31));
    return;
  }
  clock_sub_ = node.subscriber(topics::kClock, 1024);
  done_pub_ = node.publisher(topics::kStepDone);
  clock_sub_->on_sample([this](const msg::Clock&) {
    std::unique_lock lock(step_mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;  // spin() is stepping and takes this tick next
    try {
      pump(true);
    } catch (...) {
      // Not through Fast DDS's listener: spin() throws it on its own thread.
      failure_ = std::current_exception();
      left_to_spin_.store(true);
      node_.notify_arrival(this);
    }
  });
  if (options.observe_acks) {
    done_sub_ = node.subscriber(topics::kStepDone, 0);
    done_sub_->on_sample([this](const msg::StepDone& d) {
      std::lock_guard lock(acks_mutex_);
      auto& stamp = acked_[d.participant().to_string()];
      stamp = std::max<std::uint64_t>(stamp, d.stamp_ns());
    });
  }
}

LockstepFollower::~LockstepFollower() {
  stop_.store(true);
  clock_sub_.reset();  // first: its listener uses the members below
}

void LockstepFollower::end_after_tick(const std::string& participant, std::function<void()> end) {
  if (!options_.observe_acks) {
    throw LockstepError("lockstep: ending '" + participant + "' needs a follower that observes acks");
  }
  ending_.emplace_back(participant, std::move(end));
}

// Until admitted: tell the master which topics this node writes and how many writers its
// readers have matched, so the master starts (or admits it) only when no sample can be lost to
// discovery.
void LockstepFollower::say_hello() {
  msg::StepDone hello;
  hello.stamp_ns(0);
  hello.participant(node_.name().substr(0, 31));
  fill(hello.counts(), own_counts(node_), 16);
  fill(hello.matched(), matched_counts(node_), 32);
  fill(hello.readers_matched(), readers_matched(node_), 16);
  hello.clock_matched(options_.board || clock_sub_->matched_writers() > 0);
  send_done(hello);
}

bool LockstepFollower::send_done(msg::StepDone& done) {
  if (!options_.board) return done_pub_->publish(done);
  options_.board->post_done(board_slot_, done);
  return true;
}

void LockstepFollower::take_ticks() {
  if (!options_.board) {
    taken_ += clock_sub_->drain([&](msg::Clock&& c) { pending_ticks_.push_back(std::move(c)); });
    return;
  }
  msg::Clock c;
  if (options_.board->take_clock(board_clock_version_, c)) {
    pending_ticks_.push_back(std::move(c));
    ++taken_;
  }
}

void LockstepFollower::spin() {
  // However spin() ends, the listener steps no more once it has returned: the component whose
  // loops it would run is destroyed next.
  struct StopStepping {
    LockstepFollower& f;
    ~StopStepping() {
      f.stop_.store(true);
      std::lock_guard lock(f.step_mutex_);  // a step in flight on the listener ends first
    }
  } stop_stepping{*this};
  auto next_hello = std::chrono::steady_clock::now();
  while (!stop_.load()) {
    if (!admitted_ && std::chrono::steady_clock::now() >= next_hello) {
      say_hello();
      next_hello = std::chrono::steady_clock::now() + std::chrono::milliseconds(20);
    }
    const auto wait = std::chrono::milliseconds(admitted_ ? 200 : 20);
    if (options_.board) {
      // Read before taking: a tick posted after the take changes it, and the wait returns at once.
      const std::uint32_t seen = options_.board->clocks();
      {
        std::lock_guard lock(step_mutex_);
        pump(false);
      }
      if (!stop_.load()) options_.board->wait_clock(seen, wait);
      continue;
    }
    // Woken by the listener only when it leaves a tick here; a tick that came while this thread
    // was stepping is seen by the count.
    node_.wait_for_arrival(
        [&] { return stop_.load() || left_to_spin_.load() || clock_sub_->received() > taken_.load(); },
        wait, this);
    std::lock_guard lock(step_mutex_);
    if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
    pump(false);
  }
}

void LockstepFollower::pump(bool on_listener) {
  if (unfinished_ && !on_listener) {
    finish(*unfinished_);
    unfinished_.reset();
  }
  take_ticks();
  while (!unfinished_ && !pending_ticks_.empty() && !stop_.load()) {
    const msg::Clock& c = pending_ticks_.front();
    if (!admitted_) {
      const auto& a = c.admitted();
      if (std::none_of(a.begin(), a.end(), [&](const auto& n) { return n.to_string() == node_.name().substr(0, 31); })) {
        pending_ticks_.pop_front();  // a tick of the run before this participant joined it
        continue;
      }
      if (on_listener) break;
      admitted_ = true;
      join(c);
    } else if (c.stamp_ns() <= last_stamp_) {
      pending_ticks_.pop_front();  // the master sent this tick again for a joiner; answered already
      continue;
    }
    const auto inputs = inputs_of(c);
    if (on_listener && !inputs_in(inputs)) break;
    if (!run(c, inputs)) return;  // stopped
    // Ending a participant waits for its ack, which may come by this very listener thread.
    if (on_listener && !ending_.empty()) {
      unfinished_ = c;
    } else {
      finish(c);
    }
    pending_ticks_.pop_front();
  }
  left_to_spin_.store(unfinished_ || !pending_ticks_.empty());
  if (on_listener && left_to_spin_.load()) node_.notify_arrival(this);
}

std::vector<TickInput> LockstepFollower::inputs_of(const msg::Clock& tick) const {
  // The clock counts every topic of the run; each is looked up in place, by name.
  const auto& counts = tick.counts();
  return tick_inputs(node_, [&](const std::string& topic) -> std::optional<std::uint64_t> {
    const auto c = std::find_if(counts.begin(), counts.end(), [&](const msg::TopicCount& e) {
      return std::strcmp(e.topic().c_str(), topic.c_str()) == 0;
    });
    if (c == counts.end()) return std::nullopt;
    const auto off = join_offsets_.find(topic);
    return off == join_offsets_.end() ? c->published() : c->published() - std::min(c->published(), off->second);
  }, static_cast<std::int64_t>(tick.written_before_ns()));
}

void LockstepFollower::join(const msg::Clock& tick) {
  const auto offsets = to_map(tick.join_offsets());
  const auto first_seq = to_map(tick.join_first_seq());
  for (auto* r : node_.readers()) {
    if (is_clock_topic(r->topic())) continue;
    const auto first = first_seq.find(r->topic());
    const std::uint64_t kept = r->join(first == first_seq.end() ? std::nullopt : std::optional(first->second));
    const auto off = offsets.find(r->topic());
    const std::uint64_t skipped = off == offsets.end() ? 0 : off->second - std::min(kept, off->second);
    if (skipped > 0) join_offsets_[r->topic()] = skipped;
  }
}

bool LockstepFollower::acked_by(const std::string& participant, std::uint64_t stamp_ns) {
  if (options_.board) return options_.board->acked_stamp(participant.substr(0, 31)) >= stamp_ns;
  std::lock_guard lock(acks_mutex_);
  const auto it = acked_.find(participant);
  return it != acked_.end() && it->second >= stamp_ns;
}

void LockstepFollower::wait_for_ack(const std::string& participant, std::uint64_t stamp_ns) {
  const auto done = [&] { return stop_.load() || acked_by(participant, stamp_ns); };
  bool acked = done();
  if (options_.board) {
    // Rare (a fault ending a participant): polled, as the board wakes only the master.
    const auto deadline = std::chrono::steady_clock::now() + options_.timeout;
    while (!acked && std::chrono::steady_clock::now() <= deadline) {
      options_.board->wait_acks(options_.board->acks(), std::chrono::milliseconds(1));
      acked = done();
    }
  } else if (!acked) {
    acked = node_.wait_for_arrival(done, options_.timeout, done_sub_.get());
  }
  if (!acked && !stop_.load()) {
    throw LockstepError("lockstep: '" + participant + "' did not acknowledge the tick at " + std::to_string(stamp_ns) +
                        " ns, so it cannot be ended after it");
  }
}

bool LockstepFollower::run(const msg::Clock& tick, const std::vector<TickInput>& inputs) {
  ++ticks_;
  last_stamp_ = tick.stamp_ns();
  // Samples released at this tick are received at its time.
  now_ns_.store(static_cast<std::int64_t>(tick.stamp_ns()));
  if (!release_inputs(node_, inputs, options_.timeout, stop_)) return false;
  loops_.run_due(now_ns_.load());
  return true;
}

void LockstepFollower::finish(const msg::Clock& tick) {
  msg::StepDone done;
  done.stamp_ns(tick.stamp_ns());
  done.participant(node_.name().substr(0, 31));
  for (auto& [name, end] : ending_) {
    wait_for_ack(name, tick.stamp_ns());
    end();
    done.leaving().push_back(name.substr(0, 31));
  }
  ending_.clear();
  for (const auto& name : joining_) done.joining().push_back(name.substr(0, 31));
  joining_.clear();
  fill_own_counts(done.counts(), node_, 16);
  done.request_stop(stop_requested_);
  if (!send_done(done)) {
    throw LockstepError("lockstep: " + node_.name() + " could not publish its StepDone for the tick at " +
                        std::to_string(tick.stamp_ns()) + " ns (writer history full?)");
  }
}

LockstepMaster::LockstepMaster(Node& node, int followers, std::int64_t end_ns, LockstepOptions options)
    : LockstepExecutor(node, options), followers_(followers), end_ns_(end_ns) {
  if (followers < 0) throw std::invalid_argument("lockstep: follower count must be >= 0");
  if (options.board) return;
  clock_pub_ = node.publisher(topics::kClock);
  done_sub_ = node.subscriber(topics::kStepDone, 1024);
}

LockstepMaster::~LockstepMaster() = default;

void LockstepMaster::take_done(const std::function<void(const msg::StepDone&)>& fn) {
  if (options_.board) {
    options_.board->take_done(fn);
  } else {
    done_sub_->drain(fn);
  }
}

void LockstepMaster::drain_hellos() {
  take_done([&](const msg::StepDone& d) {
    if (d.stamp_ns() == 0) keep_hello(d);
  });
}

bool LockstepMaster::wait_for_board_acks(const std::function<void(const msg::StepDone&)>& take,
                                         const std::function<std::size_t()>& missing,
                                         std::chrono::steady_clock::time_point deadline) {
  TickBoard& board = *options_.board;
  while (true) {
    // Read before taking: an ack posted after the take changes it, and the wait returns at once.
    const std::uint32_t seen = board.acks();
    board.take_done(take);
    const std::size_t m = missing();
    if (m == 0) return true;
    if (std::chrono::steady_clock::now() > deadline) return false;
    // The last ack wakes this thread; one taken before its count was raised wakes it early.
    board.expect_acks(seen + static_cast<std::uint32_t>(m));
    if (board.acks() != seen) continue;
    board.wait_acks(seen, std::chrono::milliseconds(100));
  }
}

void LockstepMaster::keep_hello(const msg::StepDone& d) {
  // A hello still in flight from a participant already ticking says nothing about a later
  // process of the same name.
  if (live_.count(d.participant().to_string())) return;
  hellos_[d.participant().to_string()] =
      Hello{to_map(d.readers_matched()), to_map(d.matched()), to_map(d.counts()), d.clock_matched()};
}

std::vector<std::string> LockstepMaster::wait_for_followers() {
  // Start-up handshake: every follower repeats a hello (StepDone at stamp 0) with, per topic it
  // writes, the readers its writer has matched and, per topic it reads, the writers its reader
  // has matched. Discovery is matched from both ends separately, and a sample written before
  // its writer knows a reader is not delivered to it, so ticking starts only when both ends of
  // every writer-reader pair have matched.
  std::string waiting_for;  // the first unmatched pair, for the timeout message
  auto ready = [&] {
    if (static_cast<int>(hellos_.size()) < followers_) {
      waiting_for = "hellos from every follower";
      return false;
    }
    std::map<std::string, Hello> all = hellos_;
    all[node_.name()] = Hello{readers_matched(node_), matched_counts(node_), {}, true};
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
    drain_hellos();
    if (ready()) {
      // Every topic a follower writes is counted from the first tick on, so not even its first
      // sample reaches a reader before the clock says it was published.
      std::vector<std::string> names;
      for (const auto& [name, h] : hellos_) {
        auto& counts = live_[name];
        for (const auto& [topic, n] : h.published) set_count(counts, topic, n);
        names.push_back(name);
      }
      return names;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      std::string names;
      for (const auto& [name, h] : hellos_) names += (names.empty() ? "" : ", ") + name;
      throw LockstepError("lockstep: " + std::to_string(hellos_.size()) + " of " + std::to_string(followers_) +
                          " followers said hello within the discovery timeout (" + names + "); still waiting for " +
                          waiting_for);
    }
    node_.wait_for_arrival([&] { return stop_.load(); }, std::chrono::milliseconds(10));
  }
  return {};
}

std::vector<std::string> LockstepMaster::admit_joiners() {
  // A joiner is ready when its clock reader and every reader of its inputs have matched the
  // live writers; its own first samples reach late-matching readers through the lockstep
  // profiles' durability.
  const auto writers = live_writers(own_counts(node_));
  auto ready = [&](const std::string& name, std::string& why) {
    const auto h = hellos_.find(name);
    if (h == hellos_.end()) {
      why = "no hello yet";
      return false;
    }
    if (!h->second.clock_matched) {
      why = "its " + std::string(topics::kClock) + " reader has not matched the master";
      return false;
    }
    for (const auto& [topic, n] : h->second.matched) {
      const auto w = writers.find(topic);
      if (w == writers.end()) continue;
      // A reader matches its own participant's writer too.
      const std::uint64_t need = w->second.size() + (h->second.writes.count(topic) ? 1 : 0);
      if (n < need) {
        why = "reading '" + topic + "' (" + std::to_string(n) + " of " + std::to_string(need) + " writers matched)";
        return false;
      }
    }
    return true;
  };
  const auto deadline = std::chrono::steady_clock::now() + options_.discovery_timeout;
  while (!stop_.load()) {
    drain_hellos();
    std::string why;
    const auto not_ready =
        std::find_if(announced_.begin(), announced_.end(), [&](const std::string& n) { return !ready(n, why); });
    if (not_ready == announced_.end()) {
      std::vector<std::string> admitted;
      admitted.swap(announced_);
      for (const auto& name : admitted) live_[name] = {};
      return admitted;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      throw LockstepError("lockstep: '" + *not_ready + "' was started but is not ready to join within the discovery timeout: " + why);
    }
    node_.wait_for_arrival([&] { return stop_.load(); }, std::chrono::milliseconds(5));
  }
  return {};
}

LockstepMaster::Writers LockstepMaster::live_writers(const std::map<std::string, std::uint64_t>& own) const {
  Writers writers;
  for (const auto& [name, c] : live_) {
    for (const auto& [topic, n] : c) writers[topic].emplace_back(name, n);
  }
  for (const auto& [topic, n] : own) writers[topic].emplace_back(node_.name(), n);
  return writers;
}

void LockstepMaster::set_count(std::map<std::string, std::uint64_t>& counts, const std::string& topic, std::uint64_t n) {
  auto& was = counts[topic];
  totals_[topic] += n - was;  // unsigned arithmetic: right for a count that fell, too
  was = n;
}

void LockstepMaster::fill_join(msg::Clock& clock, const std::vector<std::string>& joiners,
                               const std::map<std::string, std::uint64_t>& own_before) const {
  std::map<std::string, std::uint64_t> offsets = totals_;
  for (const auto& [topic, n] : own_before) offsets[topic] += n;
  // Joiners have published nothing yet, so they are no writers here.
  const auto writers = live_writers(own_before);
  std::map<std::string, std::uint64_t> first_seq;
  for (const auto& [topic, w] : writers) {
    if (w.size() == 1) first_seq[topic] = w.front().second;
  }
  // A joiner tells history from news by the writer's seq, which needs one writer per topic.
  for (const auto& name : joiners) {
    const auto h = hellos_.find(name);
    if (h == hellos_.end()) continue;
    for (const auto& [topic, n] : h->second.matched) {
      const auto w = writers.find(topic);
      if (w == writers.end() || w->second.size() < 2 || offsets[topic] == 0) continue;
      std::string names;
      for (const auto& [writer, count] : w->second) names += (names.empty() ? "" : ", ") + writer;
      throw LockstepError("lockstep: '" + name + "' joins mid-run reading '" + topic + "', which has " +
                          std::to_string(w->second.size()) + " writers (" + names +
                          "); a joiner can only read topics with one writer");
    }
  }
  fill(clock.join_offsets(), offsets, 32);
  fill(clock.join_first_seq(), first_seq, 32);
}

bool LockstepMaster::wait_for_dds_acks(msg::Clock& clock, bool admitting,
                                       const std::function<void(const msg::StepDone&)>& take,
                                       const std::function<std::size_t()>& missing,
                                       std::chrono::steady_clock::time_point deadline) {
  auto resend_at = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
  while (!stop_.load()) {
    const bool complete = node_.wait_for_arrival(
        [&] {
          done_sub_->drain(take);
          return missing() == 0;
        },
        std::chrono::milliseconds(100), done_sub_.get());
    if (complete) return true;
    if (std::chrono::steady_clock::now() > deadline) return false;
    // A joiner's clock reader may match a moment after its first tick was sent (the clock is
    // volatile); followers ignore a tick they have answered.
    if (admitting && std::chrono::steady_clock::now() > resend_at) {
      clock_pub_->publish(clock);
      resend_at = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
    }
  }
  return true;
}

void LockstepMaster::spin() {
  // The tick is the fastest loop's period (the plant's rate), so every loop runs on time.
  const std::int64_t period_ns = loops_.min_period_ns();
  std::vector<std::string> admitted = wait_for_followers();
  for (std::uint64_t k = 1; !stop_.load(); ++k) {
    const std::int64_t t = static_cast<std::int64_t>(k) * period_ns;
    now_ns_.store(t);
    const auto inputs = tick_inputs(node_, [&](const std::string& topic) -> std::optional<std::uint64_t> {
      const auto it = totals_.find(topic);
      return it == totals_.end() ? std::nullopt : std::optional(it->second);
    });
    if (!release_inputs(node_, inputs, options_.timeout, stop_)) return;
    const bool joiners = k > 1 && !admitted.empty();  // tick 1 admits the start-up set
    const auto own_before = joiners ? own_counts(node_) : std::map<std::string, std::uint64_t>{};
    loops_.run_due(t);

    msg::Clock clock;
    clock.stamp_ns(static_cast<std::uint64_t>(t));
    clock.seq(k - 1);
    fill(clock.counts(), totals_, 32);
    fill_own_counts(clock.counts(), node_, 32);
    for (const auto& name : admitted) clock.admitted().push_back(name.substr(0, 31));
    if (joiners) fill_join(clock, admitted, own_before);
    clock.written_before_ns(static_cast<std::uint64_t>(source_clock_ns()));  // a resend keeps it
    if (options_.board) {
      options_.board->expect_acks(options_.board->acks() + static_cast<std::uint32_t>(live_.size()));
      options_.board->post_clock(clock);
    } else if (!clock_pub_->publish(clock)) {
      throw LockstepError("lockstep: could not publish the tick " + std::to_string(k) + " (writer history full?)");
    }
    for (const auto& name : admitted) hellos_.erase(name);

    std::set<std::string> acked;
    std::vector<std::string> leaving;
    bool stop_requested = false;
    const auto take = [&](const msg::StepDone& d) {
      if (d.stamp_ns() == 0) return keep_hello(d);
      if (d.stamp_ns() != static_cast<std::uint64_t>(t)) return;
      const std::string name = d.participant().to_string();
      const auto live = live_.find(name);
      if (live == live_.end()) return;
      acked.insert(name);
      for (const auto& c : d.counts()) set_count(live->second, c.topic().to_string(), c.published());
      stop_requested = stop_requested || d.request_stop();
      for (const auto& n : d.leaving()) leaving.push_back(n.to_string());
      for (const auto& n : d.joining()) announced_.push_back(n.to_string());
    };
    const auto missing = [&]() -> std::size_t {
      return stop_.load() || acked.size() >= live_.size() ? 0 : live_.size() - acked.size();
    };
    // Longer than a follower waits for its inputs, so a missing sample is reported by the
    // follower that misses it (naming the topic) rather than as a silent follower here.
    const auto deadline = std::chrono::steady_clock::now() + options_.timeout * 3 / 2;
    const bool complete = options_.board ? wait_for_board_acks(take, missing, deadline)
                                         : wait_for_dds_acks(clock, !admitted.empty(), take, missing, deadline);
    if (stop_.load()) return;
    if (!complete) {
      std::string silent;
      for (const auto& [name, c] : live_) {
        if (!acked.count(name)) silent += (silent.empty() ? "" : ", ") + name;
      }
      throw LockstepError("lockstep: tick " + std::to_string(k) + ": " + std::to_string(acked.size()) + " of " +
                          std::to_string(live_.size()) + " followers answered" +
                          (silent.empty() ? std::string() : "; silent: " + silent));
    }
    for (const auto& name : leaving) {
      live_.erase(name);  // its counts stay in the totals
    }
    if (stop_requested || (end_ns_ > 0 && t >= end_ns_)) break;
    admitted = announced_.empty() ? std::vector<std::string>{} : admit_joiners();
  }
}

}  // namespace swiftlet
