// position_trusted: lost after outage_s without an accepted sample, regained after
// recovery_samples good ones; and the first sample after an outage resets the position.

#include "components/estimator/outage_monitor.hpp"
#include "components/estimator/state_estimator.hpp"

#include <gtest/gtest.h>

namespace swiftlet::estimator {
namespace {

constexpr std::int64_t kMs = 1'000'000;

TEST(OutageMonitor, TrustNeedsRecoverySamplesAndEndsAfterOutage) {
  OutageMonitor m(OutageParams{0.5, 3});
  EXPECT_TRUE(m.on_accepted(0));  // first: a reset
  EXPECT_FALSE(m.trusted());
  EXPECT_FALSE(m.on_accepted(10 * kMs));
  EXPECT_FALSE(m.trusted());
  m.on_accepted(20 * kMs);
  EXPECT_TRUE(m.trusted());
  m.update(520 * kMs);  // age exactly 0.5 s: still trusted
  EXPECT_TRUE(m.trusted());
  m.update(521 * kMs);
  EXPECT_FALSE(m.trusted());
  EXPECT_EQ(m.outages(), 1u);
  EXPECT_TRUE(m.on_accepted(600 * kMs));  // after the gap: a reset
  m.on_accepted(610 * kMs);
  m.on_rejected();  // breaks the streak
  m.on_accepted(620 * kMs);
  m.on_accepted(630 * kMs);
  EXPECT_FALSE(m.trusted());
  m.on_accepted(640 * kMs);
  EXPECT_TRUE(m.trusted());
  // Once trusted, a rejected sample changes nothing.
  m.on_rejected();
  EXPECT_TRUE(m.trusted());
}

TEST(OutageMonitor, GapSeenOnlyByTheNextSampleStillCounts) {
  OutageMonitor m(OutageParams{0.5, 1});
  m.on_accepted(0);
  EXPECT_TRUE(m.trusted());
  EXPECT_TRUE(m.on_accepted(900 * kMs));
  EXPECT_EQ(m.outages(), 1u);
  EXPECT_TRUE(m.trusted());
}

TEST(StateEstimatorOutage, FlagFollowsMocapAgeAndPositionResetsAfterIt) {
  EstimatorParams p;
  StateEstimator est(p, VehicleModel::of(vehicle::VehicleParams{}));
  const Eigen::Vector3d f(0.0, 0.0, -9.81);
  std::uint64_t seq = 0;
  std::int64_t t = 0;
  auto step_to = [&](std::int64_t until, bool mocap, const Eigen::Vector3d& p_WB) {
    for (; t <= until; t += kMs) {
      est.add_imu(ImuInput{t, Eigen::Vector3d::Zero(), f});
      if (mocap && t % (10 * kMs) == 0 && t >= 10 * kMs) {
        est.add_mocap(MocapInput{t - 5 * kMs, seq++, p_WB, Eigen::Quaterniond::Identity(), true});
      }
    }
  };
  step_to(30 * kMs, true, Eigen::Vector3d::Zero());
  EXPECT_FALSE(est.estimate().position_trusted);  // 3 of 5 samples
  step_to(100 * kMs, true, Eigen::Vector3d::Zero());
  EXPECT_TRUE(est.estimate().position_trusted);
  step_to(590 * kMs, false, Eigen::Vector3d::Zero());
  EXPECT_TRUE(est.estimate().position_trusted);  // age 0.495 s
  step_to(620 * kMs, false, Eigen::Vector3d::Zero());
  EXPECT_FALSE(est.estimate().position_trusted);
  EXPECT_GT(est.estimate().mocap_age_s, 0.5);
  // The vehicle reappears 0.7 m away (moved while unseen): taken outright, not blended.
  step_to(1000 * kMs, false, Eigen::Vector3d::Zero());
  step_to(1010 * kMs, true, Eigen::Vector3d(0.7, 0.0, 0.0));
  EXPECT_NEAR(est.estimate().filter.p_WB.x(), 0.7, 1e-3);
  EXPECT_FALSE(est.estimate().position_trusted);
  step_to(1060 * kMs, true, Eigen::Vector3d(0.7, 0.0, 0.0));
  EXPECT_TRUE(est.estimate().position_trusted);
  EXPECT_EQ(est.outage().outages(), 1u);
}

}  // namespace
}  // namespace swiftlet::estimator
