#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "components/guidance/lateral.hpp"
#include "components/guidance/params.hpp"
#include "random_count.hpp"

namespace swiftlet::guidance {
namespace {

TEST(Lateral, RandomSolutionsZeroTheErrorAtArrival) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int count = test::random_count();
  int solved = 0, clamped = 0;
  for (int i = 0; i < count; ++i) {
    LateralProblem p;
    p.offset_m = -20.0 + 40.0 * u(rng);
    p.speed_mps = -6.0 + 12.0 * u(rng);
    p.arrival_time_s = 1e-4 + 6.0 * u(rng);
    p.k_per_s = 0.05 + 2.0 * u(rng);
    p.g_mps2 = 9.81;
    p.coupling_cos = 0.3 + 0.7 * u(rng);
    p.max_tilt_rad = (5.0 + 65.0 * u(rng)) * kDegToRad;
    const LateralResult r = solve_lateral(p);
    ASSERT_TRUE(std::isfinite(r.angle_rad)) << i;
    ASSERT_LE(std::abs(r.angle_rad), p.max_tilt_rad + 1e-15) << i;
    // Independent replay of equation (2a) with the returned angle.
    ModelEvaluations n;
    const Segment seg{0.0, p.speed_mps, p.g_mps2 * std::tan(r.angle_rad) / p.coupling_cos, p.k_per_s};
    const double err = seg.position(p.arrival_time_s, n) - p.offset_m;
    if (r.status == LateralStatus::Solved) {
      ASSERT_NEAR(err, 0.0, 1e-9 * std::max(1.0, std::abs(p.offset_m))) << i;
      ++solved;
      const LateralResult b = solve_lateral_bisection(p, 1e-13);
      ASSERT_NEAR(b.angle_rad, r.angle_rad, 1e-9) << i;
    } else {
      ASSERT_EQ(r.status, LateralStatus::Clamped);
      ASSERT_EQ(std::abs(r.angle_rad), p.max_tilt_rad);
      // The limit is on the side of the needed angle, so the vehicle falls short of the offset.
      ASSERT_LT(err * (std::signbit(r.angle_rad) ? -1.0 : 1.0), 1e-9) << i;
      ++clamped;
    }
  }
  EXPECT_GT(solved, count / 4);
  EXPECT_GT(clamped, 0);
}

TEST(Lateral, BaselineBisectionCountsAndAngle) {
  LateralProblem p;
  p.offset_m = 2.0;
  p.arrival_time_s = 2.0;
  p.k_per_s = 0.57 / 0.452;
  p.max_tilt_rad = 70.0 * kDegToRad;
  const LateralResult exact = solve_lateral(p);
  const LateralResult b = solve_lateral_bisection(p, 0.01 * kDegToRad);
  EXPECT_EQ(b.iterations, 14);  // 140 deg / 2^14 < 0.01 deg
  EXPECT_EQ(b.evaluations.count, 14);
  EXPECT_NEAR(b.angle_rad, exact.angle_rad, 0.01 * kDegToRad);
  EXPECT_EQ(exact.evaluations.count, 2);
}

TEST(Lateral, InvalidInputsAreReported) {
  LateralProblem p;
  p.arrival_time_s = 0.0;
  EXPECT_EQ(solve_lateral(p).status, LateralStatus::InvalidInput);
  EXPECT_NE(validate(p).find("arrival_time_s"), std::string::npos);
  p.arrival_time_s = 1.0;
  p.offset_m = NAN;
  EXPECT_EQ(solve_lateral(p).status, LateralStatus::InvalidInput);
}

}  // namespace
}  // namespace swiftlet::guidance
