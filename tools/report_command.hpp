#pragma once
// The `swiftlet report` verb: options and exit code; the report is tools/report/report.hpp's.
#include <CLI/CLI.hpp>

namespace swiftlet::tools {

/// `swiftlet report DIR`: rebuilds DIR/metrics.json (expectations from DIR/scenario.yaml when
/// present), the plots and DIR/report.html from DIR/recording.sqlite.
void add_report_command(CLI::App& app);

}  // namespace swiftlet::tools
