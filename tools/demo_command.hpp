#pragma once
// The `swiftlet demo` verb, real time only. The step sequence and its scoring are
// tools/attitude_steps.hpp's; the rectangle demo goes through the launcher.
#include <CLI/CLI.hpp>

namespace swiftlet::tools {

/// `swiftlet demo`: starts the plant and attitude processes, flies the attitude-step sequence
/// over DDS in real time and prints how each step was tracked.
void add_demo_command(CLI::App& app);

}  // namespace swiftlet::tools
