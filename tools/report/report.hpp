#pragma once
// After a run: metrics.json with the scenario's expectations, the plots and report.html, from the
// recording. No DDS: it reads files only.
#include "tools/launch/scenario.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace swiftlet::report {

struct RunData;

/// Outcome of checking a scenario's expectations against metrics.
struct ExpectationResult {
  std::string metric;
  std::string wanted;
  std::string got;
  bool held = false;
};
std::vector<ExpectationResult> check_expectations(const launch::Scenario& s, const nlohmann::json& metrics);

/// metrics.json for a loaded run: compute_metrics plus undecodable_samples and, when a scenario
/// is given, its expectations' results ("expectations"; a completed run whose expectation failed
/// becomes "failed-expectation"). Without a scenario "expectations" is an empty array.
nlohmann::json metrics_for_run(const RunData& run, std::uint64_t undecodable, const launch::Scenario* s);

/// After a launch: metrics.json (with the expectations' results), and unless `report` is false
/// plots and report.html, in run_dir; prints a summary; returns the launcher's exit code (0:
/// completed and every expectation held).
int finish_run(const std::string& run_dir, const launch::Scenario& s, bool quiet, bool report = true);

struct ReportOptions {
  std::string gnuplot = "gnuplot";  // executable, looked up in PATH when it has no '/'
  double gnuplot_timeout_s = 60.0;  // s of wall time per plot before gnuplot is killed
};

struct ReportResult {
  std::vector<std::string> plots;    // plot files written, relative to run_dir
  std::string plots_missing;         // why plots are missing; empty when every plot was drawn
};

/// Draws the plots (gnuplot, run_dir/plots/*.png from scripts and data in run_dir/plots/data/)
/// and writes run_dir/report.html from run_dir/recording.sqlite and the given metrics. Without
/// gnuplot report.html is still written and says that the plots are missing. Throws
/// std::runtime_error naming the file when the recording cannot be read or the page written.
ReportResult build_report(const std::string& run_dir, const nlohmann::json& metrics, const ReportOptions& options);

/// Runs `gnuplot script` in dir with its output appended to log; returns "" or why it failed.
std::string run_gnuplot(const ReportOptions& options, const std::string& dir, const std::string& script,
                        const std::string& log);
void build_report(const std::string& run_dir, const nlohmann::json& metrics);

}  // namespace swiftlet::report
