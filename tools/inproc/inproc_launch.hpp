#pragma once
// `swiftlet launch SCENARIO --inproc`: the run plan's components flown in one thread without DDS
// (tools/inproc/inproc_flight.hpp), with the launcher's part (the flightplan, set faults, the end
// of the run, the progress line) on the same ticks, and the same run directory as a launch.

#include "tools/launch/launcher.hpp"
#include "tools/launch/run_plan.hpp"

namespace swiftlet::inproc {

/// Runs the plan in process and returns the launch's exit code (0: completed and every
/// expectation held; 1: not). Throws params::ParamError, before anything is written, for what
/// cannot run in process (check_inproc).
int run_inproc(const launch::RunPlan& plan, const launch::LaunchOptions& options);

}  // namespace swiftlet::inproc
