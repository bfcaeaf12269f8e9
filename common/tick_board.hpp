#pragma once
// The lockstep tick board: the clock protocol's Clock and StepDone messages in one shared-memory
// segment instead of on DDS topics, for the processes of one host (docs/architecture.md,
// Lockstep). The protocol is the same; only the carrier differs. The master posts each Clock
// and wakes every follower with one futex; each follower posts its StepDone in its own slot and
// the last one a tick waits for wakes the master (why it is cheaper: docs/architecture.md).
//
// Every word shared is a lock-free atomic (address-free, so valid across processes); a message
// is copied in and out under a sequence lock, so a reader never acts on a torn copy.

#include "common/messages.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace swiftlet {

/// The board cannot be made, opened or used as asked; the message names the segment.
class TickBoardError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TickBoardLayout;

class TickBoard {
 public:
  static constexpr int kSlots = 80;  // followers (at most 64) and restarted ones under a new name

  /// Creates the segment /dev/shm/<name> afresh (an older one of that name is removed first).
  /// The creator removes it when destroyed.
  static std::shared_ptr<TickBoard> create(const std::string& name);
  /// Opens a segment made by create(); throws naming it when there is none or it is not a board.
  static std::shared_ptr<TickBoard> open(const std::string& name);
  /// The name a launcher gives the board of its run: unique per launcher process and domain.
  static std::string name_for(int domain, int launcher_pid);

  ~TickBoard();
  TickBoard(const TickBoard&) = delete;
  TickBoard& operator=(const TickBoard&) = delete;

  const std::string& name() const { return name_; }

  // Master.
  /// The acknowledgement that brings acks() to total wakes the master's wait_acks.
  void expect_acks(std::uint32_t total);
  /// Posts the tick and wakes the followers.
  void post_clock(const msg::Clock& clock);
  /// Calls fn with every StepDone posted since the last take (the newest per slot).
  void take_done(const std::function<void(const msg::StepDone&)>& fn);
  /// The number of acknowledgements posted so far, for wait_acks.
  std::uint32_t acks() const;
  /// Sleeps until acks() differs from seen, the board is woken, or timeout passes.
  void wait_acks(std::uint32_t seen, std::chrono::nanoseconds timeout) const;

  // Follower.
  /// This participant's slot, by its name (a restarted participant takes its old slot).
  int claim(const std::string& participant);
  /// Posts a hello (stamp 0) or an acknowledgement into slot.
  void post_done(int slot, const msg::StepDone& done);
  /// The count of ticks posted so far, for wait_clock.
  std::uint32_t clocks() const;
  /// The tick posted newest, when it is newer than the one read last through `seen_version`.
  bool take_clock(std::uint64_t& seen_version, msg::Clock& out) const;
  /// Sleeps until clocks() differs from seen, the board is woken, or timeout passes.
  void wait_clock(std::uint32_t seen, std::chrono::nanoseconds timeout) const;
  /// The sim time of the newest tick participant acknowledged (0: none yet, or no such slot).
  std::uint64_t acked_stamp(const std::string& participant) const;

  /// Wakes every waiter on the board (in any process): a stop.
  void wake_all();

 private:
  TickBoard(std::string name, TickBoardLayout* layout, bool owner);

  std::string name_;
  TickBoardLayout* board_;
  bool owner_;
  std::vector<std::uint64_t> done_seen_;  // master: per slot, the version taken last
  std::vector<unsigned char> scratch_;
};

}  // namespace swiftlet
