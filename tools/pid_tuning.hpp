#pragma once
// The PID baseline's position gain for one vehicle: the stiffest gain whose rest-to-rest legs
// still barely overshoot, found by flying the legs in process (tools/sim_flight.hpp, true state).
// The thesis's PID barely overshoots (1-2 cm, Table III) and still arrives; gains tuned on the
// Bebop, whose drag brakes it, overshoot 0.3-0.5 m on low-drag vehicles, where braking
// saturates at the tilt limit. No DDS here; `swiftlet tune-pid` writes the result.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "components/guidance/mission.hpp"
#include "sim/vehicle_params.hpp"

namespace swiftlet::tools {

/// A rest-to-rest leg to tune on: from waypoint 0 to waypoint 1 of a flightplan.
struct TuningLeg {
  std::string name;
  guidance::Waypoint start;
  guidance::Waypoint target;
};

struct PidTuningOptions {
  double max_tilt_deg = 30.0;     // deg, the tilt the legs are flown at (the Table III primitives)
  double max_overshoot_m = 0.02;  // m, the largest overshoot allowed on any leg
  double min_gain_per_s = 1.0;    // 1/s, lower end of the search interval of kp_pos_per_s
  double max_gain_per_s = 3.0;    // 1/s, upper end: guidance's default (guidance::PidParams)
  double resolution_per_s = 0.01; // 1/s, the gain is a multiple of this
  double leg_duration_s = 8.0;    // s of flight per leg
  double arrival_tolerance_m = 0.05;  // m, arrived when this close (docs/metrics.md, arrival rule)

  /// "" when usable, else which option is out of range and what is allowed.
  std::string validate() const;
};

struct TunedLeg {
  std::string name;
  double arrival_s = 0.0;    // s, first time within arrival_tolerance_m of the target; NaN: never
  double overshoot_m = 0.0;  // m, along-track distance past the target
};

enum class PidTuningStatus {
  Tuned,          // the largest gain in the interval whose legs stay within max_overshoot_m
  AtUpperBound,   // max_gain_per_s itself stays within it (the vehicle brakes well enough)
  NoGainFits,     // even min_gain_per_s overshoots more: no gain in the interval is good enough
};

struct PidTuning {
  PidTuningStatus status = PidTuningStatus::NoGainFits;
  double kp_pos_per_s = 0.0;   // 1/s, the gain found (min_gain_per_s for NoGainFits)
  std::vector<TunedLeg> legs;  // the legs flown with that gain
  int flights = 0;             // -, legs flown by the search
};

/// Legs from flightplan files (waypoint 0 -> 1 of each); throws params::ParamError naming a
/// file without two waypoints or with a moving target.
std::vector<TuningLeg> tuning_legs(const std::vector<std::string>& flightplan_paths);

/// The search: bisection on kp_pos_per_s over multiples of resolution_per_s, each candidate
/// flying every leg. Assumes the overshoot grows with the gain, which holds while braking
/// saturates; the result's legs show the margin.
PidTuning tune_pid(const sim::VehicleParams& vehicle, const std::vector<TuningLeg>& legs,
                   const PidTuningOptions& options);

/// The YAML guidance reads beside the vehicle (guidance.pid keys), with `comment` as its header.
std::string pid_tuning_yaml(const PidTuning& tuning, const std::string& comment);

}  // namespace swiftlet::tools
