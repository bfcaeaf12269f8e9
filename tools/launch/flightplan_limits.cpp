#include "tools/launch/flightplan_limits.hpp"

#include "common/params.hpp"
#include "common/paths.hpp"
#include "components/guidance/guidance_node_params.hpp"
#include "components/guidance/plan_limits.hpp"
#include "vehicle/vehicle_file.hpp"

namespace swiftlet::launch {

guidance::PlanLimits guidance_plan_limits(const std::vector<std::string>& argv) {
  std::string file;
  std::vector<std::string> sets;
  for (std::size_t i = 0; i + 1 < argv.size(); ++i) {
    if (argv[i] == "--params") file = argv[i + 1];
    if (argv[i] == "--set") sets.push_back(argv[i + 1]);
  }
  guidance::GuidanceNodeParams p;
  params::load(p, file, sets);
  const vehicle::VehicleParams v = vehicle::load_vehicle_file(resolve_deploy_path(p.vehicle_file));
  if (const std::string err = p.guidance.vehicle.set_vehicle(v, p.guidance.model); !err.empty()) {
    throw params::ParamError("in group 'guidance': " + err);
  }
  return guidance::plan_limits(p.guidance, p.geofence);
}

void check_flightplan_for_run(const RunPlan& run, const guidance::Flightplan& plan, const std::string& plan_file) {
  for (const PlannedComponent& c : run.components) {
    if (!c.role || !c.role->flies_controller) continue;
    const guidance::PlanCheck check = guidance::check_flightplan(plan, guidance_plan_limits(c.argv));
    if (!check.ok()) {
      throw params::ParamError(plan_file + ": refused for component '" + c.spec.name + "' of " + run.scenario.path +
                               ": " + check.message);
    }
  }
}

}  // namespace swiftlet::launch
