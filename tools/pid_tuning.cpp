#include "tools/pid_tuning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/params.hpp"
#include "components/guidance/flightplan_file.hpp"
#include "tools/sim_flight.hpp"

namespace swiftlet::tools {
namespace {

// s, the first tick within tolerance_m of p_WT (the arrival rule of docs/metrics.md); NaN if none.
double first_within(const std::vector<FlightSample>& trace, const Eigen::Vector3d& p_WT, double tolerance_m) {
  for (const FlightSample& f : trace) {
    if ((f.p_WB - p_WT).norm() <= tolerance_m) return f.t_s;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

struct Candidate {
  bool within = false;
  std::vector<TunedLeg> legs;
};

Candidate fly_legs(const sim::VehicleParams& vehicle, const std::vector<TuningLeg>& legs,
                   const PidTuningOptions& o, double kp_pos_per_s) {
  Candidate c;
  c.within = true;
  for (const TuningLeg& leg : legs) {
    SimFlightConfig config = make_sim_flight_config(vehicle, o.max_tilt_deg, "pid");
    config.guidance.pid.kp_pos_per_s = kp_pos_per_s;
    config.p_start_WB = leg.start.p_W;
    config.yaw_start_rad = std::isfinite(leg.start.heading_rad) ? leg.start.heading_rad : 0.0;
    guidance::Target target;
    target.p_WT = leg.target.p_W;
    target.desired_speed_mps = 0.0;
    target.acceptance_radius_m = leg.target.acceptance_radius_m;
    target.heading_rad = leg.target.heading_rad;
    SimFlight flight(config);
    const std::vector<FlightSample> trace = flight.fly(target, o.leg_duration_s);
    const LegMetrics m = measure_leg(trace, config.p_start_WB, target);
    const double arrival_s = first_within(trace, target.p_WT, o.arrival_tolerance_m);
    c.legs.push_back({leg.name, arrival_s, m.overshoot_m});
    // A leg that never arrives is as unusable as one that overshoots.
    c.within = c.within && std::isfinite(arrival_s) && m.overshoot_m <= o.max_overshoot_m;
  }
  return c;
}

}  // namespace

std::string PidTuningOptions::validate() const {
  auto bad = [](const char* key, double value, const char* allowed) {
    std::ostringstream s;
    s << key << ": " << value << " is out of range; allowed: " << allowed;
    return s.str();
  };
  if (!(max_tilt_deg >= 5.0 && max_tilt_deg <= 60.0)) return bad("--tilt-deg", max_tilt_deg, "5 to 60 deg");
  if (!(max_overshoot_m > 0.0 && max_overshoot_m <= 1.0)) return bad("--max-overshoot-m", max_overshoot_m, "(0, 1] m");
  if (!(resolution_per_s > 0.0 && resolution_per_s <= 1.0)) return bad("resolution_per_s", resolution_per_s, "(0, 1] 1/s");
  if (!(min_gain_per_s > 0.0 && min_gain_per_s < max_gain_per_s && max_gain_per_s <= 100.0)) {
    return bad("--min-gain/--max-gain", min_gain_per_s, "0 < min < max <= 100 1/s");
  }
  if (!(arrival_tolerance_m > 0.0 && arrival_tolerance_m <= 1.0)) {
    return bad("arrival_tolerance_m", arrival_tolerance_m, "(0, 1] m");
  }
  if (!(leg_duration_s >= 1.0 && leg_duration_s <= 60.0)) return bad("leg_duration_s", leg_duration_s, "1 to 60 s");
  return "";
}

std::vector<TuningLeg> tuning_legs(const std::vector<std::string>& flightplan_paths) {
  std::vector<TuningLeg> legs;
  for (const std::string& path : flightplan_paths) {
    const guidance::Flightplan plan = guidance::load_flightplan(path);
    if (plan.waypoints.size() < 2) {
      throw params::ParamError(path + ": a tuning leg needs waypoints 0 and 1 (rest to rest); it has " +
                               std::to_string(plan.waypoints.size()));
    }
    if (plan.waypoints[0].speed_mps != 0.0 || plan.waypoints[1].speed_mps != 0.0) {
      throw params::ParamError(path + ": waypoints 0 and 1 must have speed_mps 0 (a rest-to-rest leg)");
    }
    std::string name = path.substr(path.find_last_of('/') + 1);
    name = name.substr(0, name.rfind(".yaml"));
    legs.push_back({name, plan.waypoints[0], plan.waypoints[1]});
  }
  return legs;
}

PidTuning tune_pid(const sim::VehicleParams& vehicle, const std::vector<TuningLeg>& legs,
                   const PidTuningOptions& o) {
  // Gains as integer steps of the resolution, so the result is a clean, reproducible number.
  long lo = std::lround(o.min_gain_per_s / o.resolution_per_s);
  long hi = std::lround(o.max_gain_per_s / o.resolution_per_s);
  PidTuning t;
  auto fly = [&](long step) {
    t.flights += static_cast<int>(legs.size());
    return fly_legs(vehicle, legs, o, static_cast<double>(step) * o.resolution_per_s);
  };
  Candidate best = fly(hi);
  if (best.within) {
    t.status = PidTuningStatus::AtUpperBound;
    t.kp_pos_per_s = static_cast<double>(hi) * o.resolution_per_s;
    t.legs = best.legs;
    return t;
  }
  best = fly(lo);
  if (!best.within) {
    t.status = PidTuningStatus::NoGainFits;
    t.kp_pos_per_s = static_cast<double>(lo) * o.resolution_per_s;
    t.legs = best.legs;
    return t;
  }
  // Invariant: lo is within, hi is not.
  while (hi - lo > 1) {
    const long mid = lo + (hi - lo) / 2;
    Candidate c = fly(mid);
    if (c.within) {
      lo = mid;
      best = std::move(c);
    } else {
      hi = mid;
    }
  }
  t.status = PidTuningStatus::Tuned;
  t.kp_pos_per_s = static_cast<double>(lo) * o.resolution_per_s;
  t.legs = best.legs;
  return t;
}

std::string pid_tuning_yaml(const PidTuning& tuning, const std::string& comment) {
  std::ostringstream s;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) s << "# " << line << "\n";
  s << "kp_pos_per_s: " << tuning.kp_pos_per_s << "  # 1/s, velocity command per m of position error\n";
  return s.str();
}

}  // namespace swiftlet::tools
