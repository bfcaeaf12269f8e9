#include "components/attitude/attitude_error.hpp"
#include "components/attitude/indi_controller.hpp"
#include "tests/attitude/closed_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace swiftlet::attitude {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(AttitudeError, SmallErrorsGiveGainTimesAngleWithFrdSigns) {
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  const Eigen::Vector3d roll = rate_setpoint(level, quaternion_from_rpy(2.0 * kDeg, 0.0, 0.0), 12.0, 5.0);
  EXPECT_NEAR(roll.x(), 12.0 * 2.0 * kDeg, 1e-4);
  EXPECT_NEAR(roll.tail<2>().norm(), 0.0, 1e-9);
  const Eigen::Vector3d pitch = rate_setpoint(level, quaternion_from_rpy(0.0, -2.0 * kDeg, 0.0), 12.0, 5.0);
  EXPECT_NEAR(pitch.y(), -12.0 * 2.0 * kDeg, 1e-4);
  const Eigen::Vector3d yaw = rate_setpoint(level, quaternion_from_rpy(0.0, 0.0, 2.0 * kDeg), 12.0, 5.0);
  EXPECT_NEAR(yaw.z(), 5.0 * 2.0 * kDeg, 1e-4);
  EXPECT_NEAR(yaw.head<2>().norm(), 0.0, 1e-9);
}

TEST(AttitudeError, LargeHeadingErrorDoesNotDisturbTheTiltCommand) {
  const Eigen::Quaterniond q = quaternion_from_rpy(0.0, 0.0, 0.0);
  const Eigen::Vector3d tilt_only = rate_setpoint(q, quaternion_from_rpy(20.0 * kDeg, 0.0, 0.0), 12.0, 5.0);
  const Eigen::Vector3d with_yaw = rate_setpoint(q, quaternion_from_rpy(20.0 * kDeg, 0.0, 150.0 * kDeg), 12.0, 5.0);
  // The tilt part keeps its size; yaw is weighted down (5/12) rather than competing at full gain.
  EXPECT_NEAR(with_yaw.head<2>().norm(), tilt_only.head<2>().norm(), 0.05 * tilt_only.head<2>().norm());
  EXPECT_GT(with_yaw.z(), 0.0);
}

TEST(AttitudeError, TiltIsLimitedAndHeadingKept) {
  const Eigen::Quaterniond sp = quaternion_from_rpy(85.0 * kDeg, 0.0, 0.7);
  const Eigen::Quaterniond lim = limit_tilt(sp, 70.0 * kDeg);
  const Eigen::Vector3d z = lim * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(std::acos(z.z()), 70.0 * kDeg, 1e-9);
  EXPECT_NEAR(rpy_from_quaternion(lim)[0], 70.0 * kDeg, 1e-9);
  EXPECT_NEAR(heading_rad(lim), heading_rad(sp), 1e-9);
  const Eigen::Quaterniond ok = quaternion_from_rpy(-0.3, 0.2, 0.7);
  EXPECT_LT(limit_tilt(ok, 70.0 * kDeg).angularDistance(ok), 1e-12);
  EXPECT_TRUE(limit_tilt(Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0), 70.0 * kDeg).coeffs().allFinite());
}

TEST(AttitudeError, FailsafeSetpointIsLevelWithCurrentHeading) {
  const AttitudeSetpoint sp = level_hover_setpoint(quaternion_from_rpy(0.4, -0.3, 1.2), 4.43);
  EXPECT_NEAR(rpy_from_quaternion(sp.q_sp_WB)[2], 1.2, 1e-9);
  EXPECT_NEAR(rpy_from_quaternion(sp.q_sp_WB).head<2>().norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(sp.thrust_n, 4.43);
  EXPECT_EQ(sp.w_ff_WB_B, Eigen::Vector3d::Zero());
  const AttitudeSetpoint bad = level_hover_setpoint(Eigen::Quaterniond(NAN, 0, 0, 0), 4.43);
  EXPECT_TRUE(bad.q_sp_WB.coeffs().allFinite());
}

}  // namespace
}  // namespace swiftlet::attitude
