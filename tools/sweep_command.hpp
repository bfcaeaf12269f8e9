#pragma once
// The `swiftlet sweep` verb: options; the plan, the pool, the job files and the table are
// tools/sweep/'s.
#include <CLI/CLI.hpp>

namespace swiftlet::tools {

/// `swiftlet sweep SCENARIO --param component.key=v1,v2,... [--param ...] [--repeat N]
/// [--controller C]... [--metric PATH]... [--out DIR] [--realtime] [--jobs N] [--domain D]`: runs
/// the scenario for every combination, N launches at once, and writes a table and a plot of the
/// chosen metrics against the swept values. `--emit DIR` writes the launches as jobs for GNU
/// parallel and Slurm instead; `sweep --collect DIR` tabulates the runs they flew.
void add_sweep_command(CLI::App& app);

}  // namespace swiftlet::tools
