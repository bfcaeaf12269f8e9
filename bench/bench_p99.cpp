// Per-call timing for the tail: each case is called N times, each call timed on its own with
// steady_clock (two clock reads around one call), the N times sorted, and mean / median / p99 /
// max reported in ns. The clock pair's own cost is measured as the "clock_overhead" case and
// is included in every other figure (not subtracted). The set-ups are those of
// bench_guidance.cpp, bench_plant_indi.cpp and bench_estimator.cpp.
//
//   bench_p99 [--calls N]      prints one JSON object {case: {mean_ns, median_ns, p99_ns, max_ns}}

#include "components/attitude/indi_controller.hpp"
#include "components/estimator/state_estimator.hpp"
#include "bench/guidance_cases.hpp"
#include "sim/plant.hpp"

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

template <class F>
nlohmann::json time_calls(int n, F&& f) {
  for (int i = 0; i < n / 10 + 10; ++i) f();  // warm caches and branch predictors
  std::vector<double> ns(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto t0 = Clock::now();
    f();
    const auto t1 = Clock::now();
    ns[std::size_t(i)] = double(std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count());
  }
  double mean = 0.0;
  for (double v : ns) mean += v;
  mean /= double(n);
  std::sort(ns.begin(), ns.end());
  auto at = [&](double p) { return ns[std::min(ns.size() - 1, std::size_t(p * double(ns.size() - 1) + 0.5))]; };
  return {{"calls", n}, {"mean_ns", mean}, {"median_ns", at(0.5)}, {"p99_ns", at(0.99)}, {"max_ns", ns.back()}};
}

}  // namespace

int main(int argc, char** argv) {
  int n = 20000;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--calls") n = std::max(100, std::stoi(argv[i + 1]));
  }
  nlohmann::json out;
  out["clock_overhead"] = time_calls(n, [] { benchmark::ClobberMemory(); });

  {
    using namespace swiftlet::guidance;
    LegState l = bench::forward_sideways_leg();
    const PlanSettings s = bench::plan_settings(false);
    for (auto [name, kind] : {std::pair{"FullSolveClosedForm", SolverKind::ClosedForm},
                              std::pair{"FullSolveBisectionBaseline", SolverKind::Bisection}}) {
      out[name] = time_calls(n, [&, kind = kind] {
        benchmark::DoNotOptimize(l);
        const Plan p = plan_leg(l, Axis::X, s, kind);
        benchmark::DoNotOptimize(p);
      });
    }
    bench::PidCase pid;
    double time = 0.0;
    out["PidUpdate"] = time_calls(n, [&] {
      benchmark::DoNotOptimize(pid.state);
      const GuidanceOutput o = pid.controller.update(pid.state, pid.target, time);
      time += 1.0 / 512.0;
      benchmark::DoNotOptimize(o);
    });
  }
  {
    using namespace swiftlet;
    const sim::VehicleParams vp;
    attitude::IndiController ctrl{attitude::IndiParams{}, vp};
    ctrl.reset(Eigen::Vector4d::Constant(vp.hover_rotor_speed_radps()));
    attitude::AttitudeSetpoint sp;
    sp.q_sp_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
    sp.thrust_n = vp.weight_n();
    const Eigen::Quaterniond q_WB(Eigen::AngleAxisd(0.1, Eigen::Vector3d(1.0, 2.0, 0.5).normalized()));
    Eigen::Vector3d gyro(0.1, -0.2, 0.05);
    out["IndiUpdate"] = time_calls(n, [&] {
      gyro.x() = -gyro.x();
      benchmark::DoNotOptimize(ctrl.update(sp, gyro, q_WB, 1.0 / 512.0));
    });

    sim::Plant plant(vp);
    sim::PlantState s;
    s.p_WB = Eigen::Vector3d(0.0, 0.0, -1e6);
    s.w_WB_B = Eigen::Vector3d(0.2, -0.1, 0.3);
    s.rotor_speed_radps.setConstant(vp.hover_rotor_speed_radps());
    plant.reset(s);
    const Eigen::Vector4d cmd(690.0, 700.0, 695.0, 692.0);
    out["PlantStepRk4"] = time_calls(n, [&] {
      plant.step(1.0 / 2048.0, cmd);
      benchmark::DoNotOptimize(plant.state());
    });
  }
  {
    using namespace swiftlet::estimator;
    constexpr std::int64_t kImuNs = 1'953'125;
    StateEstimator est{EstimatorParams{}, VehicleModel::of(swiftlet::vehicle::VehicleParams{})};
    std::int64_t t = 0;
    std::uint64_t seq = 0;
    auto imu = [&] {
      t += kImuNs;
      est.add_imu(ImuInput{t, Eigen::Vector3d(0.01, -0.02, 0.005), Eigen::Vector3d(0.1, -0.05, -9.8)});
    };
    auto mocap = [&](std::int64_t stamp) {
      const double ts = double(stamp) * 1e-9;
      return MocapInput{stamp, seq++, Eigen::Vector3d(0.1 * ts, 0.0, -1.0), Eigen::Quaterniond::Identity(), true};
    };
    for (int i = 0; i < 512; ++i) imu();
    est.add_mocap(mocap(t - 10'000'000));
    int i = 0;
    out["EstimatorUpdate"] = time_calls(n, [&] {
      imu();
      if (++i % 4 == 0) benchmark::DoNotOptimize(est.add_mocap(mocap(t - 12'000'000)));
      benchmark::DoNotOptimize(est.estimate());
    });
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}
