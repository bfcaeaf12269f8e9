#pragma once
#include <CLI/CLI.hpp>

namespace swiftlet::tools {

/// `swiftlet sweep SCENARIO --param component.key=v1,v2,... [--param ...] [--repeat N]
/// [--controller C]... [--metric PATH]... [--out DIR] [--realtime]`: runs the scenario for every
/// combination and writes a table and a plot of the chosen metrics against the swept values.
void add_sweep_command(CLI::App& app);

}  // namespace swiftlet::tools
