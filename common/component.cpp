#include "common/component.hpp"

#include "common/tick_board.hpp"

#include <sched.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>

namespace swiftlet {

std::string apply_rt_priority(int priority) {
  if (priority <= 0) return {};
  sched_param sp{};
  sp.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0) {
    const int err = errno;
    return std::string("sched_setscheduler(SCHED_FIFO) failed: ") + std::strerror(err) +
           (err == EPERM ? " (needs root or CAP_SYS_NICE, or an rtprio limit: ulimit -r)" : "");
  }
  return {};
}

namespace {

// The CPUs of list ("1", "0,2-3") into set; "" or what is wrong with it.
std::string parse_cpu_list(const std::string& list, cpu_set_t& set) {
  const long n_cpus = sysconf(_SC_NPROCESSORS_ONLN);
  const std::string allowed =
      "allowed: CPU numbers 0 to " + std::to_string(n_cpus - 1) + " and ranges, comma-separated, e.g. 1 or 0,2-3";
  CPU_ZERO(&set);
  auto number = [](const std::string& text) {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 6) return -1L;
    return std::stol(text);
  };
  std::stringstream items(list);
  for (std::string item; std::getline(items, item, ',');) {
    const auto dash = item.find('-');
    const long lo = number(item.substr(0, dash));
    const long hi = dash == std::string::npos ? lo : number(item.substr(dash + 1));
    if (lo < 0 || hi < lo || hi >= n_cpus) return "'" + item + "' is not a CPU of this machine; " + allowed;
    for (long c = lo; c <= hi; ++c) CPU_SET(static_cast<int>(c), &set);
  }
  if (CPU_COUNT(&set) == 0) return "no CPU named; " + allowed;
  return {};
}

}  // namespace

std::string cpu_list_error(const std::string& list) {
  cpu_set_t set;
  return parse_cpu_list(list, set);
}

std::string apply_cpu_affinity(const std::string& list) {
  if (list.empty()) return {};
  cpu_set_t set;
  if (const std::string err = parse_cpu_list(list, set); !err.empty()) return err;
  if (sched_setaffinity(0, sizeof(set), &set) != 0) return std::string("sched_setaffinity failed: ") + std::strerror(errno);
  return {};
}

void add_common_options(CLI::App& app, CommonOptions& o) {
  app.add_option("--name", o.name, "instance name (participant, log file, <name>/health topic)");
  app.add_option("--params", o.params_file, "YAML parameter file")->check(CLI::ExistingFile);
  app.add_option("--set", o.overrides, "override one parameter, key=value (repeatable, after --params)");
  app.add_option("--domain", o.domain, "DDS domain id (default: SWIFTLET_DOMAIN or 0)")->check(CLI::Range(0, 232));
  app.add_option("--participant-id", o.participant_id,
                 "RTPS participant id, unique on the domain (default: SWIFTLET_PARTICIPANT_ID, else probed)")
      ->check(CLI::Range(0, kMaxParticipantId));
  app.add_option("--qos", o.qos_file, "Fast DDS XML QoS profiles (default: SWIFTLET_QOS_FILE or deploy/dds)");
  app.add_option("--log-level", o.log_level, "trace, debug, info, warn, error, critical, off");
  app.add_option("--log-dir", o.log_dir, "directory for <name>.log (default: SWIFTLET_LOG_DIR or /tmp/swiftlet/logs)");
  app.add_option("--health-rate", o.health_rate_hz, "Health publication rate, Hz")->check(CLI::Range(0.1, 50.0));
  app.add_flag("--print-params", o.print_params, "print the effective parameters as YAML and exit");
  auto* follower = app.add_flag("--lockstep", o.lockstep, "step on sim/clock instead of real time");
  app.add_option("--lockstep-master", o.lockstep_master, "be the lockstep clock master for N followers")
      ->check(CLI::Range(0, 64))
      ->excludes(follower);
  app.add_option("--lockstep-end", o.lockstep_end_s, "lockstep master: stop after this sim time, s (0: never)")
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--lockstep-timeout", o.lockstep_timeout_s, "lockstep: wall time to wait for a sample, s")
      ->check(CLI::Range(0.01, 3600.0));
  app.add_option("--lockstep-board", o.lockstep_board,
                 "lockstep: the run's shared-memory tick board in /dev/shm, made by the launcher (default: "
                 "sim/clock and sim/step_done by DDS)");
  app.add_option("--rt-priority", o.rt_priority,
                 "run every thread under SCHED_FIFO at this priority, 1-99 (0: the default scheduler)")
      ->check(CLI::Range(0, 99));
  app.add_option("--cpus", o.cpus, "run every thread on these CPUs only, e.g. 1 or 0,2-3 (default: any)")
      ->check(cpu_list_error);
  app.add_option("--keystore", o.keystore,
                 "DDS-Security keystore (swiftlet keys create); the participant authenticates as --enclave and may "
                 "use only the topics its permissions grant (default: unsecured)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--enclave", o.enclave, "the keystore's enclave this process runs as (default: --name)");
}

void apply_scheduling(const CommonOptions& opts, spdlog::logger& log) {
  if (const std::string err = apply_rt_priority(opts.rt_priority); !err.empty()) {
    log.warn("--rt-priority {}: {}; running under the default scheduler", opts.rt_priority, err);
  } else if (opts.rt_priority > 0) {
    log.info("SCHED_FIFO priority {}", opts.rt_priority);
  }
  if (const std::string err = apply_cpu_affinity(opts.cpus); !err.empty()) {
    log.warn("--cpus '{}': {}; running on every CPU", opts.cpus, err);
  } else if (!opts.cpus.empty()) {
    log.info("on CPUs {}", opts.cpus);
  }
}

std::unique_ptr<Executor> make_executor(const CommonOptions& o, Node& node) {
  LockstepOptions lo;
  lo.timeout = std::chrono::nanoseconds(static_cast<std::int64_t>(o.lockstep_timeout_s * 1e9));
  if (!o.lockstep_board.empty() && (o.lockstep || o.lockstep_master >= 0)) lo.board = TickBoard::open(o.lockstep_board);
  if (o.lockstep_master >= 0) {
    return std::make_unique<LockstepMaster>(node, o.lockstep_master, static_cast<std::int64_t>(o.lockstep_end_s * 1e9), lo);
  }
  if (o.lockstep) return std::make_unique<LockstepFollower>(node, lo);
  return std::make_unique<RealTimeExecutor>();
}

}  // namespace swiftlet
