#include "components/guidance/guidance_setup.hpp"

#include "common/params.hpp"
#include "common/paths.hpp"
#include "vehicle/vehicle_file.hpp"

#include <spdlog/fmt/fmt.h>

#include <fstream>

namespace swiftlet::guidance {
namespace {

// A group left at its defaults in code: the vehicle's own file then supplies it.
template <class P>
bool at_defaults(const P& p) {
  YAML::Emitter given, none;
  given << params::dump(p);
  none << params::dump(P{});
  return std::string(given.c_str()) == none.c_str();
}

bool predicts_no_loss(const TransitionCompensationParams& c) { return at_defaults(c); }

// The PID gains: explicit guidance.pid keys, else the vehicle's tuning (`swiftlet tune-pid`),
// else the defaults, which were tuned on the Bebop and overshoot on vehicles with less drag.
void apply_pid_tuning(GuidanceNodeParams& p, const std::string& vehicle_path, const SetupLog& log) {
  const std::string file = p.pid_file.empty() ? vehicle::pid_tuning_path(vehicle_path) : resolve_deploy_path(p.pid_file);
  if (!at_defaults(p.guidance.pid)) {
    log(false, "pid: gains from guidance.pid keys");
  } else if (std::ifstream(file).good()) {
    params::load_file(p.guidance.pid, file);
    log(false, fmt::format("pid: gains of this vehicle from {} (kp_pos_per_s {})", file, p.guidance.pid.kp_pos_per_s));
  } else if (!p.pid_file.empty()) {
    throw params::ParamError("key 'pid_file': " + file + " does not exist; allowed: a PID tuning file, e.g. made by "
                             "swiftlet tune-pid --vehicle " + p.vehicle_file + " -o FILE");
  } else {
    log(true, fmt::format("pid: no tuning for this vehicle ({}): default gains, which may overshoot it; make them with "
                          "swiftlet tune-pid --vehicle {} --store", file, p.vehicle_file));
  }
}

}  // namespace

// bangbang-comp's transition fit: explicit guidance.compensation keys, else the fit of that
// vehicle. Without either, bangbang-comp is refused.
GuidanceNodeParams with_vehicle(GuidanceNodeParams p, const SetupLog& log) {
  const std::string vehicle_path = resolve_deploy_path(p.vehicle_file);
  const vehicle::VehicleParams v = vehicle::load_vehicle_file(vehicle_path);
  if (const std::string err = p.guidance.vehicle.set_vehicle(v, p.guidance.model); !err.empty()) {
    throw params::ParamError("in group 'guidance': " + err);
  }
  log(false, fmt::format("{}; guidance model mass {} kg (mass_scale {}), drag {} kg/s (drag_scale {}), max tilt {} deg",
                         vehicle::summary(p.vehicle_file, v), p.guidance.vehicle.mass_kg, p.guidance.model.mass_scale,
                         p.guidance.vehicle.drag_coefficient_kgps, p.guidance.model.drag_scale,
                         p.guidance.vehicle.max_tilt_deg));

  apply_pid_tuning(p, vehicle_path, log);

  const bool explicit_fit = !predicts_no_loss(p.guidance.compensation);
  const std::string fit = p.transition_file.empty() ? vehicle::transition_fit_path(vehicle_path)
                                                    : resolve_deploy_path(p.transition_file);
  if (explicit_fit) {
    log(false, "bangbang-comp: transition models from guidance.compensation keys");
  } else if (std::ifstream(fit).good()) {
    params::load_file(p.guidance.compensation, fit);
    log(false, fmt::format("bangbang-comp: transition models of this vehicle from {}", fit));
  } else if (p.guidance.controller == "bangbang-comp") {
    throw params::ParamError(vehicle_path + ": bangbang-comp needs this vehicle's transition fit, and " + fit +
                             " does not exist; make it with: swiftlet fit-transition --generate runs/transition --count 300 "
                             "--vehicle " + p.vehicle_file + " --store" +
                             " (or fly bangbang or pid, or name a fit with guidance transition_file=FILE)");
  } else {
    log(false, fmt::format("no transition fit for this vehicle ({}): bangbang-comp is unavailable", fit));
  }
  return p;
}

SupervisorParams supervisor_params(const GuidanceNodeParams& p) {
  SupervisorParams sp;
  sp.guidance = p.guidance;
  sp.mission = p.mission;
  sp.untrusted = p.untrusted;
  sp.geofence = p.geofence;
  sp.state_timeout_s = p.state_timeout_s;
  sp.peer_wait_s = p.peer_wait_s;
  return sp;
}

void check_compensation_available(const Flightplan& plan, const GuidanceNodeParams& p) {
  if (!predicts_no_loss(p.guidance.compensation)) return;
  for (std::size_t i = 0; i < plan.waypoints.size(); ++i) {
    if (plan.waypoints[i].controller == "bangbang-comp") {
      throw params::ParamError(p.flightplan_file + ": waypoint " + std::to_string(i) +
                               " asks for bangbang-comp, and this vehicle (" + p.vehicle_file +
                               ") has no transition fit; make it with swiftlet fit-transition --generate "
                               "runs/transition --count 300 --vehicle " + p.vehicle_file + " --store");
    }
  }
}

}  // namespace swiftlet::guidance
