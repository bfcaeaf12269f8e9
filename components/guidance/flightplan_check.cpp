#include "components/guidance/flightplan_check.hpp"

#include <cmath>
#include <sstream>

namespace swiftlet::guidance {
namespace {

PlanCheck refuse(PlanRule rule, std::size_t index, const std::string& what) {
  PlanCheck c;
  c.rule = rule;
  c.waypoint = index;
  std::ostringstream s;
  s << to_string(rule);
  if (index != PlanCheck::npos) s << " at waypoint " << index;
  s << ": " << what;
  c.message = s.str();
  return c;
}

std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

std::string vec(const Eigen::Vector3d& p) { return "[" + num(p.x()) + ", " + num(p.y()) + ", " + num(p.z()) + "]"; }

PlanCheck check_plan_wide(const Flightplan& plan, const PlanLimits& limits) {
  if (plan.waypoints.empty()) return refuse(PlanRule::Empty, PlanCheck::npos, "the flightplan has no waypoints; allowed: 1 to " + std::to_string(limits.max_waypoints));
  if (plan.waypoints.size() > limits.max_waypoints) {
    return refuse(PlanRule::TooManyWaypoints, PlanCheck::npos,
                  std::to_string(plan.waypoints.size()) + " waypoints; allowed: 1 to " + std::to_string(limits.max_waypoints));
  }
  if (plan.laps < 1) return refuse(PlanRule::BadField, PlanCheck::npos, "laps is 0; allowed: at least 1");
  if (plan.loop_start >= plan.waypoints.size()) {
    return refuse(PlanRule::BadField, PlanCheck::npos,
                  "loop_start " + std::to_string(plan.loop_start) + " is not a waypoint; allowed: 0 to " +
                      std::to_string(plan.waypoints.size() - 1));
  }
  return {};
}

PlanCheck check_form(const Waypoint& w, std::size_t i) {
  if (!w.p_W.allFinite()) return refuse(PlanRule::NotFinite, i, "p_W " + vec(w.p_W) + " is not finite");
  if (!std::isfinite(w.speed_mps)) return refuse(PlanRule::NotFinite, i, "speed_mps " + num(w.speed_mps) + " is not finite");
  if (!std::isfinite(w.acceptance_radius_m)) {
    return refuse(PlanRule::NotFinite, i, "acceptance_radius_m " + num(w.acceptance_radius_m) + " is not finite");
  }
  if (std::isinf(w.heading_rad)) return refuse(PlanRule::NotFinite, i, "heading is infinite; allowed: finite, or NaN (keep)");
  if (w.speed_mps < 0.0) return refuse(PlanRule::BadField, i, "speed_mps " + num(w.speed_mps) + " is negative; allowed: >= 0");
  if (!(w.acceptance_radius_m > 0.0 && w.acceptance_radius_m <= 10.0)) {
    return refuse(PlanRule::BadField, i, "acceptance_radius_m " + num(w.acceptance_radius_m) + "; allowed: (0, 10]");
  }
  if (!w.controller.empty() && w.controller != "bangbang" && w.controller != "bangbang-comp" && w.controller != "pid") {
    return refuse(PlanRule::BadField, i, "controller '" + w.controller + "' is not allowed; allowed: bangbang, bangbang-comp, pid");
  }
  return {};
}

PlanCheck check_limits(const Waypoint& w, std::size_t i, const PlanLimits& limits) {
  if (w.p_W.z() > limits.ground_down_m) {
    return refuse(PlanRule::BelowGround, i,
                  "p_W " + vec(w.p_W) + " is " + num(w.p_W.z() - limits.ground_down_m) +
                      " m below the ground (NED down " + num(limits.ground_down_m) + " m); allowed: down <= " +
                      num(limits.ground_down_m));
  }
  if (!limits.fence.contains(w.p_W)) {
    return refuse(PlanRule::OutsideGeofence, i,
                  "p_W " + vec(w.p_W) + " is outside the geofence; allowed: from " + vec(limits.fence.min_W) + " to " +
                      vec(limits.fence.max_W) + " m (NED)");
  }
  if (w.speed_mps > limits.max_speed_mps) {
    return refuse(PlanRule::TooFast, i,
                  "speed_mps " + num(w.speed_mps) + " is above what the vehicle reaches; allowed: 0 to " +
                      num(limits.max_speed_mps) + " m/s");
  }
  return {};
}

}  // namespace

std::string_view to_string(PlanRule r) {
  switch (r) {
    case PlanRule::Ok: return "ok";
    case PlanRule::Empty: return "empty";
    case PlanRule::TooManyWaypoints: return "too-many-waypoints";
    case PlanRule::NotFinite: return "not-finite";
    case PlanRule::BelowGround: return "below-ground";
    case PlanRule::OutsideGeofence: return "outside-geofence";
    case PlanRule::TooFast: return "too-fast";
    case PlanRule::BadField: return "bad-field";
  }
  return "?";
}

PlanCheck check_flightplan(const Flightplan& plan, const PlanLimits& limits) {
  if (PlanCheck c = check_plan_wide(plan, limits); !c.ok()) return c;
  for (std::size_t i = 0; i < plan.waypoints.size(); ++i) {
    if (PlanCheck c = check_form(plan.waypoints[i], i); !c.ok()) return c;
    if (PlanCheck c = check_limits(plan.waypoints[i], i, limits); !c.ok()) return c;
  }
  return {};
}

std::string GeofenceParams::validate() const {
  for (int k = 0; k < 3; ++k) {
    if (!(min_m[k] < max_m[k])) {
      return "key 'max_m': element " + std::to_string(k) + " = " + num(max_m[k]) + " is not above min_m's " +
             num(min_m[k]) + "; allowed: max_m > min_m on every axis";
    }
  }
  return {};
}

}  // namespace swiftlet::guidance
