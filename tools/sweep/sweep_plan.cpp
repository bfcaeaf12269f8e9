#include "tools/sweep/sweep_plan.hpp"

#include "common/params.hpp"

#include <filesystem>
#include <sstream>

namespace swiftlet::sweep {

namespace fs = std::filesystem;
using nlohmann::json;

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

namespace {

std::vector<std::vector<std::size_t>> combinations(const std::vector<Axis>& axes) {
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
  return combos;
}

std::vector<std::string> launch_argv(const SweepOptions& o, const SweepPlan& plan, const SweepRow& row,
                                     std::uint64_t seed, const std::string& run_dir, const std::string& swiftlet) {
  std::vector<std::string> argv = {swiftlet, "launch", plan.scenario, o.realtime ? "--realtime" : "--lockstep",
                                   "--quiet", "--seed", std::to_string(seed), "--out", run_dir};
  if (!row.controller.empty()) argv.insert(argv.end(), {"--controller", row.controller});
  if (!o.vehicle.empty()) argv.insert(argv.end(), {"--vehicle", fs::absolute(o.vehicle).string()});
  if (o.compose) argv.push_back("--compose");
  if (o.inproc) argv.push_back("--inproc");
  for (std::size_t k = 0; k < plan.axes.size(); ++k) argv.insert(argv.end(), {"--set", plan.axes[k].key + "=" + row.values[k]});
  return argv;
}

}  // namespace

SweepPlan make_sweep_plan(const SweepOptions& o, const std::string& swiftlet, const std::string& sweep_dir) {
  SweepPlan plan;
  plan.scenario = fs::absolute(o.scenario).lexically_normal().string();
  plan.metrics = o.metrics;
  for (const auto& p : o.params) plan.axes.push_back(parse_axis(p));
  if (plan.axes.empty()) throw params::ParamError("give at least one --param component.key=v1,v2,...");
  const std::vector<std::string> controllers = o.controllers.empty() ? std::vector<std::string>{""} : o.controllers;
  const std::string home = fs::absolute(sweep_dir).lexically_normal().string();
  for (const auto& combo : combinations(plan.axes)) {
    for (const auto& controller : controllers) {
      SweepRow row{{}, controller};
      for (std::size_t k = 0; k < plan.axes.size(); ++k) row.values.push_back(plan.axes[k].values[combo[k]]);
      plan.rows.push_back(row);
      for (int r = 0; r < o.repeat; ++r) {
        SweepRun run;
        run.dir = "run-" + std::to_string(plan.runs.size());
        run.row = plan.rows.size() - 1;
        run.seed = static_cast<std::uint64_t>(1 + r);
        run.argv = launch_argv(o, plan, row, run.seed, home + "/" + run.dir, swiftlet);
        plan.runs.push_back(run);
      }
    }
  }
  return plan;
}

json plan_to_json(const SweepPlan& plan) {
  json j;
  j["scenario"] = plan.scenario;
  j["metrics"] = plan.metrics;
  for (const auto& a : plan.axes) j["axes"].push_back({{"key", a.key}, {"values", a.values}});
  for (const auto& r : plan.rows) j["rows"].push_back({{"values", r.values}, {"controller", r.controller}});
  for (const auto& r : plan.runs) {
    j["runs"].push_back({{"dir", r.dir}, {"row", r.row}, {"seed", r.seed}, {"argv", r.argv}});
  }
  return j;
}

SweepPlan plan_from_json(const json& j) {
  SweepPlan plan;
  try {
    plan.scenario = j.at("scenario").get<std::string>();
    plan.metrics = j.at("metrics").get<std::vector<std::string>>();
    for (const auto& a : j.at("axes")) plan.axes.push_back({a.at("key"), a.at("values").get<std::vector<std::string>>()});
    for (const auto& r : j.at("rows")) plan.rows.push_back({r.at("values").get<std::vector<std::string>>(), r.at("controller")});
    for (const auto& r : j.at("runs")) {
      SweepRun run{r.at("dir"), r.at("row"), r.at("seed"), r.at("argv").get<std::vector<std::string>>()};
      if (run.row >= plan.rows.size()) throw std::runtime_error("run " + run.dir + " names row " + std::to_string(run.row));
      plan.runs.push_back(run);
    }
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("not a sweep manifest: ") + e.what());
  }
  return plan;
}

}  // namespace swiftlet::sweep
