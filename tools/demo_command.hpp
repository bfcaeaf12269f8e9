#pragma once
#include <CLI/CLI.hpp>

namespace swiftlet::tools {

/// `swiftlet demo`: starts the plant and attitude processes, flies the attitude-step sequence
/// over DDS in real time and prints how each step was tracked.
void add_demo_command(CLI::App& app);

}  // namespace swiftlet::tools
