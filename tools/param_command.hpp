#pragma once
#include <CLI/CLI.hpp>

namespace swiftlet::tools {

/// `swiftlet param get COMPONENT[.KEY]` and `swiftlet param set COMPONENT.KEY VALUE` on a running
/// launch: the component validates a set exactly as at start-up and refuses a bad value with the
/// same message, changing nothing. Exit codes: 0 done, 2 refused or bad argument, 1 no answer.
void add_param_command(CLI::App& app);

}  // namespace swiftlet::tools
