#pragma once
// `swiftlet launch` end to end: the run plan, the run directory, the supervisor and the verdict.
// It joins tools/launch/run_plan.hpp, run_supervisor.hpp and run_directory.hpp; their work stays there.
#include "tools/launch/scenario.hpp"

#include <map>
#include <string>
#include <vector>

namespace swiftlet::launch {

struct LaunchOptions {
  std::string scenario;
  std::string mode;                      // "", lockstep or realtime: overrides the scenario
  std::string out_dir;                   // empty: runs/<scenario>-<controller>-<time>
  std::string controller;                // overrides the scenario
  std::string vehicle;                   // vehicle file; overrides the scenario's vehicle:
  std::optional<std::uint64_t> seed;     // overrides the scenario
  std::vector<std::string> set;          // component.key=value
  int domain = -1;                       // -1: SWIFTLET_DOMAIN, else one derived from the pid
  bool quiet = false;                    // no progress line
  double lockstep_timeout_s = 10.0;      // s of wall time a lockstep tick may take before it is an error
  int rt_priority = 0;                   // SCHED_FIFO priority for every component but the recorder (0: off)
  bool rt_chain = false;                 // rt_priority for plant and mocap, one more per stage downstream
  std::string cpus;                      // CPU list for every component but the recorder (empty: any)
  bool compose = false;                  // components on threads of the launcher, not processes
  std::string lockstep_sync;             // board or dds: how the lockstep tick goes (empty: board for processes, dds composed)
  bool inproc = false;                   // the components' libraries in one thread, no DDS (tools/inproc/)
  bool report = true;                    // false: metrics.json only, no plots or report.html
  std::string secure;                    // DDS-Security keystore (overrides the scenario's secure:); empty: the scenario's
};

/// Runs a scenario end to end and returns the exit code: 0 when it completed and every
/// expectation held; 1 when not; 2 for a bad scenario or option.
int run_launch(const LaunchOptions& options);

}  // namespace swiftlet::launch
