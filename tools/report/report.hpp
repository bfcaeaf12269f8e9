#pragma once
#include "tools/launch/scenario.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace swiftlet::report {

/// Outcome of checking a scenario's expectations against metrics.
struct ExpectationResult {
  std::string metric;
  std::string wanted;
  std::string got;
  bool held = false;
};
std::vector<ExpectationResult> check_expectations(const launch::Scenario& s, const nlohmann::json& metrics);

/// After a launch: metrics.json (with the expectations' results), plots and report.html in
/// run_dir; prints a summary; returns the launcher's exit code (0: completed and every
/// expectation held).
int finish_run(const std::string& run_dir, const launch::Scenario& s, bool quiet);

/// Rebuilds metrics.json, plots and report.html from run_dir/recording.sqlite (`swiftlet report`).
/// Returns the number of files written; throws on an unreadable recording.
void build_report(const std::string& run_dir, const nlohmann::json& metrics);

}  // namespace swiftlet::report
