// The mocap model: sample grid, noise, latency + jitter, order, dropout, outages, seeds.

#include "components/mocap/mocap_source.hpp"
#include "common/params.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace swiftlet::mocap {
namespace {

constexpr std::int64_t kTruthNs = 1'953'125;  // truth at 512 Hz

// Feeds truth (a body moving north at 2 m/s, yawing at 0.5 rad/s) for duration_s and collects
// what the link delivers, releasing at every truth tick.
std::vector<PoseSample> run(MocapSource& src, double duration_s, std::int64_t t0_ns = 0) {
  std::vector<PoseSample> out;
  const auto n = static_cast<std::int64_t>(duration_s * 512.0);
  for (std::int64_t i = 0; i <= n; ++i) {
    const std::int64_t t = t0_ns + i * kTruthNs;
    const double ts = double(i * kTruthNs) * 1e-9;
    src.add_truth(TruthPose{t, Eigen::Vector3d(2.0 * ts, 0.0, -1.5),
                            Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * ts, Eigen::Vector3d::UnitZ()))});
    for (auto& s : src.release(t)) out.push_back(s);
  }
  return out;
}

MocapParams quiet() {
  MocapParams p;
  p.position_noise_m = 0.0;
  p.heading_noise_rad = 0.0;
  p.jitter_s = 0.0;
  return p;
}

TEST(MocapSource, SamplesAtTheConfiguredRateOnAFixedGrid) {
  for (double rate : {120.0, 10.0, 240.0, 37.0}) {
    MocapParams p = quiet();
    p.rate_hz = rate;
    p.latency_s = 0.0;
    MocapSource src(p);
    const auto s = run(src, 10.0, 1'700'000'000'000'000'000);
    EXPECT_NEAR(double(s.size()), 10.0 * rate + 1.0, 1.0) << rate;
    for (std::size_t i = 1; i < s.size(); ++i) {
      EXPECT_NEAR(double(s[i].stamp_ns - s[i - 1].stamp_ns), 1e9 / rate, 1.0) << rate;
    }
  }
}

TEST(MocapSource, InterpolatesTruthAtTheSampleInstant) {
  MocapParams p = quiet();
  p.latency_s = 0.0;
  MocapSource src(p);
  for (const auto& s : run(src, 2.0)) {
    const double ts = double(s.stamp_ns) * 1e-9;
    EXPECT_NEAR(s.p_WB.x(), 2.0 * ts, 1e-9);
    EXPECT_NEAR(s.p_WB.z(), -1.5, 1e-12);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.5 * ts, Eigen::Vector3d::UnitZ()));
    EXPECT_NEAR(s.q_WB.angularDistance(q), 0.0, 1e-9);
    EXPECT_TRUE(s.tracked);
    EXPECT_EQ(s.rigid_body_id, p.rigid_body_id);
  }
}

TEST(MocapSource, NoiseHasTheConfiguredSpread) {
  MocapParams p;
  p.position_noise_m = 0.002;
  p.heading_noise_rad = 0.01;
  MocapSource src(p);
  const auto s = run(src, 60.0);
  double se = 0.0, sh = 0.0, mean = 0.0;
  for (const auto& x : s) {
    const double ts = double(x.stamp_ns) * 1e-9;
    const Eigen::Vector3d e = x.p_WB - Eigen::Vector3d(2.0 * ts, 0.0, -1.5);
    se += e.squaredNorm();
    mean += e.x();
    const Eigen::Matrix3d R = x.q_WB.toRotationMatrix();
    const double h = std::remainder(std::atan2(R(1, 0), R(0, 0)) - 0.5 * ts, 2.0 * M_PI);
    sh += h * h;
  }
  const double n = double(s.size());
  EXPECT_NEAR(std::sqrt(se / (3.0 * n)), 0.002, 0.002 * 0.05);
  EXPECT_NEAR(std::sqrt(sh / n), 0.01, 0.01 * 0.05);
  EXPECT_NEAR(mean / n, 0.0, 5.0 * 0.002 / std::sqrt(n));
}

TEST(MocapSource, DeliveryIsLatencyPlusJitterAndInOrder) {
  MocapParams p;
  p.latency_s = 0.015;
  p.jitter_s = 0.005;
  MocapSource src(p);
  const auto s = run(src, 20.0);
  double sum_delay = 0.0, max_delay = 0.0, min_delay = 1.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double d = double(s[i].deliver_ns - s[i].stamp_ns) * 1e-9;
    EXPECT_GE(d, 0.015 - 1e-9);
    EXPECT_LE(d, 0.020 + 1e-9);
    sum_delay += d;
    max_delay = std::max(max_delay, d);
    min_delay = std::min(min_delay, d);
    if (i > 0) {
      EXPECT_GE(s[i].deliver_ns, s[i - 1].deliver_ns);
      EXPECT_GT(s[i].stamp_ns, s[i - 1].stamp_ns);
    }
  }
  // Uniform jitter: mean 17.5 ms, spread over the whole window.
  EXPECT_NEAR(sum_delay / double(s.size()), 0.0175, 0.0003);
  EXPECT_GT(max_delay, 0.0195);
  EXPECT_LT(min_delay, 0.0155);
}

TEST(MocapSource, JitterLargerThanThePeriodNeverReorders) {
  MocapParams p;
  p.jitter_s = 0.05;  // six periods at 120 Hz
  MocapSource src(p);
  const auto s = run(src, 5.0);
  for (std::size_t i = 1; i < s.size(); ++i) {
    EXPECT_GE(s[i].deliver_ns, s[i - 1].deliver_ns);
    EXPECT_GT(s[i].stamp_ns, s[i - 1].stamp_ns);
  }
}

TEST(MocapSource, DropoutRateIsWithinStatisticalBounds) {
  MocapParams p;
  p.dropout_probability = 0.3;
  MocapSource src(p);
  const auto s = run(src, 100.0);
  const double n = double(src.stats().sampled);  // about 12000
  const double sigma = std::sqrt(n * 0.3 * 0.7);
  EXPECT_NEAR(double(src.stats().dropout), 0.3 * n, 5.0 * sigma);
  EXPECT_EQ(src.stats().dropout + s.size() + src.pending(), src.stats().sampled);
  EXPECT_EQ(src.stats().delivered, s.size());
  // Independent: the longest run of losses stays short (P(run >= 12) over 12000 tries < 1e-2).
  std::uint64_t longest = 0;
  for (std::size_t i = 1; i < s.size(); ++i) longest = std::max(longest, s[i].index - s[i - 1].index - 1);
  EXPECT_LT(longest, 12u);
}

TEST(MocapSource, OutagesSendUntrackedSamplesOrNothing) {
  for (const char* mode : {"untracked", "silent"}) {
    MocapParams p = quiet();
    p.latency_s = 0.0;
    p.outages = "1.0:0.5, 3.0:0.25";
    p.outage_mode = mode;
    MocapSource src(p);
    const auto s = run(src, 5.0);
    std::uint64_t untracked = 0;
    for (const auto& x : s) {
      const double ts = double(x.stamp_ns) * 1e-9;
      const bool inside = (ts >= 1.0 && ts < 1.5) || (ts >= 3.0 && ts < 3.25);
      EXPECT_EQ(x.tracked, !inside) << ts;
      if (!x.tracked) {
        ++untracked;
        EXPECT_TRUE(std::isnan(x.p_WB.x()));
        EXPECT_TRUE(std::isnan(x.q_WB.w()));
      }
    }
    const double expected = 0.75 * 120.0;
    if (std::string(mode) == "untracked") {
      EXPECT_NEAR(double(untracked), expected, 2.0);
      EXPECT_EQ(src.stats().untracked, untracked);
    } else {
      EXPECT_EQ(untracked, 0u);
      EXPECT_NEAR(double(src.stats().outage), expected, 2.0);
    }
  }
}

TEST(MocapSource, SameSeedSameSamplesDifferentSeedDifferent) {
  MocapParams p;
  p.dropout_probability = 0.1;
  p.jitter_s = 0.004;
  MocapSource a(p), b(p);
  p.seed = 2;
  MocapSource c(p);
  const auto sa = run(a, 3.0), sb = run(b, 3.0), sc = run(c, 3.0);
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t i = 0; i < sa.size(); ++i) {
    EXPECT_EQ(sa[i].stamp_ns, sb[i].stamp_ns);
    EXPECT_EQ(sa[i].deliver_ns, sb[i].deliver_ns);
    EXPECT_EQ(sa[i].p_WB, sb[i].p_WB);
  }
  bool differs = sa.size() != sc.size();
  for (std::size_t i = 0; !differs && i < sa.size(); ++i) differs = sa[i].p_WB != sc[i].p_WB;
  EXPECT_TRUE(differs);
  // reset() restarts the same sequence.
  a.reset();
  const auto again = run(a, 3.0);
  ASSERT_EQ(again.size(), sa.size());
  EXPECT_EQ(again.back().p_WB, sa.back().p_WB);
}

TEST(MocapSource, IgnoresBadAndOutOfOrderTruth) {
  MocapSource src(quiet());
  src.add_truth(TruthPose{0, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()});
  src.add_truth(TruthPose{0, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()});
  src.add_truth(TruthPose{kTruthNs, Eigen::Vector3d(std::nan(""), 0, 0), Eigen::Quaterniond::Identity()});
  EXPECT_EQ(src.ignored_truth(), 2u);
  EXPECT_EQ(src.stats().sampled, 1u);
}

TEST(MocapParams, OutageListParsesAndValidates) {
  const auto o = parse_outages(" 2.0:0.5 , 7:1.25");
  ASSERT_TRUE(o);
  ASSERT_EQ(o->size(), 2u);
  EXPECT_DOUBLE_EQ((*o)[1].start_s, 7.0);
  EXPECT_DOUBLE_EQ((*o)[1].length_s, 1.25);
  EXPECT_TRUE(parse_outages("")->empty());
  EXPECT_FALSE(parse_outages("2.0"));
  EXPECT_FALSE(parse_outages("2.0:-1"));
  EXPECT_FALSE(parse_outages("2.0:1,"));
  MocapParams p;
  EXPECT_EQ(params::check(p), "");
  p.outages = "x:1";
  EXPECT_NE(params::check(p).find("outages"), std::string::npos);
  p = MocapParams{};
  p.dropout_probability = 1.5;
  EXPECT_NE(params::check(p).find("dropout_probability"), std::string::npos);
}

}  // namespace
}  // namespace swiftlet::mocap
