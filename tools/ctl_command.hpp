#pragma once
// The `swiftlet ctl` verb: a request to a running launcher, which applies it; this side starts
// and stops no process itself.
#include <CLI/CLI.hpp>

namespace swiftlet::tools {

/// `swiftlet ctl swap A B | kill A | stop A | start A | restart A` on a running real-time launch:
/// the launcher applies the command as it applies the scenario fault of the same name and
/// records it. Exit codes: 0 done, 2 refused (the message says why), 1 no launcher answered.
void add_ctl_command(CLI::App& app);

}  // namespace swiftlet::tools
