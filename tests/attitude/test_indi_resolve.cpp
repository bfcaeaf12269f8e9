// IndiController::resolve: a command solved again within one gyro interval is the command that
// update() would have given for the newer input, and it leaves the controller's history as if
// update() had been given that input in the first place.
#include "components/attitude/indi_controller.hpp"
#include "sim/vehicle_params.hpp"

#include <gtest/gtest.h>

#include <random>

namespace swiftlet::attitude {
namespace {

AttitudeSetpoint setpoint(double roll_rad, double thrust_n) {
  AttitudeSetpoint sp;
  sp.q_sp_WB = Eigen::Quaterniond(Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()));
  sp.thrust_n = thrust_n;
  return sp;
}

// Both controllers through the same seeded history of gyro samples and setpoints.
struct Pair {
  IndiController a{IndiParams{}, sim::VehicleParams{}};
  IndiController b{IndiParams{}, sim::VehicleParams{}};
  std::mt19937 rng{7};
  const double hover_n = sim::VehicleParams{}.weight_n();

  Eigen::Vector3d gyro() {
    std::normal_distribution<double> n(0.0, 0.3);
    return {n(rng), n(rng), n(rng)};
  }
  void warm_up(int steps) {
    for (int i = 0; i < steps; ++i) {
      const Eigen::Vector3d w = gyro();
      const AttitudeSetpoint sp = setpoint(0.01 * i, hover_n);
      a.update(sp, w, Eigen::Quaterniond::Identity(), 1.0 / 512);
      b.update(sp, w, Eigen::Quaterniond::Identity(), 1.0 / 512);
    }
  }
};

TEST(IndiResolve, EqualsUpdateWithTheNewerInput) {
  Pair p;
  p.warm_up(50);
  const Eigen::Vector3d w = p.gyro();
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()));
  const AttitudeSetpoint old_sp = setpoint(0.1, p.hover_n), new_sp = setpoint(-0.2, 1.2 * p.hover_n);
  p.a.update(old_sp, w, q, 1.0 / 512);
  const IndiOutput resolved = p.a.resolve(new_sp, w, q);
  const IndiOutput direct = p.b.update(new_sp, w, q, 1.0 / 512);
  EXPECT_EQ(resolved.status, direct.status);
  EXPECT_TRUE(resolved.rotor_speed_cmd_radps.isApprox(direct.rotor_speed_cmd_radps, 1e-12))
      << resolved.rotor_speed_cmd_radps.transpose() << " vs " << direct.rotor_speed_cmd_radps.transpose();
  // The next steps agree too: resolve() left the history as update(new_sp) would have.
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector3d wi = p.gyro();
    const AttitudeSetpoint sp = setpoint(-0.01 * i, p.hover_n);
    const IndiOutput oa = p.a.update(sp, wi, q, 1.0 / 512);
    const IndiOutput ob = p.b.update(sp, wi, q, 1.0 / 512);
    ASSERT_TRUE(oa.rotor_speed_cmd_radps.isApprox(ob.rotor_speed_cmd_radps, 1e-12)) << "step " << i;
  }
}

TEST(IndiResolve, SameInputGivesTheSameCommand) {
  Pair p;
  p.warm_up(30);
  const Eigen::Vector3d w = p.gyro();
  const AttitudeSetpoint sp = setpoint(0.3, p.hover_n);
  const IndiOutput first = p.a.update(sp, w, Eigen::Quaterniond::Identity(), 1.0 / 512);
  const IndiOutput again = p.a.resolve(sp, w, Eigen::Quaterniond::Identity());
  EXPECT_TRUE(first.rotor_speed_cmd_radps.isApprox(again.rotor_speed_cmd_radps, 1e-12));
}

TEST(IndiResolve, NeedsAnUpdateFirstAndRejectsBadInput) {
  IndiController c{IndiParams{}, sim::VehicleParams{}};
  const double hover_n = sim::VehicleParams{}.weight_n();
  EXPECT_EQ(c.resolve(setpoint(0.0, hover_n), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()).status,
            IndiStatus::InputRejected);
  const IndiOutput ok = c.update(setpoint(0.0, hover_n), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), 1.0 / 512);
  const IndiOutput bad = c.resolve(setpoint(0.0, std::nan("")), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  EXPECT_EQ(bad.status, IndiStatus::InputRejected);
  EXPECT_EQ(bad.rotor_speed_cmd_radps, ok.rotor_speed_cmd_radps);  // the last command is repeated
  EXPECT_EQ(c.rejected_inputs(), 1u);  // only the bad input: before update() nothing was rejected
}

}  // namespace
}  // namespace swiftlet::attitude
