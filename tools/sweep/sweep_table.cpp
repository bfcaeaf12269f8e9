#include "tools/sweep/sweep_table.hpp"

#include "tools/report/compare.hpp"
#include "tools/report/metrics.hpp"
#include "tools/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

namespace swiftlet::sweep {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct RowTotals {
  std::string controller;
  std::vector<double> sums;
  std::vector<int> counts;
  int runs = 0, completed = 0;
  double mean(std::size_t i) const { return counts[i] ? sums[i] / counts[i] : std::nan(""); }
};

// The value of a metric path; mean_lap_time_s is the mean over the run's laps.
double metric_value(const json& m, const std::string& path) {
  if (path == "mean_lap_time_s") {
    const json& laps = m["laps"];
    if (!laps.is_array() || laps.empty()) return std::nan("");
    double sum = 0.0;
    for (const auto& l : laps) sum += l["lap_time_s"].get<double>();
    return sum / double(laps.size());
  }
  const json v = report::metric_at(m, path);
  return v.is_number() ? v.get<double>() : std::nan("");
}

std::string fmt(double x) {
  if (!std::isfinite(x)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", x);
  return b;
}

std::vector<RowTotals> read_runs(const SweepPlan& plan, const std::string& dir, SweepTally& tally) {
  std::vector<RowTotals> totals(plan.rows.size());
  for (std::size_t r = 0; r < plan.rows.size(); ++r) {
    totals[r].controller = plan.rows[r].controller;
    totals[r].sums.assign(plan.metrics.size(), 0.0);
    totals[r].counts.assign(plan.metrics.size(), 0);
  }
  std::vector<bool> named(plan.rows.size(), false);
  for (const auto& run : plan.runs) {
    RowTotals& t = totals[run.row];
    ++t.runs;
    json m;
    try {
      m = report::read_run_metrics(dir + "/" + run.dir).metrics;
    } catch (const std::exception& e) {
      tally.missing.push_back(run.dir + ": " + e.what());
      continue;
    }
    // The first run of a row names its controller (the scenario's, when the sweep gave none).
    if (!named[run.row]) t.controller = m.value("controller", t.controller);
    named[run.row] = true;
    const std::string outcome = m.value("outcome", "");
    if (outcome == "completed") {
      ++t.completed;
      tally.completed.push_back(run.dir);
    } else {
      tally.failed.push_back(run.dir + ": " + (outcome.empty() ? "no outcome" : outcome));
    }
    for (std::size_t i = 0; i < plan.metrics.size(); ++i) {
      const double v = metric_value(m, plan.metrics[i]);
      if (std::isfinite(v)) {
        t.sums[i] += v;
        ++t.counts[i];
      }
    }
  }
  return totals;
}

void write_tables(const SweepPlan& plan, const std::vector<RowTotals>& totals, const std::string& out) {
  std::ostringstream md, csv;
  md << "|";
  for (const auto& a : plan.axes) {
    md << " " << a.key << " |";
    csv << a.key << ",";
  }
  md << " controller | runs | completed |";
  csv << "controller,runs,completed";
  for (const auto& m : plan.metrics) {
    md << " " << m << " |";
    csv << "," << m;
  }
  md << "\n|";
  for (std::size_t i = 0; i < plan.axes.size() + 3 + plan.metrics.size(); ++i) md << "---|";
  md << "\n";
  csv << "\n";
  for (std::size_t r = 0; r < totals.size(); ++r) {
    const RowTotals& t = totals[r];
    md << "|";
    for (const auto& v : plan.rows[r].values) md << " " << v << " |";
    md << " " << t.controller << " | " << t.runs << " | " << t.completed << " |";
    for (const auto& v : plan.rows[r].values) csv << v << ",";
    csv << t.controller << "," << t.runs << "," << t.completed;
    for (std::size_t i = 0; i < plan.metrics.size(); ++i) {
      const double mean = t.mean(i);
      md << " " << fmt(mean) << " |";
      csv << "," << (std::isfinite(mean) ? std::to_string(mean) : "");
    }
    md << "\n";
    csv << "\n";
  }
  std::ofstream(out + "/sweep.md") << md.str();
  std::ofstream(out + "/sweep.csv") << csv.str();
  std::cout << md.str();
}

// One plot: each metric against the first swept value (numeric), a line per controller.
void write_plot(const SweepPlan& plan, const std::vector<RowTotals>& totals, const std::string& out) {
  const std::size_t n = plan.metrics.size();
  fs::create_directories(out + "/data");
  std::set<std::string> names;
  for (const auto& t : totals) names.insert(t.controller);
  std::ostringstream gp;
  gp << "set terminal pngcairo size " << 480 * n << ",400\nset output 'sweep.png'\n"
     << "set multiplot layout 1," << n << "\nset grid\nset key top left\n";
  for (std::size_t i = 0; i < n; ++i) {
    gp << "set title '" << plan.metrics[i] << "' noenhanced\nset xlabel '" << plan.axes[0].key << "' noenhanced\n";
    // gnuplot refuses to autoscale a plot without a point, which would lose every panel.
    const bool any = std::any_of(totals.begin(), totals.end(), [i](const auto& t) { return t.counts[i] > 0; });
    if (!any) {
      gp << "set label 1 'no run has this metric' at graph 0.5,0.5 center\nplot [0:1] [0:1] NaN notitle\nunset label 1\n";
      continue;
    }
    gp << "plot ";
    bool first = true;
    for (const auto& name : names) {
      const std::string file = "data/" + (name.empty() ? std::string("default") : name) + "_" + std::to_string(i) + ".dat";
      std::ofstream f(out + "/" + file);
      for (std::size_t r = 0; r < totals.size(); ++r) {
        if (totals[r].controller != name || !totals[r].counts[i]) continue;
        f << plan.rows[r].values[0] << " " << totals[r].mean(i) << "\n";
      }
      gp << (first ? "" : ", ") << "'" << file << "' using 1:2 with linespoints title '" << name << "' noenhanced";
      first = false;
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  std::ofstream(out + "/data/sweep.gp") << gp.str();
  const std::string err = report::run_gnuplot(report::ReportOptions{}, out, "data/sweep.gp", out + "/data/gnuplot.log");
  if (!err.empty()) std::cerr << "sweep: no plot: " << err << "\n";
}

}  // namespace

SweepTally tabulate_sweep(const SweepPlan& plan, const std::string& sweep_dir) {
  SweepTally tally;
  const auto totals = read_runs(plan, sweep_dir, tally);
  write_tables(plan, totals, sweep_dir);
  write_plot(plan, totals, sweep_dir);
  std::cerr << "sweep: table " << report::display_path(sweep_dir + "/sweep.md") << ", plot "
            << report::display_path(sweep_dir + "/sweep.png") << "\n";
  return tally;
}

}  // namespace swiftlet::sweep
