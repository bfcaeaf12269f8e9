#include "sim/plant.hpp"

#include "common/rotations.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace swiftlet::sim {
namespace {

constexpr double kDt = 1.0 / 2048.0;  // s

PlantState hover_state(const VehicleParams& p, const Eigen::Vector3d& p_WB) {
  PlantState s;
  s.p_WB = p_WB;
  s.rotor_speed_radps.setConstant(p.hover_rotor_speed_radps());
  return s;
}

VehicleParams motors_can_stop() {
  VehicleParams p;
  p.rotor_speed_min_radps = 0.0;
  return p;
}

// Exact solution of m z'' = m g - Cd z' from rest at z = 0 (down positive).
double fall_v(const VehicleParams& p, double t) {
  const double tau = p.mass_kg / p.drag_coefficient_kgps;
  return p.gravity_mps2 * tau * (1.0 - std::exp(-t / tau));
}
double fall_z(const VehicleParams& p, double t) {
  const double tau = p.mass_kg / p.drag_coefficient_kgps;
  return p.gravity_mps2 * tau * (t - tau * (1.0 - std::exp(-t / tau)));
}

TEST(Plant, HoverIsAnEquilibrium) {
  const VehicleParams p;
  Plant plant(p);
  const Eigen::Vector3d p0(1.0, -2.0, -10.0);
  plant.reset(hover_state(p, p0));
  const Eigen::Vector4d cmd = Eigen::Vector4d::Constant(p.hover_rotor_speed_radps());
  for (int i = 0; i < 10 * 2048; ++i) plant.step(kDt, cmd);
  EXPECT_LT((plant.state().p_WB - p0).norm(), 1e-9);
  EXPECT_LT(plant.state().v_WB_W.norm(), 1e-10);
  EXPECT_LT(plant.state().q_WB.angularDistance(Eigen::Quaterniond::Identity()), 1e-10);
  EXPECT_LT(plant.state().w_WB_B.norm(), 1e-10);
  EXPECT_FALSE(plant.on_ground());
}

TEST(Plant, FreeFallFollowsTheLinearDragSolution) {
  const VehicleParams p = motors_can_stop();
  Plant plant(p);
  PlantState s;
  s.p_WB = Eigen::Vector3d(0.0, 0.0, -100.0);
  plant.reset(s);
  for (int i = 1; i <= 3 * 2048; ++i) {
    plant.step(kDt, Eigen::Vector4d::Zero());
    if (i % 512 == 0) {
      const double t = i * kDt;
      EXPECT_NEAR(plant.state().p_WB.z() + 100.0, fall_z(p, t), 1e-9 * (1.0 + fall_z(p, t))) << "t=" << t;
      EXPECT_NEAR(plant.state().v_WB_W.z(), fall_v(p, t), 1e-9) << "t=" << t;
      EXPECT_NEAR(plant.a_WB_W().z(), p.gravity_mps2 - p.drag_coefficient_kgps / p.mass_kg * fall_v(p, t), 1e-8);
    }
  }
  // Drag matters: after 3 s the body is well below g t^2 / 2 and near terminal speed m g / Cd.
  EXPECT_LT(plant.state().p_WB.z() + 100.0, 0.8 * 0.5 * p.gravity_mps2 * 9.0);
}

// Thesis equations (1) and (2): constant attitude, the vertical thrust compensated, linear drag.
void expect_thesis_equations(double pitch, double roll, const Eigen::Vector2d& v0) {
  const VehicleParams p;
  Plant plant(p);
  PlantState s;
  s.p_WB = Eigen::Vector3d(0.0, 0.0, -20.0);
  s.v_WB_W = Eigen::Vector3d(v0.x(), v0.y(), 0.0);
  s.q_WB = quaternion_from_rpy(roll, pitch, 0.0);
  const double thrust = p.weight_n() / (std::cos(pitch) * std::cos(roll));
  s.rotor_speed_radps = p.rotor_speeds_for(thrust, Eigen::Vector3d::Zero());
  plant.reset(s);
  const double m = p.mass_kg, cd = p.drag_coefficient_kgps, W = p.weight_n();
  // NED/FRD: nose down (pitch < 0) accelerates along +x, right wing down (roll > 0) along +y.
  const double ax_ss = -W * std::tan(pitch) / cd;
  const double ay_ss = W * std::tan(roll) / (std::cos(pitch) * cd);
  const double c1 = (v0.x() - ax_ss) * m / -cd, c2 = -c1;
  const double c3 = (v0.y() - ay_ss) * m / -cd, c4 = -c3;
  for (int i = 1; i <= 4 * 2048; ++i) {
    plant.step(kDt, s.rotor_speed_radps);
    if (i % 256 != 0) continue;
    const double t = i * kDt, e = std::exp(-cd / m * t);
    const double x = c1 * e + c2 + ax_ss * t, xd = -cd / m * c1 * e + ax_ss;
    const double y = c3 * e + c4 + ay_ss * t, yd = -cd / m * c3 * e + ay_ss;
    const auto& st = plant.state();
    // The 1 % the thesis's predictor is held to, and the much tighter agreement RK4 actually gives.
    EXPECT_NEAR(st.p_WB.x(), x, 0.01 * std::abs(x) + 1e-9) << "t=" << t;
    EXPECT_NEAR(st.v_WB_W.x(), xd, 0.01 * std::abs(xd) + 1e-9) << "t=" << t;
    EXPECT_NEAR(st.p_WB.x(), x, 1e-7 * (1.0 + std::abs(x)));
    EXPECT_NEAR(st.v_WB_W.x(), xd, 1e-7 * (1.0 + std::abs(xd)));
    EXPECT_NEAR(st.p_WB.y(), y, 1e-7 * (1.0 + std::abs(y)));
    EXPECT_NEAR(st.v_WB_W.y(), yd, 1e-7 * (1.0 + std::abs(yd)));
    EXPECT_NEAR(st.p_WB.z(), -20.0, 1e-8);
    EXPECT_LT(st.q_WB.angularDistance(s.q_WB), 1e-9);
  }
}

TEST(Plant, ConstantPitchFollowsThesisEquation1) { expect_thesis_equations(-20.0 * M_PI / 180.0, 0.0, {0.0, 0.0}); }

TEST(Plant, ConstantPitchFromMotionFollowsThesisEquation1) {
  expect_thesis_equations(30.0 * M_PI / 180.0, 0.0, {4.0, 0.0});  // braking from 4 m/s
}

TEST(Plant, PitchAndRollFollowThesisEquation2) {
  expect_thesis_equations(-20.0 * M_PI / 180.0, 15.0 * M_PI / 180.0, {1.0, -0.5});
}

TEST(Plant, DropFromOneMetreLandsAndRests) {
  const VehicleParams p = motors_can_stop();
  Plant plant(p);
  PlantState s;
  s.p_WB = Eigen::Vector3d(0.3, 0.4, -1.0);
  s.q_WB = quaternion_from_rpy(10.0 * M_PI / 180.0, 0.0, 0.5);
  plant.reset(s);
  for (int i = 0; i < 2 * 2048; ++i) {
    plant.step(kDt, Eigen::Vector4d::Zero());
    ASSERT_LE(plant.state().p_WB.z(), 0.0);
  }
  // Time to fall 1 m under linear drag, by bisection on the exact solution.
  double lo = 0.0, hi = 2.0;
  for (int i = 0; i < 60; ++i) (fall_z(p, 0.5 * (lo + hi)) < 1.0 ? lo : hi) = 0.5 * (lo + hi);
  const double v_hit = fall_v(p, lo);
  EXPECT_EQ(plant.touchdown_count(), 1u);
  EXPECT_NEAR(plant.last_touchdown_speed_mps(), v_hit, 0.01 * v_hit);
  EXPECT_LT(v_hit, std::sqrt(2.0 * p.gravity_mps2));  // drag made it slower than a vacuum drop
  EXPECT_DOUBLE_EQ(plant.max_touchdown_speed_mps(), plant.last_touchdown_speed_mps());
  EXPECT_TRUE(plant.on_ground());
  EXPECT_EQ(plant.state().p_WB, Eigen::Vector3d(0.3, 0.4, 0.0));
  EXPECT_EQ(plant.state().v_WB_W, Eigen::Vector3d::Zero());
  EXPECT_EQ(plant.state().w_WB_B, Eigen::Vector3d::Zero());
  EXPECT_EQ(plant.a_WB_W(), Eigen::Vector3d::Zero());
  // It came down rolled; resting on its legs it is level with the heading it had.
  EXPECT_LT(plant.state().q_WB.angularDistance(quaternion_from_rpy(0.0, 0.0, 0.5)), 1e-9);
}

TEST(Plant, IdleOnTheGroundStaysPutAndLiftsOffAboveHover) {
  const VehicleParams p;
  Plant plant(p);
  PlantState s;
  s.q_WB = quaternion_from_rpy(0.0, 0.0, 1.0);
  plant.reset(s);
  EXPECT_TRUE(plant.on_ground());
  // Idle with a differential command that would roll and yaw it in the air.
  const Eigen::Vector4d idle(p.rotor_speed_min_radps, 1.3 * p.rotor_speed_min_radps, p.rotor_speed_min_radps,
                             p.rotor_speed_min_radps);
  for (int i = 0; i < 3 * 2048; ++i) plant.step(kDt, idle);
  EXPECT_EQ(plant.state().p_WB, Eigen::Vector3d::Zero());
  EXPECT_LT(plant.state().q_WB.angularDistance(s.q_WB), 1e-12);
  EXPECT_EQ(plant.touchdown_count(), 0u);
  EXPECT_NEAR(plant.state().rotor_speed_radps[1], 1.3 * p.rotor_speed_min_radps, 1e-6);

  const Eigen::Vector4d climb = Eigen::Vector4d::Constant(1.1 * p.hover_rotor_speed_radps());
  for (int i = 0; i < 2048; ++i) plant.step(kDt, climb);
  EXPECT_FALSE(plant.on_ground());
  EXPECT_LT(plant.state().p_WB.z(), -0.5);
  EXPECT_LT(plant.state().v_WB_W.z(), 0.0);
}

TEST(Plant, TorqueSignsFollowTheLayout) {
  VehicleParams p;
  Plant plant(p);
  const double wh = p.hover_rotor_speed_radps(), d = 50.0;
  auto wdot_at = [&](const Eigen::Vector4d& w) {
    PlantState s = hover_state(p, {0.0, 0.0, -5.0});
    s.rotor_speed_radps = w;
    plant.reset(s);
    return plant.wdot_WB_B();
  };
  // CCW pair (1, 3) faster than the CW pair: positive yaw (nose right), nothing on roll/pitch.
  const Eigen::Vector4d yaw_w(wh - d, wh + d, wh - d, wh + d);
  const Eigen::Vector3d yaw = wdot_at(yaw_w);
  const double expected = 2.0 * p.rotor_torque_coefficient * ((wh + d) * (wh + d) - (wh - d) * (wh - d)) /
                          p.inertia_kgm2.z();
  EXPECT_NEAR(yaw.z(), expected, 1e-9 * expected);
  EXPECT_GT(yaw.z(), 0.0);
  EXPECT_NEAR(yaw.head<2>().norm(), 0.0, 1e-12);
  EXPECT_GT(wdot_at({wh + d, wh - d, wh - d, wh + d}).x(), 0.0);  // left side pushes: roll right
  EXPECT_GT(wdot_at({wh + d, wh + d, wh - d, wh - d}).y(), 0.0);  // front pushes: pitch up

  // Spinning the CCW pair up reacts on the body with positive yaw too (the INDI G2 term).
  p.rotor_torque_coefficient = 0.0;
  Plant spin(p);
  spin.reset(hover_state(p, {0.0, 0.0, -5.0}));
  spin.step(kDt, Eigen::Vector4d(wh, wh + d, wh, wh + d));
  const double wdot_rotor = d / p.rotor_time_constant_s;
  EXPECT_NEAR(spin.wdot_WB_B().z(), 2.0 * p.rotor_inertia_kgm2 * wdot_rotor / p.inertia_kgm2.z(),
              0.05 * 2.0 * p.rotor_inertia_kgm2 * wdot_rotor / p.inertia_kgm2.z());
  EXPECT_GT(spin.state().w_WB_B.z(), 0.0);
}

TEST(Plant, DisturbanceForceAndTorqueAct) {
  const VehicleParams p;
  Plant plant(p);
  plant.reset(hover_state(p, {0.0, 0.0, -5.0}));
  plant.set_disturbance(Eigen::Vector3d(0.1, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, 0.002));
  plant.step(kDt, Eigen::Vector4d::Constant(p.hover_rotor_speed_radps()));
  EXPECT_NEAR(plant.a_WB_W().x(), 0.1 / p.mass_kg, 1e-3);
  EXPECT_NEAR(plant.wdot_WB_B().z(), 0.002 / p.inertia_kgm2.z(), 1e-3);
  plant.set_disturbance(Eigen::Vector3d::Constant(NAN), Eigen::Vector3d::Zero());
  plant.step(kDt, Eigen::Vector4d::Constant(p.hover_rotor_speed_radps()));
  EXPECT_TRUE(plant.state().p_WB.allFinite());
}

TEST(Plant, RejectsNonFiniteInputsAndKeepsTheLastCommand) {
  const VehicleParams p;
  Plant plant(p);
  plant.reset(hover_state(p, {0.0, 0.0, -5.0}));
  const Eigen::Vector4d hover = Eigen::Vector4d::Constant(p.hover_rotor_speed_radps());
  plant.step(kDt, hover);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  plant.step(kDt, Eigen::Vector4d(nan, 1.0, 1.0, 1.0));
  plant.step(kDt, Eigen::Vector4d(1.0, std::numeric_limits<double>::infinity(), 1.0, 1.0));
  EXPECT_EQ(plant.rejected_commands(), 2u);
  EXPECT_EQ(plant.rotor_speed_cmd_radps(), hover);
  const PlantState before = plant.state();
  plant.step(nan, hover);
  plant.step(-kDt, hover);
  plant.step(0.0, hover);
  EXPECT_EQ(plant.rejected_steps(), 3u);
  EXPECT_EQ(plant.state().p_WB, before.p_WB);
  for (int i = 0; i < 100; ++i) plant.step(kDt, hover);
  EXPECT_LT((plant.state().p_WB - Eigen::Vector3d(0.0, 0.0, -5.0)).norm(), 1e-9);
  EXPECT_THROW(plant.reset(PlantState{.p_WB = Eigen::Vector3d::Constant(nan)}), std::invalid_argument);
  // Out-of-range commands are clamped, never passed on.
  plant.step(kDt, Eigen::Vector4d::Constant(1e9));
  EXPECT_EQ(plant.rotor_speed_cmd_radps(), Eigen::Vector4d::Constant(p.rotor_speed_max_radps));
}

TEST(Plant, LongStepsAreSplitIntoTheSameSubsteps) {
  const VehicleParams p;
  Plant a(p), b(p);
  PlantState s = hover_state(p, {0.0, 0.0, -5.0});
  s.w_WB_B = Eigen::Vector3d(0.5, -0.3, 0.2);
  a.reset(s);
  b.reset(s);
  const Eigen::Vector4d cmd(650.0, 700.0, 720.0, 690.0);
  a.step(0.02, cmd);
  for (int i = 0; i < 4; ++i) b.step(0.005, cmd);
  EXPECT_LT((a.state().p_WB - b.state().p_WB).norm(), 1e-12);
  EXPECT_LT(a.state().q_WB.angularDistance(b.state().q_WB), 1e-12);
  EXPECT_NEAR(a.state().q_WB.norm(), 1.0, 1e-15);
}

}  // namespace
}  // namespace swiftlet::sim
