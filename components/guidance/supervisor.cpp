#include "components/guidance/supervisor.hpp"

#include "common/time.hpp"
#include "components/guidance/plan_limits.hpp"

#include <algorithm>
#include <cmath>

namespace swiftlet::guidance {
namespace {

bool is_unit(const Eigen::Quaterniond& q) {
  if (!q.coeffs().allFinite()) return false;
  const double n2 = q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z();
  return std::abs(n2 - 1.0) < 2e-3;  // as common/eigen_msg.hpp's is_unit_quaternion
}

Target target_of(const Waypoint& w) {
  Target t;
  t.p_WT = w.p_W;
  t.desired_speed_mps = w.speed_mps;
  t.acceptance_radius_m = w.acceptance_radius_m;
  t.heading_rad = w.heading_rad;
  return t;
}

}  // namespace

Supervisor::Supervisor(const SupervisorParams& params)
    : p_(params), limits_(plan_limits(params.guidance, params.geofence)), listening_(params.peer_wait_s > 0.0) {
  for (const char* variant : {"bangbang", "bangbang-comp", "pid"}) {
    GuidanceParams gp = p_.guidance;
    gp.controller = variant;
    controllers_[variant] = make_controller(gp);
  }
}

PlanCheck Supervisor::offer_plan(Flightplan plan) {
  if (PlanCheck c = check_flightplan(plan, limits_); !c.ok()) return c;
  if (mission_ && mission_->plan().id == plan.id) return {};
  pending_ = std::move(plan);
  return {};
}

double Supervisor::landing_thrust_n() const {
  const VehicleParams& v = p_.guidance.vehicle;
  return std::max(0.0, v.weight_n() - v.drag_coefficient_kgps * p_.untrusted.land_rate_mps);
}

bool Supervisor::is_new(const SupervisedEstimate& e) {
  if (have_state_ && e.seq == last_seq_ && e.writer == last_writer_) return false;
  last_seq_ = e.seq;
  last_writer_ = e.writer;
  have_state_ = true;
  return true;
}

void Supervisor::reset_controllers() {
  for (auto& [name, c] : controllers_) c->reset();
}

Controller& Supervisor::controller_for(const Waypoint& w) {
  const auto it = controllers_.find(w.controller.empty() ? p_.guidance.controller : w.controller);
  return *it->second;
}

void Supervisor::start_mission(const Eigen::Vector3d& p_WB, StepEvents& events) {
  mission_.emplace(std::move(*pending_), p_.mission, p_WB);
  pending_.reset();
  reset_controllers();
  fence_hold_ = false;
  events.started_plan = true;
  if (peer_ && peer_->plan_id == mission_->plan().id) {
    events.peer_writer = peer_->writer;
    if (mission_->resume(peer_->waypoint_index, peer_->lap, peer_->done)) {
      events.resumed_from_peer = true;
    } else {
      events.peer_out_of_plan = true;
    }
  }
  listening_ = false;
  peer_.reset();
}

Controller& Supervisor::hold(const Eigen::Vector3d& p_WB, double yaw_rad, double t_s, Target& target,
                              StepEvents& events) {
  // Failsafe: stop the leg, hold where the estimate is, land after a while. Trust that
  // returns before the landing resumes the flightplan; a landing is never undone.
  Controller& pid = *controllers_.find("pid")->second;
  if (!holding_) {
    holding_ = true;
    hold_since_s_ = t_s;
    hold_p_W_ = p_WB;
    hold_yaw_rad_ = yaw_rad;
    pid.reset();
    events.hold_started = true;
  }
  const double held_s = t_s - hold_since_s_;
  if (held_s >= p_.untrusted.land_after_s && !landing_) {
    landing_ = true;
    events.landing_started = true;
    events.held_s = held_s;
  }
  target.p_WT = hold_p_W_;
  target.desired_speed_mps = 0.0;
  target.heading_rad = hold_yaw_rad_;
  return pid;
}

Controller* Supervisor::hold_inside_fence(const GuidanceState& gs, const Eigen::Quaterniond& q_WB, Target& target,
                                          StepEvents& events) {
  const GeofenceParams& f = p_.geofence;
  if (!f.enforce) return nullptr;
  const Eigen::Vector3d thrust_W = q_WB.normalized() * Eigen::Vector3d(0.0, 0.0, -1.0);
  if (!fence_hold_ && heading_through_fence(gs.p_WB, gs.v_WB_W, thrust_W, p_.guidance, f)) {
    fence_hold_ = true;
    // The brake from now, without the reaction allowance: that stays a margin for the tilt reversal.
    hold_p_W_ = hold_point_inside_W(stop_point_W(gs.p_WB, gs.v_WB_W, p_.guidance, 0.0), f);
    hold_yaw_rad_ = gs.yaw_rad;
    reset_controllers();
    events.geofence_hold_started = true;
  }
  if (!fence_hold_) return nullptr;
  // A rest target at the brake's stop point: bang-bang brakes at once at the tilt limit (its model is
  // the one the stop point was computed with) and hands over to PID for the hold.
  target.p_WT = hold_p_W_;
  target.desired_speed_mps = 0.0;
  target.heading_rad = hold_yaw_rad_;
  return controllers_.find("bangbang")->second.get();
}

Step Supervisor::step(std::int64_t now_ns, const SupervisedEstimate& e, const std::optional<PeerProgress>& peer) {
  Step s;
  if (ns_to_s(now_ns - e.stamp_ns) > p_.state_timeout_s) {
    s.result = StepResult::Stale;
    return s;
  }
  if (!is_new(e)) {
    s.result = StepResult::Repeated;
    return s;
  }
  if (!e.p_WB.allFinite() || !e.v_WB_W.allFinite() || !is_unit(e.q_WB)) {
    s.result = StepResult::InvalidState;
    return s;
  }
  if (listening_ && peer) peer_ = peer;
  if (pending_ && !mission_ && listening_ && !peer_ && first_estimate_ns_ < 0) first_estimate_ns_ = now_ns;
  // A starting standby listens for peer_wait_s, so that it continues where the guidance it
  // replaces was instead of flying the plan from its start.
  const bool listened = !listening_ || peer_ ||
                        (first_estimate_ns_ >= 0 && ns_to_s(now_ns - first_estimate_ns_) >= p_.peer_wait_s);
  if (pending_ && (mission_ || listened)) start_mission(e.p_WB, s.events);
  if (!mission_) {
    s.result = StepResult::WaitingForPlan;
    return s;
  }
  // The mission waits while the fence holds: the hold is not a waypoint reached.
  if (!fence_hold_ && mission_->update(e.p_WB, e.v_WB_W)) {
    s.events.waypoint_changed = true;
    reset_controllers();
  }
  const double t_s = ns_to_s(e.stamp_ns);
  const GuidanceState gs = GuidanceState::from_quaternion(e.p_WB, e.v_WB_W, e.q_WB);
  Target target = target_of(mission_->active());
  Controller* chosen = &controller_for(mission_->active());
  if (!e.position_trusted || landing_) {
    chosen = &hold(e.p_WB, gs.yaw_rad, t_s, target, s.events);
  } else {
    if (holding_) {
      holding_ = false;
      s.events.trust_returned = true;
      s.events.held_s = t_s - hold_since_s_;
      reset_controllers();
    }
    if (Controller* fence = hold_inside_fence(gs, e.q_WB, target, s.events)) chosen = fence;
  }
  s.out = chosen->update(gs, target, t_s);
  if (landing_) {
    // The estimate drifts without mocap, so the landing does not close the loop on it: level,
    // with the thrust whose drag-limited descent speed is land_rate_mps.
    s.out.roll_rad = 0.0;
    s.out.pitch_rad = 0.0;
    s.out.yaw_rad = hold_yaw_rad_;
    s.out.thrust_n = landing_thrust_n();
  }
  s.result = StepResult::Command;
  s.controller = chosen->name();
  s.supervision = supervision();
  return s;
}

}  // namespace swiftlet::guidance
