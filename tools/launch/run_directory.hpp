#pragma once
// The run directory of a launch: what is written before the components start (the directory,
// the scenario and vehicle files, model.yaml) and after they end (the recording's metadata and
// events, metrics.json and the report, recording.mcap). No DDS and no processes.

#include "components/recorder/recording.hpp"
#include "tools/launch/run_plan.hpp"

#include <string>
#include <vector>

namespace swiftlet::launch {

/// Creates out_dir and out_dir/logs, removes a recording left from an earlier run there, and
/// copies the scenario and vehicle files in beside model.yaml.
void prepare_run_directory(const RunPlan& plan);

/// model.yaml: the run's vehicle, and what each component was told to believe of it (the
/// model-error keys; scales 1 and tilt limits 0, the vehicle's, when not given).
std::string model_record(const RunPlan& plan);

/// How the run went, for the recording's metadata.
struct RunSummary {
  std::string outcome;          // completed, timeout, crashed, aborted, interrupted; "" counts as aborted
  std::string outcome_detail;
  double wall_time_s = 0.0;     // s from the first start to the end
  double stepping_wall_s = 0.0; // s of wall time between the run loop's first and last step
  double stepping_sim_s = 0.0;  // s of flight at its last step
  std::vector<recorder::Recording::Event> events;
};

/// Writes the summary into the recording, then metrics.json, the report and (record.mcap)
/// recording.mcap; returns the launch's exit code (0: completed and every expectation held).
int finish_run_directory(const RunPlan& plan, const RunSummary& summary, bool quiet, bool report);

/// Prints the last lines of a log of the run directory (test runs and CI keep only what the
/// launcher prints, so the cause of an abort is shown).
void print_log_tail(const RunPlan& plan, const std::string& log);

}  // namespace swiftlet::launch
