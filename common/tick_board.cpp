#include "common/tick_board.hpp"

#include "common/cdr.hpp"

#include <fcntl.h>
#include <linux/futex.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <thread>

namespace swiftlet {

namespace {

constexpr std::uint64_t kMagic = 0x7377696674000001;  // "swift", layout 1
constexpr std::size_t kClockWords = 2048;             // 16 KiB: a Clock at its bounds is about 7 KiB
constexpr std::size_t kDoneWords = 1024;              // 8 KiB: a StepDone at its bounds is about 5 KiB
constexpr std::size_t kNameWords = 4;                 // a participant's name, at most 31 bytes

static_assert(std::atomic<std::uint64_t>::is_always_lock_free && std::atomic<std::uint32_t>::is_always_lock_free,
              "the board's words are shared between processes: they must be lock-free atomics");

// One message under a sequence lock: version is odd while its one writer copies it in.
template <std::size_t Words>
struct Message {
  std::atomic<std::uint64_t> version;
  std::atomic<std::uint32_t> size;
  std::atomic<std::uint64_t> words[Words];
};

struct Slot {
  std::atomic<std::uint32_t> state;  // kFree, kClaiming, kNamed
  std::atomic<std::uint64_t> name[kNameWords];
  std::atomic<std::uint64_t> acked_stamp;  // ns, the newest tick acknowledged
  Message<kDoneWords> done;
};

enum : std::uint32_t { kFree = 0, kClaiming = 1, kNamed = 2 };

}  // namespace

struct TickBoardLayout {
  std::atomic<std::uint64_t> magic;
  std::atomic<std::uint32_t> clocks;       // futex: ticks posted
  std::atomic<std::uint32_t> acks;         // futex: acknowledgements posted
  std::atomic<std::uint32_t> acks_target;  // the ack that brings acks here wakes the master
  Message<kClockWords> clock;
  Slot slots[TickBoard::kSlots];
};

namespace {

std::uint32_t* futex_word(const std::atomic<std::uint32_t>& a) {
  return reinterpret_cast<std::uint32_t*>(const_cast<std::atomic<std::uint32_t>*>(&a));
}

// Not FUTEX_PRIVATE_FLAG: the waiter and the waker are in different processes.
void futex_wait(const std::atomic<std::uint32_t>& word, std::uint32_t seen, std::chrono::nanoseconds timeout) {
  if (timeout <= std::chrono::nanoseconds::zero()) return;
  timespec ts{static_cast<time_t>(timeout.count() / 1'000'000'000), static_cast<long>(timeout.count() % 1'000'000'000)};
  syscall(SYS_futex, futex_word(word), FUTEX_WAIT, seen, &ts, nullptr, 0);
}

void futex_wake(const std::atomic<std::uint32_t>& word) {
  syscall(SYS_futex, futex_word(word), FUTEX_WAKE, INT_MAX, nullptr, nullptr, 0);
}

template <std::size_t Words>
void write_message(Message<Words>& m, const std::vector<unsigned char>& bytes, const std::string& what) {
  if (bytes.size() > Words * 8) {
    throw TickBoardError("lockstep board: " + what + " is " + std::to_string(bytes.size()) + " bytes; at most " +
                         std::to_string(Words * 8) + " fit");
  }
  // A writer killed mid-copy leaves the version odd; the next writer of the slot starts past it.
  std::uint64_t v = m.version.load(std::memory_order_relaxed);
  v += v & 1;
  m.version.store(v + 1, std::memory_order_relaxed);
  std::atomic_thread_fence(std::memory_order_release);
  m.size.store(static_cast<std::uint32_t>(bytes.size()), std::memory_order_relaxed);
  for (std::size_t i = 0; i * 8 < bytes.size(); ++i) {
    std::uint64_t w = 0;
    std::memcpy(&w, bytes.data() + i * 8, std::min<std::size_t>(8, bytes.size() - i * 8));
    m.words[i].store(w, std::memory_order_relaxed);
  }
  m.version.store(v + 2, std::memory_order_release);
}

// Copies the message into bytes when its version is not `seen` (and sets seen); false when it is
// unchanged, or is being written for longer than a few thousand tries (its writer died mid-copy).
template <std::size_t Words>
bool read_message(const Message<Words>& m, std::uint64_t& seen, std::vector<unsigned char>& bytes) {
  for (int attempt = 0; attempt < 4096; ++attempt) {
    const std::uint64_t v1 = m.version.load(std::memory_order_acquire);
    if (v1 == seen) return false;
    if (v1 & 1) {
      std::this_thread::yield();
      continue;
    }
    const std::size_t n = std::min<std::size_t>(m.size.load(std::memory_order_relaxed), Words * 8);
    bytes.resize(n);
    for (std::size_t i = 0; i * 8 < n; ++i) {
      const std::uint64_t w = m.words[i].load(std::memory_order_relaxed);
      std::memcpy(bytes.data() + i * 8, &w, std::min<std::size_t>(8, n - i * 8));
    }
    std::atomic_thread_fence(std::memory_order_acquire);
    if (m.version.load(std::memory_order_relaxed) == v1) {
      seen = v1;
      return true;
    }
  }
  return false;
}

void store_name(Slot& s, const std::string& name) {
  char buf[kNameWords * 8] = {};
  std::memcpy(buf, name.data(), std::min(name.size(), sizeof buf - 1));
  for (std::size_t i = 0; i < kNameWords; ++i) {
    std::uint64_t w;
    std::memcpy(&w, buf + i * 8, 8);
    s.name[i].store(w, std::memory_order_relaxed);
  }
}

bool has_name(const Slot& s, const std::string& name) {
  if (s.state.load(std::memory_order_acquire) != kNamed) return false;
  char buf[kNameWords * 8];
  for (std::size_t i = 0; i < kNameWords; ++i) {
    const std::uint64_t w = s.name[i].load(std::memory_order_relaxed);
    std::memcpy(buf + i * 8, &w, 8);
  }
  return std::string(buf, strnlen(buf, sizeof buf - 1)) == name.substr(0, sizeof buf - 1);
}

std::string segment_path(const std::string& name) { return "/" + name; }

std::string errno_text() { return std::strerror(errno); }

TickBoardError board_error(const std::string& name, const std::string& what) {
  return TickBoardError("lockstep board /dev/shm/" + name + ": " + what);
}

// Maps the segment open as fd (and closes fd); nullptr when it cannot.
TickBoardLayout* map_board(int fd) {
  void* p = mmap(nullptr, sizeof(TickBoardLayout), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  close(fd);
  return p == MAP_FAILED ? nullptr : static_cast<TickBoardLayout*>(p);
}

}  // namespace

std::string TickBoard::name_for(int domain, int launcher_pid) {
  return "swiftlet_lockstep_d" + std::to_string(domain) + "_p" + std::to_string(launcher_pid);
}

std::shared_ptr<TickBoard> TickBoard::create(const std::string& name) {
  const std::string path = segment_path(name);
  shm_unlink(path.c_str());
  const int fd = shm_open(path.c_str(), O_CREAT | O_EXCL | O_RDWR, 0600);
  if (fd < 0) throw board_error(name, "cannot create it: " + errno_text());
  if (ftruncate(fd, sizeof(TickBoardLayout)) != 0) {
    const std::string why = errno_text();
    close(fd);
    shm_unlink(path.c_str());
    throw board_error(name, "cannot size it to " + std::to_string(sizeof(TickBoardLayout)) + " bytes: " + why);
  }
  TickBoardLayout* layout = map_board(fd);
  if (!layout) {
    const std::string why = errno_text();
    shm_unlink(path.c_str());
    throw board_error(name, "cannot map it: " + why);
  }
  // ftruncate filled it with zeros, which is every word's initial value; the magic comes last.
  layout->magic.store(kMagic, std::memory_order_release);
  return std::shared_ptr<TickBoard>(new TickBoard(name, layout, true));
}

std::shared_ptr<TickBoard> TickBoard::open(const std::string& name) {
  const int fd = shm_open(segment_path(name).c_str(), O_RDWR, 0);
  if (fd < 0) {
    throw board_error(name, "cannot open it: " + errno_text() +
                                " (the launcher makes it for its run; --lockstep-board names it)");
  }
  struct stat st {};
  if (fstat(fd, &st) != 0 || static_cast<std::size_t>(st.st_size) != sizeof(TickBoardLayout)) {
    close(fd);
    throw board_error(name, "is " + std::to_string(st.st_size) + " bytes, not " +
                                std::to_string(sizeof(TickBoardLayout)) + ": not a board of this build");
  }
  TickBoardLayout* layout = map_board(fd);
  if (!layout) throw board_error(name, "cannot map it: " + errno_text());
  if (layout->magic.load(std::memory_order_acquire) != kMagic) {
    munmap(layout, sizeof(TickBoardLayout));
    throw board_error(name, "not a board of this build (its magic differs)");
  }
  return std::shared_ptr<TickBoard>(new TickBoard(name, layout, false));
}

TickBoard::TickBoard(std::string name, TickBoardLayout* layout, bool owner)
    : name_(std::move(name)), board_(layout), owner_(owner), done_seen_(kSlots, 0) {}

TickBoard::~TickBoard() {
  munmap(board_, sizeof(TickBoardLayout));
  if (owner_) shm_unlink(segment_path(name_).c_str());
}

void TickBoard::expect_acks(std::uint32_t total) { board_->acks_target.store(total, std::memory_order_release); }

void TickBoard::post_clock(const msg::Clock& clock) {
  write_message(board_->clock, serialize(clock), "a Clock");
  board_->clocks.fetch_add(1, std::memory_order_release);
  futex_wake(board_->clocks);
}

void TickBoard::take_done(const std::function<void(const msg::StepDone&)>& fn) {
  for (int i = 0; i < kSlots; ++i) {
    Slot& s = board_->slots[i];
    if (s.state.load(std::memory_order_acquire) != kNamed) continue;
    if (!read_message(s.done, done_seen_[static_cast<std::size_t>(i)], scratch_)) continue;
    msg::StepDone d;
    if (deserialize(scratch_, d)) fn(d);
  }
}

std::uint32_t TickBoard::acks() const { return board_->acks.load(std::memory_order_acquire); }

void TickBoard::wait_acks(std::uint32_t seen, std::chrono::nanoseconds timeout) const {
  futex_wait(board_->acks, seen, timeout);
}

int TickBoard::claim(const std::string& participant) {
  for (int i = 0; i < kSlots; ++i) {
    if (has_name(board_->slots[i], participant)) return i;
  }
  for (int i = 0; i < kSlots; ++i) {
    Slot& s = board_->slots[i];
    std::uint32_t expected = kFree;
    if (!s.state.compare_exchange_strong(expected, kClaiming, std::memory_order_acq_rel)) continue;
    store_name(s, participant);
    s.state.store(kNamed, std::memory_order_release);
    return i;
  }
  throw board_error(name_, "all " + std::to_string(kSlots) + " participant slots are taken; '" + participant +
                               "' has none");
}

void TickBoard::post_done(int slot, const msg::StepDone& done) {
  Slot& s = board_->slots[slot];
  write_message(s.done, serialize(done), "the StepDone of '" + done.participant().to_string() + "'");
  if (done.stamp_ns() == 0) return;  // a hello acknowledges nothing
  s.acked_stamp.store(done.stamp_ns(), std::memory_order_release);
  const std::uint32_t n = board_->acks.fetch_add(1, std::memory_order_acq_rel) + 1;
  if (n == board_->acks_target.load(std::memory_order_acquire)) futex_wake(board_->acks);
}

std::uint32_t TickBoard::clocks() const { return board_->clocks.load(std::memory_order_acquire); }

bool TickBoard::take_clock(std::uint64_t& seen_version, msg::Clock& out) const {
  std::vector<unsigned char> bytes;
  return read_message(board_->clock, seen_version, bytes) && deserialize(bytes, out);
}

void TickBoard::wait_clock(std::uint32_t seen, std::chrono::nanoseconds timeout) const {
  futex_wait(board_->clocks, seen, timeout);
}

std::uint64_t TickBoard::acked_stamp(const std::string& participant) const {
  for (const auto& s : board_->slots) {
    if (has_name(s, participant)) return s.acked_stamp.load(std::memory_order_acquire);
  }
  return 0;
}

void TickBoard::wake_all() {
  futex_wake(board_->clocks);
  futex_wake(board_->acks);
}

}  // namespace swiftlet
