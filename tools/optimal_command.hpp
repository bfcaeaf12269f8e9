#pragma once
// The `swiftlet optimal` verb: options, JSON out; the solve is tools/optimal/'s. No DDS.
#include <CLI/CLI.hpp>

namespace swiftlet::tools {

/// `swiftlet optimal`: the time-optimal reference of a leg, a plan or a lap (docs/optimal.md),
/// as JSON; --suggest-speeds writes a flightplan with the lap's optimal waypoint speeds.
void add_optimal_command(CLI::App& app);

}  // namespace swiftlet::tools
