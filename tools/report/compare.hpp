#pragma once
// Comparison of runs after the thesis's Table III (`swiftlet compare DIR...`).
// No DDS participant: it reads and writes files only.
//
// Rows are grouped by metric, one row per controller (metrics.json "controller"), one column per
// manoeuvre (metrics.json "scenario"); a cell is the mean over the runs with a value and their
// count, "1.38 (n=4)". The leg metrics (time of arrival, overshoot, velocity error) are those of
// the LAST leg of each run (legs[-1]): in a rest-to-rest primitive the legs before it are the
// take-off, so the last leg is the manoeuvre itself. Their definitions are compute_metrics's
// (tools/report/metrics.hpp, docs/metrics.md): compare only averages metrics.json. The lap time is the mean over every lap of
// every run of the manoeuvre (n counts laps); its row group is shown only when a run has laps.

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace swiftlet::report {

/// The metrics a comparison knows, in table order: {key, row-group title}.
const std::vector<std::pair<std::string, std::string>>& compare_metrics();

struct Cell {
  double mean = 0.0;
  std::size_t n = 0;        // values averaged
  std::size_t missing = 0;  // runs of this controller and manoeuvre without a value
};

struct CompareTable {
  std::vector<std::string> controllers;  // bangbang, bangbang-comp, pid first, then others by name
  std::vector<std::string> manoeuvres;   // in order of first appearance
  // metric -> controller -> manoeuvre -> cell; absent when no run of that pair exists.
  std::map<std::string, std::map<std::string, std::map<std::string, Cell>>> cells;
  bool has_laps = false;
  std::optional<Cell> cell(const std::string& metric, const std::string& controller, const std::string& manoeuvre) const;
};

/// A run's metrics.json with where it came from (for messages).
struct RunMetrics {
  std::string dir;
  nlohmann::json metrics;
};

/// Reads DIR/metrics.json; throws std::runtime_error naming the file when missing or malformed.
RunMetrics read_run_metrics(const std::string& dir);

CompareTable compare_runs(const std::vector<RunMetrics>& runs);

/// The table as Markdown: a header row of manoeuvres, a bold row per metric, a row per controller.
std::string compare_markdown(const CompareTable& t);

/// "CTRL_A.METRIC < CTRL_B.METRIC" (also >, <=, >=).
struct OrderExpectation {
  std::string text;
  std::string lhs_controller, lhs_metric, op, rhs_controller, rhs_metric;
};

/// Parses an expectation; throws std::invalid_argument saying the allowed form and metrics.
OrderExpectation parse_order_expectation(const std::string& text);

struct OrderCheck {
  std::string manoeuvre;
  double lhs = 0.0, rhs = 0.0;
  bool held = false;
};
struct OrderResult {
  OrderExpectation expectation;
  std::vector<OrderCheck> checks;  // one per manoeuvre where both sides have a value
  bool held = false;               // every check held and there was at least one
};

/// Evaluates an expectation for every manoeuvre where both controllers have a value.
OrderResult evaluate(const OrderExpectation& e, const CompareTable& t);

/// One line per check: "bangbang.time_of_arrival_s < pid.time_of_arrival_s on forward: 1.29 < 1.71  ok".
std::string describe(const OrderResult& r);

/// A self-contained HTML page with the table and the expectations' results.
std::string compare_html(const CompareTable& t, const std::vector<OrderResult>& results,
                         const std::vector<std::string>& dirs);

}  // namespace swiftlet::report
