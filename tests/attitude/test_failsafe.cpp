// The attitude loop's stale-setpoint failsafe (components/attitude/failsafe.hpp) as a unit:
// level at hover thrust, then a descent at failsafe.descent_rate_mps (documented default
// 0.5 m/s after descend_after_s = 1 s). First the thrust law against a hand-integrated vertical
// point mass with the plant's linear drag, then the law flown by INDI on the 6-DOF plant down to
// the ground.

#include "components/attitude/failsafe.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "closed_loop.hpp"
#include "components/attitude/indi_controller.hpp"

namespace swiftlet::attitude {
namespace {

constexpr double kMass = 0.452;  // kg, the default vehicle (sim/vehicle_params.hpp)
constexpr double kCd = 0.57;     // kg/s, its linear drag
constexpr double kG = 9.81;      // m/s^2

TEST(Failsafe, DefaultsAreTheDocumentedOnes) {
  const FailsafeParams p;
  EXPECT_EQ(p.descend_after_s, 1.0);
  EXPECT_EQ(p.descent_rate_mps, 0.5);
}

TEST(Failsafe, HoverThrustBeforeTheDescent) {
  const FailsafeParams p;
  // m g = 0.452 * 9.81 = 4.43412 N; tilted, the vertical part of the thrust stays m g.
  for (double stale_s : {0.0, 0.5, 0.999}) {
    EXPECT_NEAR(failsafe_thrust_n(p, stale_s, kMass, kG, 0.3, 1.0, kCd), 4.43412, 1e-12) << stale_s;
    EXPECT_NEAR(failsafe_thrust_n(p, stale_s, kMass, kG, -0.3, 0.8, kCd), 4.43412 / 0.8, 1e-12) << stale_s;
  }
  // Beyond 60 deg the tilt compensation is capped at 1 / cos 60 deg = 2.
  EXPECT_NEAR(failsafe_thrust_n(p, 0.0, kMass, kG, 0.0, 0.1, kCd), 2.0 * 4.43412, 1e-12);
  // Without a vertical speed the descent cannot be controlled: hover thrust also after 1 s.
  EXPECT_NEAR(failsafe_thrust_n(p, 5.0, kMass, kG, std::nan(""), 1.0, kCd), 4.43412, 1e-12);
}

TEST(Failsafe, DescentThrustIsBounded) {
  const FailsafeParams p;
  // Falling fast: at most 1.5 m g; climbing fast: at least 0.3 m g.
  EXPECT_NEAR(failsafe_thrust_n(p, 2.0, kMass, kG, 20.0, 1.0, kCd), 1.5 * 4.43412, 1e-12);
  EXPECT_NEAR(failsafe_thrust_n(p, 2.0, kMass, kG, -20.0, 1.0, kCd), 0.3 * 4.43412, 1e-12);
}

// Vertical point mass under the failsafe thrust, level: m vz' = m g - T - Cd vz (NED, + down),
// RK4 with the thrust law evaluated at every stage. Returns vz after `duration_s`.
double descend(const FailsafeParams& p, double vz, double duration_s, double stale_start_s = 1.0) {
  const double h = 1e-3;
  const int n = static_cast<int>(std::lround(duration_s / h));
  auto f = [&](double t, double v) {
    return kG - failsafe_thrust_n(p, stale_start_s + t, kMass, kG, v, 1.0, kCd) / kMass - (kCd / kMass) * v;
  };
  for (int i = 0; i < n; ++i) {
    const double t = i * h;
    const double k1 = f(t, vz), k2 = f(t + h / 2, vz + h / 2 * k1), k3 = f(t + h / 2, vz + h / 2 * k2),
                 k4 = f(t + h, vz + h * k3);
    vz += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return vz;
}

TEST(Failsafe, DescentSettlesAtTheConfiguredRateDespiteDrag) {
  // The plant has linear drag in every direction; the descent must be the configured rate, not
  // the rate less what drag takes (0.5 / (1 + Cd / (K m)) = 0.352 m/s without compensation).
  FailsafeParams p;
  // From hover the speed error decays at vertical_gain_per_s: vz(t) = r (1 - e^{-K t}).
  for (double t : {0.25, 0.5, 1.0, 2.0}) {
    EXPECT_NEAR(descend(p, 0.0, t), 0.5 * (1.0 - std::exp(-3.0 * t)), 1e-6) << t;
  }
  EXPECT_NEAR(descend(p, 0.0, 5.0), 0.5, 1e-5);
  for (double rate : {0.2, 0.8, 1.5}) {
    p.descent_rate_mps = rate;
    EXPECT_NEAR(descend(p, 0.0, 5.0), rate, 1e-5) << rate;
    EXPECT_NEAR(descend(p, 2.0, 5.0), rate, 1e-5) << rate;  // from a faster fall
  }
}

using testing::ClosedLoop;

// Flies the failsafe on the plant from `start` (stale from t = 0), with the true attitude and
// vertical speed fed back as the attitude node does.
struct FailsafeFlight {
  ClosedLoop loop;
  FailsafeParams fp;
  explicit FailsafeFlight(const sim::PlantState& start) {
    sim::PlantState s = start;
    s.rotor_speed_radps.setConstant(loop.vehicle().hover_rotor_speed_radps());
    loop.plant().reset(s);
    loop.controller().reset(s.rotor_speed_radps);
  }
  double stale_s = 0.0;
  testing::Trace fly(double duration_s) {
    const double t0 = stale_s;
    stale_s += duration_s;
    return loop.run(duration_s, [this, t0](double t) {
      const sim::PlantState& s = loop.plant().state();
      const double cos_tilt = (s.q_WB * Eigen::Vector3d::UnitZ()).z();
      const sim::VehicleParams& v = loop.vehicle();
      return level_hover_setpoint(s.q_WB, failsafe_thrust_n(fp, t0 + t, v.mass_kg, v.gravity_mps2, s.v_WB_W.z(),
                                                            cos_tilt, v.drag_coefficient_kgps));
    });
  }
};

TEST(Failsafe, OnThePlantLevelsHoversThenDescendsAtTheRateToTouchdown) {
  sim::PlantState start;
  start.p_WB = Eigen::Vector3d(0.0, 0.0, -3.0);
  start.v_WB_W = Eigen::Vector3d(1.0, -0.5, 0.0);
  start.q_WB = quaternion_from_rpy(0.2, -0.15, 0.4);  // 0.4 rad heading, 9 / 11 deg tilt
  FailsafeFlight f(start);

  // Level within the hover second, at the heading it had, and not sinking.
  const testing::Trace hover = f.fly(0.95);
  const Eigen::Vector3d rpy = hover.rpy.back();
  EXPECT_LT(rpy.head<2>().norm(), 0.1 * M_PI / 180.0);
  EXPECT_NEAR(rpy.z(), 0.4, 2.0 * M_PI / 180.0);
  const sim::PlantState& s = f.loop.plant().state();
  EXPECT_LT(std::abs(s.v_WB_W.z()), 0.02);
  EXPECT_LT(std::abs(s.p_WB.z() + 3.0), 0.02);

  // Descending: after 2 s of descent at 0.5 m/s within 5 mm/s.
  f.fly(2.05);
  EXPECT_NEAR(f.loop.plant().state().v_WB_W.z(), 0.5, 0.005);
  EXPECT_LT(f.loop.plant().state().p_WB.z(), -0.5);  // still in the air
  // Down to the ground (about 1.5 m more): touchdown at the descent rate.
  f.fly(5.0);
  EXPECT_GE(f.loop.plant().state().p_WB.z(), 0.0);
  EXPECT_NEAR(f.loop.plant().max_touchdown_speed_mps(), 0.5, 0.005);
}

}  // namespace
}  // namespace swiftlet::attitude
