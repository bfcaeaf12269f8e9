#pragma once
// The critical-axis solvers: the switching time of the bang-bang manoeuvre (thesis Part I
// section III-B, Algorithm 1) and the braking re-optimization (Part III 4.2.4).
// No DDS: Eigen and the standard library only; the node does the topics.
//
// Everything here is one-dimensional and sign-normalised: the axis points from the vehicle
// to the target, the target lies at distance D > 0, and the vehicle accelerates with +A until
// the switch and brakes with -A afterwards.
//
// E(ts) is the position at which the braking segment reaches the desired speed, minus D.
// Without compensation the explicit time-to-speed of the braking segment makes E collapse to
//   E = (v0 - vd) / k - D - (V / k) ln( w (2V + (v0 - V) w) / (vd + V) ),  w = e^{-k ts}, V = A / k,
// so E = 0 is a quadratic in w. The production solver uses that exact root and polishes with a
// safeguarded Newton step only where the transition losses depend on the switch speed.

#include <string>
#include <string_view>

#include "components/guidance/prediction.hpp"

namespace swiftlet::guidance {

/// Transition losses of one switch (thesis Part I section V), linear in the speed toward the
/// target at the switch; the rotation angle is already applied.
struct TransitionLoss {
  double dt0_s = 0.0;         // s, time lost at zero speed
  double dt_per_mps = 0.0;    // s per m/s
  double dp0_m = 0.0;         // m, distance moved toward the target at zero speed
  double dp_per_mps = 0.0;    // s, distance per m/s
  double dv0_mps = 0.0;       // m/s, speed change at zero speed
  double dv_per_mps = 0.0;    // -, speed change per m/s

  double dt(double v_mps) const { return dt0_s + dt_per_mps * v_mps; }
  double dp(double v_mps) const { return dp0_m + dp_per_mps * v_mps; }
  double dv(double v_mps) const { return dv0_mps + dv_per_mps * v_mps; }
  bool speed_dependent() const { return dp_per_mps != 0.0 || dv_per_mps != 0.0; }
};

struct SwitchProblem {
  double distance_m = 0.0;         // m, target along the axis, > 0
  double speed_mps = 0.0;          // m/s, current velocity toward the target (negative: moving away)
  double desired_speed_mps = 0.0;  // m/s, speed toward the target at the target, >= 0
  double accel_mps2 = 0.0;         // m/s^2, thrust acceleration magnitude of both bangs, > 0
  double k_per_s = 1.0;            // 1/s, Cd / m
  TransitionLoss loss;             // zero when not compensating
};

enum class SwitchStatus {
  Solved,                   // braking at switch_time_s reaches the target at the desired speed
  TooFastToStop,            // braking now at the full angle still arrives too fast
  DesiredSpeedUnreachable,  // accelerating the whole way still arrives slower than desired
  InvalidInput,             // see validate(SwitchProblem)
  NoConvergence,            // iteration limit; the best bracket point is returned
};
std::string_view to_string(SwitchStatus s);

struct SwitchResult {
  SwitchStatus status = SwitchStatus::InvalidInput;
  double switch_time_s = 0.0;      // s from now until braking starts (0: brake now)
  double arrival_time_s = 0.0;     // s from now until the target is reached
  double switch_speed_mps = 0.0;   // m/s toward the target at the switch
  double arrival_speed_mps = 0.0;  // m/s toward the target at the target (predicted)
  double residual_m = 0.0;         // m, E at the returned switch time
  int iterations = 0;              // -, root-finder iterations
  ModelEvaluations evaluations;    // closed-form evaluations used
};

/// "" when the problem is well posed, else a message naming the offending field.
std::string validate(const SwitchProblem& p);

/// E(ts) (m) and, when asked, the predicted arrival time (s) and switch speed (m/s). Costs 4
/// evaluations: position and velocity at the switch, time to the desired speed and position
/// there (the thesis's count per iteration).
double switch_error(const SwitchProblem& p, double ts_s, ModelEvaluations& n, double* arrival_s = nullptr,
                    double* switch_speed_mps = nullptr);

struct BisectionSettings {
  double initial_guess_s = 5.0;         // s, t1 of Algorithm 1
  double time_tolerance_s = 0.01;       // s, stop once t1 - t0 is below
  double position_tolerance_m = 0.0;    // m, E_T: stop once |E| is below
  int max_iterations = 60;              // -, bisection steps
};

/// The thesis's Algorithm 1: bisection on the switching time between t0 = 0 and t1 = the initial
/// guess. t1 is doubled while E(t1) < 0 (the thesis leaves a too-short guess open). The baseline.
SwitchResult solve_switch_bisection(const SwitchProblem& p, const BisectionSettings& s = {});

struct RootSettings {
  double position_tolerance_m = 1e-6;  // m
  double time_tolerance_s = 1e-9;      // s
  int max_iterations = 60;             // -
};

/// The production solver: the exact root of the uncompensated problem, refined by a
/// bracketed Newton iteration when the transition losses depend on the switch speed.
SwitchResult solve_switch(const SwitchProblem& p, const RootSettings& s = {});

enum class BrakeStatus {
  Solved,         // braking with accel_mps2 reaches the desired speed at the target
  TooFastToStop,  // even the full braking acceleration arrives too fast: full brake
  BrakingEarly,   // drag alone slows below the desired speed before the target: no brake
  Arrived,        // already at or below the desired speed: the braking segment is over
  InvalidInput,
};
std::string_view to_string(BrakeStatus s);

struct BrakeResult {
  BrakeStatus status = BrakeStatus::InvalidInput;
  double accel_mps2 = 0.0;        // m/s^2, braking thrust acceleration, in [0, max]
  double arrival_time_s = 0.0;    // s until the desired speed is reached
  double residual_m = 0.0;        // m, position where the desired speed is reached minus D
  int iterations = 0;
  ModelEvaluations evaluations;
};

/// Part III 4.2.4: the braking acceleration that reaches the target at the desired speed,
/// so that an early brake is not a full brake. Uses p.accel_mps2 as the upper bound.
BrakeResult solve_brake(const SwitchProblem& p, const RootSettings& s = {});

/// Time (s) for a segment starting at position 0 to reach position distance_m > 0, or NaN
/// when it does not within max_time_s. Safeguarded Newton on x(t) - D.
double time_to_position(const Segment& seg, double distance_m, double max_time_s, const RootSettings& s,
                        ModelEvaluations& n, int* iterations = nullptr);

}  // namespace swiftlet::guidance
