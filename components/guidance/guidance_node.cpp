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
#include "components/guidance/controller.hpp"
#include "components/guidance/flightplan_file.hpp"
#include "components/guidance/flightplan_msg.hpp"
#include "components/guidance/step_msgs.hpp"
#include "components/guidance/guidance_node_params.hpp"
#include "components/guidance/guidance_setup.hpp"
#include "components/guidance/mission.hpp"
#include "components/guidance/supervisor.hpp"

#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>

namespace swiftlet::guidance {
namespace {

PeerProgress from_msg(const msg::GuidanceStatus& m) {
  return PeerProgress{m.plan_id(), m.waypoint_index(), m.lap(), m.flightplan_done(), m.writer().to_string()};
}

SetupLog setup_log(ComponentContext& ctx) {
  return [&ctx](bool warn, const std::string& line) {
    if (warn) {
      ctx.log->warn("{}", line);
    } else {
      ctx.log->info("{}", line);
    }
  };
}

class GuidanceNode {
 public:
  GuidanceNode(ComponentContext& ctx, const GuidanceNodeParams& p)
      : ctx_(ctx), p_(with_vehicle(p, setup_log(ctx))), supervisor_(supervisor_params(p_)), state_arbiter_(s_to_ns(p.loop.ownership_lease_s)) {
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
        refusals_ = {refusals_.count + 1, m.plan_id(), c.message};
        ctx_.node.drops().add(topics::kFlightplan, std::string(to_string(c.rule)));
        ctx_.log->error("{}: flightplan {} refused: {}", topics::kFlightplan.name, m.plan_id(), c.message);
      }
    });
  }

  // The health detail, with the last refusal after it.
  std::string with_refusal(const std::string& detail) const {
    if (refusals_.count == 0) return detail;
    return detail + "; refused flightplan " + std::to_string(refusals_.plan_id) + ": " + refusals_.message;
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
    const Step step = supervisor_.step(now_ns, supervised_estimate(state), take_peer_status());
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
    msg::AttitudeSetpoint sp = setpoint_msg(step, now_ns, state.origin_ns(), ctx_.node.name(),
                                            static_cast<std::uint32_t>(p_.vehicle_id), p_.ownership_strength);
    setpoint_pub_->publish(sp);
  }

  void publish_status(const msg::StateEstimate& state, const Step& step, std::int64_t solve_ns) {
    msg::GuidanceStatus st = status_msg(step, *supervisor_.mission(), state, ctx_.node.name(), solve_ns, refusals_);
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
  PlanRefusals refusals_;                 // flightplans refused on mission/flightplan
};

}  // namespace
}  // namespace swiftlet::guidance

namespace swiftlet {

int guidance_main(int argc, char** argv, Hosted* hosted) {
  return component_main<guidance::GuidanceNode, guidance::GuidanceNodeParams>(argc, argv, hosted, "guidance",
                                                                              "swiftlet guidance (bang-bang MPC or PID)");
}

}  // namespace swiftlet
