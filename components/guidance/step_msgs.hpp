#pragma once
// Guidance's messages around one step of its supervisor: the estimate it takes in, the setpoint
// on guidance/attitude_setpoint and the status on guidance/status it puts out. The guidance node
// and an `--inproc` run (tools/inproc/) both use them, so that both say the same.
// For the node and the tools: the guidance libraries themselves never include it (no DDS types).

#include "common/eigen_msg.hpp"
#include "common/messages.hpp"
#include "common/rotations.hpp"
#include "components/guidance/mode_msg.hpp"
#include "components/guidance/supervisor.hpp"

#include <cmath>
#include <cstdint>
#include <string>

namespace swiftlet::guidance {

/// Flightplans refused on mission/flightplan so far, and the last one's rule.
struct PlanRefusals {
  std::uint32_t count = 0;    // -, plans refused
  std::uint32_t plan_id = 0;  // plan_id of the last one refused
  std::string message;        // its rule and why (PlanCheck::message)
};

/// estimator/state as the supervisor takes it.
inline SupervisedEstimate supervised_estimate(const msg::StateEstimate& m) {
  SupervisedEstimate e;
  e.stamp_ns = static_cast<std::int64_t>(m.stamp_ns());
  e.seq = m.seq();
  e.writer = m.writer().to_string();
  e.p_WB = to_eigen(m.p_WB());
  e.v_WB_W = to_eigen(m.v_WB_W());
  e.q_WB = to_quat(m.q_WB());
  e.position_trusted = m.position_trusted();
  return e;
}

/// The setpoint of step, taken at now_ns from the estimate of origin_ns; seq as in status_msg.
inline msg::AttitudeSetpoint setpoint_msg(const Step& step, std::int64_t now_ns, std::uint64_t origin_ns,
                                          const std::string& writer, std::uint32_t vehicle_id, std::int32_t strength) {
  const GuidanceOutput& out = step.out;
  msg::AttitudeSetpoint sp;
  sp.vehicle_id(vehicle_id);
  sp.stamp_ns(static_cast<std::uint64_t>(now_ns));
  sp.origin_ns(origin_ns);
  sp.q_WB(to_array(quaternion_from_rpy(out.roll_rad, out.pitch_rad, out.yaw_rad)));
  sp.thrust_n(out.thrust_n);
  sp.w_WB_B_ff(nan_array<3>());
  sp.source(std::string(step.controller));
  sp.writer(writer.substr(0, 31));
  sp.strength(static_cast<std::uint32_t>(strength));
  return sp;
}

/// The status of step (not WaitingForPlan: a mission exists) on state, written by writer; the
/// writer's seq is the caller's to set where no DDS writer numbers samples.
inline msg::GuidanceStatus status_msg(const Step& step, const Mission& mission, const msg::StateEstimate& state,
                                      const std::string& writer, std::int64_t solve_ns, const PlanRefusals& refusals) {
  const GuidanceStatus& s = step.out.status;
  const bool bang = s.mode == Mode::Accelerate || s.mode == Mode::Transition || s.mode == Mode::Brake;
  const bool landing = step.supervision == Supervision::Landing, holding = step.supervision == Supervision::Holding;
  const bool fence = step.supervision == Supervision::GeofenceHold;
  msg::GuidanceStatus st;
  st.stamp_ns(state.stamp_ns());
  st.origin_ns(state.origin_ns());
  st.controller(std::string(step.controller));
  st.writer(writer.substr(0, 31));
  st.estimate_writer(state.writer());
  st.mode(landing ? msg::GUIDANCE_LAND : holding || fence ? msg::GUIDANCE_HOLD : to_msg(s.mode));
  st.plan_id(mission.plan().id);
  st.waypoint_index(static_cast<std::uint32_t>(mission.index()));
  st.lap(mission.lap());
  st.flightplan_done(mission.done());
  st.saturated_axis(bang ? (s.axis == Axis::X ? 'x' : 'y') : ' ');
  st.switch_time_s(s.switch_time_s);
  st.arrival_time_s(s.arrival_time_s);
  st.saturation_angle_rad(bang ? s.saturation_angle_rad : std::nan(""));
  st.lateral_angle_rad(bang ? s.lateral_angle_rad : std::nan(""));
  st.evaluations(static_cast<std::uint32_t>(s.evaluations));
  st.solve_time_ns(static_cast<std::uint64_t>(solve_ns));
  st.reason(landing   ? "untrusted-landing"
            : holding ? "untrusted-hold"
            : fence   ? "geofence-hold"
                      : std::string(to_string(s.reason)).substr(0, 31));
  st.plans_refused(refusals.count);
  st.refused_plan_id(refusals.plan_id);
  st.refusal(refusals.message.substr(0, 127));
  return st;
}

}  // namespace swiftlet::guidance
