#include "tools/report/report.hpp"

#include "common/paths.hpp"
#include "components/guidance/flightplan_file.hpp"
#include "components/guidance/guidance_node_params.hpp"
#include "components/recorder/recording.hpp"
#include "tools/optimal/gap.hpp"
#include "tools/report/metrics.hpp"
#include "tools/report/run_data.hpp"
#include "vehicle/vehicle_file.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

namespace swiftlet::report {

using nlohmann::json;

namespace {
// An expectation's value as the summary prints it: numbers to 4 significant digits.
std::string shown(const json& v) {
  if (v.is_null()) return "- (no value)";
  if (v.is_number_float()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v.get<double>());
    return buf;
  }
  return v.is_string() ? v.get<std::string>() : v.dump();
}
}  // namespace

std::vector<ExpectationResult> check_expectations(const launch::Scenario& s, const json& metrics) {
  std::vector<ExpectationResult> out;
  for (const auto& e : s.expect) {
    ExpectationResult r;
    r.metric = e.metric;
    const json v = metric_at(metrics, e.metric);
    r.got = v.is_null() ? "null" : v.is_string() ? v.get<std::string>() : v.dump();
    if (e.equals) {
      r.wanted = "= " + *e.equals;
      r.held = r.got == *e.equals;
    } else {
      r.wanted = (e.min ? ">= " + json(*e.min).dump() : std::string()) + (e.min && e.max ? " and " : "") +
                 (e.max ? "<= " + json(*e.max).dump() : std::string());
      r.held = v.is_number() && (!e.min || v.get<double>() >= *e.min) && (!e.max || v.get<double>() <= *e.max);
    }
    out.push_back(r);
  }
  return out;
}

// The time-optimal references of the run's legs and laps (docs/optimal.md), from the flightplan,
// the vehicle and the guidance's tilt limit as the scenario gives them. A run whose inputs
// cannot be read gets the reason instead; the metrics never fail for it.
void add_optimal_gap(json& metrics, const launch::Scenario& s) {
  if (const char* gap = std::getenv("SWIFTLET_OPTIMAL_GAP"); gap && std::string(gap) == "off") {
    metrics["optimal"] = {{"error", "skipped: SWIFTLET_OPTIMAL_GAP=off"}};
    return;
  }
  try {
    // The scenario's paths resolve as the launcher resolves them.
    optimal::GapInputs in;
    in.plan = guidance::load_flightplan(resolve_deploy_path(s.flightplan));
    in.vehicle = vehicle::load_vehicle_file(resolve_deploy_path(s.vehicle));
    for (const launch::ComponentSpec& c : s.components) {
      if (c.name != "guidance") continue;
      guidance::GuidanceNodeParams gp;
      params::load(gp, c.params.empty() ? "" : resolve_deploy_path(c.params), c.set);
      in.max_tilt_deg = gp.guidance.vehicle.max_tilt_deg;
    }
    in.cache_dir = optimal::default_cache_dir();
    optimal::add_gap(metrics, in);
  } catch (const std::exception& e) {
    metrics["optimal"] = {{"error", e.what()}};
  }
}

json metrics_for_run(const RunData& run, std::uint64_t undecodable, const launch::Scenario* s) {
  json metrics = compute_metrics(run);
  metrics["undecodable_samples"] = undecodable;
  if (s) add_optimal_gap(metrics, *s);
  json expectations = json::array();
  bool all_held = true;
  if (s) {
    for (const auto& r : check_expectations(*s, metrics)) {
      expectations.push_back({{"metric", r.metric}, {"wanted", r.wanted}, {"got", r.got}, {"held", r.held}});
      all_held = all_held && r.held;
    }
  }
  metrics["expectations"] = expectations;
  if (metrics["outcome"] == "completed" && !all_held) metrics["outcome"] = "failed-expectation";
  return metrics;
}

int finish_run(const std::string& run_dir, const launch::Scenario& s, bool quiet, bool report) {
  recorder::Recording rec(run_dir + "/recording.sqlite", recorder::Recording::Mode::ReadOnly);
  std::uint64_t undecodable = 0;
  const RunData run = load_run(rec, &undecodable);
  const json metrics = metrics_for_run(run, undecodable, &s);
  const auto results = check_expectations(s, metrics);
  std::ofstream(run_dir + "/metrics.json") << metrics.dump(2) << "\n";
  // The metrics decide the exit code; a report that cannot be drawn must not change it.
  if (report) {
    try {
      const ReportResult r = build_report(run_dir, metrics, ReportOptions{});
      if (!r.plots_missing.empty()) std::cerr << "launch: report without plots: " << r.plots_missing << "\n";
    } catch (const std::exception& e) {
      std::cerr << "launch: no report: " << e.what() << "\n";
    }
  }

  const std::string outcome = metrics["outcome"];
  if (!quiet || outcome != "completed") {
    std::cerr << "launch: " << format_summary(metrics);
    for (const auto& r : results) {
      std::cerr << "  expect " << r.metric << " " << r.wanted << ": got " << shown(metric_at(metrics, r.metric))
                << (r.held ? "  ok" : "  FAILED") << "\n";
    }
    std::cerr << "launch: run directory " << display_path(run_dir) << "\n";
  }
  return outcome == "completed" ? 0 : 1;
}

}  // namespace swiftlet::report
