#pragma once
// Run metrics after the thesis's Table III (docs/metrics.md has the definitions): per leg time
// of arrival, overshoot past the target afterwards, velocity error at arrival and closest
// approach; per lap its time and closest approach to each waypoint; per topic rate, loss (seq
// gaps) and latency; mocap-to-motor-command latency; handovers between hot-standby writers.
// No DDS participant: it reads and writes files only.

#include "tools/report/run_data.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace swiftlet::report {

/// Parameters of the leg metrics.
struct MetricParams {
  // A rest waypoint is arrived at when the vehicle first comes this close to it (or crosses the
  // plane through it), even if it stops short of the plane: PID approaches overdamped.
  double arrival_tolerance_m = 0.05;  // m

  template <class V>
  void visit(V& v) {
    v.number("arrival_tolerance_m", arrival_tolerance_m, 1e-4, 1.0,
             "m, a rest waypoint counts as arrived at within this distance of its target (or past its plane)");
  }
};

/// metrics.json for a run. A leg's time of arrival is null only when the waypoint was never
/// reached; its "no_arrival" then says why. Other fields that cannot be computed (a lockstep
/// latency) are null. Never throws on a recording that lacks topics; "no_legs" says why there
/// are no legs.
nlohmann::json compute_metrics(const RunData& run, const MetricParams& params = {});

/// The value at a path such as "legs[1].overshoot_m", "outcome" or "laps.length"; null if absent.
nlohmann::json metric_at(const nlohmann::json& metrics, const std::string& path);

/// What a person reads after a run: outcome, sim and wall time, the legs (for a circuit, the
/// legs before the first lap and those of the last lap) and the lap table, figures rounded with
/// their units and a dash with the reason where a figure is missing. Lines end in '\n'.
std::string format_summary(const nlohmann::json& metrics);

/// A leg's or lap's time-optimal references (docs/optimal.md), "a 1.41 s (x0.90), b 1.50 s
/// (x0.85)": a the guidance's model, b the plant's, each with the flown time over it; "" without.
std::string optimum_summary(const nlohmann::json& leg_or_lap);

/// A number rounded to `digits` decimals with its unit ("1.32 s"), or "-" for null.
std::string format_value(const nlohmann::json& v, int digits, const std::string& unit);

/// A path as a person would type it: lexically normal (no "deploy/.."), relative to the
/// current directory when inside it.
std::string display_path(const std::string& path);

}  // namespace swiftlet::report
