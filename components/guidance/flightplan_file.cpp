#include "components/guidance/flightplan_file.hpp"

#include "common/params.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <numbers>

namespace swiftlet::guidance {

namespace {

using params::ParamError;

template <class T>
T read(const YAML::Node& n, const std::string& key, const std::string& where, const char* what, T fallback) {
  const YAML::Node v = n[key];
  if (!v.IsDefined()) return fallback;
  try {
    return v.as<T>();
  } catch (const YAML::Exception&) {
    throw ParamError(where + ": key '" + key + "' must be " + what);
  }
}

void only_keys(const YAML::Node& n, std::initializer_list<const char*> keys, const std::string& where) {
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    bool known = false;
    std::string list;
    for (const char* allowed : keys) {
      known = known || k == allowed;
      list += (list.empty() ? "" : ", ") + std::string(allowed);
    }
    if (!known) throw ParamError(where + ": unknown key '" + k + "'; known keys: " + list);
  }
}

}  // namespace

Flightplan load_flightplan(const std::string& path) {
  const YAML::Node root = params::load_yaml_file(path, "flightplan");
  if (!root.IsMap()) throw ParamError(path + ": a flightplan is a map with keys id, laps, waypoints");
  only_keys(root, {"id", "laps", "loop_start", "waypoints"}, path);
  Flightplan plan;
  plan.id = read<std::uint32_t>(root, "id", path, "a non-negative integer", 1);
  plan.laps = read<std::uint32_t>(root, "laps", path, "an integer >= 1", 1);
  plan.loop_start = read<std::uint32_t>(root, "loop_start", path, "a waypoint index", 0);
  const YAML::Node wps = root["waypoints"];
  // An empty or overlong list is left to the rules (flightplan_check.hpp), which name it.
  if (!wps.IsSequence()) throw ParamError(path + ": key 'waypoints' must be a list of waypoints");
  for (std::size_t i = 0; i < wps.size(); ++i) {
    const std::string where = path + ": waypoints[" + std::to_string(i) + "]";
    const YAML::Node w = wps[i];
    if (!w.IsMap()) throw ParamError(where + " must be a map");
    only_keys(w, {"name", "p_W", "speed_mps", "acceptance_radius_m", "heading_deg", "controller"}, where);
    Waypoint wp;
    const YAML::Node p = w["p_W"];
    if (!p.IsSequence() || p.size() != 3) throw ParamError(where + ": key 'p_W' must be [north, east, down] in m");
    try {
      for (int k = 0; k < 3; ++k) wp.p_W[k] = p[static_cast<std::size_t>(k)].as<double>();
    } catch (const YAML::Exception&) {
      throw ParamError(where + ": key 'p_W' must be three numbers [north, east, down] in m");
    }
    wp.speed_mps = read<double>(w, "speed_mps", where, "a number of m/s", 0.0);
    wp.acceptance_radius_m = read<double>(w, "acceptance_radius_m", where, "a number of m", 0.5);
    const double heading_deg = read<double>(w, "heading_deg", where, "a number of degrees", std::nan(""));
    wp.heading_rad = heading_deg * std::numbers::pi / 180.0;
    wp.controller = read<std::string>(w, "controller", where, "one of bangbang, bangbang-comp, pid", "");
    plan.waypoints.push_back(wp);
  }
  if (const std::string err = plan.validate(); !err.empty()) throw ParamError(path + ": refused: " + err);
  return plan;
}

}  // namespace swiftlet::guidance
