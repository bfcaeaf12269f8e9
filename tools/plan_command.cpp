#include "tools/plan_command.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/params.hpp"
#include "components/guidance/bangbang.hpp"
#include "components/guidance/leg.hpp"

namespace swiftlet::tools {
namespace {

namespace g = swiftlet::guidance;

struct PlanOptions {
  std::string vehicle;
  std::string pos = "0,0";
  std::string vel = "0,0";
  std::string target;
  double target_speed = 0.0;
  double heading_deg = NAN;
  double max_tilt_deg = NAN;
  double mass = NAN;
  double cd = NAN;
  std::string compensation;
  std::string solver = "closed-form";
};

Eigen::Vector2d parse_pair(const std::string& text, const char* what) {
  std::istringstream in(text);
  double x = 0.0, y = 0.0;
  char comma = 0;
  if (!(in >> x >> comma >> y) || comma != ',' || !(in >> std::ws).eof() || !std::isfinite(x) || !std::isfinite(y)) {
    throw std::runtime_error(std::string(what) + ": '" + text + "' is not X,Y (two finite numbers in m or m/s)");
  }
  return {x, y};
}

// A number from the vehicle file; the first of `keys` present wins.
double vehicle_number(const YAML::Node& root, const std::string& file, std::initializer_list<const char*> keys,
                      bool required, double fallback) {
  for (const char* k : keys) {
    const YAML::Node n = root[k];
    if (!n.IsDefined()) continue;
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      throw std::runtime_error(file + ": key '" + k + "' is not a number");
    }
  }
  if (!required) return fallback;
  throw std::runtime_error(file + ": missing key '" + *keys.begin() + "'");
}

std::string number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

void run(const PlanOptions& o) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(o.vehicle);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(o.vehicle + ": cannot open the vehicle file");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(o.vehicle + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap()) throw std::runtime_error(o.vehicle + ": the vehicle file must be a map of keys to values");

  g::PlanSettings s;
  g::VehicleParams& v = s.vehicle;
  const bool has_mass = std::isfinite(o.mass), has_cd = std::isfinite(o.cd), has_tilt = std::isfinite(o.max_tilt_deg);
  v.mass_kg = has_mass ? o.mass : vehicle_number(root, o.vehicle, {"mass_kg"}, true, 0.0);
  v.drag_coefficient_kgps =
      has_cd ? o.cd : vehicle_number(root, o.vehicle, {"drag_coefficient_kgps", "drag_coefficient"}, true, 0.0);
  v.max_tilt_deg = has_tilt ? o.max_tilt_deg : vehicle_number(root, o.vehicle, {"max_tilt_deg"}, true, 0.0);
  v.gravity_mps2 = vehicle_number(root, o.vehicle, {"gravity_mps2"}, true, 0.0);
  v.max_thrust_to_weight = vehicle_number(root, o.vehicle, {"max_thrust_to_weight"}, false, v.max_thrust_to_weight);
  const std::string err = swiftlet::params::check(v);
  if (!err.empty()) throw std::runtime_error(o.vehicle + " (with command-line overrides): " + err);
  if (!o.compensation.empty()) {
    g::TransitionCompensationParams c;
    swiftlet::params::load_file(c, o.compensation);
    s.compensation = c;
  }
  if (!std::isfinite(o.target_speed) || o.target_speed < 0.0) {
    throw std::runtime_error("--target-speed: must be a finite speed >= 0 m/s");
  }

  const Eigen::Vector2d p_WB = parse_pair(o.pos, "--pos");
  const Eigen::Vector2d v_WB = parse_pair(o.vel, "--vel");
  const Eigen::Vector2d p_WT = parse_pair(o.target, "--target");
  const Eigen::Vector2d e_W = p_WT - p_WB;
  // As in the controller: without a heading the leg frame faces the target.
  const double heading = std::isfinite(o.heading_deg) ? o.heading_deg * g::kDegToRad
                                                      : (e_W.norm() > 1e-9 ? std::atan2(e_W.y(), e_W.x()) : 0.0);
  g::LegState leg;
  leg.p_BT_L = g::world_to_leg(e_W, heading);
  leg.v_WB_L = g::world_to_leg(v_WB, heading);
  leg.desired_speed_mps = o.target_speed;
  const g::Axis axis = g::select_critical_axis(leg.p_BT_L.x(), leg.p_BT_L.y(), std::nullopt, 0.0);
  const g::Plan plan =
      g::plan_leg(leg, axis, s, o.solver == "bisection" ? g::SolverKind::Bisection : g::SolverKind::ClosedForm);

  std::string status(g::to_string(plan.critical.status));
  if (plan.critical.status == g::SwitchStatus::Solved && plan.desired_speed_clamped) status = "desired_speed_clamped";
  std::cout << "{\"axis\":\"" << g::to_string(axis) << "\",\"switch_time_s\":" << number(plan.critical.switch_time_s)
            << ",\"arrival_time_s\":" << number(plan.critical.arrival_time_s)
            << ",\"saturation_angle_rad\":" << number(plan.saturation_angle_rad)
            << ",\"lateral_angle_rad\":" << number(plan.lateral_angle_rad) << ",\"evaluations\":" << plan.evaluations
            << ",\"status\":\"" << status << "\",\"lateral_status\":\"" << g::to_string(plan.lateral.status)
            << "\",\"desired_speed_mps\":" << number(plan.desired_speed_mps) << "}\n";
}

}  // namespace

void add_plan_command(CLI::App& app) {
  auto opts = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand("plan", "Solve one bang-bang leg (switching time and lateral angle), print JSON");
  cmd->add_option("--vehicle", opts->vehicle, "Vehicle YAML (mass_kg, drag_coefficient_kgps, max_tilt_deg, gravity_mps2)")
      ->required();
  cmd->add_option("--pos", opts->pos, "Vehicle position X,Y (m, NED)")->capture_default_str();
  cmd->add_option("--vel", opts->vel, "Vehicle velocity VX,VY (m/s, NED)")->capture_default_str();
  cmd->add_option("--target", opts->target, "Target position X,Y (m, NED)")->required();
  cmd->add_option("--target-speed", opts->target_speed, "Desired speed at the target (m/s)")->capture_default_str();
  cmd->add_option("--heading-deg", opts->heading_deg, "Leg heading (deg); default: facing the target");
  cmd->add_option("--max-tilt-deg", opts->max_tilt_deg, "Override max_tilt_deg of the vehicle file (deg)");
  cmd->add_option("--mass", opts->mass, "Override mass_kg of the vehicle file (kg)");
  cmd->add_option("--cd", opts->cd, "Override the drag coefficient of the vehicle file (kg/s)");
  cmd->add_option("--compensation", opts->compensation,
                  "Transition model YAML (pitch_forward, pitch_backward, roll); enables compensation");
  cmd->add_option("--solver", opts->solver, "closed-form (production) or bisection (the thesis's Algorithm 1)")
      ->check(CLI::IsMember({"closed-form", "bisection"}))
      ->capture_default_str();
  cmd->callback([opts] {
    try {
      run(*opts);
    } catch (const std::exception& e) {
      std::cerr << "plan: " << e.what() << "\n";
      throw CLI::RuntimeError(swiftlet::params::kParamErrorExitCode);
    }
  });
}

}  // namespace swiftlet::tools
