// One estimator update: predict with an IMU sample, and a 120 Hz-like mocap correction (late,
// at its stamp) every 4th call; plus the two separately.

#include "components/estimator/state_estimator.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace swiftlet::estimator;

constexpr std::int64_t kImuNs = 1'953'125;

struct Rig {
  StateEstimator est{EstimatorParams{}, VehicleModel::of(swiftlet::vehicle::VehicleParams{})};
  std::int64_t t = 0;
  std::uint64_t seq = 0;
  Rig() {
    for (int i = 0; i < 512; ++i) imu();
    est.add_mocap(mocap(t - 10'000'000));
  }
  void imu() {
    t += kImuNs;
    est.add_imu(ImuInput{t, Eigen::Vector3d(0.01, -0.02, 0.005), Eigen::Vector3d(0.1, -0.05, -9.8)});
  }
  MocapInput mocap(std::int64_t stamp) {
    const double ts = double(stamp) * 1e-9;
    return MocapInput{stamp, seq++, Eigen::Vector3d(0.1 * ts, 0.0, -1.0), Eigen::Quaterniond::Identity(), true};
  }
};

void BM_EstimatorUpdate(benchmark::State& state) {
  Rig r;
  int i = 0;
  for (auto _ : state) {
    r.imu();
    if (++i % 4 == 0) benchmark::DoNotOptimize(r.est.add_mocap(r.mocap(r.t - 12'000'000)));
    benchmark::DoNotOptimize(r.est.estimate());
  }
}
BENCHMARK(BM_EstimatorUpdate);

void BM_EstimatorPredict(benchmark::State& state) {
  Rig r;
  for (auto _ : state) {
    r.imu();
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EstimatorPredict);

void BM_EstimatorCorrect(benchmark::State& state) {
  Rig r;
  for (auto _ : state) {
    state.PauseTiming();
    for (int k = 0; k < 4; ++k) r.imu();
    const MocapInput m = r.mocap(r.t - 12'000'000);
    state.ResumeTiming();
    benchmark::DoNotOptimize(r.est.add_mocap(m));
  }
}
BENCHMARK(BM_EstimatorCorrect);

}  // namespace
