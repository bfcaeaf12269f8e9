#include "tools/optimal/gap.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "common/params.hpp"
#include "tools/optimal/flightplan_problems.hpp"

namespace swiftlet::optimal {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// Everything the optimum depends on, as text: the cache key, and stored beside the result so
// that a hash collision reads as a miss.
std::string key_text(const Problem& p, const vehicle::VehicleParams& v, const OptimalParams& s) {
  std::ostringstream k;
  k.precision(17);
  k << "level " << to_string(p.level) << "\nperiodic " << p.periodic << "\nheading " << p.heading_rad << "\ntilt "
    << p.max_tilt_deg << "\n";
  for (const auto& q : p.points) k << "point " << q.p_W.transpose() << " r " << q.acceptance_radius_m << "\n";
  if (p.v_start_W) k << "v_start " << p.v_start_W->transpose() << "\n";
  if (p.v_end_W) k << "v_end " << p.v_end_W->transpose() << "\n";
  vehicle::VehicleParams vc = v;
  OptimalParams sc = s;
  k << "vehicle\n" << YAML::Dump(params::dump(vc)) << "\nsettings\n" << YAML::Dump(params::dump(sc)) << "\n";
  return k.str();
}

std::string fnv1a_hex(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

Status status_named(const std::string& name) {
  for (Status s : {Status::Optimal, Status::Infeasible, Status::NotConverged, Status::MeshNotConverged,
                   Status::SolverFailed, Status::InvalidProblem}) {
    if (to_string(s) == name) return s;
  }
  return Status::SolverFailed;
}

json level_entry(const CachedOptimum& o, const json& flown_s) {
  const bool ok = o.status == Status::Optimal;
  json e{{"status", std::string(to_string(o.status))}};
  e["time_s"] = ok ? json(o.time_s) : json(nullptr);
  e["ratio"] = ok && flown_s.is_number() && o.time_s > 0.0 ? json(flown_s.get<double>() / o.time_s) : json(nullptr);
  if (!ok) e["message"] = o.message;
  return e;
}

}  // namespace

std::string default_cache_dir() {
  if (const char* dir = std::getenv("SWIFTLET_OPTIMAL_CACHE")) return std::string(dir) == "off" ? "" : dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::string(xdg) + "/swiftlet/optimal";
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.cache/swiftlet/optimal";
  return "";
}

CachedOptimum cached_solve(const Problem& p, const vehicle::VehicleParams& v, const OptimalParams& s,
                           const std::string& cache_dir) {
  const std::string key = key_text(p, v, s);
  const std::string file = cache_dir.empty() ? "" : cache_dir + "/" + fnv1a_hex(key) + ".json";
  if (!file.empty()) {
    std::ifstream in(file);
    if (in) {
      try {
        const json j = json::parse(in);
        if (j.at("key") == key) {
          CachedOptimum c;
          c.status = status_named(j.at("status"));
          c.message = j.at("message");
          c.time_s = j.at("time_s");
          c.leg_times_s = j.at("leg_times_s").get<std::vector<double>>();
          return c;
        }
      } catch (const json::exception&) {
        // A damaged entry is a miss; the solve below rewrites it.
      }
    }
  }
  const Solution sol = solve(p, v, s);
  CachedOptimum c{sol.status, sol.message, sol.time_s, sol.leg_times_s};
  if (!file.empty()) {
    std::error_code ec;
    fs::create_directories(cache_dir, ec);
    // Written aside and renamed, so that a report running beside another never reads half a file.
    const std::string tmp = file + ".tmp" + std::to_string(::getpid());
    std::ofstream(tmp) << json{{"key", key}, {"status", std::string(to_string(c.status))}, {"message", c.message},
                               {"time_s", c.time_s}, {"leg_times_s", c.leg_times_s}}
                              .dump();
    fs::rename(tmp, file, ec);
  }
  return c;
}

void add_gap(json& metrics, const GapInputs& in) {
  const auto& wps = in.plan.waypoints;
  const ModelLevel levels[] = {ModelLevel::PointMass, ModelLevel::RigidBody};
  auto solve_at = [&](Problem p) {
    p.max_tilt_deg = in.max_tilt_deg;
    return cached_solve(p, in.vehicle, in.params, in.cache_dir);
  };
  std::vector<CachedOptimum> laps;
  if (has_lap(in.plan) && wps.size() >= in.plan.loop_start + 2) {
    for (ModelLevel l : levels) laps.push_back(solve_at(lap_problem(in.plan, l)));
  }
  if (metrics.contains("legs") && metrics["legs"].is_array()) {
    for (json& leg : metrics["legs"]) {
      if (!leg["from"].is_number_integer() || !leg["to"].is_number_integer()) continue;
      const auto from = leg["from"].get<std::size_t>(), to = leg["to"].get<std::size_t>();
      if (from >= wps.size() || to >= wps.size() || from == to) continue;
      json entry;
      if (wps[from].speed_mps == 0.0 && wps[to].speed_mps == 0.0 && to == from + 1) {
        entry["kind"] = "rest-to-rest";
        for (ModelLevel l : levels) {
          entry[to_string(l)] = level_entry(solve_at(rest_leg_problem(in.plan, from, l)), leg["time_of_arrival_s"]);
        }
      } else if (!laps.empty() && from >= in.plan.loop_start && to >= in.plan.loop_start) {
        // The lap's share of this leg: the leg into waypoint `to` is the lap problem's leg to - loop_start.
        entry["kind"] = "lap-leg";
        for (std::size_t i = 0; i < laps.size(); ++i) {
          CachedOptimum share = laps[i];
          const std::size_t j = to - in.plan.loop_start;
          if (j < share.leg_times_s.size()) share.time_s = share.leg_times_s[j];
          entry[to_string(levels[i])] = level_entry(share, leg["time_of_arrival_s"]);
        }
      } else {
        continue;
      }
      leg["optimal"] = entry;
    }
  }
  if (!laps.empty() && metrics.contains("laps") && metrics["laps"].is_array()) {
    for (json& lap : metrics["laps"]) {
      json entry;
      for (std::size_t i = 0; i < laps.size(); ++i) entry[to_string(levels[i])] = level_entry(laps[i], lap["lap_time_s"]);
      lap["optimal"] = entry;
    }
  }
  metrics["optimal"] = {{"max_tilt_deg", in.max_tilt_deg}, {"cache", in.cache_dir}};
}

}  // namespace swiftlet::optimal
