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

Eigen::Vector3d stop_point_W(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB_W, const GuidanceParams& g,
                             double reaction_s) {
  const Eigen::Vector3d v_h(v_WB_W.x(), v_WB_W.y(), 0.0);
  const double speed = v_h.norm();
  if (speed < kRestSpeedMps) return p_WB;
  const double d = speed * reaction_s +
                   braking_distance_m(speed, full_tilt_accel_mps2(g), g.vehicle.decay_rate_per_s());
  return p_WB + v_h / speed * d;
}

bool heading_through_fence(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB_W, const GuidanceParams& g,
                           const GeofenceParams& fence) {
  const Eigen::Vector3d stop = stop_point_W(p_WB, v_WB_W, g, fence.reaction_s);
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
