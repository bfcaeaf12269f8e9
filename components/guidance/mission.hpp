#pragma once
// Waypoint sequencing: which waypoint of the flightplan is active, laps, and when one counts as
// reached. Eigen and the standard library only.

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace swiftlet::guidance {

struct Waypoint {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // m, target position in world (NED)
  double speed_mps = 0.0;                         // m/s, desired speed at the target; 0: end in rest
  double acceptance_radius_m = 0.5;               // m
  double heading_rad = std::numeric_limits<double>::quiet_NaN();  // rad; NaN keeps the current heading
  std::string controller;                         // variant for this leg; empty: the node's default
};

struct Flightplan {
  std::uint32_t id = 0;
  std::uint32_t laps = 1;                         // passes over waypoints[loop_start:], >= 1
  std::uint32_t loop_start = 0;                   // laps restart here; earlier waypoints (take-off) fly once
  std::vector<Waypoint> waypoints;
  /// "" when usable, else what is wrong: check_flightplan (flightplan_check.hpp) without limits.
  std::string validate() const;
};

struct MissionParams {
  double rest_speed_mps = 0.3;  // m/s, a rest waypoint is reached within its radius below this speed

  template <class V>
  void visit(V& v) {
    v.number("rest_speed_mps", rest_speed_mps, 0.01, 5.0,
             "m/s, a rest waypoint (speed 0) counts as reached inside its radius below this speed");
  }
};

/// Tracks progress through a flightplan. A waypoint with speed > 0 is reached inside its
/// acceptance radius or when the vehicle crosses the plane through it perpendicular to the leg
/// (so a near miss does not turn the vehicle around); a rest waypoint inside its radius and
/// below rest_speed_mps. After the last waypoint of the last lap the mission is done and the
/// last waypoint stays the target.
class Mission {
 public:
  Mission(Flightplan plan, const MissionParams& params, const Eigen::Vector3d& p_start_W);

  /// Continues where another guidance (a hot standby) reports the mission to be; false, and no
  /// change, when index or lap is outside the plan.
  bool resume(std::size_t index, std::uint32_t lap, bool done);

  /// Advances past every waypoint the state has reached; returns true when the active one changed.
  bool update(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB_W);

  const Waypoint& active() const { return plan_.waypoints[index_]; }
  /// Where the active leg starts: the previous waypoint, or the start position.
  const Eigen::Vector3d& leg_start() const { return leg_start_; }
  std::size_t index() const { return index_; }
  std::uint32_t lap() const { return lap_; }
  bool done() const { return done_; }
  const Flightplan& plan() const { return plan_; }

 private:
  bool reached(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& v_WB_W) const;

  Flightplan plan_;
  MissionParams params_;
  std::size_t index_ = 0;
  std::uint32_t lap_ = 0;
  bool done_ = false;
  Eigen::Vector3d leg_start_;
};

}  // namespace swiftlet::guidance
