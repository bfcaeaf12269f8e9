#include "tools/optimal_command.hpp"

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/params.hpp"
#include "components/guidance/flightplan_file.hpp"
#include "tools/optimal/flightplan_problems.hpp"
#include "tools/optimal/problem.hpp"
#include "vehicle/vehicle_file.hpp"

namespace swiftlet::tools {
namespace {

namespace o = swiftlet::optimal;
using nlohmann::json;

struct OptimalOptions {
  std::string vehicle;
  std::string level = "point-mass";
  double max_tilt_deg = 0.0;
  std::string params;
  std::vector<std::string> sets;
  std::string from, to;
  double entry_speed_mps = 0.0;
  double exit_speed_mps = 0.0;
  std::string flightplan;
  std::string suggest_speeds;
  std::string plan_out;
  std::string out;
  std::string plot;
  std::string run_dir;
};

Eigen::Vector3d parse_point(const std::string& text, const char* what) {
  std::istringstream in(text);
  Eigen::Vector3d p;
  char c1 = 0, c2 = 0;
  if (!(in >> p.x() >> c1 >> p.y() >> c2 >> p.z()) || c1 != ',' || c2 != ',' || !(in >> std::ws).eof() || !p.allFinite()) {
    throw std::runtime_error(std::string(what) + ": '" + text + "' is not N,E,D (three finite numbers in m, NED)");
  }
  return p;
}

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json to_json(const o::Problem& p, const o::Solution& s, const std::string& kind, const std::string& vehicle) {
  json j;
  j["problem"] = {{"kind", kind}, {"level", o::to_string(p.level)}, {"vehicle", vehicle}, {"periodic", p.periodic},
                  {"heading_rad", p.heading_rad}, {"max_tilt_deg", p.max_tilt_deg}};
  for (const auto& q : p.points) {
    j["problem"]["points"].push_back({{"p_W_m", {q.p_W.x(), q.p_W.y(), q.p_W.z()}}, {"acceptance_radius_m", q.acceptance_radius_m}});
  }
  const bool optimal = s.status == o::Status::Optimal;
  j["status"] = std::string(o::to_string(s.status));
  j["exit_code"] = o::exit_code(s.status);
  j["message"] = s.message;
  // Only an optimum is presented as one; the best time of a failed solve is for diagnosis.
  j["min_time_s"] = optimal ? json(s.time_s) : json(nullptr);
  j["best_time_s"] = s.samples.empty() ? json(nullptr) : json(s.samples.back().t_s);
  j["coarse_time_s"] = number_or_null(s.coarse_time_s);
  j["mesh_change"] = number_or_null(s.mesh_change());
  j["leg_times_s"] = s.leg_times_s;
  j["first_switch_s"] = number_or_null(s.first_switch_s);
  for (const auto& v : s.pass_velocity_W) j["pass_velocity_W_mps"].push_back({v.x(), v.y(), v.z()});
  j["solver"] = {{"ipopt_status", s.solver_status}, {"iterations", s.iterations}};
  json& t = j["trajectory"];
  t["states"] = s.state_names;
  t["inputs"] = s.input_names;
  for (const auto& smp : s.samples) {
    t["t_s"].push_back(smp.t_s);
    t["x"].push_back(std::vector<double>(smp.x.data(), smp.x.data() + smp.x.size()));
    t["u"].push_back(std::vector<double>(smp.u.data(), smp.u.data() + smp.u.size()));
  }
  return j;
}

// A top view (east right, north up) of the optimal path over the waypoints and, with a run
// directory, the flown truth (its report's plots/data/truth.dat: t, north, east, ...).
void write_plot(const std::string& png, const o::Problem& p, const o::Solution& s, const std::string& run_dir) {
  const std::string dat = png + ".dat";
  {
    std::ofstream d(dat);
    for (const auto& smp : s.samples) d << smp.t_s << ' ' << smp.x(0) << ' ' << smp.x(1) << '\n';
    d << "\n\n";
    for (const auto& q : p.points) d << q.p_W.x() << ' ' << q.p_W.y() << ' ' << q.acceptance_radius_m << '\n';
    if (!d) throw std::runtime_error(dat + ": cannot write the plot data");
  }
  std::ostringstream g;
  g << "set terminal pngcairo size 900,700\nset output '" << png << "'\nset size ratio -1\nset grid\n"
    << "set xlabel 'east (m)'\nset ylabel 'north (m)'\nset key outside bottom center horizontal\n"
    << "plot '" << dat << "' index 1 using 2:1:3 with circles lc rgb '#9fb7d9' fs transparent solid 0.25 title 'acceptance', \\\n"
    << "     '" << dat << "' index 0 using 3:2 with lines lw 2 lc rgb '#a31515' title 'time-optimal (" << o::to_string(p.level) << ")'";
  if (!run_dir.empty()) {
    const std::string truth = run_dir + "/plots/data/truth.dat";
    if (!std::ifstream(truth)) throw std::runtime_error("--run: " + truth + " not found (the run's report draws it: swiftlet report DIR)");
    g << ", \\\n     '" << truth << "' using 3:2 with lines lw 2 lc rgb '#1f4e9a' title 'flown'";
  }
  g << "\n";
  const std::string script = png + ".gp";
  std::ofstream(script) << g.str();
  if (std::system(("gnuplot '" + script + "'").c_str()) != 0) throw std::runtime_error("gnuplot failed on " + script);
}

void write_flightplan(const std::string& in_path, const std::string& out_path, const std::vector<double>& speeds,
                      const std::string& level, double lap_time_s) {
  YAML::Node root = YAML::LoadFile(in_path);
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", speeds[i]);  // the suggestion's own rounding, not binary noise
    root["waypoints"][i]["speed_mps"] = std::string(text);
  }
  YAML::Emitter e;
  e << root;
  std::ofstream f(out_path);
  f << "# " << in_path << " with the waypoint speeds of its time-optimal lap (swiftlet optimal --suggest-speeds, "
    << level << " model, lap " << lap_time_s << " s).\n"
    << e.c_str() << "\n";
  if (!f) throw std::runtime_error("--plan-out: cannot write " + out_path);
}

int run(const OptimalOptions& opt) {
  const vehicle::VehicleParams v = vehicle::load_vehicle_file(opt.vehicle);
  o::OptimalParams params;
  params::load(params, opt.params, opt.sets);
  const o::ModelLevel level = opt.level == "rigid-body" ? o::ModelLevel::RigidBody : o::ModelLevel::PointMass;

  const int sources = !opt.from.empty() + !opt.flightplan.empty() + !opt.suggest_speeds.empty();
  if (sources != 1) throw std::runtime_error("give exactly one of --from/--to, --flightplan and --suggest-speeds");
  o::Problem problem;
  std::string kind;
  guidance::Flightplan plan;
  if (!opt.from.empty()) {
    if (opt.to.empty()) throw std::runtime_error("--from needs --to");
    const Eigen::Vector3d a = parse_point(opt.from, "--from"), b = parse_point(opt.to, "--to");
    Eigen::Vector3d dir = b - a;
    if (level == o::ModelLevel::PointMass) dir.z() = 0.0;
    if (dir.norm() > 0.0) dir.normalize();
    problem.level = level;
    problem.points = {{a, 0.0}, {b, 0.0}};
    problem.v_start_W = opt.entry_speed_mps * dir;
    problem.v_end_W = opt.exit_speed_mps * dir;
    problem.heading_rad = 0.0;
    kind = opt.entry_speed_mps == 0.0 && opt.exit_speed_mps == 0.0 ? "rest-to-rest" : "leg";
  } else {
    const std::string& path = opt.flightplan.empty() ? opt.suggest_speeds : opt.flightplan;
    plan = guidance::load_flightplan(path);
    if (!opt.suggest_speeds.empty() && !o::has_lap(plan)) {
      throw std::runtime_error("--suggest-speeds: " + path + " has no lap (laps > 1 or loop_start > 0)");
    }
    problem = o::has_lap(plan) ? o::lap_problem(plan, level) : o::chain_problem(plan, level);
    kind = o::has_lap(plan) ? "lap" : "chain";
  }
  problem.max_tilt_deg = opt.max_tilt_deg;
  if (!opt.suggest_speeds.empty() && opt.plan_out.empty()) throw std::runtime_error("--suggest-speeds needs --plan-out FILE");

  const o::Solution s = o::solve(problem, v, params);
  json j = to_json(problem, s, kind, opt.vehicle);
  if (!opt.suggest_speeds.empty() && s.status == o::Status::Optimal) {
    const std::vector<double> speeds = o::suggested_speeds(plan, s);
    j["suggested_speeds_mps"] = speeds;
    write_flightplan(opt.suggest_speeds, opt.plan_out, speeds, opt.level, s.time_s);
  }
  if (opt.out.empty()) {
    std::cout << j.dump() << "\n";
  } else {
    std::ofstream f(opt.out);
    f << j.dump(1) << "\n";
    if (!f) throw std::runtime_error("--out: cannot write " + opt.out);
  }
  if (!opt.plot.empty() && !s.samples.empty()) write_plot(opt.plot, problem, s, opt.run_dir);
  if (s.status != o::Status::Optimal) std::cerr << "optimal: " << o::to_string(s.status) << ": " << s.message << "\n";
  return o::exit_code(s.status);
}

}  // namespace

void add_optimal_command(CLI::App& app) {
  auto opts = std::make_shared<OptimalOptions>();
  CLI::App* cmd = app.add_subcommand("optimal", "Time-optimal reference: minimum-time trajectory by collocation (IPOPT), as JSON");
  cmd->add_option("--vehicle", opts->vehicle, "Vehicle YAML (deploy/vehicles/NAME.yaml): every model constant")->required();
  cmd->add_option("--level", opts->level, "Model: point-mass (the guidance's prediction) or rigid-body (the plant's)")
      ->check(CLI::IsMember({"point-mass", "rigid-body"}))
      ->capture_default_str();
  cmd->add_option("--max-tilt-deg", opts->max_tilt_deg,
                  "Tilt limit of the flight (deg; the guidance's vehicle.max_tilt_deg, 30 in the indoor scenarios); 0: the vehicle's")
      ->capture_default_str();
  cmd->add_option("--params", opts->params, "Solver settings YAML (intervals_per_leg, mesh_tolerance, ...)");
  cmd->add_option("--set", opts->sets, "key=value solver setting (repeatable)");
  cmd->add_option("--from", opts->from, "Leg start N,E,D (m)");
  cmd->add_option("--to", opts->to, "Leg end N,E,D (m)");
  cmd->add_option("--entry-speed", opts->entry_speed_mps, "Speed along the leg at its start (m/s)")->capture_default_str();
  cmd->add_option("--exit-speed", opts->exit_speed_mps, "Speed along the leg at its end (m/s)")->capture_default_str();
  cmd->add_option("--flightplan", opts->flightplan, "Flightplan YAML: its lap (periodic), or the plan flown once");
  cmd->add_option("--suggest-speeds", opts->suggest_speeds, "Flightplan YAML with a lap: write it with the lap's optimal speeds");
  cmd->add_option("--plan-out", opts->plan_out, "Where --suggest-speeds writes the flightplan");
  cmd->add_option("--out", opts->out, "JSON file (default: one line on stdout)");
  cmd->add_option("--plot", opts->plot, "PNG: top view of the optimal path (gnuplot)");
  cmd->add_option("--run", opts->run_dir, "With --plot: a run directory whose flown path is drawn beside it");
  cmd->callback([opts] {
    int rc = 0;
    try {
      rc = run(*opts);
    } catch (const std::exception& e) {
      std::cerr << "optimal: " << e.what() << "\n";
      throw CLI::RuntimeError(swiftlet::params::kParamErrorExitCode);
    }
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace swiftlet::tools
