#pragma once
// A sweep's table and plot, from its run directories. It reads results only and starts nothing.
#include "tools/sweep/sweep_plan.hpp"

#include <string>
#include <vector>

namespace swiftlet::sweep {

/// How the runs of a sweep ended, read from their run directories.
struct SweepTally {
  std::vector<std::string> completed;  // run directories whose outcome is "completed"
  std::vector<std::string> failed;     // with metrics.json but another outcome: "run-3: aborted"
  std::vector<std::string> missing;    // without a readable metrics.json: "run-5: why"
  bool all_completed() const { return failed.empty() && missing.empty(); }
};

/// Reads every run's metrics.json under sweep_dir and writes sweep.md, sweep.csv and sweep.png
/// there (one row per combination and controller: runs, completed, the mean of each metric over
/// the runs that have it), printing the table on stdout. The files depend only on the plan and
/// the run directories, not on the order in which the runs finished.
SweepTally tabulate_sweep(const SweepPlan& plan, const std::string& sweep_dir);

}  // namespace swiftlet::sweep
