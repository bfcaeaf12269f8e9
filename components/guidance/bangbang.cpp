#include "components/guidance/bangbang.hpp"

#include <algorithm>
#include <cmath>

#include "components/guidance/transition.hpp"

namespace swiftlet::guidance {
namespace {

int index_of(Axis a) { return a == Axis::X ? 0 : 1; }

RootSettings root_settings(const SolverParams& s) {
  return {s.position_tolerance_m, s.time_tolerance_s, s.max_iterations};
}

Reason reason_of(SwitchStatus s) {
  switch (s) {
    case SwitchStatus::Solved: return Reason::Nominal;
    case SwitchStatus::TooFastToStop: return Reason::TooFastToStop;
    case SwitchStatus::DesiredSpeedUnreachable: return Reason::DesiredSpeedUnreachable;
    case SwitchStatus::InvalidInput:
    case SwitchStatus::NoConvergence: return Reason::SolverFailed;
  }
  return Reason::SolverFailed;
}

// Pitch used in the roll-critical coupling, kept inside the envelope so that 1/cos stays sane.
double coupling_pitch(const VehicleParams& v, double pitch_rad, double sat_rad) {
  const double lim = tilt_limit_rad(v, sat_rad);
  return std::clamp(std::isfinite(pitch_rad) ? pitch_rad : 0.0, -lim, lim);
}

}  // namespace

double critical_accel(const VehicleParams& v, Axis axis, double tilt_rad, double pitch_rad) {
  const double a = v.gravity_mps2 * std::tan(std::abs(tilt_rad));
  return axis == Axis::X ? a : a / std::cos(pitch_rad);
}

Plan plan_leg(const LegState& leg, Axis axis, const PlanSettings& settings, SolverKind solver) {
  const VehicleParams& v = settings.vehicle;
  const SolverParams& sp = settings.solver;
  const double g = v.gravity_mps2;
  const double k = v.decay_rate_per_s();
  const int i = index_of(axis);
  const int j = 1 - i;

  Plan plan;
  plan.axis = axis;
  const double e = leg.p_BT_L[i];
  plan.direction = e >= 0.0 ? 1.0 : -1.0;
  const double sat = tilt_limit_rad(v, 0.0);
  const double pitch_c = coupling_pitch(v, leg.pitch_rad, sat);
  plan.accel_mps2 = critical_accel(v, axis, sat, pitch_c);
  const double lateral_limit = tilt_limit_rad(v, sat);
  // The lateral roll of an x-critical leg sees 1/cos of the saturated pitch (Appendix B.2).
  const double lateral_coupling = axis == Axis::X ? std::cos(sat) : 1.0;

  const double vmax = settings.max_speed_fraction * plan.accel_mps2 / k;
  plan.desired_speed_mps = std::min(std::max(leg.desired_speed_mps, 0.0), vmax);
  plan.desired_speed_clamped = leg.desired_speed_mps > vmax;

  SwitchProblem p;
  p.distance_m = std::abs(e);
  p.speed_mps = plan.direction * leg.v_WB_L[i];
  p.desired_speed_mps = plan.desired_speed_mps;
  p.accel_mps2 = plan.accel_mps2;
  p.k_per_s = k;
  if (settings.compensation) {
    const auto& model = select_transition_model(*settings.compensation, axis, plan.direction > 0.0);
    p.loss = make_transition_loss(model, 2.0 * sat);
  }
  plan.loss = p.loss;

  if (solver == SolverKind::ClosedForm) {
    plan.critical = solve_switch(p, root_settings(sp));
  } else {
    BisectionSettings bs;
    bs.initial_guess_s = sp.bisection_initial_guess_s;
    bs.time_tolerance_s = sp.bisection_time_tolerance_s;
    bs.position_tolerance_m = sp.bisection_position_tolerance_m;
    bs.max_iterations = sp.max_iterations;
    plan.critical = solve_switch_bisection(p, bs);
  }

  LateralProblem lp;
  lp.offset_m = leg.p_BT_L[j];
  lp.speed_mps = leg.v_WB_L[j];
  lp.arrival_time_s = plan.critical.arrival_time_s;
  lp.k_per_s = k;
  lp.g_mps2 = g;
  lp.coupling_cos = lateral_coupling;
  lp.max_tilt_rad = lateral_limit;
  plan.lateral = solver == SolverKind::ClosedForm
                     ? solve_lateral(lp)
                     : solve_lateral_bisection(lp, sp.bisection_angle_tolerance_deg * kDegToRad, sp.max_iterations);

  // Forward tilt accelerates along +x, so pitch = -tilt; roll accelerates along +y.
  plan.saturation_angle_rad = axis == Axis::X ? -plan.direction * sat : plan.direction * sat;
  plan.lateral_angle_rad = axis == Axis::X ? plan.lateral.angle_rad : -plan.lateral.angle_rad;
  plan.evaluations = plan.critical.evaluations.count + plan.lateral.evaluations.count;
  plan.iterations = plan.critical.iterations + plan.lateral.iterations;
  return plan;
}

BangBangController::BangBangController(const GuidanceParams& params)
    : params_(params),
      solver_(params.solver.solver == "bisection" ? SolverKind::Bisection : SolverKind::ClosedForm),
      pid_(params.pid, params.altitude, params.vehicle, params.max_dt_s),
      altitude_(params.altitude, params.vehicle) {
  settings_.vehicle = params.vehicle;
  settings_.solver = params.solver;
  settings_.max_speed_fraction = params.bangbang.max_speed_fraction;
  if (params.controller == "bangbang-comp") settings_.compensation = params.compensation;
}

void BangBangController::reset() {
  pid_.reset();
  altitude_.reset();
  leg_.reset();
  mode_ = Mode::Accelerate;
  axis_.reset();
  pid_latched_ = false;
  have_t_ = false;
}

GuidanceOutput BangBangController::attitude(Axis axis, double critical_rad, double lateral_rad) const {
  GuidanceOutput out;
  out.pitch_rad = axis == Axis::X ? critical_rad : lateral_rad;
  out.roll_rad = axis == Axis::X ? lateral_rad : critical_rad;
  return out;
}

GuidanceOutput BangBangController::accelerate(const LegState& leg, double t_s, GuidanceStatus& st) {
  const Axis axis = select_critical_axis(leg.p_BT_L.x(), leg.p_BT_L.y(), axis_, params_.bangbang.axis_hysteresis_m);
  axis_ = axis;
  const Plan plan = plan_leg(leg, axis, settings_, solver_);
  st.mode = Mode::Accelerate;
  st.axis = axis;
  st.switch_time_s = plan.critical.switch_time_s;
  st.arrival_time_s = plan.critical.arrival_time_s;
  st.saturation_angle_rad = plan.saturation_angle_rad;
  st.lateral_angle_rad = plan.lateral_angle_rad;
  st.lateral_clamped = plan.lateral.status == LateralStatus::Clamped;
  st.desired_speed_mps = plan.desired_speed_mps;
  st.evaluations += plan.evaluations;
  st.iterations += plan.iterations;
  st.reason = reason_of(plan.critical.status);
  if (st.reason == Reason::Nominal) {
    if (plan.desired_speed_clamped) {
      st.reason = Reason::DesiredSpeedClamped;
    } else if (plan.direction * leg.v_WB_L[index_of(axis)] < 0.0) {
      st.reason = Reason::MovingAway;
    }
  }
  const bool switch_now =
      plan.critical.status == SwitchStatus::TooFastToStop ||
      (plan.critical.status == SwitchStatus::Solved && plan.critical.switch_time_s <= params_.bangbang.switch_threshold_s);
  if (switch_now) {
    direction_ = plan.direction;
    if (settings_.compensation) {
      // Fly the transition blind for its predicted length (thesis Part I section V).
      mode_ = Mode::Transition;
      transition_end_s_ = t_s + std::max(plan.loss.dt(plan.critical.switch_speed_mps), 0.0);
      held_brake_rad_ = -plan.saturation_angle_rad;
      held_lateral_rad_ = plan.lateral_angle_rad;
    } else {
      mode_ = Mode::Brake;
    }
  }
  return attitude(axis, plan.saturation_angle_rad, plan.lateral_angle_rad);
}

GuidanceOutput BangBangController::brake(const LegState& leg, GuidanceStatus& st, bool& leg_done) {
  const VehicleParams& v = params_.vehicle;
  const double g = v.gravity_mps2;
  const double k = v.decay_rate_per_s();
  const Axis axis = axis_.value_or(Axis::X);
  const int i = index_of(axis);
  const int j = 1 - i;
  const double d = direction_ * leg.p_BT_L[i];
  const double v0 = direction_ * leg.v_WB_L[i];
  const double sat = tilt_limit_rad(v, 0.0);
  const double pitch_c = coupling_pitch(v, leg.pitch_rad, sat);
  const double a_max = critical_accel(v, axis, sat, pitch_c);
  const double vd = std::min(leg.desired_speed_mps, params_.bangbang.max_speed_fraction * a_max / k);
  // The braking bang is over once the target plane is passed or the speed is down to vd.
  if (d <= 0.0 || v0 <= vd + 1e-6) {
    leg_done = true;
    return {};
  }
  SwitchProblem p;
  p.distance_m = d;
  p.speed_mps = v0;
  p.desired_speed_mps = vd;
  p.accel_mps2 = a_max;
  p.k_per_s = k;
  const BrakeResult br = solve_brake(p, root_settings(params_.solver));
  const double tilt = axis == Axis::X ? std::atan(br.accel_mps2 / g) : std::atan(br.accel_mps2 * std::cos(pitch_c) / g);
  const double critical = axis == Axis::X ? direction_ * tilt : -direction_ * tilt;

  LateralProblem lp;
  lp.offset_m = leg.p_BT_L[j];
  lp.speed_mps = leg.v_WB_L[j];
  lp.arrival_time_s = std::isfinite(br.arrival_time_s) && br.arrival_time_s > 0.0 ? br.arrival_time_s : d / v0;
  lp.k_per_s = k;
  lp.g_mps2 = g;
  lp.coupling_cos = axis == Axis::X ? std::cos(tilt) : 1.0;
  lp.max_tilt_rad = tilt_limit_rad(v, tilt);
  const LateralResult lat = solve_lateral(lp);
  const double lateral = axis == Axis::X ? lat.angle_rad : -lat.angle_rad;

  st.mode = Mode::Brake;
  st.axis = axis;
  st.switch_time_s = 0.0;
  st.arrival_time_s = lp.arrival_time_s;
  st.saturation_angle_rad = critical;
  st.lateral_angle_rad = lateral;
  st.lateral_clamped = lat.status == LateralStatus::Clamped;
  st.desired_speed_mps = vd;
  st.evaluations += br.evaluations.count + lat.evaluations.count;
  st.iterations += br.iterations + lat.iterations;
  switch (br.status) {
    case BrakeStatus::TooFastToStop: st.reason = Reason::TooFastToStop; break;
    case BrakeStatus::BrakingEarly: st.reason = Reason::BrakingEarly; break;
    case BrakeStatus::Solved: st.reason = Reason::Nominal; break;
    default: st.reason = Reason::SolverFailed; break;
  }
  return attitude(axis, critical, lateral);
}

GuidanceOutput BangBangController::update(const GuidanceState& state, const Target& target, double t_s) {
  const double dt = clamp_dt(t_s, last_t_s_, have_t_, params_.max_dt_s);
  if (!state.finite()) return hold_output(params_.vehicle, leg_.heading_rad(), Reason::InvalidState);
  if (!target.valid()) return hold_output(params_.vehicle, state.yaw_rad, Reason::InvalidTarget);
  if (leg_.update(target, state)) {
    mode_ = Mode::Accelerate;
    axis_.reset();
    pid_latched_ = false;
    pid_.reset();
  }
  const double heading = leg_.heading_rad();
  LegState leg;
  leg.p_BT_L = world_to_leg((target.p_WT - state.p_WB).head<2>(), heading);
  leg.v_WB_L = world_to_leg(state.v_WB_W.head<2>(), heading);
  leg.desired_speed_mps = target.desired_speed_mps;
  leg.pitch_rad = state.pitch_rad;
  const double distance = leg.p_BT_L.norm();
  const bool rest = target.desired_speed_mps <= params_.bangbang.rest_speed_mps;

  GuidanceOutput out;
  GuidanceStatus st;
  if (distance < params_.bangbang.min_leg_length_m ||
      (rest && (pid_latched_ || distance <= params_.bangbang.pid_handover_radius_m))) {
    const bool zero_length = !pid_latched_ && distance < params_.bangbang.min_leg_length_m;
    pid_latched_ = true;
    mode_ = Mode::Pid;
    out = pid_.step(state, target, heading, dt);
    st = out.status;
    st.reason = zero_length ? Reason::ZeroLengthLeg : Reason::PidHandover;
  } else {
    // At most accelerate -> brake -> (leg over) accelerate within one update.
    for (int pass = 0; pass < 3; ++pass) {
      if (mode_ == Mode::Pid || mode_ == Mode::Hold) mode_ = Mode::Accelerate;
      if (mode_ == Mode::Accelerate) {
        const int evals = st.evaluations;
        const int iters = st.iterations;
        st = GuidanceStatus{};
        st.evaluations = evals;
        st.iterations = iters;
        out = accelerate(leg, t_s, st);
        if (mode_ == Mode::Accelerate) break;
        continue;
      }
      if (mode_ == Mode::Transition) {
        if (t_s < transition_end_s_) {
          out = attitude(axis_.value_or(Axis::X), held_brake_rad_, held_lateral_rad_);
          st.mode = Mode::Transition;
          st.axis = axis_.value_or(Axis::X);
          st.reason = Reason::TransitionPaused;
          st.switch_time_s = 0.0;
          st.saturation_angle_rad = held_brake_rad_;
          st.lateral_angle_rad = held_lateral_rad_;
          st.transition_remaining_s = transition_end_s_ - t_s;
          st.desired_speed_mps = target.desired_speed_mps;
          break;
        }
        mode_ = Mode::Brake;
      }
      bool done = false;
      const GuidanceStatus before = st;
      out = brake(leg, st, done);
      if (!done) break;
      st = before;
      mode_ = Mode::Accelerate;
    }
  }
  out.yaw_rad = heading;
  out.thrust_n = altitude_.update(target.p_WT.z(), state.p_WB.z(), state.v_WB_W.z(), state.roll_rad, state.pitch_rad,
                                  dt);
  st.distance_m = distance;
  st.within_acceptance = distance <= target.acceptance_radius_m;
  out.status = st;
  if (!std::isfinite(out.roll_rad) || !std::isfinite(out.pitch_rad) || !std::isfinite(out.thrust_n)) {
    return hold_output(params_.vehicle, heading, Reason::SolverFailed);
  }
  return out;
}

}  // namespace swiftlet::guidance
