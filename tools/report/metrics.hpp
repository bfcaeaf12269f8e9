#pragma once
// Run metrics after thesis Table III (docs/architecture.md, Run directory): per leg time of arrival
// (first crossing of the plane through the target perpendicular to the leg), overshoot (largest
// along-track distance past the target afterwards), velocity error at arrival and closest
// approach; per lap its time and closest approach to each waypoint; per topic rate, loss (seq
// gaps) and latency; mocap-to-motor-command latency.

#include "tools/report/run_data.hpp"

#include <nlohmann/json.hpp>

namespace swiftlet::report {

/// metrics.json for a run. Fields that cannot be computed (no arrival, a lockstep latency) are null.
nlohmann::json compute_metrics(const RunData& run);

/// The value at a path such as "legs[1].overshoot_m", "outcome" or "laps.length"; null if absent.
nlohmann::json metric_at(const nlohmann::json& metrics, const std::string& path);

}  // namespace swiftlet::report
