#pragma once
#include <CLI/CLI.hpp>

namespace swiftlet::launch {

/// `swiftlet launch SCENARIO [--lockstep|--realtime] [--out DIR] [--controller C] [--seed N] [--set c.k=v]`
void add_launch_command(CLI::App& app);

}  // namespace swiftlet::launch
