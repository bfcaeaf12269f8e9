#pragma once
// The gap to the time-optimal reference in a run's metrics.json (docs/optimal.md, The gap in
// every report): each rest-to-rest leg and each lap gains its minimum time under both model
// levels and the flown time over it. Solves are cached on disk by problem, vehicle and solver
// settings, so a report re-solves only geometry it has not seen.
// No DDS participant: it reads and writes files only.

#include <nlohmann/json.hpp>

#include <string>

#include "components/guidance/mission.hpp"
#include "tools/optimal/problem.hpp"

namespace swiftlet::optimal {

/// The optimum of a problem from the cache directory, solved and stored there when absent. An
/// empty directory solves every time. A solution that is not Optimal is cached too: it is as
/// deterministic as an optimum.
struct CachedOptimum {
  Status status = Status::InvalidProblem;
  std::string message;
  double time_s = 0.0;
  std::vector<double> leg_times_s;
};
CachedOptimum cached_solve(const Problem& p, const vehicle::VehicleParams& v, const OptimalParams& s,
                           const std::string& cache_dir);

/// The cache directory: SWIFTLET_OPTIMAL_CACHE, else $XDG_CACHE_HOME/swiftlet/optimal, else
/// ~/.cache/swiftlet/optimal; "" (no cache) when SWIFTLET_OPTIMAL_CACHE is "off".
std::string default_cache_dir();

struct GapInputs {
  guidance::Flightplan plan;
  vehicle::VehicleParams vehicle;
  double max_tilt_deg = 0.0;   // deg, the guidance's tilt limit in the run; 0: the vehicle's
  OptimalParams params;
  std::string cache_dir;
};

/// Adds "optimal" to each leg between two rest waypoints and to each lap of metrics (keys
/// "legs", "laps"), per level: {"time_s", "ratio" (flown / optimal), "status"}, time and ratio
/// null unless the status is optimal; and metrics["optimal"] with the inputs.
void add_gap(nlohmann::json& metrics, const GapInputs& in);

}  // namespace swiftlet::optimal
