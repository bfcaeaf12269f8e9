#pragma once
// Loading a vehicle file (deploy/vehicles/*.yaml) for a component: every key is required, so a
// file says everything about its airframe and nothing falls back to another vehicle's value.

#include "common/params.hpp"
#include "vehicle/vehicle.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace swiftlet::vehicle {

namespace detail {

// Lists every declared key with what is allowed, for the "missing key" message.
struct KeyLister {
  struct Key {
    std::string name;
    std::string allowed;
  };
  std::vector<Key> keys;

  template <class T>
  void number(const std::string& key, T&, T min, T max, const char* doc) {
    keys.push_back({key, "a number in [" + params::detail::fmt(min) + ", " + params::detail::fmt(max) + "] (" + doc + ")"});
  }
  template <class Vec>
  void vector(const std::string& key, Vec& value, double min, double max, const char* doc) {
    keys.push_back({key, "a list of " + std::to_string(value.size()) + " numbers in [" + params::detail::fmt(min) + ", " +
                             params::detail::fmt(max) + "] (" + doc + ")"});
  }
};

}  // namespace detail

/// Loads and validates a vehicle file. Throws params::ParamError (components exit with code 2)
/// naming the file, the key and what is allowed, for a missing, unknown or out-of-range key and
/// for a vehicle that cannot fly (VehicleParams::validate).
inline VehicleParams load_vehicle_file(const std::string& path) {
  const YAML::Node root = params::load_yaml_file(path, "vehicle");
  VehicleParams v;
  {
    // Unknown keys first: a misspelt key is also a missing one, and its own name is the better hint.
    VehicleParams scratch;
    params::detail::Applier applier(root, path);
    bool visited = true;
    try {
      scratch.visit(applier);
    } catch (const params::ParamError&) {
      visited = false;  // a wrong type: apply_yaml below reports it
    }
    if (visited) applier.reject_unknown();
  }
  detail::KeyLister lister;
  v.visit(lister);
  for (const auto& k : lister.keys) {
    if (!root.IsMap() || !root[k.name].IsDefined()) {
      throw params::ParamError(path + ": key '" + k.name + "' is missing; every vehicle key is required; allowed: " +
                               k.allowed);
    }
  }
  params::apply_yaml(v, root, path);
  return v;
}

/// A file that belongs to a vehicle lives beside it: "<stem><suffix>"
/// (vehicles/bebop.yaml, ".transition.yaml" -> vehicles/bebop.transition.yaml).
inline std::string beside_vehicle(const std::string& vehicle_path, const std::string& suffix) {
  const std::string ext = ".yaml";
  const bool has_ext = vehicle_path.size() > ext.size() && vehicle_path.compare(vehicle_path.size() - ext.size(), ext.size(), ext) == 0;
  return (has_ext ? vehicle_path.substr(0, vehicle_path.size() - ext.size()) : vehicle_path) + suffix;
}

/// bangbang-comp's transition-loss fit of a vehicle (`swiftlet fit-transition --store`).
inline std::string transition_fit_path(const std::string& vehicle_path) {
  return beside_vehicle(vehicle_path, ".transition.yaml");
}

/// The PID baseline's gains for a vehicle (`swiftlet tune-pid --store`).
inline std::string pid_tuning_path(const std::string& vehicle_path) { return beside_vehicle(vehicle_path, ".pid.yaml"); }

/// One line for a component's start-up log: which file, and the facts a reader checks first.
inline std::string summary(const std::string& path, const VehicleParams& v) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "vehicle %s: mass %g kg, drag %g kg/s, hover rotor speed %.1f rad/s, max T/W %.2f",
                path.c_str(), v.mass_kg, v.drag_coefficient_kgps, v.hover_rotor_speed_radps(), v.max_thrust_to_weight());
  return buf;
}

}  // namespace swiftlet::vehicle
