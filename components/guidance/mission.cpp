#include "components/guidance/mission.hpp"

#include "components/guidance/flightplan_check.hpp"

#include <cmath>

namespace swiftlet::guidance {

std::string Flightplan::validate() const { return check_flightplan(*this, PlanLimits{}).message; }

Mission::Mission(Flightplan plan, const MissionParams& params, const Eigen::Vector3d& p_start_W)
    : plan_(std::move(plan)), params_(params), leg_start_(p_start_W) {}

bool Mission::resume(std::size_t index, std::uint32_t lap, bool done) {
  if (index >= plan_.waypoints.size() || lap >= plan_.laps) return false;
  if (lap > 0 && index < plan_.loop_start) return false;  // the fly-once part is behind a lap > 0
  if (index > 0) leg_start_ = plan_.waypoints[index - 1].p_W;
  if (index == plan_.loop_start && lap > 0) leg_start_ = plan_.waypoints.back().p_W;
  index_ = index;
  lap_ = lap;
  done_ = done;
  return true;
}

bool Mission::reached(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB_W) const {
  const Waypoint& w = active();
  const double distance = (p_WB - w.p_W).norm();
  if (w.speed_mps <= 0.0) return distance < w.acceptance_radius_m && v_WB_W.norm() < params_.rest_speed_mps;
  if (distance < w.acceptance_radius_m) return true;
  const Eigen::Vector3d leg = w.p_W - leg_start_;
  if (leg.norm() < 1e-6) return false;
  return (p_WB - w.p_W).dot(leg.normalized()) > 0.0;
}

bool Mission::update(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB_W) {
  bool changed = false;
  // One waypoint per update at most, so the event order stays visible in the recording.
  if (!done_ && reached(p_WB, v_WB_W)) {
    const bool last = index_ + 1 == plan_.waypoints.size();
    if (last && lap_ + 1 >= plan_.laps) {
      done_ = true;
    } else {
      leg_start_ = active().p_W;
      if (last) {
        index_ = plan_.loop_start;
        ++lap_;
      } else {
        ++index_;
      }
      changed = true;
    }
  }
  return changed;
}

}  // namespace swiftlet::guidance
