// An independent oracle for the bang-bang prediction (components/guidance/switching.hpp).
//
// The solvers evaluate the closed forms of components/guidance/prediction.hpp, and the
// bisection baseline they are compared with elsewhere shares eval_switch() and the finish_*
// helpers, so a modelling error in shared code shows in neither comparison. This file knows the
// model only as the thesis states it (Part I section III-A): a point mass with linear drag at
// constant altitude, m x'' = +-F - Cd x' along the critical axis, F = m A from the tilt limit, a
// full acceleration bang until the switch and a full braking bang after it. With transition
// compensation (Part I section V) the switch costs a time dt, moves the vehicle dp toward the
// target and changes its speed by dv, each linear in the speed at the switch. The oracle
// integrates that ODE with a fixed-step RK4 (nothing from prediction.hpp or switching.cpp),
// finds events (speed down to the desired speed, target reached) by bisecting the last step,
// finds the switching time by its own bracketed root search, and decides the status itself.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <random>

#include "components/guidance/params.hpp"
#include "components/guidance/switching.hpp"
#include "random_count.hpp"

namespace swiftlet::guidance {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kG = 9.81;  // m/s^2

struct State {
  double x = 0.0;  // m, along the axis toward the target
  double v = 0.0;  // m/s
};

// One RK4 step of x' = v, v' = a - k v.
State rk4(const State& s, double a, double k, double h) {
  const double k1x = s.v, k1v = a - k * s.v;
  const double v2 = s.v + 0.5 * h * k1v;
  const double k2x = v2, k2v = a - k * v2;
  const double v3 = s.v + 0.5 * h * k2v;
  const double k3x = v3, k3v = a - k * v3;
  const double v4 = s.v + h * k3v;
  const double k4x = v4, k4v = a - k * v4;
  return {s.x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x), s.v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)};
}

// Fixed step: fine against the time constant 1/k (RK4 error per step ~ (k h)^5 / 120).
double step_for(double k) { return std::min(1e-3, 0.01 / k); }

// Integrates for exactly `duration` seconds.
State flow(State s, double a, double k, double duration) {
  if (!(duration > 0.0)) return s;
  const double h = step_for(k);
  const int n = std::max(1, static_cast<int>(std::ceil(duration / h)));
  const double hh = duration / n;
  for (int i = 0; i < n; ++i) s = rk4(s, a, k, hh);
  return s;
}

struct Event {
  double t = kNaN;  // s after the start, NaN if it does not happen within the horizon
  State s;
};

// Integrates until done(state) first holds; the crossing is located by bisecting the last step.
template <class Done>
Event until(State s, double a, double k, Done done, double horizon_s = 2000.0) {
  Event e;
  if (done(s)) {
    e.t = 0.0;
    e.s = s;
    return e;
  }
  const double h = step_for(k);
  double t = 0.0;
  while (t < horizon_s) {
    const State next = rk4(s, a, k, h);
    if (done(next)) {
      double lo = 0.0, hi = h;
      for (int i = 0; i < 80 && hi - lo > 1e-15; ++i) {
        const double mid = 0.5 * (lo + hi);
        (done(rk4(s, a, k, mid)) ? hi : lo) = mid;
      }
      e.t = t + hi;
      e.s = rk4(s, a, k, hi);
      return e;
    }
    s = next;
    t += h;
  }
  return e;
}

// The manoeuvre with the switch at ts: where and when the braking bang reaches the desired
// speed. error = position there - D; NaN when braking starts below the desired speed (it can
// then never reach it).
struct Manoeuvre {
  double error_m = kNaN;
  double arrival_s = kNaN;
  double switch_speed_mps = kNaN;
  double brake_start_speed_mps = kNaN;
};

Manoeuvre fly(const SwitchProblem& p, double ts) {
  const double A = p.accel_mps2, k = p.k_per_s, vd = p.desired_speed_mps;
  const State at_switch = flow({0.0, p.speed_mps}, +A, k, ts);
  const double vs = at_switch.v;
  const TransitionLoss& l = p.loss;
  const State after{at_switch.x + l.dp0_m + l.dp_per_mps * vs, vs + l.dv0_mps + l.dv_per_mps * vs};
  Manoeuvre m;
  m.switch_speed_mps = vs;
  m.brake_start_speed_mps = after.v;
  if (after.v < vd - 1e-9) return m;
  const Event slow = until(after, -A, k, [vd](const State& s) { return s.v <= vd; });
  if (!std::isfinite(slow.t)) return m;
  m.error_m = slow.s.x - p.distance_m;
  m.arrival_s = ts + l.dt0_s + l.dt_per_mps * vs + slow.t;
  return m;
}

// Position and speed at time T of the manoeuvre switching at ts (accelerate, transition, brake).
State replay(const SwitchProblem& p, double ts, double T) {
  const State at_switch = flow({0.0, p.speed_mps}, +p.accel_mps2, p.k_per_s, ts);
  const double vs = at_switch.v;
  const TransitionLoss& l = p.loss;
  const State after{at_switch.x + l.dp0_m + l.dp_per_mps * vs, vs + l.dv0_mps + l.dv_per_mps * vs};
  return flow(after, -p.accel_mps2, p.k_per_s, T - ts - (l.dt0_s + l.dt_per_mps * vs));
}

// The root of error(ts) = 0 in [lo, hi] (error(lo) < 0 < error(hi)) by the Illinois variant of
// regula falsi, to 1e-12 s.
double root(const SwitchProblem& p, double lo, double hi, double elo, double ehi) {
  bool last_lo = false, last_hi = false;
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    double t = (lo * ehi - hi * elo) / (ehi - elo);
    if (!(t > lo && t < hi)) t = 0.5 * (lo + hi);
    const double e = fly(p, t).error_m;
    if (!std::isfinite(e)) return kNaN;
    if (e == 0.0) return t;
    if (e < 0.0) {
      lo = t;
      elo = e;
      if (last_lo) ehi *= 0.5;
      last_lo = true;
      last_hi = false;
    } else {
      hi = t;
      ehi = e;
      if (last_hi) elo *= 0.5;
      last_hi = true;
      last_lo = false;
    }
  }
  return 0.5 * (lo + hi);
}

// The oracle's own reading of a problem without transition losses.
SwitchStatus oracle_status_no_loss(const SwitchProblem& p, double& t_through_s) {
  // Accelerating the whole way: the speed at the target.
  const double D = p.distance_m;
  const Event through = until({0.0, p.speed_mps}, p.accel_mps2, p.k_per_s, [D](const State& s) { return s.x >= D; });
  t_through_s = through.t;
  if (through.s.v < p.desired_speed_mps) return SwitchStatus::DesiredSpeedUnreachable;
  // Braking now: the desired speed is reached beyond the target.
  if (fly(p, 0.0).error_m > 0.0) return SwitchStatus::TooFastToStop;
  return SwitchStatus::Solved;
}

struct Case {
  SwitchProblem p;
  bool with_loss = false;
};

// Seeded problems over the statuses: rest to rest, fast toward the target, high desired speed
// at a near target, moving away ("behind": the target lies behind the velocity), each with and
// without transition losses. Terminal speeds 1-40 m/s, legs 0.2-40 m.
Case random_case(std::mt19937_64& rng, int i) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Case c;
  SwitchProblem& p = c.p;
  double vt = 0.0;
  do {
    p.k_per_s = 0.3 + 3.7 * u(rng);
    p.accel_mps2 = kG * std::tan((10.0 + 60.0 * u(rng)) * kDegToRad);
    vt = p.accel_mps2 / p.k_per_s;
  } while (vt < 1.0 || vt > 40.0);
  p.distance_m = 0.2 + 39.8 * std::pow(u(rng), 2.0);
  switch (i % 4) {
    case 0:  // from rest or moving toward it slowly
      p.speed_mps = 0.5 * vt * u(rng);
      p.desired_speed_mps = u(rng) < 0.5 ? 0.0 : 0.8 * vt * u(rng);
      break;
    case 1: {  // fast toward a target near the full-brake stopping distance
      p.speed_mps = (0.3 + 0.9 * u(rng)) * vt;
      p.desired_speed_mps = u(rng) < 0.5 ? 0.0 : 0.5 * p.speed_mps * u(rng);
      const double vd = p.desired_speed_mps;
      const Event stop =
          until({0.0, p.speed_mps}, -p.accel_mps2, p.k_per_s, [vd](const State& s) { return s.v <= vd; });
      p.distance_m = std::max(0.05, stop.s.x * (0.3 + 1.4 * u(rng)));
      break;
    }
    case 2:  // desired speed that may not be reachable before the target
      p.speed_mps = 0.3 * vt * u(rng);
      p.desired_speed_mps = (0.3 + 0.65 * u(rng)) * vt;
      break;
    default:  // moving away, up to 1.5 terminal speeds
      p.speed_mps = -1.5 * vt * u(rng);
      p.desired_speed_mps = u(rng) < 0.5 ? 0.0 : 0.6 * vt * u(rng);
      break;
  }
  c.with_loss = (i / 4) % 2 == 1;
  if (c.with_loss) {
    // Shapes of the fitted models (deploy/vehicles/bebop.transition.yaml): a time loss of a few
    // hundredths to tenths of a second, distance gained and speed lost with the switch speed.
    p.loss.dt0_s = 0.02 + 0.28 * u(rng);
    p.loss.dt_per_mps = 0.01 * u(rng);
    p.loss.dp0_m = 0.2 * u(rng);
    p.loss.dp_per_mps = 0.3 * u(rng);
    p.loss.dv0_mps = -0.2 * u(rng);
    p.loss.dv_per_mps = -0.4 * u(rng);
  }
  return c;
}

constexpr double kPosTol = 1e-5;   // m: solver 1e-6 m plus integration error
constexpr double kTimeTol = 1e-5;  // s
constexpr double kSpeedTol = 1e-6;  // m/s, at the same time

// Checks one solver result against the oracle and counts its status in `seen`.
void check_against_oracle(const Case& c, const SwitchResult& r, const char* solver, int i,
                          std::map<SwitchStatus, int>& seen) {
  const double time_tol = kTimeTol;
  const SwitchProblem& p = c.p;
  const TransitionLoss& l = p.loss;
  SCOPED_TRACE(testing::Message() << std::setprecision(17) << solver << " case " << i << ": D " << p.distance_m
                                  << " v0 " << p.speed_mps << " vd " << p.desired_speed_mps << " A " << p.accel_mps2
                                  << " k " << p.k_per_s << " loss dt " << l.dt0_s << " + " << l.dt_per_mps << " v, dp "
                                  << l.dp0_m << " + " << l.dp_per_mps << " v, dv " << l.dv0_mps << " + "
                                  << l.dv_per_mps << " v -> " << to_string(r.status) << " ts " << r.switch_time_s
                                  << " T " << r.arrival_time_s << " residual " << r.residual_m);
  ASSERT_TRUE(std::isfinite(r.switch_time_s) && std::isfinite(r.arrival_time_s));
  if (!c.with_loss) {
    double t_through = kNaN;
    const SwitchStatus expected = oracle_status_no_loss(p, t_through);
    ASSERT_EQ(to_string(r.status), to_string(expected));
  }
  ++seen[r.status];
  switch (r.status) {
    case SwitchStatus::Solved: {
      ASSERT_GE(r.switch_time_s, 0.0);
      // The switch speed and the state at the predicted arrival, by integration.
      const State at_switch = flow({0.0, p.speed_mps}, p.accel_mps2, p.k_per_s, r.switch_time_s);
      EXPECT_NEAR(r.switch_speed_mps, at_switch.v, kSpeedTol);
      const State end = replay(p, r.switch_time_s, r.arrival_time_s);
      EXPECT_NEAR(end.x, p.distance_m, kPosTol * std::max(1.0, p.distance_m));
      EXPECT_NEAR(end.v, p.desired_speed_mps, kSpeedTol);
      EXPECT_EQ(r.arrival_speed_mps, p.desired_speed_mps);
      // The oracle's own switching time: a bracket around the solver's, then its own root.
      const Manoeuvre here = fly(p, r.switch_time_s);
      ASSERT_TRUE(std::isfinite(here.error_m)) << "braking from the switch cannot reach the desired speed";
      EXPECT_NEAR(here.error_m, 0.0, kPosTol * std::max(1.0, p.distance_m));
      EXPECT_NEAR(here.arrival_s, r.arrival_time_s, time_tol);
      const double delta = 1e-3 * std::max(1.0, r.switch_time_s);
      const double lo = std::max(0.0, r.switch_time_s - delta), hi = r.switch_time_s + delta;
      const Manoeuvre mlo = fly(p, lo), mhi = fly(p, hi);
      if (lo == 0.0 && mlo.error_m >= 0.0) {
        // Braking now is just in time.
        EXPECT_LE(mlo.error_m, kPosTol);
        EXPECT_LE(r.switch_time_s, time_tol);
      } else if (std::isfinite(mlo.error_m)) {
        ASSERT_LT(mlo.error_m, 0.0) << "an earlier switch already overshoots";
        ASSERT_GT(mhi.error_m, 0.0) << "a later switch still falls short";
        const double ts = root(p, lo, hi, mlo.error_m, mhi.error_m);
        EXPECT_NEAR(r.switch_time_s, ts, time_tol);
        EXPECT_NEAR(r.arrival_time_s, fly(p, ts).arrival_s, time_tol);
      }
      break;
    }
    case SwitchStatus::TooFastToStop: {
      EXPECT_EQ(r.switch_time_s, 0.0);
      EXPECT_EQ(r.switch_speed_mps, p.speed_mps);
      // Braking now reaches the desired speed only beyond the target.
      const Manoeuvre now = fly(p, 0.0);
      if (std::isfinite(now.error_m)) {
        EXPECT_GT(now.error_m, 0.0);
      }
      // Transition at v0, then the full brake until the target.
      const double v0 = p.speed_mps;
      const State after{l.dp0_m + l.dp_per_mps * v0, v0 + l.dv0_mps + l.dv_per_mps * v0};
      const double D = p.distance_m;
      const Event hit = until(after, -p.accel_mps2, p.k_per_s, [D](const State& s) { return s.x >= D; });
      ASSERT_TRUE(std::isfinite(hit.t)) << "the full brake stops short of the target";
      const double dt = l.dt0_s + l.dt_per_mps * v0;
      EXPECT_NEAR(r.arrival_time_s, dt + hit.t, time_tol);
      // At the predicted arrival: at the target (or beyond, if the transition alone carried the
      // vehicle past it), at the predicted speed.
      const State end = flow(after, -p.accel_mps2, p.k_per_s, r.arrival_time_s - dt);
      if (hit.t > 0.0) {
        EXPECT_NEAR(end.x, p.distance_m, kPosTol * std::max(1.0, p.distance_m));
      } else {
        EXPECT_GE(end.x, p.distance_m);
      }
      EXPECT_NEAR(r.arrival_speed_mps, end.v, kSpeedTol);
      if (!c.with_loss) {
        EXPECT_GT(r.arrival_speed_mps, p.desired_speed_mps);
      }
      break;
    }
    case SwitchStatus::DesiredSpeedUnreachable: {
      // Accelerating through the target.
      const double D = p.distance_m;
      const Event hit =
          until({0.0, p.speed_mps}, p.accel_mps2, p.k_per_s, [D](const State& s) { return s.x >= D; });
      ASSERT_TRUE(std::isfinite(hit.t));
      EXPECT_NEAR(r.arrival_time_s, hit.t, time_tol);
      EXPECT_EQ(r.switch_time_s, r.arrival_time_s);
      const State end = flow({0.0, p.speed_mps}, p.accel_mps2, p.k_per_s, r.arrival_time_s);
      EXPECT_NEAR(end.x, p.distance_m, kPosTol * std::max(1.0, p.distance_m));
      EXPECT_NEAR(r.arrival_speed_mps, end.v, kSpeedTol);
      if (!c.with_loss) {
        EXPECT_LT(r.arrival_speed_mps, p.desired_speed_mps + kSpeedTol);
      }
      break;
    }
    default:
      FAIL() << "unexpected status";
  }
}

TEST(SwitchingOracle, IntegratorReproducesHandComputedMotion) {
  // The oracle itself against a hand computation: from rest with a = 2 m/s^2, k = 0.5 1/s,
  // v(t) = 4 (1 - e^{-t/2}), x(t) = 4 t - 8 (1 - e^{-t/2}); at t = 2 s: v = 2.528482, x = 2.943036.
  const State s = flow({0.0, 0.0}, 2.0, 0.5, 2.0);
  EXPECT_NEAR(s.v, 4.0 * (1.0 - std::exp(-1.0)), 1e-11);
  EXPECT_NEAR(s.x, 8.0 - 8.0 * (1.0 - std::exp(-1.0)), 1e-11);
  // Braking from 3 m/s to rest, a = -2, k = 0.5: t = 2 ln(1 + 3 * 0.5 / 2) = 2 ln 1.75 = 1.119232 s,
  // x = (3 - 0) / 0.5 - 4 t = 6 - 4.476930 = 1.523070 m.
  const Event stop = until({0.0, 3.0}, -2.0, 0.5, [](const State& x) { return x.v <= 0.0; });
  EXPECT_NEAR(stop.t, 2.0 * std::log(1.75), 1e-12);
  EXPECT_NEAR(stop.s.x, 6.0 - 8.0 * std::log(1.75), 1e-10);
}

TEST(SwitchingOracle, RestToRestTableOneLegMatchesIntegration) {
  // Table I vehicle, 70 deg, 30 m from rest to rest (the thesis's Fig. 2 leg).
  SwitchProblem p;
  p.distance_m = 30.0;
  p.k_per_s = 0.57 / 0.452;
  p.accel_mps2 = kG * std::tan(70.0 * kDegToRad);
  const SwitchResult r = solve_switch(p);
  ASSERT_EQ(r.status, SwitchStatus::Solved);
  const Manoeuvre m0 = fly(p, 1.0), m1 = fly(p, 3.0);
  ASSERT_LT(m0.error_m, 0.0);
  ASSERT_GT(m1.error_m, 0.0);
  const double ts = root(p, 1.0, 3.0, m0.error_m, m1.error_m);
  EXPECT_NEAR(r.switch_time_s, ts, 1e-7);
  EXPECT_NEAR(r.arrival_time_s, fly(p, ts).arrival_s, 1e-7);
  const State end = replay(p, r.switch_time_s, r.arrival_time_s);
  EXPECT_NEAR(end.x, 30.0, 1e-6);
  EXPECT_NEAR(end.v, 0.0, 1e-6);
}

TEST(SwitchingOracle, TooFastToStopArrivalIncludesTheTransition) {
  // 15 m/s toward a target 2.5 m away (a full brake needs 2.88 m), with a 0.128 s time loss
  // (the thesis's Part III 4.5): arrival = 0.128 s + the braking time to 2.5 m.
  SwitchProblem p;
  p.distance_m = 2.5;
  p.speed_mps = 15.0;
  p.k_per_s = 0.57 / 0.452;
  p.accel_mps2 = kG * std::tan(70.0 * kDegToRad);
  p.loss.dt0_s = 0.128;
  const SwitchResult r = solve_switch(p);
  ASSERT_EQ(r.status, SwitchStatus::TooFastToStop);
  const Event hit = until({0.0, 15.0}, -p.accel_mps2, p.k_per_s, [](const State& s) { return s.x >= 2.5; });
  ASSERT_TRUE(std::isfinite(hit.t));
  EXPECT_NEAR(r.arrival_time_s, 0.128 + hit.t, 1e-6);
  EXPECT_NEAR(r.arrival_speed_mps, hit.s.v, 1e-6);
  const SwitchResult b = solve_switch_bisection(p);
  ASSERT_EQ(b.status, SwitchStatus::TooFastToStop);
  EXPECT_NEAR(b.arrival_time_s, 0.128 + hit.t, 1e-6);
}

TEST(SwitchingOracle, TooFastByLessThanTheFirstGuessSaysIsTooFast) {
  // Found by the randomized case below at 20000 cases: with speed-dependent losses the first
  // guess of solve_switch was a tiny positive switching time, so E(0) was never evaluated, and
  // the Newton bracket closed onto ts = 0 from above with E = 8e-5 m > 0. It returned "solved"
  // at ts = 6e-10 s with a residual 80 times its tolerance; braking now is already late.
  SwitchProblem p;
  p.distance_m = 0.10834128094466053;
  p.speed_mps = 0.82080620536694771;
  p.accel_mps2 = 3.627398074117032;
  p.k_per_s = 2.0709484493279566;
  p.loss = {0.13952569077327515, 0.0044900985360413143, 0.082080436534100187,
            0.0084870492689804403, -0.13948809894776831, -0.34014751296972945};
  const Manoeuvre now = fly(p, 0.0);
  ASSERT_GT(now.error_m, 5e-5);  // the oracle: braking now stops 0.08 mm beyond the target
  std::map<SwitchStatus, int> seen;
  check_against_oracle({p, true}, solve_switch(p), "solve_switch", 0, seen);
  check_against_oracle({p, true}, solve_switch_bisection(p), "solve_switch_bisection", 0, seen);
  EXPECT_EQ(seen[SwitchStatus::TooFastToStop], 2);
}

TEST(SwitchingOracle, RandomProblemsMatchTheIntegratedModelForEveryStatus) {
  std::mt19937_64 rng(20211122);
  std::map<SwitchStatus, int> seen, seen_loss, seen_bisection;
  int behind_solved = 0, behind_beyond_terminal = 0;
  const int count = test::random_count(1200);
  BisectionSettings tight;
  tight.time_tolerance_s = 1e-12;
  tight.max_iterations = 200;
  for (int i = 0; i < count; ++i) {
    const Case c = random_case(rng, i);
    const SwitchResult r = solve_switch(c.p);
    check_against_oracle(c, r, "solve_switch", i, c.with_loss ? seen_loss : seen);
    if (HasFatalFailure() || HasNonfatalFailure()) return;  // one case's report is enough
    // The baseline shares no closed form with the oracle either.
    check_against_oracle(c, solve_switch_bisection(c.p, tight), "solve_switch_bisection", i, seen_bisection);
    if (HasFatalFailure() || HasNonfatalFailure()) return;
    if (c.p.speed_mps < 0.0 && r.status == SwitchStatus::Solved) {
      ++behind_solved;
      if (c.p.speed_mps < -c.p.accel_mps2 / c.p.k_per_s) ++behind_beyond_terminal;
    }
  }
  // Every status, with and without losses, and the target behind the velocity, must be drawn.
  for (auto* m : {&seen, &seen_loss}) {
    EXPECT_GT((*m)[SwitchStatus::Solved], count / 8);
    EXPECT_GT((*m)[SwitchStatus::TooFastToStop], count / 40);
    EXPECT_GT((*m)[SwitchStatus::DesiredSpeedUnreachable], count / 60);
  }
  EXPECT_GT(behind_solved, count / 20);
  EXPECT_GT(behind_beyond_terminal, 0);
}

TEST(SwitchingOracle, BrakeReoptimizationMatchesIntegration) {
  // solve_brake (Part III 4.2.4): the braking acceleration it returns, integrated, must reach the
  // desired speed at the target at the predicted time; full brake / coast claims likewise.
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::map<BrakeStatus, int> seen;
  const int count = test::random_count(1200);
  for (int i = 0; i < count; ++i) {
    SwitchProblem p;
    p.k_per_s = 0.3 + 3.7 * u(rng);
    p.accel_mps2 = kG * std::tan((10.0 + 60.0 * u(rng)) * kDegToRad);
    p.speed_mps = 0.5 + 15.0 * u(rng);
    p.desired_speed_mps = u(rng) < 0.5 ? 0.0 : 1.2 * p.speed_mps * u(rng);
    p.distance_m = 0.1 + 2.0 * p.speed_mps / p.k_per_s * u(rng);
    const BrakeResult r = solve_brake(p);
    ++seen[r.status];
    SCOPED_TRACE(testing::Message() << "case " << i << " -> " << to_string(r.status));
    const double vd = p.desired_speed_mps, D = p.distance_m;
    auto reach_vd = [vd](const State& s) { return s.v <= vd; };
    if (p.speed_mps <= vd) {
      ASSERT_EQ(r.status, BrakeStatus::Arrived);
      continue;
    }
    // Drag alone never quite stops the vehicle: for vd = 0 coast down to 1e-7 of the speed.
    const double coast_to = std::max(vd, 1e-7 * p.speed_mps);
    const Event coast =
        until({0.0, p.speed_mps}, 0.0, p.k_per_s, [coast_to](const State& s) { return s.v <= coast_to; });
    const Event full = until({0.0, p.speed_mps}, -p.accel_mps2, p.k_per_s, reach_vd);
    ASSERT_TRUE(std::isfinite(coast.t) && std::isfinite(full.t));
    if (coast.s.x <= D) {
      ASSERT_EQ(r.status, BrakeStatus::BrakingEarly);
      EXPECT_EQ(r.accel_mps2, 0.0);
      if (vd > 0.0) {
        EXPECT_NEAR(r.arrival_time_s, coast.t, 1e-6);
      }
      continue;
    }
    if (full.s.x >= D) {
      ASSERT_EQ(r.status, BrakeStatus::TooFastToStop);
      EXPECT_EQ(r.accel_mps2, p.accel_mps2);
      EXPECT_NEAR(r.arrival_time_s, full.t, 1e-6);
      EXPECT_NEAR(r.residual_m, full.s.x - D, 1e-6);
      continue;
    }
    ASSERT_EQ(r.status, BrakeStatus::Solved);
    ASSERT_GT(r.accel_mps2, 0.0);
    ASSERT_LT(r.accel_mps2, p.accel_mps2);
    const Event got = until({0.0, p.speed_mps}, -r.accel_mps2, p.k_per_s, reach_vd);
    EXPECT_NEAR(got.s.x, D, 1e-5 * std::max(1.0, D));
    EXPECT_NEAR(got.t, r.arrival_time_s, 1e-6);
    if (HasFailure()) return;
  }
  EXPECT_GT(seen[BrakeStatus::Solved], count / 10);
  EXPECT_GT(seen[BrakeStatus::TooFastToStop], count / 20);
  EXPECT_GT(seen[BrakeStatus::BrakingEarly], count / 20);
  EXPECT_GT(seen[BrakeStatus::Arrived], 0);
}

}  // namespace
}  // namespace swiftlet::guidance
