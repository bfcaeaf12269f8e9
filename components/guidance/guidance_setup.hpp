#pragma once
// The guidance process's start-up work on its parameters, without DDS: the guidance model from
// the vehicle file (and guidance.model's deliberate error), the PID gains of the vehicle, and
// bangbang-comp's transition fit. The node and `swiftlet launch --inproc` (tools/inproc/) both
// build their Supervisor from it, so that they fly the same controller.

#include "components/guidance/guidance_node_params.hpp"
#include "components/guidance/mission.hpp"
#include "components/guidance/supervisor.hpp"

#include <functional>
#include <string>

namespace swiftlet::guidance {

/// What the start-up says, for a logger: warn is false for information.
using SetupLog = std::function<void(bool warn, const std::string& line)>;

/// The parameters with the guidance model built from the vehicle file, the vehicle's PID tuning
/// (unless guidance.pid keys are given) and its transition fit (unless guidance.compensation keys
/// are). Throws params::ParamError for a missing pid_file or a bangbang-comp run without a fit.
GuidanceNodeParams with_vehicle(GuidanceNodeParams p, const SetupLog& log);

/// The supervisor's share of the parameters.
SupervisorParams supervisor_params(const GuidanceNodeParams& p);

/// Throws params::ParamError when a waypoint of the plan asks for bangbang-comp without a fit.
void check_compensation_available(const Flightplan& plan, const GuidanceNodeParams& p);

}  // namespace swiftlet::guidance
