// The guidance process: copies the newest estimate and the flightplan in, advances the mission,
// calls the controller of the active leg and publishes the attitude setpoint and the status.

#include "components/entries.hpp"
#include "common/component.hpp"
#include "common/eigen_msg.hpp"
#include "common/ownership_arbiter.hpp"
#include "common/paths.hpp"
#include "common/rotations.hpp"
#include "common/time.hpp"
#include "components/guidance/controller.hpp"
#include "components/guidance/flightplan_file.hpp"
#include "components/guidance/guidance_node_params.hpp"
#include "components/guidance/mission.hpp"
#include "vehicle/vehicle_file.hpp"

#include <chrono>
#include <fstream>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>

namespace swiftlet::guidance {
namespace {

Flightplan from_msg(const msg::Flightplan& m) {
  Flightplan p;
  p.id = m.plan_id();
  p.laps = m.laps();
  p.loop_start = m.loop_start();
  for (const auto& w : m.waypoints()) {
    Waypoint wp;
    wp.p_W = to_eigen(w.p_W());
    wp.speed_mps = w.speed_mps();
    wp.acceptance_radius_m = w.acceptance_radius_m();
    wp.heading_rad = w.heading_rad();
    wp.controller = w.controller();
    p.waypoints.push_back(wp);
  }
  return p;
}

msg::GuidanceMode to_msg(Mode m) {
  switch (m) {
    case Mode::Accelerate: return msg::GUIDANCE_ACCELERATE;
    case Mode::Transition: return msg::GUIDANCE_TRANSITION;
    case Mode::Brake: return msg::GUIDANCE_BRAKE;
    case Mode::Pid: return msg::GUIDANCE_PID;
    case Mode::Hold: return msg::GUIDANCE_HOLD;
  }
  return msg::GUIDANCE_HOLD;
}

// The parameters with the guidance model built from the vehicle file (and the deliberate model
// error of guidance.model), and bangbang-comp's transition fit: explicit guidance.compensation
// keys, else the fit of that vehicle. Without either, bangbang-comp is refused.
bool predicts_no_loss(const TransitionCompensationParams& c) {
  YAML::Emitter given, none;
  given << params::dump(c);
  none << params::dump(TransitionCompensationParams{});
  return std::string(given.c_str()) == none.c_str();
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

class GuidanceNode {
 public:
  GuidanceNode(ComponentContext& ctx, const GuidanceNodeParams& p)
      : ctx_(ctx), p_(with_vehicle(p, ctx)), state_arbiter_(s_to_ns(p.loop.ownership_lease_s)) {
    for (const char* variant : {"bangbang", "bangbang-comp", "pid"}) {
      GuidanceParams gp = p_.guidance;
      gp.controller = variant;
      controllers_[variant] = make_controller(gp);
    }
    if (!p.flightplan_file.empty()) pending_ = load_flightplan(resolve_deploy_path(p.flightplan_file));
    if (pending_ && predicts_no_loss(p_.guidance.compensation)) {
      for (std::size_t i = 0; i < pending_->waypoints.size(); ++i) {
        if (pending_->waypoints[i].controller == "bangbang-comp") {
          throw params::ParamError(p.flightplan_file + ": waypoint " + std::to_string(i) +
                                   " asks for bangbang-comp, and this vehicle (" + p.vehicle_file +
                                   ") has no transition fit; make it with swiftlet fit-transition --generate "
                                   "runs/transition --count 300 --vehicle " + p.vehicle_file + " --store");
        }
      }
    }
    state_sub_ = ctx.node.subscriber(topics::kState);
    plan_sub_ = ctx.node.subscriber(topics::kFlightplan);
    setpoint_pub_ = ctx.node.publisher(topics::kAttitudeSetpoint, p.ownership_strength);
    status_pub_ = ctx.node.publisher(topics::kGuidanceStatus);
    if (p.peer_wait_s > 0.0) {
      // Listening to peers is start-up work. The reader stays after it (no queue, so nothing to
      // drain): a loop may run on a DDS listener thread, where deleting a reader can deadlock.
      listening_ = true;
      peer_sub_ = ctx.node.subscriber(topics::kGuidanceStatus, 0);
      peer_sub_->on_sample([this](const msg::GuidanceStatus& st) {
        if (st.writer().to_string() == ctx_.node.name().substr(0, 31) || st.plan_id() == 0) return;
        std::lock_guard lock(peer_mutex_);
        if (listening_) heard_ = st;
      });
    }
    // Each estimate is acted on once (tick() checks its seq), so a run per estimate is the rate.
    const LoopTrigger wake = add_loop(ctx.executor, "guidance", p.loop, [this](std::int64_t t) { tick(t); });
    if (p.loop.event()) state_sub_->on_sample([wake](const msg::StateEstimate&) { wake.fire(); });
    ctx.log->info("guidance at {} Hz, default controller {}, strength {}{}", p.loop.rate_hz, p.guidance.controller,
                  p.ownership_strength, p.flightplan_file.empty() ? "" : ", flightplan " + p.flightplan_file);
  }

 private:
  void take_flightplans() {
    plan_sub_->drain([&](const msg::Flightplan& m) {
      Flightplan plan = from_msg(m);
      if (const std::string err = plan.validate(); !err.empty()) {
        ctx_.node.drops().add(topics::kFlightplan, "invalid");
        ctx_.log->error("{}: flightplan {} rejected: {}", topics::kFlightplan.name, m.plan_id(), err);
        return;
      }
      if (mission_ && mission_->plan().id == plan.id) return;  // the same plan again (transient local)
      pending_ = std::move(plan);
    });
  }

  // The newest status of another guidance (a hot standby flying the same flightplan).
  void take_peer_status() {
    std::lock_guard lock(peer_mutex_);
    if (listening_ && heard_) peer_ = heard_;
  }

  Controller& controller_for(const Waypoint& w) {
    return *controllers_.at(w.controller.empty() ? p_.guidance.controller : w.controller);
  }

  void tick(std::int64_t now_ns) {
    take_flightplans();
    state_sub_->drain(
        [&](const msg::StateEstimate& e) { state_arbiter_.offer(e.writer().to_string(), e.strength(), now_ns, e); });
    const auto owner = state_arbiter_.owner(now_ns);
    const msg::StateEstimate* state = owner ? &state_arbiter_.heard(*owner).sample : nullptr;
    if (!state) {
      ctx_.health.set(msg::HEALTH_STARTING, "waiting for estimator/state");
      return;
    }
    if (ns_to_s(now_ns - static_cast<std::int64_t>(state->stamp_ns())) > p_.state_timeout_s) {
      ctx_.health.set(msg::HEALTH_DEGRADED, "estimator/state stale: no setpoints");
      return;
    }
    if (state->seq() == last_state_seq_ && *owner == last_state_writer_ && have_state_) return;  // each estimate once
    last_state_seq_ = state->seq();
    last_state_writer_ = *owner;
    have_state_ = true;
    const Eigen::Vector3d p_WB = to_eigen(state->p_WB());
    const Eigen::Vector3d v_WB_W = to_eigen(state->v_WB_W());
    if (!p_WB.allFinite() || !v_WB_W.allFinite() || !is_unit_quaternion(state->q_WB())) {
      ctx_.node.drops().add(topics::kState, "nan");
      return;
    }
    take_peer_status();
    if (pending_ && !mission_ && listening_ && !peer_ && first_estimate_ns_ < 0) first_estimate_ns_ = now_ns;
    const bool listened =
        !listening_ || peer_ || (first_estimate_ns_ >= 0 && ns_to_s(now_ns - first_estimate_ns_) >= p_.peer_wait_s);
    if (pending_ && (mission_ || listened)) {
      mission_.emplace(std::move(*pending_), p_.mission, p_WB);
      pending_.reset();
      for (auto& [name, c] : controllers_) c->reset();
      ctx_.log->info("flying flightplan {}: {} waypoints, {} laps", mission_->plan().id,
                     mission_->plan().waypoints.size(), mission_->plan().laps);
      if (peer_ && peer_->plan_id() == mission_->plan().id) {
        if (mission_->resume(peer_->waypoint_index(), peer_->lap(), peer_->flightplan_done())) {
          ctx_.log->info("continuing at waypoint {} (lap {}) as {} reports", mission_->index(), mission_->lap(),
                         peer_->writer().to_string());
        } else {
          ctx_.node.drops().add(topics::kGuidanceStatus, "peer-progress-out-of-plan");
        }
      }
      {
        std::lock_guard lock(peer_mutex_);
        listening_ = false;
        heard_.reset();
      }
      peer_.reset();
    }
    if (!mission_) {
      ctx_.health.set(msg::HEALTH_STARTING, "waiting for mission/flightplan");
      return;
    }
    if (mission_->update(p_WB, v_WB_W)) {
      ctx_.log->info("waypoint {} (lap {})", mission_->index(), mission_->lap());
      for (auto& [name, c] : controllers_) c->reset();
    }
    const double t_s = ns_to_s(static_cast<std::int64_t>(state->stamp_ns()));
    const Waypoint& w = mission_->active();
    Target target;
    target.p_WT = w.p_W;
    target.desired_speed_mps = w.speed_mps;
    target.acceptance_radius_m = w.acceptance_radius_m;
    target.heading_rad = w.heading_rad;
    Controller* chosen = &controller_for(w);
    if (!state->position_trusted() || landing_) {
      // Failsafe: stop the leg, hold where the estimate is, land after a while. Trust that
      // returns before the landing resumes the flightplan; a landing is never undone.
      if (!holding_) {
        holding_ = true;
        hold_since_s_ = t_s;
        hold_p_W_ = p_WB;
        hold_yaw_rad_ = GuidanceState::from_quaternion(p_WB, v_WB_W, to_quat(state->q_WB())).yaw_rad;
        controllers_.at("pid")->reset();
        ctx_.log->warn("estimate not trusted: holding at ({:.2f}, {:.2f}, {:.2f})", p_WB.x(), p_WB.y(), p_WB.z());
      }
      const double held_s = t_s - hold_since_s_;
      if (held_s >= p_.untrusted.land_after_s && !landing_) {
        landing_ = true;
        ctx_.log->warn("estimate not trusted for {:.1f} s: landing", held_s);
      }
      target.p_WT = hold_p_W_;
      target.desired_speed_mps = 0.0;
      target.heading_rad = hold_yaw_rad_;
      chosen = controllers_.at("pid").get();
    } else if (holding_) {
      holding_ = false;
      ctx_.log->info("estimate trusted again after {:.2f} s: resuming the flightplan", t_s - hold_since_s_);
      for (auto& [name, c] : controllers_) c->reset();
    }
    Controller& controller = *chosen;
    const GuidanceState gs = GuidanceState::from_quaternion(p_WB, v_WB_W, to_quat(state->q_WB()));
    const auto t_start = std::chrono::steady_clock::now();
    GuidanceOutput out = controller.update(gs, target, t_s);
    if (landing_) {
      // The estimate drifts without mocap, so the landing does not close the loop on it: level,
      // with the thrust whose drag-limited descent speed is land_rate_mps (W - Cd v).
      const VehicleParams& v = p_.guidance.vehicle;
      out.roll_rad = 0.0;
      out.pitch_rad = 0.0;
      out.yaw_rad = hold_yaw_rad_;
      out.thrust_n = std::max(0.0, v.weight_n() - v.drag_coefficient_kgps * p_.untrusted.land_rate_mps);
    }
    const auto solve_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t_start);

    const Eigen::Quaterniond q_sp = quaternion_from_rpy(out.roll_rad, out.pitch_rad, out.yaw_rad);
    msg::AttitudeSetpoint sp;
    sp.vehicle_id(static_cast<std::uint32_t>(p_.vehicle_id));
    sp.stamp_ns(static_cast<std::uint64_t>(now_ns));
    sp.origin_ns(state->origin_ns());
    sp.q_WB(to_array(q_sp));
    sp.thrust_n(out.thrust_n);
    sp.w_WB_B_ff(nan_array<3>());
    sp.source(std::string(controller.name()));
    sp.writer(ctx_.node.name().substr(0, 31));
    sp.strength(static_cast<std::uint32_t>(p_.ownership_strength));
    setpoint_pub_->publish(sp);

    const GuidanceStatus& s = out.status;
    const bool bang = s.mode == Mode::Accelerate || s.mode == Mode::Transition || s.mode == Mode::Brake;
    msg::GuidanceStatus st;
    st.stamp_ns(state->stamp_ns());
    st.origin_ns(state->origin_ns());
    st.controller(std::string(controller.name()));
    st.writer(ctx_.node.name().substr(0, 31));
    st.mode(landing_ ? msg::GUIDANCE_LAND : holding_ ? msg::GUIDANCE_HOLD : to_msg(s.mode));
    st.plan_id(mission_->plan().id);
    st.waypoint_index(static_cast<std::uint32_t>(mission_->index()));
    st.lap(mission_->lap());
    st.flightplan_done(mission_->done());
    st.saturated_axis(bang ? (s.axis == Axis::X ? 'x' : 'y') : ' ');
    st.switch_time_s(s.switch_time_s);
    st.arrival_time_s(s.arrival_time_s);
    st.saturation_angle_rad(bang ? s.saturation_angle_rad : std::nan(""));
    st.lateral_angle_rad(bang ? s.lateral_angle_rad : std::nan(""));
    st.evaluations(static_cast<std::uint32_t>(s.evaluations));
    st.solve_time_ns(static_cast<std::uint64_t>(solve_ns.count()));
    st.reason(landing_ ? "untrusted-landing" : holding_ ? "untrusted-hold" : std::string(to_string(s.reason)).substr(0, 31));
    status_pub_->publish(st);

    if (landing_) {
      ctx_.health.set(msg::HEALTH_FAILSAFE, "estimate not trusted: landing");
    } else if (holding_) {
      ctx_.health.set(msg::HEALTH_FAILSAFE, "estimate not trusted (mocap outage): holding position");
    } else {
      ctx_.health.set(msg::HEALTH_OK, mission_->done() ? "flightplan done: holding the last waypoint" : "flying");
    }
  }

  ComponentContext& ctx_;
  GuidanceNodeParams p_;
  std::map<std::string, std::unique_ptr<Controller>> controllers_;
  std::optional<Flightplan> pending_;
  std::optional<Mission> mission_;
  bool holding_ = false;
  bool landing_ = false;
  double hold_since_s_ = 0.0;
  double hold_yaw_rad_ = 0.0;
  Eigen::Vector3d hold_p_W_ = Eigen::Vector3d::Zero();
  OwnershipArbiter<msg::StateEstimate> state_arbiter_;  // which estimator is followed (hot standby)
  std::string last_state_writer_;
  std::uint64_t last_state_seq_ = 0;
  bool have_state_ = false;
  std::unique_ptr<Subscriber<msg::StateEstimate>> state_sub_;
  std::unique_ptr<Subscriber<msg::Flightplan>> plan_sub_;
  std::unique_ptr<Publisher<msg::AttitudeSetpoint>> setpoint_pub_;
  std::unique_ptr<Publisher<msg::GuidanceStatus>> status_pub_;
  std::unique_ptr<Subscriber<msg::GuidanceStatus>> peer_sub_;
  std::mutex peer_mutex_;
  bool listening_ = false;                     // guarded by peer_mutex_ where the callback reads it
  std::optional<msg::GuidanceStatus> heard_;   // guarded by peer_mutex_: newest status of a peer
  std::optional<msg::GuidanceStatus> peer_;
  std::int64_t first_estimate_ns_ = -1;  // ns, first estimate with a flightplan waiting for its start
};

}  // namespace
}  // namespace swiftlet::guidance

namespace swiftlet {

int guidance_main(int argc, char** argv, Hosted* hosted) {
  return component_main<guidance::GuidanceNode, guidance::GuidanceNodeParams>(argc, argv, hosted, "guidance",
                                                                              "swiftlet guidance (bang-bang MPC or PID)");
}

}  // namespace swiftlet
