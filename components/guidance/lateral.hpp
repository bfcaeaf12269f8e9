#pragma once
// The non-critical axis (thesis Part I section III-B b): one constant angle that zeroes the
// lateral error at the critical axis' predicted arrival time. Equation (2a) is linear in the
// acceleration, so tan(angle) has an exact closed form; the bisection is the thesis's baseline.
// No DDS: Eigen and the standard library only; the node does the topics.

#include <string>
#include <string_view>

#include "components/guidance/prediction.hpp"

namespace swiftlet::guidance {

struct LateralProblem {
  double offset_m = 0.0;         // m, target minus vehicle along the axis (signed)
  double speed_mps = 0.0;        // m/s, current velocity along the axis (signed)
  double arrival_time_s = 0.0;   // s, when the offset must be zero, > 0
  double k_per_s = 1.0;          // 1/s, Cd / m
  double g_mps2 = 9.81;          // m/s^2
  double coupling_cos = 1.0;     // -, accel = g tan(angle) / coupling_cos (cos(pitch) for roll)
  double max_tilt_rad = 1.0;     // rad, |angle| limit
};

enum class LateralStatus {
  Solved,        // the angle zeroes the offset at the arrival time
  Clamped,       // the angle needed exceeds the tilt limit; the limit is returned
  InvalidInput,  // see validate(LateralProblem)
};
std::string_view to_string(LateralStatus s);

struct LateralResult {
  LateralStatus status = LateralStatus::InvalidInput;
  double angle_rad = 0.0;       // rad, signed: positive accelerates along +axis
  double accel_mps2 = 0.0;      // m/s^2, thrust acceleration of that angle
  double residual_m = 0.0;      // m, predicted position minus target at the arrival time
  int iterations = 0;
  ModelEvaluations evaluations;
};

/// "" when the problem is well posed, else a message naming the offending field.
std::string validate(const LateralProblem& p);

/// Exact: a = k (offset - v0 H) / (T - H), H = (1 - e^{-kT}) / k.
LateralResult solve_lateral(const LateralProblem& p);

/// The thesis's baseline: bisection on the angle over [-max, max] until the bracket is below
/// angle_tolerance_rad.
LateralResult solve_lateral_bisection(const LateralProblem& p, double angle_tolerance_rad, int max_iterations = 60);

}  // namespace swiftlet::guidance
