#pragma once
// The flightplan limits of a guidance as the launcher starts it (its parameter file, the arena
// as its geofence, its overrides, the run's vehicle), and the check of a scenario's flightplan
// against them: used by `swiftlet launch` before anything starts and by `swiftlet mission send`.
// Reads files only; starts nothing, no DDS.
#include "components/guidance/flightplan_check.hpp"
#include "tools/launch/run_plan.hpp"

#include <string>
#include <vector>

namespace swiftlet::launch {

/// The limits guidance would check flightplans against, started with this command line (the
/// argv of a PlannedComponent: --params FILE and --set KEY=VALUE are read, in order). Throws
/// params::ParamError as guidance would refuse its parameters.
guidance::PlanLimits guidance_plan_limits(const std::vector<std::string>& argv);

/// Checks `plan` against every guidance of the run; throws params::ParamError naming the file, the
/// component, the rule and the waypoint for the first refusal.
void check_flightplan_for_run(const RunPlan& run, const guidance::Flightplan& plan, const std::string& plan_file);

}  // namespace swiftlet::launch
