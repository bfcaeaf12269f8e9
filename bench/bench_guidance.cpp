// One full solve (critical + lateral axis) with the production solver and with the thesis's
// bisection (Algorithm 1, the baseline), one compensated solve, and one PID update.
// Counter "evaluations": closed-form model evaluations per solve.

#include <benchmark/benchmark.h>

#include "bench/guidance_cases.hpp"

namespace {

using namespace swiftlet::guidance;

void run_plan(benchmark::State& state, SolverKind kind, bool compensate) {
  const PlanSettings s = bench::plan_settings(compensate);
  LegState l = bench::forward_sideways_leg();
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

// One update per iteration, 1/512 s of controller time apart; with count_evaluations the
// counter "evaluations" of the last one.
template <class Controller>
void run_updates(benchmark::State& state, Controller& c, GuidanceState s, const Target& t, bool count_evaluations) {
  double time = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s);
    const GuidanceOutput o = c.update(s, t, time);
    time += 1.0 / 512.0;
    benchmark::DoNotOptimize(o);
    if (count_evaluations) state.counters["evaluations"] = o.status.evaluations;
  }
}

void BM_PidUpdate(benchmark::State& state) {
  bench::PidCase pid;
  run_updates(state, pid.controller, pid.state, pid.target, false);
}

void BM_BangBangControllerUpdate(benchmark::State& state) {
  GuidanceParams gp;
  gp.vehicle = VehicleParams::of(swiftlet::vehicle::VehicleParams{});
  BangBangController c(gp);
  GuidanceState s;
  s.v_WB_W = {3.0, 0.5, 0.0};
  Target t;
  t.p_WT = {10.0, 2.0, 0.0};
  run_updates(state, c, s, t, true);
}

}  // namespace

BENCHMARK(BM_FullSolveClosedForm);
BENCHMARK(BM_FullSolveBisectionBaseline);
BENCHMARK(BM_FullSolveCompensated);
BENCHMARK(BM_FullSolveCompensatedBisection);
BENCHMARK(BM_PidUpdate);
BENCHMARK(BM_BangBangControllerUpdate);
