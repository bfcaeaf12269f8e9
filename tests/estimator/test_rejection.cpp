// Every reason a mocap or IMU sample is turned away, and that a rejected sample never moves
// the filter.

#include "components/estimator/state_estimator.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace swiftlet::estimator {
namespace {

constexpr std::int64_t kImuNs = 1'953'125;       // 512 Hz
constexpr std::int64_t kMocapNs = 8'333'333;     // 120 Hz
const Eigen::Vector3d kHover_f_B(0.0, 0.0, -9.81);

// An estimator that has seen 0.1 s of level IMU and one mocap sample at the origin.
struct Rig {
  StateEstimator est{EstimatorParams{}, VehicleModel::of(vehicle::VehicleParams{})};
  std::int64_t imu_ns = 0;
  std::uint64_t seq = 0;

  Rig() {
    imu_until(100'000'000);
    EXPECT_EQ(est.add_mocap(sample(50'000'000, Eigen::Vector3d::Zero())), MocapResult::Accepted);
  }
  void imu_until(std::int64_t t_ns) {
    for (; imu_ns <= t_ns; imu_ns += kImuNs) est.add_imu(ImuInput{imu_ns, Eigen::Vector3d::Zero(), kHover_f_B});
  }
  MocapInput sample(std::int64_t stamp_ns, const Eigen::Vector3d& p) { return MocapInput{stamp_ns, seq++, p, Eigen::Quaterniond::Identity(), true}; }
};

void expect_unchanged(const Estimate& before, const Estimate& after) {
  EXPECT_EQ(before.filter.p_WB, after.filter.p_WB);
  EXPECT_EQ(before.filter.v_WB_W, after.filter.v_WB_W);
  EXPECT_EQ(before.filter.q_WB.coeffs(), after.filter.q_WB.coeffs());
  EXPECT_EQ(before.origin_ns, after.origin_ns);
}

void expect_rejected(Rig& rig, const MocapInput& m, MocapResult expected) {
  const Estimate before = rig.est.estimate();
  const std::uint64_t n = rig.est.count(expected);
  EXPECT_EQ(rig.est.add_mocap(m), expected) << to_string(expected);
  EXPECT_EQ(rig.est.count(expected), n + 1);
  expect_unchanged(before, rig.est.estimate());
}

TEST(MocapRejection, NanPosition) {
  Rig rig;
  expect_rejected(rig, rig.sample(60'000'000, Eigen::Vector3d(std::nan(""), 0.0, 0.0)), MocapResult::Nan);
}

TEST(MocapRejection, NanOrNonUnitQuaternion) {
  Rig rig;
  MocapInput m = rig.sample(60'000'000, Eigen::Vector3d::Zero());
  m.q_WB.coeffs().setConstant(std::numeric_limits<double>::infinity());
  expect_rejected(rig, m, MocapResult::Nan);
  m.q_WB = Eigen::Quaterniond(2.0, 0.0, 0.0, 0.0);
  expect_rejected(rig, m, MocapResult::Nan);
}

TEST(MocapRejection, Untracked) {
  Rig rig;
  MocapInput m = rig.sample(60'000'000, Eigen::Vector3d::Zero());
  m.tracked = false;
  expect_rejected(rig, m, MocapResult::Untracked);
}

TEST(MocapRejection, StampNotNewerThanTheLastAccepted) {
  Rig rig;
  expect_rejected(rig, rig.sample(50'000'000, Eigen::Vector3d::Zero()), MocapResult::Stale);
  expect_rejected(rig, rig.sample(40'000'000, Eigen::Vector3d::Zero()), MocapResult::Stale);
}

TEST(MocapRejection, RepeatedSeq) {
  Rig rig;
  MocapInput m = rig.sample(60'000'000, Eigen::Vector3d::Zero());
  m.seq = rig.seq - 2;  // the accepted sample's seq
  expect_rejected(rig, m, MocapResult::SeqRepeat);
}

TEST(MocapRejection, JumpLargerThanTheGate) {
  Rig rig;
  // One 120 Hz sample later the gate is 1 m + 10 m/s * 8.3 ms = 1.083 m.
  expect_rejected(rig, rig.sample(50'000'000 + kMocapNs, Eigen::Vector3d(1.2, 0.0, 0.0)), MocapResult::Jump);
  EXPECT_EQ(rig.est.add_mocap(rig.sample(50'000'000 + kMocapNs, Eigen::Vector3d(0.05, 0.0, 0.0))),
            MocapResult::Accepted);
}

TEST(MocapRejection, TooLateForTheHistory) {
  Rig rig;
  rig.imu_until(400'000'000);
  expect_rejected(rig, rig.sample(100'000'000, Eigen::Vector3d::Zero()), MocapResult::TooLate);
}

TEST(MocapRejection, NoImuYet) {
  StateEstimator est{EstimatorParams{}, VehicleModel::of(vehicle::VehicleParams{})};
  EXPECT_EQ(est.add_mocap(MocapInput{1, 0, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), true}),
            MocapResult::NoImu);
  EXPECT_FALSE(est.initialized());
}

TEST(MocapRejection, ReasonsHaveDistinctNames) {
  std::set<std::string> names;
  for (int i = 0; i < kMocapResultCount; ++i) names.insert(to_string(static_cast<MocapResult>(i)));
  EXPECT_EQ(names.size(), std::size_t(kMocapResultCount));
  for (const auto& n : names) EXPECT_LE(n.size(), 23u);  // fits Health.DropCount.reason
}

TEST(ImuRejection, NanAndStaleAndClamped) {
  StateEstimator est{EstimatorParams{}, VehicleModel::of(vehicle::VehicleParams{})};
  EXPECT_EQ(est.add_imu(ImuInput{0, Eigen::Vector3d::Zero(), kHover_f_B}), ImuResult::First);
  EXPECT_EQ(est.add_imu(ImuInput{kImuNs, Eigen::Vector3d(std::nan(""), 0, 0), kHover_f_B}), ImuResult::Nan);
  EXPECT_EQ(est.add_imu(ImuInput{0, Eigen::Vector3d::Zero(), kHover_f_B}), ImuResult::Stale);
  EXPECT_EQ(est.add_imu(ImuInput{kImuNs, Eigen::Vector3d::Zero(), kHover_f_B}), ImuResult::Accepted);
  EXPECT_EQ(est.add_imu(ImuInput{kImuNs + 500'000'000, Eigen::Vector3d::Zero(), kHover_f_B}), ImuResult::Clamped);
  EXPECT_EQ(est.estimate().filter.stamp_ns, kImuNs + 500'000'000);
}

TEST(EstimatorParamsCheck, HistoryMustCoverTheGateDelay) {
  EstimatorParams p;
  EXPECT_EQ(p.validate(), "");
  p.gate.max_delay_s = 0.6;
  EXPECT_NE(p.validate(), "");
  p = EstimatorParams{};
  p.dt_min_s = 0.05;
  EXPECT_NE(p.validate(), "");
}

TEST(EstimatorFactory, UnknownTypeThrows) {
  EstimatorParams p;
  p.type = "kalman";
  EXPECT_THROW(make_estimator(p, VehicleModel::of(vehicle::VehicleParams{})), std::invalid_argument);
  p.type = "complementary";
  EXPECT_STREQ(make_estimator(p, VehicleModel::of(vehicle::VehicleParams{}))->name(), "complementary");
}

}  // namespace
}  // namespace swiftlet::estimator
