// One full solve (critical + lateral axis) with the production solver and with the thesis's
// bisection (Algorithm 1, the baseline), one compensated solve, and one PID update.
// Counter "evaluations": closed-form model evaluations per solve.

#include <benchmark/benchmark.h>

#include "components/guidance/bangbang.hpp"
#include "components/guidance/pid.hpp"

namespace {

using namespace swiftlet::guidance;

// A forward-sideways leg of the thesis's Fig. 1 (10 m ahead, 5 m right), mid-flight.
LegState leg() {
  LegState l;
  l.p_BT_L = {10.0, 2.0};
  l.v_WB_L = {3.0, 0.5};
  return l;
}

void run_plan(benchmark::State& state, SolverKind kind, bool compensate) {
  PlanSettings s;
  s.vehicle = VehicleParams::of(swiftlet::vehicle::VehicleParams{});
  if (compensate) s.compensation = TransitionCompensationParams{};
  LegState l = leg();
  int evals = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(l);
    const Plan p = plan_leg(l, Axis::X, s, kind);
    evals = p.evaluations;
    benchmark::DoNotOptimize(p);
  }
  state.counters["evaluations"] = evals;
}

void BM_FullSolveClosedForm(benchmark::State& st) { run_plan(st, SolverKind::ClosedForm, false); }
void BM_FullSolveBisectionBaseline(benchmark::State& st) { run_plan(st, SolverKind::Bisection, false); }
void BM_FullSolveCompensated(benchmark::State& st) { run_plan(st, SolverKind::ClosedForm, true); }
void BM_FullSolveCompensatedBisection(benchmark::State& st) { run_plan(st, SolverKind::Bisection, true); }

void BM_PidUpdate(benchmark::State& state) {
  PidController c(PidParams{}, AltitudeParams{}, VehicleParams::of(swiftlet::vehicle::VehicleParams{}));
  GuidanceState s;
  s.v_WB_W = {2.0, 0.1, 0.0};
  Target t;
  t.p_WT = {4.0, 1.0, -1.0};
  double time = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s);
    const GuidanceOutput o = c.update(s, t, time);
    time += 1.0 / 512.0;
    benchmark::DoNotOptimize(o);
  }
}

void BM_BangBangControllerUpdate(benchmark::State& state) {
  GuidanceParams gp;
  gp.vehicle = VehicleParams::of(swiftlet::vehicle::VehicleParams{});
  BangBangController c(gp);
  GuidanceState s;
  s.v_WB_W = {3.0, 0.5, 0.0};
  Target t;
  t.p_WT = {10.0, 2.0, 0.0};
  double time = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s);
    const GuidanceOutput o = c.update(s, t, time);
    time += 1.0 / 512.0;
    benchmark::DoNotOptimize(o);
    state.counters["evaluations"] = o.status.evaluations;
  }
}

}  // namespace

BENCHMARK(BM_FullSolveClosedForm);
BENCHMARK(BM_FullSolveBisectionBaseline);
BENCHMARK(BM_FullSolveCompensated);
BENCHMARK(BM_FullSolveCompensatedBisection);
BENCHMARK(BM_PidUpdate);
BENCHMARK(BM_BangBangControllerUpdate);
