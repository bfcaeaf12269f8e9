#pragma once
// The `swiftlet tune-pid` verb: options and files; the tuning is tools/pid_tuning.hpp's. No DDS.
#include <CLI/CLI.hpp>

namespace swiftlet::tools {

/// `swiftlet tune-pid --vehicle FILE`: the PID baseline's position gain for a vehicle
/// (tools/pid_tuning.hpp), printed or, with --store, written beside the vehicle file where
/// guidance finds it (<stem>.pid.yaml); --check compares with the stored one.
void add_tune_pid_command(CLI::App& app);

}  // namespace swiftlet::tools
