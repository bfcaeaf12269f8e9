// The Y-up Optitrack axes and their conversion to NED.

#include "components/natnet/optitrack_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace swiftlet::natnet {
namespace {

constexpr double kTol = 1e-12;

TEST(OptitrackFrame, AxesMapAsDocumented) {
  // X_O north, Y_O up, Z_O east.
  EXPECT_TRUE(optitrack_to_ned(Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(optitrack_to_ned(Eigen::Vector3d(0, 1, 0)).isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_TRUE(optitrack_to_ned(Eigen::Vector3d(0, 0, 1)).isApprox(Eigen::Vector3d(0, 1, 0)));
  // 1.5 m above the floor, 2 m north, 3 m east.
  EXPECT_TRUE(optitrack_to_ned(Eigen::Vector3d(2.0, 1.5, 3.0)).isApprox(Eigen::Vector3d(2.0, 3.0, -1.5)));
}

TEST(OptitrackFrame, IsRightHandedAndARotation) {
  const Eigen::Matrix3d R = R_ned_from_optitrack();
  EXPECT_NEAR(R.determinant(), 1.0, kTol);
  EXPECT_TRUE((R * R.transpose()).isApprox(Eigen::Matrix3d::Identity()));
  const Eigen::Vector3d p(0.3, -1.2, 4.5);
  EXPECT_TRUE((R * p).isApprox(optitrack_to_ned(p)));
}

TEST(OptitrackFrame, PositionAndAttitudeRoundTrip) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 3.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(n(rng), n(rng), n(rng));
    EXPECT_TRUE(optitrack_to_ned(ned_to_optitrack(p)).isApprox(p, kTol));
    EXPECT_TRUE(ned_to_optitrack(optitrack_to_ned(p)).isApprox(p, kTol));
    const Eigen::Quaterniond q = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
    EXPECT_NEAR(optitrack_to_ned(ned_to_optitrack(q)).angularDistance(q), 0.0, 1e-9);
  }
}

TEST(OptitrackFrame, KnownRotationYawEastIsMinusNinetyAboutUp) {
  // Nose east in NED (+90 deg about down) is -90 deg about Optitrack's up axis.
  const Eigen::Quaterniond q_OR(Eigen::AngleAxisd(-M_PI / 2.0, Eigen::Vector3d::UnitY()));
  const Eigen::Quaterniond q_WB = optitrack_to_ned(q_OR);
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(q_WB.angularDistance(expected), 0.0, 1e-9);
  // The body's forward axis then points east.
  EXPECT_TRUE((q_WB * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(0, 1, 0), 1e-9));
}

TEST(OptitrackFrame, KnownRotationRollRightIsAboutOptitrackNorth) {
  // Right wing down (+roll about FRD x, facing north): the rigid body's right axis Z_R tips
  // toward -Y_O (down).
  const double roll = 0.3;
  const Eigen::Quaterniond q_WB(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond q_OR = ned_to_optitrack(q_WB);
  // Body right axis in NED is (0, cos, sin), so in Optitrack (0, -sin, cos).
  const Eigen::Vector3d right_O = q_OR * Eigen::Vector3d::UnitZ();
  EXPECT_TRUE(right_O.isApprox(Eigen::Vector3d(0.0, -std::sin(roll), std::cos(roll)), 1e-12));
}

}  // namespace
}  // namespace swiftlet::natnet
