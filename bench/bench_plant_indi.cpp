// One INDI update and one RK4 plant step, the two calls the 512 Hz loop and the plant make, and
// one control period of the simulation harness (IMU, INDI, four plant steps), what every
// in-process flight costs per 1/512 s.

#include "components/attitude/indi_controller.hpp"
#include "sim/plant.hpp"
#include "tools/sim_harness.hpp"

#include <benchmark/benchmark.h>

namespace {

using swiftlet::attitude::AttitudeSetpoint;
using swiftlet::attitude::IndiController;
using swiftlet::attitude::IndiParams;
using swiftlet::sim::Plant;
using swiftlet::sim::PlantState;
using swiftlet::sim::VehicleParams;

void BM_IndiUpdate(benchmark::State& state) {
  const VehicleParams vp;
  IndiController ctrl{IndiParams{}, vp};
  ctrl.reset(Eigen::Vector4d::Constant(vp.hover_rotor_speed_radps()));
  AttitudeSetpoint sp;
  sp.q_sp_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  sp.thrust_n = vp.weight_n();
  const Eigen::Quaterniond q_WB(Eigen::AngleAxisd(0.1, Eigen::Vector3d(1.0, 2.0, 0.5).normalized()));
  Eigen::Vector3d gyro(0.1, -0.2, 0.05);
  for (auto _ : state) {
    gyro.x() = -gyro.x();  // keep the filters moving
    benchmark::DoNotOptimize(ctrl.update(sp, gyro, q_WB, 1.0 / 512.0));
  }
}
BENCHMARK(BM_IndiUpdate);

void BM_PlantStepRk4(benchmark::State& state) {
  const VehicleParams vp;
  Plant plant(vp);
  PlantState s;
  s.p_WB = Eigen::Vector3d(0.0, 0.0, -1e6);  // far from the ground for the whole run
  s.w_WB_B = Eigen::Vector3d(0.2, -0.1, 0.3);
  s.rotor_speed_radps.setConstant(vp.hover_rotor_speed_radps());
  plant.reset(s);
  const Eigen::Vector4d cmd(690.0, 700.0, 695.0, 692.0);
  for (auto _ : state) {
    plant.step(1.0 / 2048.0, cmd);
    benchmark::DoNotOptimize(plant.state());
  }
}
BENCHMARK(BM_PlantStepRk4);

void BM_HarnessControlPeriod(benchmark::State& state) {
  swiftlet::tools::HarnessConfig c;
  c.p_start_WB = Eigen::Vector3d(0.0, 0.0, -1e6);  // far from the ground for the whole run
  swiftlet::tools::SimHarness harness(c);
  AttitudeSetpoint sp;
  sp.thrust_n = c.vehicle.weight_n();
  double roll = 0.1;
  for (auto _ : state) {
    roll = -roll;  // a step every period keeps INDI and the rotors moving
    sp.q_sp_WB = Eigen::Quaterniond(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
    benchmark::DoNotOptimize(harness.step([&](const swiftlet::tools::HarnessTick&) { return sp; }));
  }
}
BENCHMARK(BM_HarnessControlPeriod);

}  // namespace
