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
#include "vehicle/vehicle_file.hpp"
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

std::string number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

void run(const PlanOptions& o) {
  const swiftlet::vehicle::VehicleParams vehicle = swiftlet::vehicle::load_vehicle_file(o.vehicle);
  g::PlanSettings s;
  g::VehicleParams& v = s.vehicle;
  v = g::VehicleParams::of(vehicle);
  if (std::isfinite(o.mass)) v.mass_kg = o.mass;
  if (std::isfinite(o.cd)) v.drag_coefficient_kgps = o.cd;
  if (std::isfinite(o.max_tilt_deg)) v.max_tilt_deg = o.max_tilt_deg;
  v.max_thrust_to_weight = vehicle.max_collective_thrust_n() / v.weight_n();
  if (!(v.mass_kg > 0.0 && v.drag_coefficient_kgps > 0.0 && v.max_tilt_deg > 0.0 && v.max_tilt_deg < 89.0)) {
    throw std::runtime_error(o.vehicle + " (with command-line overrides): --mass and --cd must be > 0, --max-tilt-deg in (0, 89)");
  }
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
