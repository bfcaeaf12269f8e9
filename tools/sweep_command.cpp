#include "tools/sweep_command.hpp"

#include "common/params.hpp"
#include "common/paths.hpp"
#include "tools/launch/launcher.hpp"
#include "tools/report/compare.hpp"
#include "tools/report/metrics.hpp"
#include "tools/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

namespace swiftlet::tools {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct SweepOptions {
  std::string scenario;
  std::vector<std::string> params;       // component.key=v1,v2,...
  std::vector<std::string> controllers;  // empty: the scenario's
  std::vector<std::string> metrics = {"legs[-1].time_of_arrival_s", "legs[-1].overshoot_m", "mean_lap_time_s"};
  int repeat = 1;
  std::string out;
  bool realtime = false;
  bool compose = false;
  std::string vehicle;                   // empty: the scenario's
  int domain = -1;
};

struct Axis {
  std::string key;                  // component.key
  std::vector<std::string> values;
};

Axis parse_axis(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || text.find('.') > eq || eq + 1 >= text.size()) {
    throw params::ParamError("--param '" + text + "' is not of the form component.key=v1,v2,...");
  }
  Axis a{text.substr(0, eq), {}};
  std::stringstream ss(text.substr(eq + 1));
  for (std::string v; std::getline(ss, v, ',');) {
    if (v.empty()) throw params::ParamError("--param '" + text + "': an empty value");
    a.values.push_back(v);
  }
  return a;
}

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

int run_sweep(const SweepOptions& o) {
  std::vector<Axis> axes;
  try {
    for (const auto& p : o.params) axes.push_back(parse_axis(p));
  } catch (const params::ParamError& e) {
    std::cerr << "sweep: " << e.what() << "\n";
    return params::kParamErrorExitCode;
  }
  if (axes.empty()) {
    std::cerr << "sweep: give at least one --param component.key=v1,v2,...\n";
    return params::kParamErrorExitCode;
  }
  const std::vector<std::string> controllers = o.controllers.empty() ? std::vector<std::string>{""} : o.controllers;
  std::string out = o.out;
  if (out.empty()) {
    char stamp[32];
    const std::time_t t = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
    out = deploy_dir() + "/../runs/sweep-" + fs::path(o.scenario).stem().string() + "-" + stamp;
  }
  fs::create_directories(out);

  // Every combination of the axes (the first axis varies slowest), per controller and repeat.
  std::vector<std::vector<std::size_t>> combos{{}};
  for (const auto& a : axes) {
    std::vector<std::vector<std::size_t>> next;
    for (const auto& c : combos) {
      for (std::size_t i = 0; i < a.values.size(); ++i) {
        auto d = c;
        d.push_back(i);
        next.push_back(d);
      }
    }
    combos = next;
  }
  struct Row {
    std::vector<std::string> values;
    std::string controller;
    std::vector<double> sums;
    std::vector<int> counts;
    int runs = 0, completed = 0;
  };
  std::vector<Row> rows;
  int run_index = 0;
  for (const auto& combo : combos) {
    for (const auto& controller : controllers) {
      Row row;
      for (std::size_t k = 0; k < axes.size(); ++k) row.values.push_back(axes[k].values[combo[k]]);
      row.sums.assign(o.metrics.size(), 0.0);
      row.counts.assign(o.metrics.size(), 0);
      for (int r = 0; r < o.repeat; ++r) {
        launch::LaunchOptions lo;
        lo.scenario = o.scenario;
        lo.mode = o.realtime ? "realtime" : "lockstep";
        lo.controller = controller;
        lo.seed = static_cast<std::uint64_t>(1 + r);
        lo.quiet = true;
        lo.domain = o.domain;
        lo.compose = o.compose;
        lo.vehicle = o.vehicle;
        lo.out_dir = out + "/run-" + std::to_string(run_index++);
        for (std::size_t k = 0; k < axes.size(); ++k) lo.set.push_back(axes[k].key + "=" + row.values[k]);
        std::cerr << "sweep: " << report::display_path(lo.out_dir) << ":";
        for (const auto& s : lo.set) std::cerr << " " << s;
        std::cerr << (controller.empty() ? "" : " controller " + controller) << " seed " << *lo.seed << "\n";
        const int rc = launch::run_launch(lo);
        if (rc == params::kParamErrorExitCode) return rc;
        ++row.runs;
        json m;
        try {
          m = report::read_run_metrics(lo.out_dir).metrics;
        } catch (const std::exception& e) {
          std::cerr << "sweep: " << e.what() << "\n";
          continue;
        }
        row.controller = m.value("controller", controller);
        if (m.value("outcome", "") == "completed") ++row.completed;
        for (std::size_t i = 0; i < o.metrics.size(); ++i) {
          const double v = metric_value(m, o.metrics[i]);
          if (std::isfinite(v)) {
            row.sums[i] += v;
            ++row.counts[i];
          }
        }
      }
      rows.push_back(row);
    }
  }

  std::ostringstream md, csv, dat;
  md << "|";
  for (const auto& a : axes) {
    md << " " << a.key << " |";
    csv << a.key << ",";
  }
  md << " controller | runs | completed |";
  csv << "controller,runs,completed";
  for (const auto& m : o.metrics) {
    md << " " << m << " |";
    csv << "," << m;
  }
  md << "\n|";
  for (std::size_t i = 0; i < axes.size() + 3 + o.metrics.size(); ++i) md << "---|";
  md << "\n";
  csv << "\n";
  for (const auto& r : rows) {
    md << "|";
    for (const auto& v : r.values) md << " " << v << " |";
    md << " " << r.controller << " | " << r.runs << " | " << r.completed << " |";
    for (const auto& v : r.values) csv << v << ",";
    csv << r.controller << "," << r.runs << "," << r.completed;
    for (std::size_t i = 0; i < o.metrics.size(); ++i) {
      const double mean = r.counts[i] ? r.sums[i] / r.counts[i] : std::nan("");
      md << " " << fmt(mean) << " |";
      csv << "," << (std::isfinite(mean) ? std::to_string(mean) : "");
    }
    md << "\n";
    csv << "\n";
  }
  std::ofstream(out + "/sweep.md") << md.str();
  std::ofstream(out + "/sweep.csv") << csv.str();
  std::cout << md.str();

  // One plot: each metric against the first swept value (numeric), a line per controller.
  fs::create_directories(out + "/data");
  std::set<std::string> names;
  for (const auto& r : rows) names.insert(r.controller);
  std::ostringstream gp;
  gp << "set terminal pngcairo size " << 480 * o.metrics.size() << ",400\nset output 'sweep.png'\n"
     << "set multiplot layout 1," << o.metrics.size() << "\nset grid\nset key top left\n";
  for (std::size_t i = 0; i < o.metrics.size(); ++i) {
    gp << "set title '" << o.metrics[i] << "' noenhanced\nset xlabel '" << axes[0].key << "' noenhanced\n";
    // gnuplot refuses to autoscale a plot without a point, which would lose every panel.
    const bool any = std::any_of(rows.begin(), rows.end(), [i](const auto& r) { return r.counts[i] > 0; });
    if (!any) {
      gp << "set label 1 'no run has this metric' at graph 0.5,0.5 center\nplot [0:1] [0:1] NaN notitle\nunset label 1\n";
      continue;
    }
    gp << "plot ";
    bool first = true;
    for (const auto& name : names) {
      const std::string file = "data/" + (name.empty() ? std::string("default") : name) + "_" + std::to_string(i) + ".dat";
      std::ofstream f(out + "/" + file);
      for (const auto& r : rows) {
        if (r.controller != name || !r.counts[i]) continue;
        f << r.values[0] << " " << r.sums[i] / r.counts[i] << "\n";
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
  std::cerr << "sweep: table " << report::display_path(out + "/sweep.md") << ", plot " << report::display_path(out + "/sweep.png") << "\n";
  int completed = 0, total = 0;
  for (const auto& r : rows) {
    completed += r.completed;
    total += r.runs;
  }
  return completed == total ? 0 : 1;
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  auto* cmd = app.add_subcommand("sweep", "run a scenario over parameter values and tabulate and plot metrics");
  cmd->add_option("scenario", o->scenario, "scenario file")->required();
  cmd->add_option("--param", o->params, "component.key=v1,v2,... (repeatable; every combination is run)")->required();
  cmd->add_option("--controller", o->controllers, "controllers to run (repeatable; default: the scenario's)")
      ->check(CLI::IsMember({"bangbang", "bangbang-comp", "pid"}));
  cmd->add_option("--metric", o->metrics,
                  "metrics.json paths to tabulate (default: legs[-1].time_of_arrival_s, legs[-1].overshoot_m, "
                  "mean_lap_time_s)");
  cmd->add_option("--vehicle", o->vehicle, "vehicle file every run flies; overrides the scenario's vehicle:");
  cmd->add_option("--repeat", o->repeat, "runs per combination, seeds 1..N")->check(CLI::Range(1, 100));
  cmd->add_option("--out", o->out, "sweep directory (default: runs/sweep-<scenario>-<time>)");
  cmd->add_flag("--realtime", o->realtime, "run in real time instead of lockstep");
  cmd->add_flag("--compose", o->compose, "run each launch composed in one process (launch --compose)");
  cmd->add_option("--domain", o->domain, "DDS domain id")->check(CLI::Range(0, 232));
  cmd->callback([o] { throw CLI::RuntimeError(run_sweep(*o)); });
}

}  // namespace swiftlet::tools
