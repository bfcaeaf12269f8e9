#include "components/guidance/switching.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swiftlet::guidance {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
// Beyond this horizon (s) a leg is not worth predicting; it only bounds bracket expansion.
constexpr double kMaxHorizonS = 1e4;

struct SwitchEval {
  double error_m = kNaN;         // E(ts)
  double derivative_mps = kNaN;  // dE/dts
  double arrival_s = kNaN;       // ts + transition + braking time to the desired speed
  double switch_speed_mps = kNaN;
  double brake_start_speed_mps = kNaN;  // after the transition loss
};

SwitchEval eval_switch(const SwitchProblem& p, double ts, ModelEvaluations& n) {
  const double k = p.k_per_s;
  const double vt = p.accel_mps2 / k;
  const Segment accel{0.0, p.speed_mps, p.accel_mps2, k};
  const double p1 = accel.position(ts, n);
  const double vs = accel.velocity(ts, n);
  const double pb = p1 + p.loss.dp(vs);
  const double vb = vs + p.loss.dv(vs);
  const double dvs_dts = k * (vt - vs);
  SwitchEval e;
  e.switch_speed_mps = vs;
  e.brake_start_speed_mps = vb;
  if (vb >= 0.0) {
    const Segment brake{pb, vb, -p.accel_mps2, k};
    const double tau = brake.time_to_velocity(p.desired_speed_mps, n);
    e.error_m = brake.position(tau, n) - p.distance_m;
    e.arrival_s = ts + p.loss.dt(vs) + tau;
    e.derivative_mps = vs + p.loss.dp_per_mps * dvs_dts + (1.0 + p.loss.dv_per_mps) * (dvs_dts / k) * vb / (vb + vt);
  } else {
    // Moving away after the switch: the braking segment never reaches the desired speed. The
    // analytic continuation of (1b) would turn back up here, so E continues from its value
    // at vb = 0 with unit slope in vb, which keeps it monotone and negative.
    n.add(2);
    const double vd = p.desired_speed_mps;
    const double g0 = -vd + vt * std::log1p(vd / vt);
    e.error_m = pb + (g0 + vb) / k - p.distance_m;
    e.derivative_mps = vs + p.loss.dp_per_mps * dvs_dts + (1.0 + p.loss.dv_per_mps) * dvs_dts / k;
  }
  return e;
}

// ln w of the exact root of E = 0 with speed-independent losses dp0, dv0, or NaN when the root
// is not on the monotone branch (the caller falls back to iteration).
double closed_form_log_w(const SwitchProblem& p, double dp0_m, double dv0_mps) {
  const double k = p.k_per_s;
  const double vt = p.accel_mps2 / k;
  const double vd = p.desired_speed_mps;
  const double a = p.speed_mps - vt;
  const double b = 2.0 * vt + dv0_mps;
  if (!(b > 0.0)) return kNaN;
  const double x = (p.speed_mps + dv0_mps - vd + k * (dp0_m - p.distance_m)) / vt;
  if (x > 600.0) return kInf;  // R overflows: the root lies far beyond w = 1 (too fast)
  const double log_r = std::log(vd + vt) + x;
  const double r = std::exp(log_r);
  const double disc = b * b + 4.0 * a * r;
  if (!(disc >= 0.0)) return kNaN;
  // The root with b + 2 a w > 0 (E increasing in ts), in the form that does not cancel.
  return std::log(2.0) + log_r - std::log(b + std::sqrt(disc));
}

void finish_unreachable(const SwitchProblem& p, const RootSettings& s, SwitchResult& r) {
  // The vehicle passes the target before it is fast enough: accelerate through the target.
  const Segment accel{0.0, p.speed_mps, p.accel_mps2, p.k_per_s};
  int it = 0;
  const double t = time_to_position(accel, p.distance_m, kMaxHorizonS, s, r.evaluations, &it);
  r.iterations += it;
  r.status = SwitchStatus::DesiredSpeedUnreachable;
  r.arrival_time_s = std::isfinite(t) ? t : kMaxHorizonS;
  r.switch_time_s = r.arrival_time_s;
  r.arrival_speed_mps = accel.velocity(r.arrival_time_s, r.evaluations);
  r.switch_speed_mps = r.arrival_speed_mps;
}

void finish_too_fast(const SwitchProblem& p, const RootSettings& s, double e0, SwitchResult& r) {
  const double v0 = p.speed_mps;
  const Segment brake{0.0, v0 + p.loss.dv(v0), -p.accel_mps2, p.k_per_s};
  const double remaining = p.distance_m - p.loss.dp(v0);
  double t = 0.0;
  if (remaining > 0.0) {
    int it = 0;
    t = time_to_position(brake, remaining, kMaxHorizonS, s, r.evaluations, &it);
    r.iterations += it;
  }
  r.status = SwitchStatus::TooFastToStop;
  r.switch_time_s = 0.0;
  r.switch_speed_mps = v0;
  r.residual_m = e0;
  if (std::isfinite(t)) {
    r.arrival_time_s = p.loss.dt(v0) + t;
    r.arrival_speed_mps = brake.velocity(t, r.evaluations);
  } else {
    r.arrival_time_s = p.distance_m / std::max(v0, 0.1);
    r.arrival_speed_mps = v0;
  }
}

void finish_solved(const SwitchProblem& p, const RootSettings& s, double ts, const SwitchEval& e,
                   SwitchResult& r) {
  r.switch_time_s = ts;
  r.residual_m = e.error_m;
  r.switch_speed_mps = e.switch_speed_mps;
  // A root on the continuation (braking would have to start below the desired speed) means
  // the target comes before the desired speed does.
  if (e.brake_start_speed_mps < p.desired_speed_mps - 1e-9) {
    finish_unreachable(p, s, r);
    return;
  }
  r.status = SwitchStatus::Solved;
  r.arrival_time_s = e.arrival_s;
  r.arrival_speed_mps = p.desired_speed_mps;
}

SwitchResult invalid(const SwitchProblem&) {
  SwitchResult r;
  r.status = SwitchStatus::InvalidInput;
  return r;
}

}  // namespace

std::string_view to_string(SwitchStatus s) {
  switch (s) {
    case SwitchStatus::Solved: return "solved";
    case SwitchStatus::TooFastToStop: return "too_fast_to_stop";
    case SwitchStatus::DesiredSpeedUnreachable: return "desired_speed_unreachable";
    case SwitchStatus::InvalidInput: return "invalid_input";
    case SwitchStatus::NoConvergence: return "no_convergence";
  }
  return "unknown";
}

std::string_view to_string(BrakeStatus s) {
  switch (s) {
    case BrakeStatus::Solved: return "solved";
    case BrakeStatus::TooFastToStop: return "too_fast_to_stop";
    case BrakeStatus::BrakingEarly: return "braking_early";
    case BrakeStatus::Arrived: return "arrived";
    case BrakeStatus::InvalidInput: return "invalid_input";
  }
  return "unknown";
}

std::string validate(const SwitchProblem& p) {
  auto finite = [](double x) { return std::isfinite(x); };
  if (!finite(p.distance_m) || !(p.distance_m > 0.0)) return "distance_m must be finite and > 0";
  if (!finite(p.speed_mps)) return "speed_mps must be finite";
  if (!finite(p.desired_speed_mps) || p.desired_speed_mps < 0.0) return "desired_speed_mps must be finite and >= 0";
  if (!finite(p.accel_mps2) || !(p.accel_mps2 > 0.0)) return "accel_mps2 must be finite and > 0";
  if (!finite(p.k_per_s) || !(p.k_per_s > 0.0)) return "k_per_s must be finite and > 0";
  const TransitionLoss& l = p.loss;
  for (double x : {l.dt0_s, l.dt_per_mps, l.dp0_m, l.dp_per_mps, l.dv0_mps, l.dv_per_mps}) {
    if (!finite(x)) return "loss coefficients must be finite";
  }
  if (l.dv_per_mps <= -1.0) return "loss.dv_per_mps must be > -1 (the transition cannot reverse the speed)";
  return {};
}

double switch_error(const SwitchProblem& p, double ts_s, ModelEvaluations& n, double* arrival_s,
                    double* switch_speed_mps) {
  const SwitchEval e = eval_switch(p, ts_s, n);
  if (arrival_s) *arrival_s = e.arrival_s;
  if (switch_speed_mps) *switch_speed_mps = e.switch_speed_mps;
  return e.error_m;
}

SwitchResult solve_switch_bisection(const SwitchProblem& p, const BisectionSettings& s) {
  if (!validate(p).empty()) return invalid(p);
  SwitchResult r;
  RootSettings rs;
  double t0 = 0.0;
  double t1 = s.initial_guess_s;
  SwitchEval e1 = eval_switch(p, t1, r.evaluations);
  while (e1.error_m < 0.0 && t1 < kMaxHorizonS) {
    t0 = t1;
    t1 *= 2.0;
    e1 = eval_switch(p, t1, r.evaluations);
  }
  double ts = t1;
  SwitchEval e = e1;
  bool converged = false;
  while (r.iterations < s.max_iterations) {
    ts = 0.5 * (t0 + t1);
    e = eval_switch(p, ts, r.evaluations);
    ++r.iterations;
    if (std::abs(e.error_m) <= s.position_tolerance_m) {
      converged = true;
      break;
    }
    if (e.error_m > 0.0) {
      t1 = ts;
    } else {
      t0 = ts;
    }
    if (t1 - t0 <= s.time_tolerance_s) {
      converged = true;
      break;
    }
  }
  // The bracket collapsed onto ts = 0: braking now is already late or just in time.
  if (t0 == 0.0 && t1 <= s.time_tolerance_s) {
    const SwitchEval e0 = eval_switch(p, 0.0, r.evaluations);
    if (e0.error_m > s.position_tolerance_m && e0.error_m > 0.0) {
      finish_too_fast(p, rs, e0.error_m, r);
      return r;
    }
  }
  finish_solved(p, rs, ts, e, r);
  if (!converged && r.status == SwitchStatus::Solved) r.status = SwitchStatus::NoConvergence;
  return r;
}

namespace {

// The Newton start: log w of the closed-form root, with the losses frozen at constants.
double first_guess_log_w(const SwitchProblem& p, ModelEvaluations& evaluations) {
  if (!p.loss.speed_dependent()) {
    const double guess_log_w = closed_form_log_w(p, p.loss.dp0_m, p.loss.dv0_mps);
    evaluations.add();
    return guess_log_w;
  }
  // Start from the uncompensated root and freeze the losses at its switch speed.
  SwitchProblem plain = p;
  plain.loss = {};
  const double lw0 = closed_form_log_w(plain, 0.0, 0.0);
  evaluations.add();
  if (!std::isfinite(lw0)) return lw0;
  const double vt = p.accel_mps2 / p.k_per_s;
  const double vs = vt + (p.speed_mps - vt) * std::exp(std::min(lw0, 0.0));
  const double guess_log_w = closed_form_log_w(p, p.loss.dp(vs), p.loss.dv(vs));
  evaluations.add(2);
  return guess_log_w;
}

}  // namespace

SwitchResult solve_switch(const SwitchProblem& p, const RootSettings& s) {
  if (!validate(p).empty()) return invalid(p);
  SwitchResult r;
  const double guess_log_w = first_guess_log_w(p, r.evaluations);

  double ts = kNaN;
  if (guess_log_w == kInf || (std::isfinite(guess_log_w) && guess_log_w >= 0.0)) {
    ts = 0.0;  // the root lies at ts <= 0: decided by E(0) below
  } else if (std::isfinite(guess_log_w)) {
    ts = -guess_log_w / p.k_per_s;
  }

  // Bracketed Newton. lo keeps E < 0, hi keeps E > 0.
  double lo = 0.0;
  double hi = kInf;
  SwitchEval e;
  if (!(ts > 0.0)) {
    e = eval_switch(p, 0.0, r.evaluations);
    if (e.error_m >= 0.0) {
      if (e.error_m > s.position_tolerance_m) {
        finish_too_fast(p, s, e.error_m, r);
      } else {
        finish_solved(p, s, 0.0, e, r);
      }
      return r;
    }
    ts = std::isfinite(ts) ? std::max(ts, 0.0) : p.distance_m / std::max(std::abs(p.speed_mps), 1.0);
    if (!(ts > 0.0)) ts = 1.0;
  }
  bool converged = false;
  for (int i = 0; i < s.max_iterations; ++i) {
    e = eval_switch(p, ts, r.evaluations);
    if (i > 0) ++r.iterations;
    if (std::abs(e.error_m) <= s.position_tolerance_m) {
      converged = true;
      break;
    }
    if (e.error_m < 0.0) {
      lo = ts;
    } else {
      hi = ts;
    }
    double next = ts - e.error_m / e.derivative_mps;
    if (!std::isfinite(next) || next <= lo || next >= hi) {
      next = std::isfinite(hi) ? 0.5 * (lo + hi) : std::max(2.0 * ts, ts + 1.0);
    }
    if (std::abs(next - ts) <= s.time_tolerance_s || (std::isfinite(hi) && hi - lo <= s.time_tolerance_s)) {
      ts = next;
      e = eval_switch(p, ts, r.evaluations);
      ++r.iterations;
      converged = true;
      break;
    }
    if (next > kMaxHorizonS) break;
    ts = next;
  }
  // A positive first guess skips the check of E(0) above, and the bracket can then close onto
  // ts = 0 from above with E still positive: braking now is already late.
  if (lo == 0.0 && e.error_m > s.position_tolerance_m) {
    const SwitchEval e0 = eval_switch(p, 0.0, r.evaluations);
    if (e0.error_m > s.position_tolerance_m) {
      finish_too_fast(p, s, e0.error_m, r);
      return r;
    }
  }
  finish_solved(p, s, ts, e, r);
  if (!converged && r.status == SwitchStatus::Solved) r.status = SwitchStatus::NoConvergence;
  return r;
}

double time_to_position(const Segment& seg, double distance_m, double max_time_s, const RootSettings& s,
                        ModelEvaluations& n, int* iterations) {
  double lo = 0.0;
  double hi = kInf;
  const double v0 = seg.v0_mps;
  double t = v0 > 0.0 ? (distance_m - seg.p0_m) / v0 : 1.0;
  if (!(t > 0.0) || !std::isfinite(t)) t = 1.0;
  int it = 0;
  double result = kNaN;
  for (; it < s.max_iterations + 40; ++it) {
    const double f = seg.position(t, n) - distance_m;
    if (std::abs(f) <= s.position_tolerance_m) {
      result = t;
      break;
    }
    if (f < 0.0) {
      lo = t;
    } else {
      hi = t;
    }
    const double v = seg.velocity(t, n);
    double next = t - f / v;
    if (!std::isfinite(next) || next <= lo || next >= hi) {
      next = std::isfinite(hi) ? 0.5 * (lo + hi) : 2.0 * t + 1.0;
    }
    if (std::isfinite(hi) && hi - lo <= s.time_tolerance_s) {
      result = next;
      break;
    }
    if (next > max_time_s) break;
    t = next;
  }
  if (iterations) *iterations = it;
  return result;
}

BrakeResult solve_brake(const SwitchProblem& p, const RootSettings& s) {
  BrakeResult r;
  if (!validate(p).empty()) return r;
  const double k = p.k_per_s;
  const double v = p.speed_mps;
  const double vd = p.desired_speed_mps;
  const double d = p.distance_m;
  if (v <= vd) {
    r.status = BrakeStatus::Arrived;
    return r;
  }
  // Distance (m) the braking segment covers until the desired speed with terminal speed vb:
  // (v - vd) / k - (vb / k) ln((v + vb) / (vd + vb)), falling from (v - vd) / k at vb = 0.
  auto reach = [&](double vb) {
    r.evaluations.add(2);
    if (vb <= 0.0) return (v - vd) / k;
    return (v - vd) / k - (vb / k) * std::log((v + vb) / (vd + vb));
  };
  auto time_of = [&](double vb) {
    r.evaluations.add();
    if (vb <= 0.0) return vd > 0.0 ? std::log(v / vd) / k : kInf;
    return std::log((v + vb) / (vd + vb)) / k;
  };
  const double vb_max = p.accel_mps2 / k;
  const double coast = reach(0.0);
  if (coast <= d) {
    r.status = BrakeStatus::BrakingEarly;
    r.accel_mps2 = 0.0;
    r.residual_m = coast - d;
    const double t = time_of(0.0);
    r.arrival_time_s = std::isfinite(t) ? t : d / v;
    return r;
  }
  const double full = reach(vb_max);
  if (full >= d) {
    r.status = BrakeStatus::TooFastToStop;
    r.accel_mps2 = p.accel_mps2;
    r.residual_m = full - d;
    r.arrival_time_s = time_of(vb_max);
    return r;
  }
  // reach(vb) - d is decreasing in vb with a root in (0, vb_max). Newton in vb, bracketed.
  double lo = 0.0;
  double hi = vb_max;
  // No-drag kinematics as the first guess: a = (v^2 - vd^2) / (2 d) less the mean drag.
  double vb = std::clamp(((v * v - vd * vd) / (2.0 * d) - 0.5 * k * (v + vd)) / k, 0.05 * vb_max, 0.95 * vb_max);
  double f = 0.0;
  for (r.iterations = 0; r.iterations < s.max_iterations; ++r.iterations) {
    f = reach(vb) - d;
    if (std::abs(f) <= s.position_tolerance_m) break;
    if (f > 0.0) {
      lo = vb;
    } else {
      hi = vb;
    }
    const double lr = std::log((v + vb) / (vd + vb));
    const double df = -(lr - vb * (v - vd) / ((v + vb) * (vd + vb))) / k;
    double next = vb - f / df;
    if (!std::isfinite(next) || next <= lo || next >= hi) next = 0.5 * (lo + hi);
    if (hi - lo <= 1e-12 * vb_max) break;
    vb = next;
  }
  r.status = BrakeStatus::Solved;
  r.accel_mps2 = vb * k;
  r.residual_m = f;
  r.arrival_time_s = time_of(vb);
  return r;
}

}  // namespace swiftlet::guidance
