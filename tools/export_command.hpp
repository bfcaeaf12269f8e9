#pragma once
// The `swiftlet export` verb: options and exit code; the exports are tools/report/csv_export.hpp's
// and tools/mcap/mcap_export.hpp's.
#include <CLI/CLI.hpp>

namespace swiftlet::tools {

/// `swiftlet export DIR --csv OUTDIR`: one CSV per recorded topic (tools/report/csv_export.hpp);
/// `--mcap FILE`: the recording as one MCAP file (tools/mcap/mcap_export.hpp).
void add_export_command(CLI::App& app);

}  // namespace swiftlet::tools
