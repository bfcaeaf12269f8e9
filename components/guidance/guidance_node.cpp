// The guidance process: copies the newest estimate, the flightplan and a peer's progress in,
// lets the Supervisor (supervisor.hpp) decide and run the controller, and publishes the attitude
// setpoint, the status and the health.

#include "components/entries.hpp"
#include "common/component.hpp"
#include "common/eigen_msg.hpp"
#include "common/ownership_arbiter.hpp"
#include "common/paths.hpp"
#include "common/rotations.hpp"
#include "common/time.hpp"
#include "components/guidance/mode_msg.hpp"
#include "components/guidance/controller.hpp"
#include "components/guidance/flightplan_file.hpp"
#include "components/guidance/flightplan_msg.hpp"
#include "components/guidance/guidance_node_params.hpp"
#include "components/guidance/mission.hpp"
#include "components/guidance/supervisor.hpp"
#include "vehicle/vehicle_file.hpp"

#include <chrono>
#include <fstream>
#include <cmath>
#include <mutex>
#include <optional>

namespace swiftlet::guidance {
namespace {

// The parameters with the guidance model built from the vehicle file (and the deliberate model
// error of guidance.model), and bangbang-comp's transition fit: explicit guidance.compensation
// keys, else the fit of that vehicle. Without either, bangbang-comp is refused.
template <class P>
bool at_defaults(const P& p) {
  YAML::Emitter given, none;
  given << params::dump(p);
  none << params::dump(P{});
  return std::string(given.c_str()) == none.c_str();
}

bool predicts_no_loss(const TransitionCompensationParams& c) { return at_defaults(c); }

// The PID gains: explicit guidance.pid keys, else the vehicle's tuning (`swiftlet tune-pid`),
// else the defaults, which were tuned on the Bebop and overshoot on vehicles with less drag.
void apply_pid_tuning(GuidanceNodeParams& p, const std::string& vehicle_path, ComponentContext& ctx) {
  const std::string file = p.pid_file.empty() ? vehicle::pid_tuning_path(vehicle_path) : resolve_deploy_path(p.pid_file);
  if (!at_defaults(p.guidance.pid)) {
    ctx.log->info("pid: gains from guidance.pid keys");
  } else if (std::ifstream(file).good()) {
    params::load_file(p.guidance.pid, file);
    ctx.log->info("pid: gains of this vehicle from {} (kp_pos_per_s {})", file, p.guidance.pid.kp_pos_per_s);
  } else if (!p.pid_file.empty()) {
    throw params::ParamError("key 'pid_file': " + file + " does not exist; allowed: a PID tuning file, e.g. made by "
                             "swiftlet tune-pid --vehicle " + p.vehicle_file + " -o FILE");
  } else {
    ctx.log->warn("pid: no tuning for this vehicle ({}): default gains, which may overshoot it; make them with "
                  "swiftlet tune-pid --vehicle {} --store", file, p.vehicle_file);
  }
}

GuidanceNodeParams with_vehicle(GuidanceNodeParams p, ComponentContext& ctx) {
  const std::string vehicle_path = resolve_deploy_path(p.vehicle_file);
  const vehicle::VehicleParams v = vehicle::load_vehicle_file(vehicle_path);
  if (const std::string err = p.guidance.vehicle.set_vehicle(v, p.guidance.model); !err.empty()) {
    throw params::ParamError("in group 'guidance': " + err);
  }
  ctx.log->info("{}; guidance model mass {} kg (mass_scale {}), drag {} kg/s (drag_scale {}), max tilt {} deg",
                vehicle::summary(p.vehicle_file, v), p.guidance.vehicle.mass_kg, p.guidance.model.mass_scale,
                p.guidance.vehicle.drag_coefficient_kgps, p.guidance.model.drag_scale, p.guidance.vehicle.max_tilt_deg);

  apply_pid_tuning(p, vehicle_path, ctx);

  const bool explicit_fit = !predicts_no_loss(p.guidance.compensation);
  const std::string fit = p.transition_file.empty() ? vehicle::transition_fit_path(vehicle_path)
                                                    : resolve_deploy_path(p.transition_file);
  if (explicit_fit) {
    ctx.log->info("bangbang-comp: transition models from guidance.compensation keys");
  } else if (std::ifstream(fit).good()) {
    params::load_file(p.guidance.compensation, fit);
    ctx.log->info("bangbang-comp: transition models of this vehicle from {}", fit);
  } else if (p.guidance.controller == "bangbang-comp") {
    throw params::ParamError(vehicle_path + ": bangbang-comp needs this vehicle's transition fit, and " + fit +
                             " does not exist; make it with: swiftlet fit-transition --generate runs/transition --count 300 "
                             "--vehicle " + p.vehicle_file + " --store" +
                             " (or fly bangbang or pid, or name a fit with guidance transition_file=FILE)");
  } else {
    ctx.log->info("no transition fit for this vehicle ({}): bangbang-comp is unavailable", fit);
  }
  return p;
}

SupervisorParams supervisor_params(const GuidanceNodeParams& p) {
  SupervisorParams sp;
  sp.guidance = p.guidance;
  sp.mission = p.mission;
  sp.untrusted = p.untrusted;
  sp.geofence = p.geofence;
  sp.state_timeout_s = p.state_timeout_s;
  sp.peer_wait_s = p.peer_wait_s;
  return sp;
}

SupervisedEstimate from_msg(const msg::StateEstimate& m) {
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

PeerProgress from_msg(const msg::GuidanceStatus& m) {
  return PeerProgress{m.plan_id(), m.waypoint_index(), m.lap(), m.flightplan_done(), m.writer().to_string()};
}

// Every flightplan waypoint that asks for bangbang-comp needs the vehicle's transition fit.
void check_compensation_available(const Flightplan& plan, const GuidanceNodeParams& p) {
  if (!predicts_no_loss(p.guidance.compensation)) return;
  for (std::size_t i = 0; i < plan.waypoints.size(); ++i) {
    if (plan.waypoints[i].controller == "bangbang-comp") {
      throw params::ParamError(p.flightplan_file + ": waypoint " + std::to_string(i) +
                               " asks for bangbang-comp, and this vehicle (" + p.vehicle_file +
                               ") has no transition fit; make it with swiftlet fit-transition --generate "
                               "runs/transition --count 300 --vehicle " + p.vehicle_file + " --store");
    }
  }
}

class GuidanceNode {
 public:
  GuidanceNode(ComponentContext& ctx, const GuidanceNodeParams& p)
      : ctx_(ctx), p_(with_vehicle(p, ctx)), supervisor_(supervisor_params(p_)), state_arbiter_(s_to_ns(p.loop.ownership_lease_s)) {
    if (!p.flightplan_file.empty()) {
      Flightplan plan = load_flightplan(resolve_deploy_path(p.flightplan_file));
      check_compensation_available(plan, p_);
      if (const PlanCheck c = supervisor_.offer_plan(std::move(plan)); !c.ok()) {
        throw params::ParamError(p.flightplan_file + ": refused: " + c.message);
      }
    }
    state_sub_ = ctx.node.subscriber(topics::kState);
    plan_sub_ = ctx.node.subscriber(topics::kFlightplan);
    setpoint_pub_ = ctx.node.publisher(topics::kAttitudeSetpoint, p.ownership_strength);
    status_pub_ = ctx.node.publisher(topics::kGuidanceStatus);
    if (supervisor_.listening()) {
      // Listening to peers is start-up work. The reader stays after it (no queue, so nothing to
      // drain): a loop may run on a DDS listener thread, where deleting a reader can deadlock.
      listening_ = true;
      peer_sub_ = ctx.node.subscriber(topics::kGuidanceStatus, 0);
      peer_sub_->on_sample([this](const msg::GuidanceStatus& st) {
        if (st.writer().to_string() == ctx_.node.name().substr(0, 31) || st.plan_id() == 0) return;
        std::lock_guard lock(peer_mutex_);
        if (listening_) heard_ = from_msg(st);
      });
    }
    // Each estimate is acted on once (the supervisor checks its seq), so a run per estimate is the rate.
    const LoopTrigger wake = add_loop(ctx.executor, "guidance", p.loop, [this](std::int64_t t) { tick(t); });
    if (p.loop.event()) state_sub_->on_sample([wake](const msg::StateEstimate&) { wake.fire(); });
    ctx.log->info("guidance at {} Hz, default controller {}, strength {}{}", p.loop.rate_hz, p.guidance.controller,
                  p.ownership_strength, p.flightplan_file.empty() ? "" : ", flightplan " + p.flightplan_file);
  }

 private:
  // A refused plan is counted by its rule and reported in the status and the health; the plan
  // flown (or none) stays.
  void take_flightplans() {
    plan_sub_->drain([&](const msg::Flightplan& m) {
      if (const PlanCheck c = supervisor_.offer_plan(guidance::from_msg(m)); !c.ok()) {
        ++plans_refused_;
        refused_plan_id_ = m.plan_id();
        refusal_ = c.message;
        ctx_.node.drops().add(topics::kFlightplan, std::string(to_string(c.rule)));
        ctx_.log->error("{}: flightplan {} refused: {}", topics::kFlightplan.name, m.plan_id(), c.message);
      }
    });
  }

  // The health detail, with the last refusal after it.
  std::string with_refusal(const std::string& detail) const {
    if (plans_refused_ == 0) return detail;
    return detail + "; refused flightplan " + std::to_string(refused_plan_id_) + ": " + refusal_;
  }

  // The newest status of another guidance (a hot standby flying the same flightplan).
  std::optional<PeerProgress> take_peer_status() {
    std::lock_guard lock(peer_mutex_);
    return listening_ ? heard_ : std::nullopt;
  }

  void stop_listening() {
    std::lock_guard lock(peer_mutex_);
    listening_ = false;
    heard_.reset();
  }

  void tick(std::int64_t now_ns) {
    take_flightplans();
    state_sub_->drain(
        [&](const msg::StateEstimate& e) { state_arbiter_.offer(e.writer().to_string(), e.strength(), now_ns, e); });
    const auto owner = state_arbiter_.owner(now_ns);
    if (!owner) {
      ctx_.health.set(msg::HEALTH_STARTING, "waiting for estimator/state");
      return;
    }
    const msg::StateEstimate& state = state_arbiter_.heard(*owner).sample;
    const auto t_start = std::chrono::steady_clock::now();
    const Step step = supervisor_.step(now_ns, from_msg(state), take_peer_status());
    const auto solve_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t_start);
    log_events(step.events);
    if (step.events.started_plan) stop_listening();
    switch (step.result) {
      case StepResult::Stale: ctx_.health.set(msg::HEALTH_DEGRADED, "estimator/state stale: no setpoints"); return;
      case StepResult::Repeated: return;  // each estimate once
      case StepResult::InvalidState: ctx_.node.drops().add(topics::kState, "nan"); return;
      case StepResult::WaitingForPlan:
        ctx_.health.set(msg::HEALTH_STARTING, with_refusal("waiting for mission/flightplan"));
        return;
      case StepResult::Command: break;
    }
    publish_setpoint(now_ns, state, step);
    publish_status(state, step, solve_ns.count());
    set_health(step.supervision);
  }

  void log_events(const StepEvents& ev) {
    const std::optional<Mission>& mission = supervisor_.mission();
    if (ev.started_plan) {
      ctx_.log->info("flying flightplan {}: {} waypoints, {} laps", mission->plan().id, mission->plan().waypoints.size(),
                     mission->plan().laps);
    }
    if (ev.resumed_from_peer) {
      ctx_.log->info("continuing at waypoint {} (lap {}) as {} reports", mission->index(), mission->lap(), ev.peer_writer);
    }
    if (ev.peer_out_of_plan) ctx_.node.drops().add(topics::kGuidanceStatus, "peer-progress-out-of-plan");
    if (ev.waypoint_changed) ctx_.log->info("waypoint {} (lap {})", mission->index(), mission->lap());
    if (ev.hold_started) {
      const Eigen::Vector3d& p = supervisor_.hold_p_W();
      ctx_.log->warn("estimate not trusted: holding at ({:.2f}, {:.2f}, {:.2f})", p.x(), p.y(), p.z());
    }
    if (ev.landing_started) ctx_.log->warn("estimate not trusted for {:.1f} s: landing", ev.held_s);
    if (ev.trust_returned) ctx_.log->info("estimate trusted again after {:.2f} s: resuming the flightplan", ev.held_s);
    if (ev.geofence_hold_started) {
      const Eigen::Vector3d& p = supervisor_.hold_p_W();
      ctx_.log->warn("geofence: the stop point reaches the fence; braking to hold at ({:.2f}, {:.2f}, {:.2f})", p.x(),
                     p.y(), p.z());
    }
  }

  void publish_setpoint(std::int64_t now_ns, const msg::StateEstimate& state, const Step& step) {
    const GuidanceOutput& out = step.out;
    const Eigen::Quaterniond q_sp = quaternion_from_rpy(out.roll_rad, out.pitch_rad, out.yaw_rad);
    msg::AttitudeSetpoint sp;
    sp.vehicle_id(static_cast<std::uint32_t>(p_.vehicle_id));
    sp.stamp_ns(static_cast<std::uint64_t>(now_ns));
    sp.origin_ns(state.origin_ns());
    sp.q_WB(to_array(q_sp));
    sp.thrust_n(out.thrust_n);
    sp.w_WB_B_ff(nan_array<3>());
    sp.source(std::string(step.controller));
    sp.writer(ctx_.node.name().substr(0, 31));
    sp.strength(static_cast<std::uint32_t>(p_.ownership_strength));
    setpoint_pub_->publish(sp);
  }

  void publish_status(const msg::StateEstimate& state, const Step& step, std::int64_t solve_ns) {
    const GuidanceStatus& s = step.out.status;
    const Mission& mission = *supervisor_.mission();
    const bool bang = s.mode == Mode::Accelerate || s.mode == Mode::Transition || s.mode == Mode::Brake;
    const bool landing = step.supervision == Supervision::Landing, holding = step.supervision == Supervision::Holding;
    const bool fence = step.supervision == Supervision::GeofenceHold;
    msg::GuidanceStatus st;
    st.stamp_ns(state.stamp_ns());
    st.origin_ns(state.origin_ns());
    st.controller(std::string(step.controller));
    st.writer(ctx_.node.name().substr(0, 31));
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
    st.plans_refused(plans_refused_);
    st.refused_plan_id(refused_plan_id_);
    st.refusal(refusal_.substr(0, 127));
    status_pub_->publish(st);
  }

  void set_health(Supervision supervision) {
    switch (supervision) {
      case Supervision::Landing: ctx_.health.set(msg::HEALTH_FAILSAFE, "estimate not trusted: landing"); return;
      case Supervision::Holding:
        ctx_.health.set(msg::HEALTH_FAILSAFE, "estimate not trusted (mocap outage): holding position");
        return;
      case Supervision::GeofenceHold:
        ctx_.health.set(msg::HEALTH_FAILSAFE, with_refusal("geofence: braked to hold inside the fence"));
        return;
      case Supervision::Flying:
        ctx_.health.set(msg::HEALTH_OK, with_refusal(supervisor_.mission()->done() ? "flightplan done: holding the last waypoint" : "flying"));
        return;
    }
  }

  ComponentContext& ctx_;
  GuidanceNodeParams p_;
  Supervisor supervisor_;
  OwnershipArbiter<msg::StateEstimate> state_arbiter_;  // which estimator is followed (hot standby)
  std::unique_ptr<Subscriber<msg::StateEstimate>> state_sub_;
  std::unique_ptr<Subscriber<msg::Flightplan>> plan_sub_;
  std::unique_ptr<Publisher<msg::AttitudeSetpoint>> setpoint_pub_;
  std::unique_ptr<Publisher<msg::GuidanceStatus>> status_pub_;
  std::unique_ptr<Subscriber<msg::GuidanceStatus>> peer_sub_;
  std::mutex peer_mutex_;
  bool listening_ = false;                // guarded by peer_mutex_ where the callback reads it
  std::optional<PeerProgress> heard_;     // guarded by peer_mutex_: newest progress of a peer
  std::uint32_t plans_refused_ = 0;       // flightplans refused on mission/flightplan
  std::uint32_t refused_plan_id_ = 0;     // plan_id of the last one refused
  std::string refusal_;                   // its rule and why (PlanCheck::message)
};

}  // namespace
}  // namespace swiftlet::guidance

namespace swiftlet {

int guidance_main(int argc, char** argv, Hosted* hosted) {
  return component_main<guidance::GuidanceNode, guidance::GuidanceNodeParams>(argc, argv, hosted, "guidance",
                                                                              "swiftlet guidance (bang-bang MPC or PID)");
}

}  // namespace swiftlet
