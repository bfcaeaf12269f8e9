#include "components/guidance/plan_limits.hpp"

#include "components/guidance/prediction.hpp"

#include <algorithm>
#include <cmath>

namespace swiftlet::guidance {
namespace {

// Below this horizontal speed the vehicle is at rest for the fence.
constexpr double kRestSpeedMps = 0.05;

double full_tilt_accel_mps2(const GuidanceParams& g) {
  return accel_x_from_tilt(g.vehicle.max_tilt_rad(), g.vehicle.gravity_mps2);
}

}  // namespace

double max_reachable_speed_mps(const GuidanceParams& g) {
  return g.bangbang.max_speed_fraction * full_tilt_accel_mps2(g) / g.vehicle.decay_rate_per_s();
}

PlanLimits plan_limits(const GuidanceParams& guidance, const GeofenceParams& fence) {
  PlanLimits l;
  l.fence = fence.box();
  l.ground_down_m = fence.ground_down_m;
  l.max_speed_mps = std::min(30.0, max_reachable_speed_mps(guidance));
  return l;
}

double tilt_along_motion_deg(const Eigen::Vector3d& v_WB_W, const Eigen::Vector3d& thrust_W) {
  const Eigen::Vector2d v_h = v_WB_W.head<2>();
  if (v_h.norm() < kRestSpeedMps) return 0.0;
  return std::atan2(thrust_W.head<2>().dot(v_h.normalized()), -thrust_W.z()) / kDegToRad;
}

double reaction_allowance_s(const GuidanceParams& g, const GeofenceParams& fence, double tilt_along_deg) {
  const double rate = g.vehicle.max_tilt_rate_degps, tilt = g.vehicle.max_tilt_deg;
  const double to_turn_deg = std::clamp(tilt_along_deg + tilt, 0.0, 2.0 * tilt);
  return fence.reaction_s + (std::isfinite(rate) && rate > 0.0 ? to_turn_deg / rate : 0.0);
}

Eigen::Vector3d stop_point_W(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB_W, const GuidanceParams& g,
                             double reaction_s) {
  const Eigen::Vector3d v_h(v_WB_W.x(), v_WB_W.y(), 0.0);
  const double speed = v_h.norm();
  if (speed < kRestSpeedMps) return p_WB;
  const double d = speed * reaction_s +
                   braking_distance_m(speed, full_tilt_accel_mps2(g), g.vehicle.decay_rate_per_s());
  return p_WB + v_h / speed * d;
}

bool heading_through_fence(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB_W, const Eigen::Vector3d& thrust_W,
                           const GuidanceParams& g, const GeofenceParams& fence) {
  const double allowance_s = reaction_allowance_s(g, fence, tilt_along_motion_deg(v_WB_W, thrust_W));
  const Eigen::Vector3d stop = stop_point_W(p_WB, v_WB_W, g, allowance_s);
  for (int k = 0; k < 2; ++k) {
    if (v_WB_W[k] > kRestSpeedMps && stop[k] > fence.max_m[k] - fence.margin_m) return true;
    if (v_WB_W[k] < -kRestSpeedMps && stop[k] < fence.min_m[k] + fence.margin_m) return true;
  }
  return false;
}

Eigen::Vector3d hold_point_inside_W(const Eigen::Vector3d& stop_W, const GeofenceParams& fence) {
  Eigen::Vector3d p = stop_W;
  for (int k = 0; k < 2; ++k) {
    const double lo = fence.min_m[k] + fence.margin_m, hi = fence.max_m[k] - fence.margin_m;
    p[k] = lo <= hi ? std::clamp(p[k], lo, hi) : 0.5 * (fence.min_m[k] + fence.max_m[k]);
  }
  return p;
}

}  // namespace swiftlet::guidance
