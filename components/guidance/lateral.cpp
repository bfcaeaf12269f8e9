#include "components/guidance/lateral.hpp"

#include <algorithm>
#include <cmath>

namespace swiftlet::guidance {
namespace {

// T - (1 - e^{-kT}) / k (s), with a series where the difference cancels.
double drift_time_s(double k, double t) {
  const double x = k * t;
  if (x < 1e-3) return t * x * (0.5 - x / 6.0 + x * x / 24.0);
  return t - drag_horizon_s(k, t);
}

double accel_of(const LateralProblem& p, double angle) { return p.g_mps2 * std::tan(angle) / p.coupling_cos; }
double angle_of(const LateralProblem& p, double accel) { return std::atan(accel * p.coupling_cos / p.g_mps2); }

double residual(const LateralProblem& p, double accel, ModelEvaluations& n) {
  const Segment seg{0.0, p.speed_mps, accel, p.k_per_s};
  return seg.position(p.arrival_time_s, n) - p.offset_m;
}

}  // namespace

std::string_view to_string(LateralStatus s) {
  switch (s) {
    case LateralStatus::Solved: return "solved";
    case LateralStatus::Clamped: return "clamped";
    case LateralStatus::InvalidInput: return "invalid_input";
  }
  return "unknown";
}

std::string validate(const LateralProblem& p) {
  if (!std::isfinite(p.offset_m)) return "offset_m must be finite";
  if (!std::isfinite(p.speed_mps)) return "speed_mps must be finite";
  if (!std::isfinite(p.arrival_time_s) || !(p.arrival_time_s > 0.0)) return "arrival_time_s must be finite and > 0";
  if (!std::isfinite(p.k_per_s) || !(p.k_per_s > 0.0)) return "k_per_s must be finite and > 0";
  if (!std::isfinite(p.g_mps2) || !(p.g_mps2 > 0.0)) return "g_mps2 must be finite and > 0";
  if (!(p.coupling_cos > 0.0 && p.coupling_cos <= 1.0)) return "coupling_cos must be in (0, 1]";
  if (!(p.max_tilt_rad >= 0.0 && p.max_tilt_rad < 1.5707)) return "max_tilt_rad must be in [0, pi/2)";
  return {};
}

LateralResult solve_lateral(const LateralProblem& p) {
  LateralResult r;
  if (!validate(p).empty()) return r;
  const double k = p.k_per_s;
  const double t = p.arrival_time_s;
  r.evaluations.add();
  const double a = k * (p.offset_m - p.speed_mps * drag_horizon_s(k, t)) / drift_time_s(k, t);
  const double angle = angle_of(p, a);
  r.status = LateralStatus::Solved;
  r.angle_rad = angle;
  if (!std::isfinite(angle) || std::abs(angle) > p.max_tilt_rad) {
    r.status = LateralStatus::Clamped;
    r.angle_rad = std::copysign(p.max_tilt_rad, std::isfinite(angle) ? angle : p.offset_m);
  }
  r.accel_mps2 = r.status == LateralStatus::Solved ? a : accel_of(p, r.angle_rad);
  r.residual_m = residual(p, r.accel_mps2, r.evaluations);
  return r;
}

LateralResult solve_lateral_bisection(const LateralProblem& p, double angle_tolerance_rad, int max_iterations) {
  LateralResult r;
  if (!validate(p).empty()) return r;
  double lo = -p.max_tilt_rad;
  double hi = p.max_tilt_rad;
  double angle = 0.0;
  double e = 0.0;
  while (r.iterations < max_iterations && hi - lo > angle_tolerance_rad) {
    angle = 0.5 * (lo + hi);
    e = residual(p, accel_of(p, angle), r.evaluations);
    ++r.iterations;
    if (e > 0.0) {
      hi = angle;
    } else {
      lo = angle;
    }
  }
  r.angle_rad = angle;
  r.accel_mps2 = accel_of(p, angle);
  r.residual_m = e;
  // Bisection converges onto the limit when the exact angle lies outside it.
  const bool at_limit = p.max_tilt_rad - std::abs(angle) <= angle_tolerance_rad;
  r.status = at_limit && std::abs(e) > 1e-9 ? LateralStatus::Clamped : LateralStatus::Solved;
  return r;
}

}  // namespace swiftlet::guidance
