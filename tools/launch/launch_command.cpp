#include "tools/launch/launch_command.hpp"

#include "common/component.hpp"
#include "tools/launch/launcher.hpp"

namespace swiftlet::launch {

void add_launch_command(CLI::App& app) {
  auto o = std::make_shared<LaunchOptions>();
  auto* cmd = app.add_subcommand("launch", "run a scenario: start its processes, fly, record, report");
  cmd->add_option("scenario", o->scenario, "scenario file (deploy/scenarios/NAME.yaml)")->required();
  auto* lockstep = cmd->add_flag_callback("--lockstep", [o] { o->mode = "lockstep"; }, "deterministic lockstep clock");
  cmd->add_flag_callback("--realtime", [o] { o->mode = "realtime"; }, "real time")->excludes(lockstep);
  cmd->add_flag("--compose", o->compose,
                "run every component on a thread of the launcher instead of as a process (samples go by "
                "intra-process delivery); kill faults need processes");
  cmd->add_flag("--inproc", o->inproc,
                "fly the components' libraries in one thread without DDS (simulated time, no hop delays; "
                "faults that need processes are refused)");
  cmd->add_option("--out", o->out_dir, "run directory (default: runs/<scenario>-<controller>-<time>)");
  cmd->add_option("--controller", o->controller, "guidance controller")
      ->check(CLI::IsMember({"bangbang", "bangbang-comp", "pid"}));
  cmd->add_option("--vehicle", o->vehicle,
                  "vehicle file (deploy/vehicles/NAME.yaml or any path) every component models; overrides the "
                  "scenario's vehicle:");
  cmd->add_option_function<std::uint64_t>("--seed", [o](std::uint64_t s) { o->seed = s; }, "random seed");
  cmd->add_option("--set", o->set, "component.key=value parameter override (repeatable)");
  cmd->add_option("--domain", o->domain, "DDS domain id")->check(CLI::Range(0, 232));
  cmd->add_flag("--quiet", o->quiet, "no progress line");
  cmd->add_flag_callback("--no-report", [o] { o->report = false; },
                         "write metrics.json only: no plots or report.html (`swiftlet report DIR` draws them later)");
  cmd->add_option("--rt-priority", o->rt_priority,
                  "SCHED_FIFO priority (1-99) for every component but the recorder; 0: the default scheduler")
      ->check(CLI::Range(0, 99));
  cmd->add_flag("--rt-chain", o->rt_chain,
                "with --rt-priority N: plant and mocap at N, estimator N+1, guidance N+2, attitude N+3, so that "
                "each stage preempts the ones upstream of it");
  cmd->add_option("--cpus", o->cpus, "CPU list (1, 0,2-3) for every component but the recorder; default: any")
      ->check(cpu_list_error);
  cmd->add_option("--lockstep-sync", o->lockstep_sync,
                  "how the lockstep clock reaches the participants: board (a shared-memory tick board in /dev/shm) "
                  "or dds (the sim/clock and sim/step_done topics); default: board as processes, dds composed")
      ->check(CLI::IsMember({"board", "dds"}));
  cmd->add_option("--lockstep-timeout", o->lockstep_timeout_s, "s of wall time a lockstep tick may take")
      ->check(CLI::Range(0.1, 3600.0));
  cmd->add_option("--secure", o->secure,
                  "run every process with its own DDS-Security identity from this keystore (swiftlet keys create "
                  "DIR --scenario ...; docs/security.md); overrides the scenario's secure:")
      ->check(CLI::ExistingDirectory);
  cmd->callback([o] { throw CLI::RuntimeError(run_launch(*o)); });
}

}  // namespace swiftlet::launch
