#include "common/loop_stats.hpp"

#include <gtest/gtest.h>

namespace {

TEST(LoopStats, RateAndJitterOfAKnownSequence) {
  swiftlet::LoopStats s("x", 100.0);
  std::int64_t t = 0;
  for (int i = 0; i < 101; ++i) {
    s.record_start(t);
    t += (i % 10 == 9) ? 10'500'000 : 10'000'000;  // every tenth period 0.5 ms late
  }
  const auto r = s.take(t - 10'000'000);
  EXPECT_NEAR(r.achieved_hz, 101.0 / (double(t - 10'000'000) * 1e-9), 1e-6);
  EXPECT_NEAR(r.period_error_p99_us, 500.0, 1e-6);
  EXPECT_EQ(r.runs, 101u);
}

TEST(LoopStats, EmptyWindow) {
  swiftlet::LoopStats s("x", 100.0);
  const auto r = s.take(0);
  EXPECT_EQ(r.achieved_hz, 0.0);
  EXPECT_EQ(r.period_error_p99_us, 0.0);
}

}  // namespace
