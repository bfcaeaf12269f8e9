#pragma once
// The main() of every swiftlet component: the common command line, parameters (exit code 2 on
// a bad one), logging, signals, the DDS node, the executor and Health. A component supplies its
// params struct and a factory that wires topics to its algorithm, as its entry point
// (components/entries.hpp), which runs as a process of its own or on a thread of a host:
// Only an entry point uses it: an algorithm library never includes it.
//
//   int attitude_main(int argc, char** argv, Hosted* hosted) {
//     return component_main<AttitudeNode, AttitudeNodeParams>(argc, argv, hosted, "attitude",
//                                                             "swiftlet INDI attitude loop");
//   }

#include "common/component_context.hpp"
#include "common/dds_node.hpp"
#include "common/executor.hpp"
#include "common/health.hpp"
#include "common/lockstep.hpp"
#include "common/logging.hpp"
#include "common/param_service.hpp"
#include "common/params.hpp"
#include "common/signals.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace swiftlet {

/// Stops an executor once it runs, and one that starts after the request at once.
class StopLatch {
 public:
  void request() {
    std::lock_guard lock(mutex_);
    requested_ = true;
    if (running_) running_->stop();
  }
  /// The executor that request() stops from now on (nullptr: none).
  void attach(Executor* e) {
    std::lock_guard lock(mutex_);
    running_ = e;
    if (requested_ && e) e->stop();
  }

 private:
  std::mutex mutex_;
  Executor* running_ = nullptr;
  bool requested_ = false;
};

/// A component run on a thread of a host process (`swiftlet launch --compose`) rather than as
/// a process of its own: no signal handling (the host has it), logs to its file only, and
/// stopped through stop() where a process would get SIGTERM.
struct Hosted {
  StopLatch stop;
};

/// Options every process accepts.
struct CommonOptions {
  std::string name;                    // instance name: participant, log file, health topic
  std::string params_file;             // --params FILE
  std::vector<std::string> overrides;  // --set key=value, applied after the file, in order
  int domain = -1;                     // --domain; -1: SWIFTLET_DOMAIN or 0
  std::string qos_file;                // --qos; empty: default_qos_file()
  std::string log_level = "info";
  std::string log_dir;                 // empty: default_log_dir()
  double health_rate_hz = 2.0;         // Hz
  bool print_params = false;           // print the effective parameters as YAML and exit
  bool lockstep = false;               // --lockstep: step on sim/clock (follower)
  int participant_id = -1;             // --participant-id; -1: SWIFTLET_PARTICIPANT_ID, else probed
  int lockstep_master = -1;            // --lockstep-master N: be the clock master for N followers
  double lockstep_end_s = 0.0;         // master: stop after this sim time, s (0: never)
  double lockstep_timeout_s = 10.0;    // wall time to wait for a sample or an acknowledgement, s
  std::string lockstep_board;          // --lockstep-board: the run's tick board in /dev/shm (empty: by DDS)
  int rt_priority = 0;                 // --rt-priority: SCHED_FIFO priority of every thread (0: off)
  std::string cpus;                    // --cpus: CPUs every thread may run on, "1" or "0,2-3" (empty: any)
  std::string keystore;                // --keystore: DDS-Security keystore (empty: unsecured)
  std::string enclave;                 // --enclave: its enclave; empty: the instance name
};

/// Puts the calling thread, and so every thread it starts afterwards, under SCHED_FIFO at
/// priority (1..99); 0 leaves the default policy. Returns "" or why it failed (the process then
/// runs on under the default policy).
std::string apply_rt_priority(int priority);

/// "" when list names CPUs of this machine ("1", "0,2-3"), else what is wrong and what is allowed.
std::string cpu_list_error(const std::string& list);

/// Restricts the calling thread, and so every thread it starts afterwards, to the CPUs of list;
/// empty leaves them free. Returns "" or why not (the process then runs on every CPU).
std::string apply_cpu_affinity(const std::string& list);

/// The executor the options ask for: real time, lockstep follower or lockstep master.
std::unique_ptr<Executor> make_executor(const CommonOptions& o, Node& node);

void add_common_options(CLI::App& app, CommonOptions& o);

/// --rt-priority and --cpus for the calling thread (and every thread it starts afterwards); what
/// fails is logged as a warning, and the process runs on under the defaults.
void apply_scheduling(const CommonOptions& opts, spdlog::logger& log);

/// The parameters from --params and --set: an exit code when the process is to stop here (2 on a
/// bad value, said on stderr; 0 after --print-params), else none.
template <class Params>
std::optional<int> load_params(Params& p, const CommonOptions& opts, const char* default_name) {
  try {
    params::load(p, opts.params_file, opts.overrides);
  } catch (const params::ParamError& e) {
    std::cerr << default_name << ": parameter error: " << e.what() << "\n";
    return params::kParamErrorExitCode;
  }
  if (opts.print_params) {
    std::cout << params::dump(p) << "\n";
    return 0;
  }
  return std::nullopt;
}

/// Runs a component until SIGINT/SIGTERM (hosted: Hosted::stop) or until it stops its executor.
/// Exit codes: 0 clean stop, 1 runtime failure (DDS), 2 bad command line or parameters.
template <class Params, class Make>
int run_component(int argc, char** argv, const char* default_name, const char* description, Make make,
                  Hosted* hosted = nullptr) {
  CommonOptions opts;
  opts.name = default_name;
  CLI::App app{description, default_name};
  add_common_options(app, opts);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : params::kParamErrorExitCode;
  }

  Params p;
  if (const auto rc = load_params(p, opts, default_name)) return *rc;

  std::shared_ptr<spdlog::logger> log;
  try {
    log = make_logger(opts.name, opts.log_level, opts.log_dir.empty() ? default_log_dir() : opts.log_dir,
                      /*to_stderr=*/hosted == nullptr);
  } catch (const std::exception& e) {
    std::cerr << default_name << ": " << e.what() << "\n";
    return params::kParamErrorExitCode;
  }
  // Before any other thread exists, so that DDS and the executor inherit it.
  apply_scheduling(opts, *log);

  // Signals are blocked before DDS starts its threads; the executor they stop comes later.
  StopLatch own_latch;
  StopLatch& latch = hosted ? hosted->stop : own_latch;
  std::optional<ShutdownSignals> signals;
  if (!hosted) {
    signals.emplace([&](int sig) {
      log->info("signal {}: stopping", sig);
      latch.request();
    });
  }
  try {
    const int domain = opts.domain >= 0 ? opts.domain : domain_from_env(0);
    const Credentials credentials{opts.keystore, opts.enclave.empty() ? opts.name : opts.enclave};
    Node node(NodeOptions{opts.name, domain, opts.qos_file, opts.participant_id, /*data_sharing=*/hosted == nullptr,
                          credentials});
    std::unique_ptr<Executor> executor = make_executor(opts, node);
    latch.attach(executor.get());
    struct Detach {
      StopLatch& latch;
      ~Detach() { latch.attach(nullptr); }
    } detach{latch};
    node.set_gated(opts.lockstep || opts.lockstep_master >= 0);
    {
      HealthReporter health(node, *executor, log, opts.health_rate_hz);
      ComponentContext ctx{node, *executor, health, log};
      log->info("starting on domain {} ({}) with parameters {}", domain,
                opts.lockstep ? "lockstep" : opts.lockstep_master >= 0 ? "lockstep master" : "real time",
                opts.params_file.empty() ? "(defaults)" : opts.params_file);
      auto component = make(ctx, p);
      ParamService<Params, typename decltype(component)::element_type> param_service(ctx, p, *component);
      executor->spin();
      log->info("stopping");
    }
  } catch (const params::ParamError& e) {
    log->error("parameter error: {}", e.what());
    return params::kParamErrorExitCode;
  } catch (const KeystoreError& e) {
    log->critical("{}", e.what());
    return kNotPermittedExitCode;
  } catch (const NotPermitted& e) {
    log->critical("{}", e.what());
    return kNotPermittedExitCode;
  } catch (const std::exception& e) {
    log->critical("{}", e.what());
    return 1;
  }
  log->info("stopped");
  log->flush();
  return 0;
}

/// A component's entry point: run_component with a Node made as Node(ctx, params), kept alive
/// until the component stops.
template <class Node, class Params>
int component_main(int argc, char** argv, Hosted* hosted, const char* name, const char* description) {
  return run_component<Params>(
      argc, argv, name, description,
      [](ComponentContext& ctx, const Params& p) { return std::make_unique<Node>(ctx, p); }, hosted);
}

}  // namespace swiftlet
