#include "tools/report/compare.hpp"

#include "tools/report/html.hpp"
#include "tools/report/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace swiftlet::report {

using nlohmann::json;

namespace {

const std::vector<std::string> kKnownControllers = {"bangbang", "bangbang-comp", "pid"};

std::string fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

std::string cell_text(const std::optional<Cell>& c) {
  if (!c) return "";
  std::string s = (c->n ? fixed(c->mean, 2) : std::string("-")) + " (n=" + std::to_string(c->n);
  if (c->missing) s += ", " + std::to_string(c->missing) + " without";
  return s + ")";
}

std::string string_or(const json& m, const char* key, const char* fallback) {
  const auto it = m.find(key);
  return it != m.end() && it->is_string() && !it->get<std::string>().empty() ? it->get<std::string>() : fallback;
}

// The flown time over the time-optimal one (docs/optimal.md) at one model level: every lap's in
// a circuit, else the last leg's.
std::vector<double> optimal_ratios(const json& metrics, const std::string& level) {
  std::vector<double> out;
  auto ratio = [&](const json& item) {
    if (!item.is_object() || !item.contains("optimal")) return;
    const json& o = item["optimal"];
    if (o.contains(level) && o[level].contains("ratio") && o[level]["ratio"].is_number()) out.push_back(o[level]["ratio"].get<double>());
  };
  const json laps = metric_at(metrics, "laps");
  if (laps.is_array() && !laps.empty()) {
    for (const auto& l : laps) ratio(l);
  } else {
    ratio(metric_at(metrics, "legs[-1]"));
  }
  return out;
}

// Values of one metric in one run: the last leg's for leg metrics, every lap's for the lap time.
std::vector<double> run_values(const json& metrics, const std::string& metric) {
  std::vector<double> out;
  if (metric == "optimal_ratio_point_mass") return optimal_ratios(metrics, "point-mass");
  if (metric == "optimal_ratio_rigid_body") return optimal_ratios(metrics, "rigid-body");
  if (metric == "lap_time_s") {
    const json laps = metric_at(metrics, "laps");
    if (laps.is_array()) {
      for (const auto& l : laps) {
        if (l.contains("lap_time_s") && l["lap_time_s"].is_number()) out.push_back(l["lap_time_s"].get<double>());
      }
    }
    return out;
  }
  const json v = metric_at(metrics, "legs[-1]." + metric);
  if (v.is_number()) out.push_back(v.get<double>());
  return out;
}

bool compare_op(double a, const std::string& op, double b) {
  if (op == "<") return a < b;
  if (op == ">") return a > b;
  if (op == "<=") return a <= b;
  return a >= b;
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& compare_metrics() {
  static const std::vector<std::pair<std::string, std::string>> m = {
      {"time_of_arrival_s", "Mean Time of Arrival [s]"},
      {"overshoot_m", "Mean Overshoot [m]"},
      {"velocity_error_mps", "Mean Velocity Error [m/s]"},
      {"lap_time_s", "Mean Lap Time [s]"},
      {"optimal_ratio_point_mass", "Mean Time over Optimum, point mass (a) [-]"},
      {"optimal_ratio_rigid_body", "Mean Time over Optimum, rigid body (b) [-]"},
  };
  return m;
}

std::optional<Cell> CompareTable::cell(const std::string& metric, const std::string& controller,
                                       const std::string& manoeuvre) const {
  const auto a = cells.find(metric);
  if (a == cells.end()) return std::nullopt;
  const auto b = a->second.find(controller);
  if (b == a->second.end()) return std::nullopt;
  const auto c = b->second.find(manoeuvre);
  if (c == b->second.end()) return std::nullopt;
  return c->second;
}

RunMetrics read_run_metrics(const std::string& dir) {
  const std::string path = dir + "/metrics.json";
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open (is " + dir + " a run directory?)");
  RunMetrics r{dir, json()};
  try {
    f >> r.metrics;
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
  if (!r.metrics.is_object()) throw std::runtime_error(path + ": not a JSON object");
  return r;
}

CompareTable compare_runs(const std::vector<RunMetrics>& runs) {
  CompareTable t;
  std::set<std::string> controllers;
  // Sums per metric, controller, manoeuvre.
  std::map<std::string, std::map<std::string, std::map<std::string, double>>> sums;
  for (const auto& run : runs) {
    const std::string ctrl = string_or(run.metrics, "controller", "unknown");
    const std::string man = string_or(run.metrics, "scenario", "unknown");
    controllers.insert(ctrl);
    if (std::find(t.manoeuvres.begin(), t.manoeuvres.end(), man) == t.manoeuvres.end()) t.manoeuvres.push_back(man);
    for (const auto& [metric, title] : compare_metrics()) {
      const auto values = run_values(run.metrics, metric);
      if (metric == "lap_time_s" && !values.empty()) t.has_laps = true;
      Cell& c = t.cells[metric][ctrl][man];
      if (values.empty()) ++c.missing;
      for (double v : values) {
        sums[metric][ctrl][man] += v;
        ++c.n;
      }
    }
  }
  for (auto& [metric, by_ctrl] : t.cells) {
    for (auto& [ctrl, by_man] : by_ctrl) {
      for (auto& [man, c] : by_man) {
        c.mean = c.n ? sums[metric][ctrl][man] / double(c.n) : std::nan("");
        // A run without laps is no missing lap time: a rest-to-rest primitive has none.
        if (metric == "lap_time_s") c.missing = 0;
      }
    }
  }
  for (const auto& k : kKnownControllers) {
    if (controllers.count(k)) t.controllers.push_back(k);
  }
  for (const auto& k : controllers) {
    if (std::find(kKnownControllers.begin(), kKnownControllers.end(), k) == kKnownControllers.end()) {
      t.controllers.push_back(k);
    }
  }
  return t;
}

std::string compare_markdown(const CompareTable& t) {
  std::ostringstream out;
  out << "| |";
  for (const auto& m : t.manoeuvres) out << " " << m << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < t.manoeuvres.size(); ++i) out << "---|";
  out << "\n";
  for (const auto& [metric, title] : compare_metrics()) {
    if (metric == "lap_time_s" && !t.has_laps) continue;
    out << "| **" << title << "** |";
    for (std::size_t i = 0; i < t.manoeuvres.size(); ++i) out << " |";
    out << "\n";
    for (const auto& ctrl : t.controllers) {
      out << "| " << ctrl << " |";
      for (const auto& man : t.manoeuvres) {
        auto c = t.cell(metric, ctrl, man);
        if (metric == "lap_time_s" && c && c->n == 0) c.reset();  // no laps in this manoeuvre
        out << " " << cell_text(c) << " |";
      }
      out << "\n";
    }
  }
  return out.str();
}

OrderExpectation parse_order_expectation(const std::string& text) {
  static const std::regex re(R"(^\s*([A-Za-z0-9_-]+)\.([A-Za-z0-9_]+)\s*(<=|>=|<|>)\s*([A-Za-z0-9_-]+)\.([A-Za-z0-9_]+)\s*$)");
  std::string allowed;
  for (const auto& [k, title] : compare_metrics()) allowed += (allowed.empty() ? "" : ", ") + k;
  const std::string form = "allowed form: \"CONTROLLER.METRIC OP CONTROLLER.METRIC\" with OP one of <, >, <=, >= and "
                           "METRIC one of " + allowed + " (e.g. \"bangbang.time_of_arrival_s < pid.time_of_arrival_s\")";
  std::smatch m;
  if (!std::regex_match(text, m, re)) throw std::invalid_argument("--expect '" + text + "' is malformed; " + form);
  OrderExpectation e{text, m[1], m[2], m[3], m[4], m[5]};
  for (const std::string* metric : {&e.lhs_metric, &e.rhs_metric}) {
    const bool known = std::any_of(compare_metrics().begin(), compare_metrics().end(),
                                   [&](const auto& p) { return p.first == *metric; });
    if (!known) throw std::invalid_argument("--expect '" + text + "': unknown metric '" + *metric + "'; " + form);
  }
  return e;
}

OrderResult evaluate(const OrderExpectation& e, const CompareTable& t) {
  OrderResult r{e, {}, false};
  for (const auto& man : t.manoeuvres) {
    const auto a = t.cell(e.lhs_metric, e.lhs_controller, man);
    const auto b = t.cell(e.rhs_metric, e.rhs_controller, man);
    if (!a || !b || a->n == 0 || b->n == 0) continue;
    r.checks.push_back({man, a->mean, b->mean, compare_op(a->mean, e.op, b->mean)});
  }
  r.held = !r.checks.empty() && std::all_of(r.checks.begin(), r.checks.end(), [](const OrderCheck& c) { return c.held; });
  return r;
}

std::string describe(const OrderResult& r) {
  const auto& e = r.expectation;
  const std::string what = e.lhs_controller + "." + e.lhs_metric + " " + e.op + " " + e.rhs_controller + "." + e.rhs_metric;
  if (r.checks.empty()) {
    return "expect " + what + ": FAILED, no manoeuvre has values for both " + e.lhs_controller + " and " +
           e.rhs_controller + "\n";
  }
  std::string out;
  for (const auto& c : r.checks) {
    out += "expect " + what + " on " + c.manoeuvre + ": " + fixed(c.lhs, 3) + " " + e.op + " " + fixed(c.rhs, 3) +
           (c.held ? "  ok" : "  FAILED") + "\n";
  }
  return out;
}

std::string compare_html(const CompareTable& t, const std::vector<OrderResult>& results,
                         const std::vector<std::string>& dirs) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>swiftlet compare</title>\n<style>"
    << kReportCss << "</style>\n</head>\n<body>\n<h1>Comparison of " << dirs.size() << " runs</h1>\n";
  h << "<p>Leg metrics are those of each run's last leg (legs[-1], the manoeuvre of a rest-to-rest primitive), "
       "as metrics.json defines them (docs/metrics.md): the time of arrival at a rest waypoint is the first instant "
       "within the arrival tolerance of the target or past its plane; overshoot and velocity error are taken from "
       "that instant. The lap time is the mean over all laps. A cell is the mean and the number of values; "
       "\"without\" counts runs whose last leg has no value (never reached).</p>\n";
  h << "<table>\n<tr><th class=\"l\"></th>";
  for (const auto& m : t.manoeuvres) h << "<th>" << html_escape(m) << "</th>";
  h << "</tr>\n";
  for (const auto& [metric, title] : compare_metrics()) {
    if (metric == "lap_time_s" && !t.has_laps) continue;
    h << "<tr class=\"group\"><th colspan=\"" << t.manoeuvres.size() + 1 << "\">" << html_escape(title) << "</th></tr>\n";
    for (const auto& ctrl : t.controllers) {
      h << "<tr><td class=\"l\">" << html_escape(ctrl) << "</td>";
      for (const auto& man : t.manoeuvres) {
        auto c = t.cell(metric, ctrl, man);
        if (metric == "lap_time_s" && c && c->n == 0) c.reset();
        h << "<td>" << html_escape(cell_text(c)) << "</td>";
      }
      h << "</tr>\n";
    }
  }
  h << "</table>\n";
  if (!results.empty()) {
    h << "<h2>Expectations</h2>\n<table>\n<tr><th class=\"l\">expectation</th><th class=\"l\">manoeuvre</th>"
         "<th>left</th><th>right</th><th class=\"l\">result</th></tr>\n";
    for (const auto& r : results) {
      if (r.checks.empty()) {
        h << "<tr><td class=\"l\">" << html_escape(r.expectation.text)
          << "</td><td class=\"l\" colspan=\"3\">no manoeuvre has values for both</td><td class=\"l bad\">FAILED</td></tr>\n";
      }
      for (const auto& c : r.checks) {
        h << "<tr><td class=\"l\">" << html_escape(r.expectation.text) << "</td><td class=\"l\">" << html_escape(c.manoeuvre)
          << "</td><td>" << fixed(c.lhs, 3) << "</td><td>" << fixed(c.rhs, 3) << "</td><td class=\"l "
          << (c.held ? "ok\">ok" : "bad\">FAILED") << "</td></tr>\n";
      }
    }
    h << "</table>\n";
  }
  h << "<h2>Runs</h2>\n<ul>\n";
  for (const auto& d : dirs) h << "<li>" << html_escape(d) << "</li>\n";
  h << "</ul>\n</body>\n</html>\n";
  return h.str();
}

}  // namespace swiftlet::report
