#include "tools/launch/run_directory.hpp"

#include "common/paths.hpp"
#include "tools/mcap/mcap_export.hpp"
#include "tools/report/metrics.hpp"
#include "tools/report/report.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <iostream>

namespace swiftlet::launch {
namespace {

namespace fs = std::filesystem;

// recording.mcap beside recording.sqlite, after metrics.json (which it attaches). A run whose
// MCAP file could not be written completely does not succeed.
int write_recording_mcap(const std::string& out, int rc) {
  const auto r = mcap::export_run(out, out + "/recording.mcap");
  for (const auto& p : r.problems) std::cerr << "launch: recording.mcap: " << p << "\n";
  return r.problems.empty() || rc != 0 ? rc : 1;
}

}  // namespace

std::string model_record(const RunPlan& plan) {
  struct Key {
    const char* component;
    const char* key;
  };
  static constexpr Key kKeys[] = {{"estimator", "model.mass_scale"},          {"estimator", "model.drag_scale"},
                                  {"guidance", "guidance.model.mass_scale"},  {"guidance", "guidance.model.drag_scale"},
                                  {"guidance", "guidance.vehicle.max_tilt_deg"}, {"attitude", "indi.effectiveness_scale"},
                                  {"attitude", "indi.max_tilt_deg"}};
  const vehicle::VehicleParams& v = plan.vehicle;
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "vehicle_file" << YAML::Value << resolve_deploy_path(plan.scenario.vehicle);
  e << YAML::Key << "mass_kg" << YAML::Value << v.mass_kg;
  e << YAML::Key << "drag_coefficient_kgps" << YAML::Value << v.drag_coefficient_kgps;
  e << YAML::Key << "hover_rotor_speed_radps" << YAML::Value << v.hover_rotor_speed_radps();
  e << YAML::Key << "max_thrust_to_weight" << YAML::Value << v.max_thrust_to_weight();
  e << YAML::Key << "components" << YAML::Value << YAML::BeginMap;
  for (const auto& pc : plan.components) {
    const ComponentSpec& c = pc.spec;
    if (!pc.role->models_vehicle || pc.role->clock_master) continue;  // the plant is the vehicle
    e << YAML::Key << c.name << YAML::Value << YAML::BeginMap;
    for (const Key& k : kKeys) {
      if (c.executable != k.component) continue;
      const std::string value = plan.configured(c, k.key);
      const bool is_tilt = std::string(k.key).find("max_tilt_deg") != std::string::npos;
      e << YAML::Key << k.key << YAML::Value << (value.empty() ? (is_tilt ? "0" : "1") : value);
    }
    e << YAML::EndMap;
  }
  e << YAML::EndMap << YAML::EndMap;
  return std::string("# The run's vehicle and what each component believes of it (model-error keys;\n"
                     "# scales are 1 and tilt limits 0 = the vehicle's unless set). docs/vehicles.md.\n") +
         e.c_str() + "\n";
}

void prepare_run_directory(const RunPlan& plan) {
  const std::string& out = plan.out_dir;
  fs::create_directories(plan.logs_dir);
  fs::remove(out + "/recording.sqlite");
  fs::remove(out + "/recording.sqlite-wal");
  fs::remove(out + "/recording.sqlite-shm");
  fs::copy_file(plan.scenario.path, out + "/scenario.yaml", fs::copy_options::overwrite_existing);
  fs::copy_file(resolve_deploy_path(plan.scenario.vehicle), out + "/vehicle.yaml", fs::copy_options::overwrite_existing);
  std::ofstream(out + "/model.yaml") << model_record(plan);
}

int finish_run_directory(const RunPlan& plan, const RunSummary& summary, bool quiet, bool report) {
  const Scenario& s = plan.scenario;
  const std::string& out = plan.out_dir;
  const std::string outcome = summary.outcome.empty() ? "aborted" : summary.outcome;
  const std::string db = out + "/recording.sqlite";
  if (!fs::exists(db)) {
    std::cerr << "launch: no recording was written (" << db << "): " << summary.outcome << " " << summary.outcome_detail
              << "\n";
    std::ofstream(out + "/metrics.json") << nlohmann::json{{"outcome", outcome}, {"outcome_detail", summary.outcome_detail}}
                                                .dump(2)
                                         << "\n";
    return 1;
  }
  {
    recorder::Recording rec(db, recorder::Recording::Mode::ReadWrite);
    rec.set_meta("scenario", s.name);
    rec.set_meta("mode", plan.lockstep ? "lockstep" : "realtime");
    rec.set_meta("deployment", plan.inproc ? "inproc" : plan.compose ? "composed" : "processes");
    rec.set_meta("transport", plan.inproc ? "inproc" : "dds");
    rec.set_meta("secured", plan.keystore.empty() ? "false" : "true");
    rec.set_meta("controller", s.controller);
    rec.set_meta("seed", std::to_string(s.seed));
    rec.set_meta("outcome", outcome);
    rec.set_meta("outcome_detail", summary.outcome_detail);
    rec.set_meta("wall_time_s", std::to_string(summary.wall_time_s));
    rec.set_meta("stepping_wall_s", std::to_string(summary.stepping_wall_s));
    rec.set_meta("stepping_sim_s", std::to_string(summary.stepping_sim_s));
    rec.set_meta("flightplan", s.flightplan);
    for (const auto& e : summary.events) rec.add_event(e.t_ns, e.kind, e.detail);
  }
  const int rc = report::finish_run(out, s, quiet, report);
  return s.record_mcap ? write_recording_mcap(out, rc) : rc;
}

void print_log_tail(const RunPlan& plan, const std::string& log) {
  constexpr std::size_t kLines = 20;
  std::ifstream in(plan.out_dir + "/" + log);
  std::vector<std::string> tail;
  for (std::string line; std::getline(in, line);) {
    tail.push_back(std::move(line));
    if (tail.size() > kLines) tail.erase(tail.begin());
  }
  std::cerr << "launch: the last " << tail.size() << " lines of " << log << ":\n";
  for (const auto& line : tail) std::cerr << "  | " << line << "\n";
}

}  // namespace swiftlet::launch
