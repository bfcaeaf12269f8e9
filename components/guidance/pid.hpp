#pragma once
// The PID baseline of the thesis (Part I section VI-A): position -> velocity (limited) ->
// acceleration -> attitude, one set of gains for every manoeuvre, the same tilt limits as
// bang-bang. It also holds rest targets after bang-bang hands over.
// No DDS: Eigen and the standard library only; the node does the topics.

#include "components/guidance/altitude.hpp"
#include "components/guidance/leg.hpp"
#include "components/guidance/params.hpp"
#include "components/guidance/types.hpp"

namespace swiftlet::guidance {

class PidController {
 public:
  PidController(const PidParams& pid, const AltitudeParams& altitude, const VehicleParams& vehicle,
                double max_dt_s = 0.05);

  /// command = controller.update(state, target); t_s is the sample time (s), used for dt.
  GuidanceOutput update(const GuidanceState& state, const Target& target, double t_s);

  /// One step toward target with a given leg heading (rad) and step dt_s (s); for the handover
  /// from bang-bang, which owns the leg.
  GuidanceOutput step(const GuidanceState& state, const Target& target, double heading_rad, double dt_s);

  void reset();

 private:
  PidParams p_;
  VehicleParams v_;
  double max_dt_s_;
  AltitudeController altitude_;
  LegTracker leg_;
  Eigen::Vector2d integral_ = Eigen::Vector2d::Zero();      // m, integral of the velocity error (L)
  Eigen::Vector2d last_error_ = Eigen::Vector2d::Zero();    // m/s, previous velocity error (L)
  bool have_last_ = false;
  double last_t_s_ = 0.0;
  bool have_t_ = false;
};

/// Hover output for invalid input: level, hover thrust, yaw_rad (rad).
GuidanceOutput hold_output(const VehicleParams& v, double yaw_rad, Reason reason);

/// dt (s) between samples, clamped to [0, max_dt_s]; 0 for the first sample.
double clamp_dt(double t_s, double& last_t_s, bool& have_t, double max_dt_s);

}  // namespace swiftlet::guidance
