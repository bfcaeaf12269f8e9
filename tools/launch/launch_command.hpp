#pragma once
// The `swiftlet launch` verb: options only; the launch is tools/launch/launcher.hpp's.
#include <CLI/CLI.hpp>

namespace swiftlet::launch {

/// `swiftlet launch SCENARIO [--lockstep|--realtime] [--out DIR] [--controller C] [--seed N] [--set c.k=v]`
void add_launch_command(CLI::App& app);

}  // namespace swiftlet::launch
