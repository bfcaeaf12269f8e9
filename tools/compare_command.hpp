#pragma once
// The `swiftlet compare` verb: options and exit code; the comparison is tools/report/compare.hpp's.
#include <CLI/CLI.hpp>

namespace swiftlet::tools {

/// `swiftlet compare DIR... [--html FILE] [--expect "A.METRIC < B.METRIC"]...`: the thesis's
/// Table III over runs (tools/report/compare.hpp); exit code 1 when an expectation fails.
void add_compare_command(CLI::App& app);

}  // namespace swiftlet::tools
