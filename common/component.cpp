#include "common/component.hpp"

#include <sched.h>

#include <cerrno>
#include <cstring>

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

void add_common_options(CLI::App& app, CommonOptions& o) {
  app.add_option("--name", o.name, "instance name (participant, log file, <name>/health topic)");
  app.add_option("--params", o.params_file, "YAML parameter file")->check(CLI::ExistingFile);
  app.add_option("--set", o.overrides, "override one parameter, key=value (repeatable, after --params)");
  app.add_option("--domain", o.domain, "DDS domain id (default: SWIFTLET_DOMAIN or 0)")->check(CLI::Range(0, 232));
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
  app.add_option("--rt-priority", o.rt_priority,
                 "run every thread under SCHED_FIFO at this priority, 1-99 (0: the default scheduler)")
      ->check(CLI::Range(0, 99));
}

std::unique_ptr<Executor> make_executor(const CommonOptions& o, Node& node) {
  LockstepOptions lo;
  lo.timeout = std::chrono::nanoseconds(static_cast<std::int64_t>(o.lockstep_timeout_s * 1e9));
  if (o.lockstep_master >= 0) {
    return std::make_unique<LockstepMaster>(node, o.lockstep_master, static_cast<std::int64_t>(o.lockstep_end_s * 1e9), lo);
  }
  if (o.lockstep) return std::make_unique<LockstepFollower>(node, lo);
  return std::make_unique<RealTimeExecutor>();
}

}  // namespace swiftlet
