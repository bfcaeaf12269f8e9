// The mocap gate (components/estimator/mocap_gate.hpp) at the boundary of every rejection
// reason: a sample just inside passes, one just outside is turned away for that reason. The
// limits are the gate's documented ones: a unit quaternion within 2e-3 in squared norm,
// max_delay_s behind the newest IMU sample, and a jump allowance of jump_gate_m plus
// jump_gate_speed_mps times the time since the last accepted sample.

#include "components/estimator/mocap_gate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace swiftlet::estimator {
namespace {

constexpr std::int64_t kMs = 1'000'000;  // ns

// A rotated quaternion whose squared norm is 1 + e.
Eigen::Quaterniond with_squared_norm(double e) {
  Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, -2.0, 0.5).normalized()));
  q.coeffs() *= std::sqrt(1.0 + e);
  return q;
}

MocapInput sample(std::int64_t stamp_ns, std::uint64_t seq, const Eigen::Vector3d& p = Eigen::Vector3d::Zero()) {
  MocapInput m;
  m.stamp_ns = stamp_ns;
  m.seq = seq;
  m.p_WB = p;
  m.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  return m;
}

// A gate with default parameters that accepted seq 10 at (1, 2, -1) m, t = 1 s.
struct Rig {
  MocapGateParams params;
  MocapGate gate{params};
  const Eigen::Vector3d p0{1.0, 2.0, -1.0};
  const std::int64_t t0 = 1000 * kMs;
  Rig() {
    const MocapInput first = sample(t0, 10, p0);
    EXPECT_EQ(gate.check(first, true, t0), MocapResult::Accepted);
    gate.accept(first);
  }
  MocapResult check(const MocapInput& m) const { return gate.check(m, true, m.stamp_ns); }
};

TEST(MocapGateBoundary, DefaultsAreTheDocumentedLimits) {
  const MocapGateParams p;
  EXPECT_EQ(p.jump_gate_m, 1.0);
  EXPECT_EQ(p.jump_gate_speed_mps, 10.0);
  EXPECT_EQ(p.max_delay_s, 0.25);
}

TEST(MocapGateBoundary, UnitQuaternionToleranceIsTwoThousandthsInSquaredNorm) {
  const MocapGate gate{MocapGateParams{}};
  for (double e : {0.0, 1.9e-3, -1.9e-3}) {
    MocapInput m = sample(0, 1);
    m.q_WB = with_squared_norm(e);
    ASSERT_NEAR(m.q_WB.squaredNorm(), 1.0 + e, 1e-12);
    EXPECT_EQ(gate.check(m, true, 0), MocapResult::Accepted) << "squared norm 1 + " << e;
  }
  for (double e : {2.1e-3, -2.1e-3, 0.01, -0.01, 0.3, -0.3, 3.0}) {
    MocapInput m = sample(0, 1);
    m.q_WB = with_squared_norm(e);
    EXPECT_EQ(gate.check(m, true, 0), MocapResult::Nan) << "squared norm 1 + " << e;
  }
}

TEST(MocapGateBoundary, NonFiniteElementsAreNan) {
  const MocapGate gate{MocapGateParams{}};
  for (int i = 0; i < 3; ++i) {
    for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
      MocapInput m = sample(0, 1);
      m.p_WB[i] = bad;
      EXPECT_EQ(gate.check(m, true, 0), MocapResult::Nan) << "position element " << i;
    }
  }
  for (int i = 0; i < 4; ++i) {
    MocapInput m = sample(0, 1);
    m.q_WB.coeffs()[i] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(gate.check(m, true, 0), MocapResult::Nan) << "quaternion element " << i;
  }
  // Large but finite positions are not the gate's business (the jump gate is).
  EXPECT_EQ(gate.check(sample(0, 1, Eigen::Vector3d(1e6, -1e6, 1e6)), true, 0), MocapResult::Accepted);
}

TEST(MocapGateBoundary, UntrackedAndNoImu) {
  const MocapGate gate{MocapGateParams{}};
  MocapInput m = sample(0, 1);
  EXPECT_EQ(gate.check(m, true, 0), MocapResult::Accepted);
  EXPECT_EQ(gate.check(m, false, 0), MocapResult::NoImu);
  m.tracked = false;
  EXPECT_EQ(gate.check(m, true, 0), MocapResult::Untracked);
  // Untracked comes first: the body was lost, whatever the numbers say.
  m.p_WB.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(gate.check(m, false, 0), MocapResult::Untracked);
  m.tracked = true;
  EXPECT_EQ(gate.check(m, false, 0), MocapResult::Nan);  // bad data before the missing IMU
}

TEST(MocapGateBoundary, SequenceAndStampMustAdvance) {
  Rig rig;
  // Same seq, even with a newer stamp: a repeat.
  EXPECT_EQ(rig.check(sample(rig.t0 + 10 * kMs, 10, rig.p0)), MocapResult::SeqRepeat);
  // Stamp equal to the last accepted one: stale; one nanosecond later: accepted.
  EXPECT_EQ(rig.check(sample(rig.t0, 11, rig.p0)), MocapResult::Stale);
  EXPECT_EQ(rig.check(sample(rig.t0 - 1, 11, rig.p0)), MocapResult::Stale);
  EXPECT_EQ(rig.check(sample(rig.t0 + 1, 11, rig.p0)), MocapResult::Accepted);
  // After a reset nothing is a repeat or stale.
  rig.gate.reset();
  EXPECT_EQ(rig.check(sample(rig.t0, 10, rig.p0)), MocapResult::Accepted);
}

TEST(MocapGateBoundary, TooLateAtMaxDelayBehindTheNewestImu) {
  Rig rig;
  const std::int64_t stamp = rig.t0 + 10 * kMs;
  const MocapInput m = sample(stamp, 11, rig.p0);
  const std::int64_t max_delay_ns = 250 * kMs;  // the default max_delay_s
  EXPECT_EQ(rig.gate.check(m, true, stamp + max_delay_ns - 1000), MocapResult::Accepted);  // 1 us inside
  EXPECT_EQ(rig.gate.check(m, true, stamp + max_delay_ns + 1000), MocapResult::TooLate);   // 1 us outside
  EXPECT_EQ(rig.gate.check(m, true, stamp - 5 * kMs), MocapResult::Accepted);  // IMU behind the camera
  // The limit is the parameter, not a constant.
  MocapGateParams tight;
  tight.max_delay_s = 0.02;
  const MocapGate gate{tight};
  EXPECT_EQ(gate.check(m, true, stamp + 19 * kMs), MocapResult::Accepted);
  EXPECT_EQ(gate.check(m, true, stamp + 21 * kMs), MocapResult::TooLate);
}

TEST(MocapGateBoundary, JumpAllowanceGrowsWithTheTimeSinceTheLastSample) {
  Rig rig;
  // 0.1 s after the last sample: allowed 1 m + 10 m/s * 0.1 s = 2 m, measured as a 3-D distance
  // (a 2 m step split over x, y and z is 1.15 m per axis, within 2 m on each).
  const Eigen::Vector3d dir = Eigen::Vector3d(1.0, 1.0, -1.0).normalized();
  const std::int64_t t = rig.t0 + 100 * kMs;
  EXPECT_EQ(rig.check(sample(t, 11, rig.p0 + 1.999 * dir)), MocapResult::Accepted);
  EXPECT_EQ(rig.check(sample(t, 11, rig.p0 + 2.001 * dir)), MocapResult::Jump);
  // 1 s later: 11 m.
  const std::int64_t t1 = rig.t0 + 1000 * kMs;
  EXPECT_EQ(rig.check(sample(t1, 11, rig.p0 + 10.99 * dir)), MocapResult::Accepted);
  EXPECT_EQ(rig.check(sample(t1, 11, rig.p0 + 11.01 * dir)), MocapResult::Jump);
  // Without the speed allowance the gate is jump_gate_m whatever the gap.
  MocapGateParams fixed;
  fixed.jump_gate_speed_mps = 0.0;
  MocapGate gate{fixed};
  const MocapInput first = sample(rig.t0, 10, rig.p0);
  gate.accept(first);
  EXPECT_EQ(gate.check(sample(t1, 11, rig.p0 + 0.999 * dir), true, t1), MocapResult::Accepted);
  EXPECT_EQ(gate.check(sample(t1, 11, rig.p0 + 1.001 * dir), true, t1), MocapResult::Jump);
  // The first sample after a reset has no reference: any finite position is accepted.
  gate.reset();
  EXPECT_EQ(gate.check(sample(t1, 11, rig.p0 + 100.0 * dir), true, t1), MocapResult::Accepted);
}

TEST(MocapGateBoundary, CheckDoesNotMoveTheReference) {
  Rig rig;
  const std::int64_t t = rig.t0 + 100 * kMs;
  // A checked but unused sample 1.9 m away does not become the reference: a sample another
  // 1.9 m on is still judged from p0 (3.8 m > 2 m).
  const Eigen::Vector3d step(1.9, 0.0, 0.0);
  ASSERT_EQ(rig.check(sample(t, 11, rig.p0 + step)), MocapResult::Accepted);
  EXPECT_EQ(rig.check(sample(t, 12, rig.p0 + 2.0 * step)), MocapResult::Jump);
  EXPECT_EQ(rig.gate.last_stamp_ns(), rig.t0);
  // Accepting it does.
  rig.gate.accept(sample(t, 11, rig.p0 + step));
  EXPECT_EQ(rig.gate.last_stamp_ns(), t);
  EXPECT_EQ(rig.check(sample(t + 100 * kMs, 12, rig.p0 + 2.0 * step)), MocapResult::Accepted);
}

}  // namespace
}  // namespace swiftlet::estimator
