#pragma once
// Lockstep clock (docs/architecture.md, Lockstep). The plant is the master: per tick it runs its
// own loops, publishes Clock(t) with the per-topic count of every sample published so far by
// all participants, and waits for StepDone(t) from each follower. A follower, on Clock(t),
// waits until its readers have received those counts, releases exactly those samples to the
// component, runs the loops due at t, publishes, and answers StepDone with its own counts.
// Components see the same samples in the same order every run: the run is deterministic.
// Component code never sees it: the executor (common/executor.hpp) and the launcher do.
// Clock and StepDone go by DDS (sim/clock, sim/step_done) or, between the processes of one host,
// by a shared-memory tick board (common/tick_board.hpp): the same messages, fewer wake-ups.

#include "common/dds_node.hpp"
#include "common/executor.hpp"

#include <atomic>
#include <chrono>
#include <deque>
#include <exception>
#include <optional>
#include <map>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace swiftlet {

/// A lockstep protocol failure: a sample or an acknowledgement did not arrive in time.
class LockstepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TickBoard;

struct LockstepOptions {
  std::chrono::nanoseconds timeout{std::chrono::seconds(10)};           // wall time to wait for a sample or ack
  std::chrono::nanoseconds discovery_timeout{std::chrono::seconds(30)};  // master: for the followers to appear
  bool observe_acks = false;  // follower: watch every participant's StepDone (needed by end_after_tick)
  std::shared_ptr<TickBoard> board;  // Clock and StepDone by this board instead of DDS (none: DDS)
};

/// Shared by master and follower: loops scheduled in sim time.
class LockstepLoops {
 public:
  void add(const std::string& name, double rate_hz, LoopFn fn);
  /// Runs every loop due at t (each at most once per tick).
  void run_due(std::int64_t t_ns);
  std::vector<LoopReport> take_reports(std::int64_t t_ns);
  std::int64_t min_period_ns() const;

 private:
  struct Loop {
    LoopFn fn;
    std::int64_t period_ns;
    std::int64_t next_ns;
    LoopStats stats;
  };
  std::vector<Loop> loops_;
};

/// One reader's share of a tick: the samples it releases (none: every one as it arrives).
struct TickInput {
  GatedReader* reader;
  std::optional<std::uint64_t> count;
  std::int64_t written_before_ns = 0;  // Clock.written_before_ns: the counted samples are those written before it
};
/// The inputs of a tick for every reader of node but the clock's own, with the count
/// count_of(topic) gives its topic. A vector rather than a map by topic: every follower builds
/// one per tick, and composed in one process the maps took about a tenth of the tick.
std::vector<TickInput> tick_inputs(const Node& node,
                                   const std::function<std::optional<std::uint64_t>(const std::string&)>& count_of,
                                   std::int64_t written_before_ns = 0);

/// Waits until every reader in inputs has received its count, then releases those samples.
/// Throws LockstepError naming the topic when a count is not reached within timeout; returns
/// false (releasing nothing) when stop is set meanwhile.
bool release_inputs(Node& node, const std::vector<TickInput>& inputs, std::chrono::nanoseconds timeout,
                    const std::atomic<bool>& stop);

/// What master and follower share: loops in sim time, the stop flag and the current tick.
class LockstepExecutor : public Executor {
 public:
  void add_periodic(const std::string& name, double rate_hz, LoopFn fn) override { loops_.add(name, rate_hz, std::move(fn)); }
  void stop() override;
  bool stopped() const override { return stop_.load(); }
  std::int64_t now_ns() const override { return now_ns_.load(); }
  std::vector<LoopReport> take_loop_reports() override { return loops_.take_reports(now_ns_.load()); }

 protected:
  LockstepExecutor(Node& node, LockstepOptions options) : node_(node), options_(options) {}

  Node& node_;
  LockstepOptions options_;
  LockstepLoops loops_;
  std::atomic<bool> stop_{false};
  std::atomic<std::int64_t> now_ns_{0};
};

/// A participant may join mid-run (started by the launcher, which announces it with
/// announce_join): it says hello until the master admits it at a tick boundary, then drops the
/// samples published before it joined, so that its counts start with the run's at that tick.
class LockstepFollower final : public LockstepExecutor {
 public:
  LockstepFollower(Node& node, LockstepOptions options = {});
  ~LockstepFollower() override;
  void spin() override;
  /// Asks the master to stop after the current tick (sent with this tick's StepDone).
  void request_stop() { stop_requested_ = true; }
  /// From a loop body: once `participant` has acknowledged this tick, calls end() (which stops
  /// the process and waits for it), and tells the master it has left. Needs observe_acks.
  void end_after_tick(const std::string& participant, std::function<void()> end);
  /// From a loop body: `participant` was started at this tick; the master stops the clock until
  /// it has said hello and admits it at the next tick, so it joins at the same sim time every run.
  void announce_join(const std::string& participant) { joining_.push_back(participant); }
  std::uint64_t ticks() const { return ticks_; }

 private:
  void say_hello();
  /// Sends a hello or an acknowledgement by the board or DDS; false when DDS could not.
  bool send_done(msg::StepDone& done);
  /// Moves the ticks that came (by the board: the newest) to pending_ticks_.
  void take_ticks();
  /// Takes the ticks that arrived and steps through them in order. On the DDS listener thread
  /// that delivered a tick (on_listener), it steps only while a tick's inputs have all arrived
  /// already and leaves the rest to spin(): no thread switch per tick where the inputs came
  /// first, as they always do when every participant shares one process.
  void pump(bool on_listener);
  std::vector<TickInput> inputs_of(const msg::Clock& tick) const;
  void join(const msg::Clock& tick);
  /// Releases the tick's inputs and runs the loops due; false when stopped meanwhile.
  bool run(const msg::Clock& tick, const std::vector<TickInput>& inputs);
  /// Ends the participants due to leave and acknowledges the tick.
  void finish(const msg::Clock& tick);
  /// Whether participant has acknowledged the tick at stamp_ns (by the board, or as observed by DDS).
  bool acked_by(const std::string& participant, std::uint64_t stamp_ns);
  void wait_for_ack(const std::string& participant, std::uint64_t stamp_ns);

  std::unique_ptr<Subscriber<msg::Clock>> clock_sub_;
  std::unique_ptr<Publisher<msg::StepDone>> done_pub_;
  std::unique_ptr<Subscriber<msg::StepDone>> done_sub_;  // observe_acks by DDS only
  int board_slot_ = -1;                  // by the board: this participant's slot
  std::uint64_t board_clock_version_ = 0;  // by the board: the version of the tick taken last
  std::mutex acks_mutex_;
  std::map<std::string, std::uint64_t> acked_;  // participant -> newest tick stamp it acknowledged
  std::map<std::string, std::uint64_t> join_offsets_;  // topic -> samples published before this node joined (non-zero only)
  std::vector<std::pair<std::string, std::function<void()>>> ending_;
  std::vector<std::string> joining_;
  std::mutex step_mutex_;            // one pump() at a time: spin() or the clock's listener
  std::deque<msg::Clock> pending_ticks_;    // guarded by step_mutex_: taken, not yet stepped
  std::atomic<std::uint64_t> taken_{0};       // ticks taken from clock_sub_
  std::atomic<bool> left_to_spin_{false};     // the listener left a tick for spin()
  std::optional<msg::Clock> unfinished_;      // guarded by step_mutex_: run, not yet finished
  std::exception_ptr failure_;                // guarded by step_mutex_: thrown on the listener
  bool admitted_ = false;
  bool stop_requested_ = false;
  std::uint64_t last_stamp_ = 0;
  std::uint64_t ticks_ = 0;
};

/// The set of followers can change at tick boundaries: a follower's StepDone names who left
/// after that tick (their counts stay in the totals) and who was started (admitted next tick).
class LockstepMaster final : public LockstepExecutor {
 public:
  /// followers: how many lockstep participants besides the master answer every tick. The tick
  /// is the period of the master's fastest loop. end_ns: stop after this sim time (0: never).
  LockstepMaster(Node& node, int followers, std::int64_t end_ns = 0, LockstepOptions options = {});
  ~LockstepMaster() override;
  void spin() override;

 private:
  struct Hello {
    std::map<std::string, std::uint64_t> writes;     // topic -> readers matched
    std::map<std::string, std::uint64_t> matched;    // topic -> writers matched
    std::map<std::string, std::uint64_t> published;  // topic -> samples published (0 before the first tick)
    bool clock_matched = false;
  };
  /// The start-up handshake; returns the names of the followers.
  std::vector<std::string> wait_for_followers();
  /// Stops the clock until every announced joiner is ready; returns their names.
  std::vector<std::string> admit_joiners();
  void keep_hello(const msg::StepDone& d);
  void drain_hellos();
  /// Calls fn with every StepDone that came, by the board or DDS.
  void take_done(const std::function<void(const msg::StepDone&)>& fn);
  /// Waits by the board for the acknowledgements of the tick just sent: take() keeps each, and
  /// missing() says how many are still to come (0: all in, or stopped). False when deadline
  /// passed first.
  bool wait_for_board_acks(const std::function<void(const msg::StepDone&)>& take,
                           const std::function<std::size_t()>& missing, std::chrono::steady_clock::time_point deadline);
  /// The same by DDS; resends the tick every 100 ms while admitting (a joiner may match late).
  bool wait_for_dds_acks(msg::Clock& clock, bool admitting, const std::function<void(const msg::StepDone&)>& take,
                         const std::function<std::size_t()>& missing, std::chrono::steady_clock::time_point deadline);
  /// Per topic, the live writers (followers with their counts at their last ack, and the master
  /// with `own`).
  using Writers = std::map<std::string, std::vector<std::pair<std::string, std::uint64_t>>>;
  Writers live_writers(const std::map<std::string, std::uint64_t>& own) const;
  /// A follower's count for topic is now n (in `counts`, its entry in live_), and so are the totals.
  void set_count(std::map<std::string, std::uint64_t>& counts, const std::string& topic, std::uint64_t n);
  /// What a participant joining before this tick's own samples needs (Clock join fields).
  void fill_join(msg::Clock& clock, const std::vector<std::string>& joiners,
                 const std::map<std::string, std::uint64_t>& own_before) const;

  int followers_;
  std::int64_t end_ns_;
  std::unique_ptr<Publisher<msg::Clock>> clock_pub_;
  std::unique_ptr<Subscriber<msg::StepDone>> done_sub_;
  std::map<std::string, Hello> hellos_;                            // newest hello per participant
  std::map<std::string, std::map<std::string, std::uint64_t>> live_;  // follower -> its published counts
  std::map<std::string, std::uint64_t> totals_;  // topic -> samples published so far by followers, present and departed
  std::vector<std::string> announced_;                             // started, not yet admitted
};

}  // namespace swiftlet
