#pragma once
// Child processes of the launcher and the tools (start, poll, terminate). POSIX only: no DDS, and
// no decision about what a child's end means.
#include <sys/types.h>

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace swiftlet {

/// How a child process ended.
struct ExitStatus {
  bool exited = false;     // returned from main / called exit
  int code = 0;            // exit code when exited
  int signal = 0;          // terminating signal otherwise
  std::string describe() const;
};

/// A child process in its own process group, killed with its parent (PR_SET_PDEATHSIG), so a
/// crashed or interrupted supervisor leaves nothing behind.
class ChildProcess {
 public:
  /// Starts argv[0] (a path) with argv, extra environment entries and stdout/stderr appended to
  /// output_file (empty: inherit). Throws std::runtime_error when it cannot start.
  ChildProcess(std::vector<std::string> argv, const std::map<std::string, std::string>& env,
               const std::string& output_file);
  ~ChildProcess();  // terminates and reaps if still running
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  const std::string& program() const { return argv_.front(); }
  /// Non-blocking; the status once it ended.
  std::optional<ExitStatus> poll();
  /// SIGTERM, then SIGKILL after grace; returns how it ended.
  ExitStatus terminate(std::chrono::milliseconds grace = std::chrono::milliseconds(1500));
  void kill_now();  // SIGKILL

 private:
  std::vector<std::string> argv_;
  pid_t pid_ = -1;
  std::optional<ExitStatus> status_;
};

/// What run_command saw: how the command ended and its stdout and stderr, interleaved.
struct CommandResult {
  ExitStatus status;
  std::string output;
  bool ok() const { return status.exited && status.code == 0; }
};

/// Runs argv to its end (argv[0] looked up on PATH, stdin from /dev/null) and returns its
/// status and output. Throws std::runtime_error when it cannot start.
CommandResult run_command(const std::vector<std::string>& argv);

}  // namespace swiftlet
