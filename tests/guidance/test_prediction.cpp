#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "components/guidance/prediction.hpp"
#include "random_count.hpp"

namespace swiftlet::guidance {
namespace {

// RK4 of m x'' = m a - Cd x', independent of the closed form.
void integrate(double a, double k, double t_end, double& x, double& v) {
  const int n = 4000;
  const double h = t_end / n;
  for (int i = 0; i < n; ++i) {
    auto f = [&](double vv) { return a - k * vv; };
    const double k1v = f(v), k1x = v;
    const double k2v = f(v + 0.5 * h * k1v), k2x = v + 0.5 * h * k1v;
    const double k3v = f(v + 0.5 * h * k2v), k3x = v + 0.5 * h * k2v;
    const double k4v = f(v + h * k3v), k4x = v + h * k3v;
    x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
}

TEST(Prediction, AppendixAConstantsMatchInitialConditions) {
  const Segment s{2.0, -3.0, 9.81 * std::tan(0.5), 0.57 / 0.452};
  ModelEvaluations n;
  EXPECT_NEAR(s.position(0.0, n), 2.0, 1e-15);
  EXPECT_NEAR(s.velocity(0.0, n), -3.0, 1e-15);
  EXPECT_NEAR(s.c1() + s.c2(), 2.0, 1e-15);
  // Equation (1a) in the thesis's own form.
  const double t = 1.3;
  const double seed = s.c1() * std::exp(-s.k_per_s * t) + s.c2() + s.terminal_mps() * t;
  EXPECT_NEAR(s.position(t, n), seed, 1e-12);
  EXPECT_EQ(n.count, 3);
}

TEST(Prediction, ClosedFormMatchesNumericalIntegration) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int count = std::max(50, test::random_count() / 20);
  for (int i = 0; i < count; ++i) {
    const double k = 0.05 + 2.0 * u(rng);
    const double a = -25.0 + 50.0 * u(rng);
    const Segment s{-5.0 + 10.0 * u(rng), -10.0 + 20.0 * u(rng), a, k};
    const double t = 3.0 * u(rng);
    double x = s.p0_m, v = s.v0_mps;
    integrate(a, k, t, x, v);
    ModelEvaluations n;
    ASSERT_NEAR(s.position(t, n), x, 1e-9) << i;
    ASSERT_NEAR(s.velocity(t, n), v, 1e-9) << i;
  }
}

TEST(Prediction, TimeToVelocityInvertsVelocity) {
  const Segment s{0.0, 12.0, -20.0, 1.26};
  ModelEvaluations n;
  const double t = s.time_to_velocity(3.0, n);
  EXPECT_GT(t, 0.0);
  EXPECT_NEAR(s.velocity(t, n), 3.0, 1e-12);
  EXPECT_LT(s.time_to_velocity(14.0, n), 0.0);  // behind the segment start
}

TEST(Prediction, LateralCouplingOfAppendixB2) {
  // W tan(phi) / cos(theta): the roll acceleration grows with pitch.
  EXPECT_NEAR(accel_y_from_tilt(0.2, 0.0, 9.81), 9.81 * std::tan(0.2), 1e-12);
  EXPECT_NEAR(accel_y_from_tilt(0.2, 1.0, 9.81), 9.81 * std::tan(0.2) / std::cos(1.0), 1e-12);
  EXPECT_NEAR(accel_x_from_tilt(1.0, 9.81), 9.81 * std::tan(1.0), 1e-12);
}

}  // namespace
}  // namespace swiftlet::guidance
