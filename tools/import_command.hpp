#pragma once
// The `swiftlet import` verb: options and exit code; the import is tools/mcap/mcap_import.hpp's.
#include <CLI/CLI.hpp>

namespace swiftlet::tools {

/// `swiftlet import FILE.mcap --out DIR`: an MCAP file as a run's recording (tools/mcap/mcap_import.hpp).
void add_import_command(CLI::App& app);

}  // namespace swiftlet::tools
