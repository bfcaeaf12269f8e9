#pragma once
// The one set of rules a flightplan must pass before it is flown: guidance checks it on the
// vehicle, `swiftlet launch` before it publishes and `swiftlet mission send` before it uploads.
// Eigen and the standard library only: no DDS, no files.
#include "components/guidance/mission.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>

namespace swiftlet::guidance {

/// At most this many waypoints: the bound of Flightplan.waypoints in idl/swiftlet/Flightplan.idl.
inline constexpr std::size_t kMaxWaypoints = 64;

/// Which rule a flightplan broke (Ok: none). to_string gives the name messages and tools use.
enum class PlanRule {
  Ok,
  Empty,              // no waypoints
  TooManyWaypoints,   // more than PlanLimits::max_waypoints
  NotFinite,          // a NaN or infinite position, speed or radius (heading NaN means "keep")
  BelowGround,        // down (z, NED) greater than the ground's
  OutsideGeofence,    // a waypoint outside the geofence box
  TooFast,            // speed_mps above what the vehicle can reach
  BadField,           // laps, loop_start, acceptance radius, speed sign or controller name not allowed
};
std::string_view to_string(PlanRule r);

/// An axis-aligned box in world (NED), m.
struct GeofenceBox {
  Eigen::Vector3d min_W = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  Eigen::Vector3d max_W = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  bool contains(const Eigen::Vector3d& p_W) const {
    return (p_W.array() >= min_W.array()).all() && (p_W.array() <= max_W.array()).all();
  }
};

/// What a flightplan is checked against. The defaults check the form only (no fence, no ground,
/// no speed limit beyond the 30 m/s every plan obeys).
struct PlanLimits {
  GeofenceBox fence;
  double ground_down_m = std::numeric_limits<double>::infinity();  // m, NED z of the ground; below it is z > this
  double max_speed_mps = 30.0;                                     // m/s, the fastest speed_mps allowed
  std::size_t max_waypoints = kMaxWaypoints;
};

/// The verdict: the rule broken, the waypoint (npos for the whole plan) and a message that names
/// both, the value and what is allowed.
struct PlanCheck {
  PlanRule rule = PlanRule::Ok;
  std::size_t waypoint = npos;
  std::string message;
  bool ok() const { return rule == PlanRule::Ok; }
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
};

/// Checks every rule, the plan-wide ones first, then waypoint by waypoint in order: the first
/// broken rule is returned.
PlanCheck check_flightplan(const Flightplan& plan, const PlanLimits& limits);

/// The geofence of guidance and of the launcher's arena: a box in NED (m). The launcher gives
/// guidance the scenario's arena unless its parameters name a geofence.
struct GeofenceParams {
  Eigen::Vector3d min_m{-50.0, -50.0, -30.0};  // m, [north, east, down] lower corner, NED
  Eigen::Vector3d max_m{50.0, 50.0, 0.5};      // m, upper corner
  double ground_down_m = 0.0;                  // m, NED down of the ground; a waypoint below it is refused
  bool enforce = true;                         // brake and hold when the vehicle would cross the fence in flight
  double margin_m = 0.2;                       // m, the hold is triggered this far before the stop point reaches the fence
  double reaction_s = 0.1;                     // s, flown on before braking acts, besides the tilt reversal

  GeofenceBox box() const { return GeofenceBox{min_m, max_m}; }
  std::string validate() const;

  template <class V>
  void visit(V& v) {
    v.vector("min_m", min_m, -1e6, 1e6, "m, [north, east, down] of the geofence's lower corner (NED)");
    v.vector("max_m", max_m, -1e6, 1e6, "m, [north, east, down] of the geofence's upper corner (NED)");
    v.number("ground_down_m", ground_down_m, -1e3, 1e3, "m, NED down of the ground: a waypoint below it (down greater) is refused");
    v.flag("enforce", enforce, "in flight, brake and hold inside when the stop point would reach the fence");
    v.number("margin_m", margin_m, 0.0, 10.0, "m, the in-flight hold starts this far before the stop point reaches the fence");
    v.number("reaction_s", reaction_s, 0.0, 2.0,
             "s, flown at the current speed before the brake takes effect, on top of the tilt reversal (2 max tilt / tilt rate)");
  }
};

}  // namespace swiftlet::guidance
