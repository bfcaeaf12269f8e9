#include "tools/sweep/sweep_pool.hpp"

#include "common/dds_node.hpp"
#include "common/domain_ports.hpp"
#include "common/params.hpp"
#include "common/process.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

namespace swiftlet::sweep {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string clock_text(double s) {
  const long t = static_cast<long>(s + 0.5);
  char b[32];
  std::snprintf(b, sizeof b, "%ld:%02ld", t / 60, t % 60);
  return b;
}

// One line for the whole sweep; on a terminal it is redrawn in place, elsewhere (a log) each
// finished run adds one.
class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total), tty_(isatty(STDERR_FILENO) != 0) {}
  void finished(const std::string& run, const std::string& how, bool failed) {
    ++done_;
    failed_ += failed ? 1 : 0;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double left = elapsed / double(done_) * double(total_ - done_);
    std::string line = "sweep: " + std::to_string(done_) + "/" + std::to_string(total_) + " runs done, " +
                       std::to_string(failed_) + " failed, " + clock_text(elapsed) + " elapsed, about " +
                       clock_text(left) + " left";
    if (tty_) {
      if (failed) std::cerr << "\r\033[K" << "sweep: " << run << ": " << how << "\n";
      std::cerr << "\r\033[K" << line << (done_ == total_ ? "\n" : "") << std::flush;
    } else {
      std::cerr << line << " (" << run << ": " << how << ")\n";
    }
  }

 private:
  std::size_t total_, done_ = 0, failed_ = 0;
  bool tty_;
  Clock::time_point start_ = Clock::now();
};

struct Slot {
  std::unique_ptr<ChildProcess> child;
  std::size_t run = 0;
};

}  // namespace

int choose_base_domain(int requested, int jobs) {
  int base = requested;
  if (base < 0) {
    const auto eph = ephemeral_ports();
    const int clear = eph ? highest_clear_domain(*eph) : 232;
    const int span = std::max(1, clear - jobs + 1);
    base = domain_from_env(1 + static_cast<int>(getpid() % span));
  }
  if (base + jobs - 1 > 232) {
    throw params::ParamError("--domain " + std::to_string(base) + " with --jobs " + std::to_string(jobs) +
                             " needs domains up to " + std::to_string(base + jobs - 1) +
                             "; allowed: a base domain in [0, " + std::to_string(233 - jobs) + "]");
  }
  return base;
}

int run_pool(const SweepPlan& plan, const std::string& sweep_dir, const PoolOptions& o) {
  fs::create_directories(sweep_dir + "/logs");
  std::vector<Slot> slots(static_cast<std::size_t>(o.jobs));
  Progress progress(plan.runs.size());
  std::size_t next = 0;
  bool bad_option = false;
  for (;;) {
    bool busy = false;
    for (std::size_t k = 0; k < slots.size(); ++k) {
      Slot& s = slots[k];
      if (s.child) {
        const auto status = s.child->poll();
        if (!status) {
          busy = true;
          continue;
        }
        const std::string& dir = plan.runs[s.run].dir;
        bad_option = bad_option || (status->exited && status->code == params::kParamErrorExitCode);
        const bool ok = status->exited && status->code == 0;
        progress.finished(dir, ok ? "ok" : status->describe() + ", see logs/" + dir + ".log", !ok);
        s.child.reset();
      }
      if (next < plan.runs.size() && !bad_option) {
        const SweepRun& run = plan.runs[next];
        auto argv = run.argv;
        argv.insert(argv.end(), {"--domain", std::to_string(o.base_domain + static_cast<int>(k))});
        const std::string log = sweep_dir + "/logs/" + run.dir + ".log";
        fs::remove(log);
        s.child = std::make_unique<ChildProcess>(argv, std::map<std::string, std::string>{}, log);
        s.run = next++;
        busy = true;
      }
    }
    if (!busy) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (bad_option) {
    std::cerr << "sweep: a launch reported a bad scenario or option; see its log under "
              << sweep_dir << "/logs\n";
    return params::kParamErrorExitCode;
  }
  return 0;
}

}  // namespace swiftlet::sweep
