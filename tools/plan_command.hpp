#pragma once
// The `swiftlet plan` verb: one solve of the guidance library, no DDS and no flight.
#include <CLI/CLI.hpp>

namespace swiftlet::tools {

/// `swiftlet plan`: one bang-bang solve (critical and lateral axis) for a given state and target,
/// printed as one JSON object on one line.
void add_plan_command(CLI::App& app);

}  // namespace swiftlet::tools
