#include "tools/sim_flight.hpp"

#include "common/rotations.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace swiftlet::tools {
SimFlightConfig make_sim_flight_config(const sim::VehicleParams& vehicle, double max_tilt_deg,
                                       const std::string& controller) {
  SimFlightConfig c;
  c.vehicle = vehicle;
  c.vehicle.max_tilt_deg = max_tilt_deg;

  c.guidance.vehicle = guidance::VehicleParams::of(c.vehicle);
  c.guidance.controller = controller;

  const double tilt = max_tilt_deg * guidance::kDegToRad;
  c.indi.max_tilt_deg = std::acos(std::cos(tilt) * std::cos(tilt)) / guidance::kDegToRad;
  return c;
}

SimFlight::SimFlight(const SimFlightConfig& config)
    : config_(config), harness_(config), guidance_(guidance::make_controller(config.guidance)) {}

FlightSample SimFlight::step(const guidance::Target& target) {
  FlightSample out;
  out.t_s = time_s();
  harness_.step([&](const HarnessTick& tick) {
    const sim::PlantState& x = tick.truth;
    out.p_WB = x.p_WB;
    out.v_WB_W = x.v_WB_W;
    const guidance::GuidanceState gs = guidance::GuidanceState::from_quaternion(x.p_WB, x.v_WB_W, x.q_WB);
    out.roll_rad = gs.roll_rad;
    out.pitch_rad = gs.pitch_rad;
    out.yaw_rad = gs.yaw_rad;
    out.command = guidance_->update(gs, target, out.t_s);
    attitude::AttitudeSetpoint sp;
    sp.q_sp_WB = quaternion_from_rpy(out.command.roll_rad, out.command.pitch_rad, out.command.yaw_rad);
    sp.thrust_n = out.command.thrust_n;
    return sp;
  });
  return out;
}

std::vector<FlightSample> SimFlight::fly(const guidance::Target& target, double duration_s) {
  const auto n = static_cast<std::size_t>(std::max(0.0, std::round(duration_s * config_.control_rate_hz)));
  std::vector<FlightSample> trace;
  trace.reserve(n);
  for (std::size_t i = 0; i < n; ++i) trace.push_back(step(target));
  return trace;
}

LegMetrics measure_leg(const std::vector<FlightSample>& trace, const Eigen::Vector3d& p_start_WB,
                       const guidance::Target& target) {
  LegMetrics m;
  if (trace.empty()) return m;
  const Eigen::Vector3d leg = target.p_WT - p_start_WB;
  const Eigen::Vector3d u = leg.norm() > 1e-9 ? Eigen::Vector3d(leg.normalized()) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d v_desired = target.desired_speed_mps * u;
  // Signed along-track distance past the target: negative before the plane, positive beyond.
  auto past = [&](const FlightSample& s) { return (s.p_WB - target.p_WT).dot(u); };
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const double s = past(trace[i]);
    if (std::isnan(m.arrival_s)) {
      if (s < 0.0) continue;
      if (i == 0) {
        m.arrival_s = trace[0].t_s;
        m.velocity_error_mps = (trace[0].v_WB_W - v_desired).norm();
      } else {
        const double s0 = past(trace[i - 1]);
        const double f = s0 < s ? -s0 / (s - s0) : 1.0;
        m.arrival_s = trace[i - 1].t_s + f * (trace[i].t_s - trace[i - 1].t_s);
        const Eigen::Vector3d v = trace[i - 1].v_WB_W + f * (trace[i].v_WB_W - trace[i - 1].v_WB_W);
        m.velocity_error_mps = (v - v_desired).norm();
      }
    }
    m.overshoot_m = std::max(m.overshoot_m, s);
  }
  m.final_error_m = (trace.back().p_WB - target.p_WT).norm();
  m.final_speed_mps = trace.back().v_WB_W.norm();
  return m;
}

}  // namespace swiftlet::tools
