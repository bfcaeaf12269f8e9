#pragma once
// When a flight of a scenario ends, and how: the rules the launcher applies at every step, for
// processes and for an `--inproc` run alike.

#include "common/messages.hpp"
#include "tools/launch/scenario.hpp"

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>

namespace swiftlet::launch {

struct FlightEnd {
  std::string outcome;  // crashed, completed or timeout
  std::string detail;   // why, for the log and metrics.json's outcome_detail
};

/// The end of a flight of s at t_s s after it began: crashed (truth outside the arena, or a
/// touchdown faster than crash_speed_mps), completed (end: duration at timeout_s, or end:
/// flightplan settle_s after the flightplan was done), timeout; nullopt while it flies on.
/// truth: null before the first; done_for_s: s since the flightplan was done, < 0 before.
inline std::optional<FlightEnd> flight_end(const Scenario& s, const msg::GroundTruth* truth, double t_s,
                                           double done_for_s) {
  if (truth) {
    const auto& p = truth->p_WB();
    for (std::size_t i = 0; i < 3; ++i) {
      if (p[i] < s.arena_min[i] || p[i] > s.arena_max[i]) {
        return FlightEnd{"crashed", "left the arena at (" + std::to_string(p[0]) + ", " + std::to_string(p[1]) +
                                        ", " + std::to_string(p[2]) + ") m"};
      }
    }
    if (std::isfinite(truth->touchdown_speed_mps()) && truth->touchdown_speed_mps() > s.crash_speed_mps) {
      return FlightEnd{"crashed", "hit the ground at " + std::to_string(truth->touchdown_speed_mps()) + " m/s"};
    }
  }
  if (s.end == "duration" && t_s >= s.timeout_s) return FlightEnd{"completed", ""};
  if (s.end == "flightplan" && done_for_s >= 0.0 && done_for_s >= s.settle_s) return FlightEnd{"completed", ""};
  if (t_s >= s.timeout_s) {
    return FlightEnd{"timeout", "the flightplan was not done after " + std::to_string(s.timeout_s) + " s"};
  }
  return std::nullopt;
}

}  // namespace swiftlet::launch
