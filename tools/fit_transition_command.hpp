#pragma once
// The `swiftlet fit-transition` verb: options and files; the fit is tools/transition_fit.hpp's.
#include <CLI/CLI.hpp>

namespace swiftlet::tools {

/// `swiftlet fit-transition RUN_DIR...`: least-squares fit of the transition-loss models
/// (thesis Part I section VI-B) to RUN_DIR/transitions.csv, written as the YAML of
/// guidance.compensation; `--generate OUT_DIR` first flies seeded in-process legs to make one.
void add_fit_transition_command(CLI::App& app);

}  // namespace swiftlet::tools
