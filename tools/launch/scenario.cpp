#include "tools/launch/scenario.hpp"
#include "tools/launch/run_plan.hpp"

#include "common/dds_node.hpp"
#include "common/params.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>

namespace swiftlet::launch {

namespace {

using params::ParamError;

void only_keys(const YAML::Node& n, const std::vector<std::string>& keys, const std::string& where) {
  if (!n.IsMap()) throw ParamError(where + " must be a map");
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
      std::string list;
      for (const auto& s : keys) list += (list.empty() ? "" : ", ") + s;
      throw ParamError(where + ": unknown key '" + k + "'; known keys: " + list);
    }
  }
}

template <class T>
T get(const YAML::Node& n, const std::string& key, const std::string& where, const std::string& what, T fallback) {
  const YAML::Node v = n[key];
  if (!v.IsDefined() || v.IsNull()) return fallback;
  try {
    return v.as<T>();
  } catch (const YAML::Exception&) {
    throw ParamError(where + ": key '" + key + "' must be " + what);
  }
}

std::string choice(const YAML::Node& n, const std::string& key, const std::string& where,
                   const std::vector<std::string>& allowed, const std::string& fallback) {
  const std::string v = get<std::string>(n, key, where, "text", fallback);
  if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    std::string list;
    for (const auto& s : allowed) list += (list.empty() ? "" : ", ") + s;
    throw ParamError(where + ": key '" + key + "': value '" + v + "' is not allowed; allowed: " + list);
  }
  return v;
}

double number(const YAML::Node& n, const std::string& key, const std::string& where, double min, double max, double fallback) {
  const double v = get<double>(n, key, where, "a number", fallback);
  if (!(v >= min && v <= max)) {
    throw ParamError(where + ": key '" + key + "': value " + std::to_string(v) + " is out of range; allowed: [" +
                     std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return v;
}

std::vector<std::string> overrides(const YAML::Node& n, const std::string& where) {
  std::vector<std::string> out;
  const YAML::Node s = n["set"];
  if (!s.IsDefined() || s.IsNull()) return out;
  if (!s.IsMap()) throw ParamError(where + ": key 'set' must be a map of parameter keys to values");
  for (const auto& kv : s) {
    YAML::Emitter e;
    e << YAML::Flow << kv.second;
    out.push_back(kv.first.as<std::string>() + "=" + e.c_str());
  }
  return out;
}

// The components: map (instance name -> executable, params, set, start, restart, transport).
void read_components(const YAML::Node& root, const std::string& path, Scenario& s) {
  const YAML::Node comps = root["components"];
  if (!comps.IsMap() || comps.size() == 0) {
    throw ParamError(path + ": key 'components' must be a map of instance names to {executable, params, set, start, restart, transport}");
  }
  for (const auto& kv : comps) {
    ComponentSpec c;
    c.name = kv.first.as<std::string>();
    const std::string where = path + ": components." + c.name;
    const YAML::Node n = kv.second.IsNull() ? YAML::Node(YAML::NodeType::Map) : kv.second;
    only_keys(n, {"executable", "params", "set", "start", "restart", "transport", "host"}, where);
    c.executable = choice(n, "executable", where, executable_names(), c.name);
    c.params = get<std::string>(n, "params", where, "a file path", "");
    c.set = overrides(n, where);
    c.start = get<bool>(n, "start", where, "true or false", true);
    c.restart = choice(n, "restart", where, {"never", "on-failure"}, "never");
    c.transport = choice(n, "transport", where, {"shm", "udp"}, s.transport);
    // The recorder is the launcher's: it records where the operator is.
    c.host = choice(n, "host", where, {"ground", "vehicle"}, c.executable == "recorder" ? "ground" : "vehicle");
    if (n["host"] && !s.hosts.split()) {
      throw ParamError(where + ": key 'host' needs the scenario's hosts: {ground: NETNS, vehicle: NETNS}");
    }
    s.components.push_back(c);
  }
  if (std::count_if(s.components.begin(), s.components.end(),
                    [](const auto& c) { return role_of(c.executable)->clock_master; }) != 1) {
    throw ParamError(path + ": components: exactly one component must be the plant (executable: plant)");
  }
  // A fixed DDS participant id each at start, the launcher's 0 and the recorder's among them.
  if (static_cast<int>(s.components.size()) + 2 > kMaxParticipantId) {
    throw ParamError(path + ": components: " + std::to_string(s.components.size()) + " components; allowed: at most " +
                     std::to_string(kMaxParticipantId - 2));
  }
}

// The faults: list, each naming components of s.
void read_faults(const YAML::Node& root, const std::string& path, Scenario& s) {
  std::set<std::string> names;
  for (const auto& c : s.components) names.insert(c.name);
  if (const YAML::Node faults = root["faults"]; faults.IsDefined()) {
    if (!faults.IsSequence()) throw ParamError(path + ": key 'faults' must be a list");
    for (std::size_t i = 0; i < faults.size(); ++i) {
      const std::string where = path + ": faults[" + std::to_string(i) + "]";
      only_keys(faults[i],
                {"at_s", "kill", "stop", "start", "restart", "swap", "to", "restart_after_s", "set", "link_down"}, where);
      Fault f;
      f.at_s = number(faults[i], "at_s", where, 0.0, 86400.0, 0.0);
      if (faults[i]["link_down"]) {
        if (faults[i].size() != (faults[i]["at_s"] ? 2u : 1u)) {
          throw ParamError(where + ": link_down: S takes at_s and nothing else");
        }
        if (s.hosts.link.empty()) {
          throw ParamError(where + ": link_down needs the scenario's hosts: {ground, vehicle, link: INTERFACE}");
        }
        f.kind = "link_down";
        f.link_down_s = number(faults[i], "link_down", where, 0.01, 60.0, 0.0);
        s.faults.push_back(f);
        continue;
      }
      for (const char* kind : {"kill", "stop", "start", "restart", "swap"}) {
        if (faults[i][kind]) {
          if (!f.kind.empty()) throw ParamError(where + ": one of kill, stop, start, restart, swap per fault");
          f.kind = kind;
          f.component = faults[i][kind].as<std::string>();
        }
      }
      if (faults[i]["set"]) {
        if (!f.kind.empty()) throw ParamError(where + ": one of kill, stop, start, restart, set per fault");
        f.kind = "set";
        const std::string a = faults[i]["set"].as<std::string>();
        const auto dot = a.find('.');
        const auto eq = a.find('=');
        if (dot == std::string::npos || eq == std::string::npos || dot > eq) {
          throw ParamError(where + ": set: '" + a + "' is not COMPONENT.KEY=VALUE (e.g. mocap.mocap.rate_hz=10)");
        }
        f.component = a.substr(0, dot);
        f.assignment = a.substr(dot + 1);
      }
      if (f.kind.empty()) {
        throw ParamError(where + ": needs one of kill, stop, start, restart, swap: COMPONENT or set: C.KEY=VALUE");
      }
      if (!names.count(f.component)) throw ParamError(where + ": no component named '" + f.component + "'");
      if (f.kind == "swap") {
        if (!faults[i]["to"]) throw ParamError(where + ": swap: " + f.component + " needs to: COMPONENT (the one that replaces it)");
        f.to = faults[i]["to"].as<std::string>();
        if (!names.count(f.to) || f.to == f.component) {
          throw ParamError(where + ": to: '" + f.to + "' must name another component of the scenario");
        }
      } else if (faults[i]["to"]) {
        throw ParamError(where + ": to: is only allowed with swap");
      }
      if (faults[i]["restart_after_s"]) f.restart_after_s = number(faults[i], "restart_after_s", where, 0.0, 86400.0, 0.0);
      s.faults.push_back(f);
    }
  }
}

// The hosts: map of the ground's and the vehicle's network namespaces and the link between them.
void read_hosts(const YAML::Node& root, const std::string& path, Scenario& s) {
  const YAML::Node h = root["hosts"];
  if (!h.IsDefined() || h.IsNull()) return;
  const std::string where = path + ": hosts";
  only_keys(h, {"ground", "vehicle", "link"}, where);
  s.hosts.ground = get<std::string>(h, "ground", where, "a network namespace name", "");
  s.hosts.vehicle = get<std::string>(h, "vehicle", where, "a network namespace name", "");
  s.hosts.link = get<std::string>(h, "link", where, "a network interface name", "");
  for (const std::string* ns : {&s.hosts.ground, &s.hosts.vehicle}) {
    if (ns->empty() || ns->find('/') != std::string::npos || *ns == "." || *ns == "..") {
      throw ParamError(where + ": ground and vehicle must both name a network namespace (ip netns list); got '" +
                       *ns + "'");
    }
  }
}

// The expect: map of metric paths to {min, max} or a value.
void read_expectations(const YAML::Node& root, const std::string& path, Scenario& s) {
  if (const YAML::Node expect = root["expect"]; expect.IsDefined()) {
    if (!expect.IsMap()) throw ParamError(path + ": key 'expect' must be a map of metric paths to {min, max} or a value");
    for (const auto& kv : expect) {
      Expectation e;
      e.metric = kv.first.as<std::string>();
      const std::string where = path + ": expect." + e.metric;
      if (kv.second.IsScalar()) {
        e.equals = kv.second.as<std::string>();
      } else {
        only_keys(kv.second, {"min", "max"}, where);
        if (kv.second["min"]) e.min = get<double>(kv.second, "min", where, "a number", 0.0);
        if (kv.second["max"]) e.max = get<double>(kv.second, "max", where, "a number", 0.0);
        if (!e.min && !e.max) throw ParamError(where + ": needs min, max or both");
      }
      s.expect.push_back(e);
    }
  }
}

}  // namespace

const ComponentSpec* Scenario::find(const std::string& component) const {
  for (const auto& c : components) {
    if (c.name == component) return &c;
  }
  return nullptr;
}

Scenario load_scenario(const std::string& path) {
  const YAML::Node root = params::load_yaml_file(path, "scenario");
  only_keys(root,
            {"description", "vehicle", "mode", "seed", "controller", "flightplan", "end", "timeout_s", "settle_s",
             "crash_speed_mps", "arena", "components", "faults", "expect", "transport", "record", "hosts", "discovery",
             "discovery_server", "secure"},
            path);
  Scenario s;
  s.path = path;
  s.name = std::filesystem::path(path).stem().string();
  s.description = get<std::string>(root, "description", path, "text", "");
  s.vehicle = get<std::string>(root, "vehicle", path, "a file path", s.vehicle);
  s.mode = choice(root, "mode", path, {"lockstep", "realtime"}, s.mode);
  s.seed = get<std::uint64_t>(root, "seed", path, "a non-negative integer", s.seed);
  s.controller = choice(root, "controller", path, {"bangbang", "bangbang-comp", "pid"}, s.controller);
  s.transport = choice(root, "transport", path, {"shm", "udp"}, s.transport);
  s.flightplan = get<std::string>(root, "flightplan", path, "a file path", "");
  if (s.flightplan.empty()) throw ParamError(path + ": key 'flightplan' is required (a file in deploy/flightplans/)");
  s.end = choice(root, "end", path, {"flightplan", "duration"}, s.end);
  s.timeout_s = number(root, "timeout_s", path, 0.1, 86400.0, s.timeout_s);
  s.settle_s = number(root, "settle_s", path, 0.0, 600.0, s.settle_s);
  s.crash_speed_mps = number(root, "crash_speed_mps", path, 0.1, 100.0, s.crash_speed_mps);
  if (const YAML::Node rec = root["record"]; rec.IsDefined() && !rec.IsNull()) {
    only_keys(rec, {"mcap"}, path + ": record");
    s.record_mcap = get<bool>(rec, "mcap", path + ": record", "true or false", false);
  }
  if (const YAML::Node a = root["arena"]; a.IsDefined()) {
    only_keys(a, {"min", "max"}, path + ": arena");
    for (const char* key : {"min", "max"}) {
      const YAML::Node v = a[key];
      if (!v.IsSequence() || v.size() != 3) throw ParamError(path + ": arena." + key + " must be [north, east, down] in m");
      for (std::size_t i = 0; i < 3; ++i) (std::string(key) == "min" ? s.arena_min : s.arena_max)[i] = v[i].as<double>();
    }
  }

  read_hosts(root, path, s);
  s.discovery = choice(root, "discovery", path, {"multicast", "server"}, s.discovery);
  s.discovery_server = get<std::string>(root, "discovery_server", path, "IPv4:PORT", s.discovery_server);
  {
    unsigned a = 0, b = 0, c = 0, d = 0, port = 0;
    char end = 0;
    if (std::sscanf(s.discovery_server.c_str(), "%u.%u.%u.%u:%u%c", &a, &b, &c, &d, &port, &end) != 5 || a > 255 ||
        b > 255 || c > 255 || d > 255 || port < 1 || port > 65535) {
      throw ParamError(path + ": key 'discovery_server': value '" + s.discovery_server +
                       "' is not allowed; allowed: IPv4:PORT, e.g. 10.77.0.1:11811");
    }
  }
  s.secure = get<std::string>(root, "secure", path, "a keystore directory (swiftlet keys create)", "");
  read_components(root, path, s);
  read_faults(root, path, s);
  read_expectations(root, path, s);
  return s;
}

}  // namespace swiftlet::launch
