#include "tools/optimal/flightplan_problems.hpp"

#include <cmath>

namespace swiftlet::optimal {
namespace {

// The heading the problem holds: the first waypoint's that sets one (the shipped plans fly
// north throughout), else north.
double plan_heading_rad(const guidance::Flightplan& plan) {
  for (const auto& w : plan.waypoints) {
    if (std::isfinite(w.heading_rad)) return w.heading_rad;
  }
  return 0.0;
}

}  // namespace

bool has_lap(const guidance::Flightplan& plan) { return plan.laps > 1 || plan.loop_start > 0; }

Problem lap_problem(const guidance::Flightplan& plan, ModelLevel level) {
  Problem p;
  p.level = level;
  p.periodic = true;
  p.heading_rad = plan_heading_rad(plan);
  const auto& last = plan.waypoints.back();
  p.points.push_back({last.p_W, last.acceptance_radius_m});
  for (std::size_t i = plan.loop_start; i < plan.waypoints.size(); ++i) {
    p.points.push_back({plan.waypoints[i].p_W, plan.waypoints[i].acceptance_radius_m});
  }
  return p;
}

Problem chain_problem(const guidance::Flightplan& plan, ModelLevel level) {
  Problem p;
  p.level = level;
  p.heading_rad = plan_heading_rad(plan);
  p.v_start_W = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < plan.waypoints.size(); ++i) {
    const auto& w = plan.waypoints[i];
    const bool rest = i == 0 || w.speed_mps == 0.0;
    p.points.push_back({w.p_W, rest ? 0.0 : w.acceptance_radius_m});
  }
  if (plan.waypoints.back().speed_mps == 0.0) p.v_end_W = Eigen::Vector3d::Zero();
  return p;
}

Problem rest_leg_problem(const guidance::Flightplan& plan, std::size_t i, ModelLevel level) {
  Problem p;
  p.level = level;
  p.heading_rad = plan_heading_rad(plan);
  p.points = {{plan.waypoints.at(i).p_W, 0.0}, {plan.waypoints.at(i + 1).p_W, 0.0}};
  p.v_start_W = Eigen::Vector3d::Zero();
  p.v_end_W = Eigen::Vector3d::Zero();
  return p;
}

std::vector<double> suggested_speeds(const guidance::Flightplan& plan, const Solution& lap) {
  std::vector<double> speeds;
  for (const auto& w : plan.waypoints) speeds.push_back(w.speed_mps);
  // Pass point j of the lap (j >= 1) is waypoint loop_start + j - 1, entered from the one before.
  const std::size_t n = plan.waypoints.size();
  for (std::size_t j = 1; j < lap.pass_velocity_W.size() && plan.loop_start + j - 1 < n; ++j) {
    const std::size_t i = plan.loop_start + j - 1;
    const std::size_t from = i == plan.loop_start ? n - 1 : i - 1;
    Eigen::Vector3d leg = plan.waypoints[i].p_W - plan.waypoints[from].p_W;
    if (lap.pass_velocity_W[j].z() == 0.0) leg.z() = 0.0;  // the point-mass model is horizontal
    const double along = leg.norm() > 0.0 ? lap.pass_velocity_W[j].dot(leg.normalized()) : 0.0;
    speeds[i] = std::round(std::max(0.0, along) * 100.0) / 100.0;
  }
  return speeds;
}

}  // namespace swiftlet::optimal
