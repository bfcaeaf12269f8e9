#pragma once
// Leg bookkeeping shared by the controllers: a new leg starts whenever the target changes,
// and the leg's heading is frozen at its start (thesis: heading fixed during a manoeuvre).

#include <cmath>

#include "components/guidance/types.hpp"

namespace swiftlet::guidance {

class LegTracker {
 public:
  /// True when `target` starts a new leg; the heading is then fixed for it.
  bool update(const Target& target, const GuidanceState& state) {
    if (active_ && same(target, last_)) return false;
    active_ = true;
    last_ = target;
    if (std::isfinite(target.heading_rad)) {
      heading_rad_ = target.heading_rad;
    } else {
      const Eigen::Vector2d e = (target.p_WT - state.p_WB).head<2>();
      heading_rad_ = e.norm() > 1e-6 ? std::atan2(e.y(), e.x()) : state.yaw_rad;
    }
    return true;
  }
  void reset() { active_ = false; }
  /// Yaw of the leg frame L (rad).
  double heading_rad() const { return heading_rad_; }

 private:
  static bool same_number(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }
  static bool same(const Target& a, const Target& b) {
    return a.p_WT == b.p_WT && same_number(a.desired_speed_mps, b.desired_speed_mps) &&
           same_number(a.heading_rad, b.heading_rad) && same_number(a.acceptance_radius_m, b.acceptance_radius_m);
  }
  bool active_ = false;
  Target last_;
  double heading_rad_ = 0.0;
};

/// World (NED) horizontal vector expressed in the leg frame L of yaw heading_rad.
inline Eigen::Vector2d world_to_leg(const Eigen::Vector2d& x_W, double heading_rad) {
  const double c = std::cos(heading_rad);
  const double s = std::sin(heading_rad);
  return {c * x_W.x() + s * x_W.y(), -s * x_W.x() + c * x_W.y()};
}

/// Leg frame L vector expressed in world (NED).
inline Eigen::Vector2d leg_to_world(const Eigen::Vector2d& x_L, double heading_rad) {
  const double c = std::cos(heading_rad);
  const double s = std::sin(heading_rad);
  return {c * x_L.x() - s * x_L.y(), s * x_L.x() + c * x_L.y()};
}

}  // namespace swiftlet::guidance
