// Known answers for the metrics that have no trajectory behind them (tools/report/metrics.cpp):
// handovers between setpoint writers (gap_ms, altitude_loss_m), per-topic loss and latency
// percentiles, and the mocap-to-motor end-to-end latency. Each input is built by hand with the
// answer fixed by construction, so a metric stuck at 0 or off by a sample fails. Legs and laps
// are covered by test_metrics.cpp.

#include "synthetic.hpp"
#include "common/topics.hpp"
#include "tools/report/metrics.hpp"
#include "tools/report/run_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

namespace swiftlet::report {
namespace {

using nlohmann::json;
constexpr std::int64_t kMs = 1'000'000;  // ns

void add_truth(RunData& run, std::int64_t t_ns, double z) {
  msg::GroundTruth g;
  g.stamp_ns(static_cast<std::uint64_t>(t_ns));
  g.p_WB({0.0, 0.0, z});
  g.touchdown_speed_mps(NAN);
  run.truth.push_back({t_ns, t_ns, g});
}

void add_setpoint(RunData& run, std::int64_t t_ns, const std::string& writer) {
  msg::AttitudeSetpoint s;
  s.stamp_ns(static_cast<std::uint64_t>(t_ns));
  s.writer(writer);
  run.setpoints.push_back({t_ns, t_ns, s});
}

void add_motor(RunData& run, std::int64_t t_ns, const std::string& writer, std::int64_t origin_ns = 0,
               std::int64_t recv_ns = -1) {
  msg::MotorCommand c;
  c.stamp_ns(static_cast<std::uint64_t>(t_ns));
  c.setpoint_writer(writer);
  c.origin_ns(static_cast<std::uint64_t>(origin_ns));
  run.motors.push_back({t_ns, recv_ns < 0 ? t_ns : recv_ns, c});
}

// Hot standby flight, 1 ms truth, 2 ms motor commands, 10 ms setpoints per writer, t0 = 5 s:
//  - "guidance" owns until its last setpoint at 3.000 s (run time); "standby" publishes all the
//    time; the attitude loop follows "guidance" in commands up to 3.030 s and "standby" from
//    the command at 3.046 s (no command in between). Gap: 3.046 - 3.000 = 46 ms.
//    Altitude z = -1 m until 3.000 s, sinks at 1 m/s to -0.92 m at 3.080 s, climbs back to
//    -1 m by 3.160 s: loss 0.08 m. Before the last setpoint a 0.5 m dip at 2 s (not counted),
//    and a 0.3 m dip at 4.2 s, 1.154 s after the change (outside the 1 s window).
//  - "standby" hands back to "guidance" at 6.020 s (its first command). The standby's setpoints
//    are stamped 3 ms after the 10 ms grid, its last at 6.003 s: gap 17 ms. z sinks at 1 m/s
//    from 6.000 s to -0.97 m at 6.030 s and stays there; from z at 6.003 s (-0.997 m): 0.027 m.
RunData handover_flight() {
  RunData run;
  const std::int64_t t0 = 5000 * kMs;
  run.meta["mode"] = "realtime";
  run.t0_ns = t0;
  for (int ms = 0; ms <= 7000; ++ms) {
    double z = -1.0;
    if (ms >= 1990 && ms <= 2010) z = -0.5;                                   // before the handover
    if (ms > 3000 && ms <= 3080) z = -1.0 + 0.001 * (ms - 3000);              // sink
    if (ms > 3080 && ms <= 3160) z = -0.92 - 0.001 * (ms - 3080);             // climb back
    if (ms >= 4190 && ms <= 4210) z = -0.7;                                   // after the window
    if (ms > 6000 && ms <= 6030) z = -1.0 + 0.001 * (ms - 6000);              // second sink
    if (ms > 6030) z = -0.97;
    add_truth(run, t0 + ms * kMs, z);
  }
  for (int ms = 0; ms <= 7000; ms += 10) {
    if (ms <= 3000 || ms >= 6010) add_setpoint(run, t0 + ms * kMs, "guidance");
    if (ms <= 6000) add_setpoint(run, t0 + ms * kMs + 3 * kMs, "standby");  // 3 ms later; last 6.003 s
  }
  for (int ms = 0; ms <= 7000; ms += 2) {
    if (ms <= 3030) {
      add_motor(run, t0 + ms * kMs, "guidance");
    } else if (ms >= 3046 && ms < 6020) {
      add_motor(run, t0 + ms * kMs, "standby");
    } else if (ms >= 6020) {
      add_motor(run, t0 + ms * kMs, "guidance");
    }
  }
  return run;
}

TEST(HandoverMetrics, GapAndAltitudeLossOfAKnownHandover) {
  const json m = compute_metrics(handover_flight());
  const json& h = m["handovers"];
  ASSERT_EQ(h.size(), 2u) << h.dump();
  EXPECT_EQ(h[0]["from"], "guidance");
  EXPECT_EQ(h[0]["to"], "standby");
  EXPECT_NEAR(h[0]["at_s"].get<double>(), 3.046, 1e-9);
  EXPECT_NEAR(h[0]["gap_ms"].get<double>(), 46.0, 1e-9);
  EXPECT_NEAR(h[0]["altitude_loss_m"].get<double>(), 0.08, 1e-12);
  EXPECT_EQ(h[1]["from"], "standby");
  EXPECT_EQ(h[1]["to"], "guidance");
  EXPECT_NEAR(h[1]["at_s"].get<double>(), 6.020, 1e-9);
  EXPECT_NEAR(h[1]["gap_ms"].get<double>(), 17.0, 1e-9);
  EXPECT_NEAR(h[1]["altitude_loss_m"].get<double>(), 0.027, 1e-12);
}

TEST(HandoverMetrics, NoHandoverWithOneWriterAndNoSinkWhenClimbing) {
  RunData run;
  run.t0_ns = 0;
  for (int ms = 0; ms <= 1000; ++ms) add_truth(run, ms * kMs, -1.0 - 0.001 * ms);  // climbing
  for (int ms = 0; ms <= 1000; ms += 10) add_setpoint(run, ms * kMs, "guidance");
  // Commands before any setpoint name no writer: not an owner.
  for (int ms = 0; ms <= 1000; ms += 2) add_motor(run, ms * kMs, ms < 100 ? "" : "guidance");
  EXPECT_TRUE(compute_metrics(run)["handovers"].empty());

  // A change to a writer whose predecessor never published a setpoint: no gap, but the change is
  // reported; climbing all the way, nothing is lost.
  for (int ms = 1002; ms <= 1100; ms += 2) add_motor(run, ms * kMs, "standby");
  RunData other = run;
  other.setpoints.clear();
  const json h = compute_metrics(other)["handovers"];
  ASSERT_EQ(h.size(), 1u);
  EXPECT_TRUE(h[0]["gap_ms"].is_null());
  const json h2 = compute_metrics(run)["handovers"];
  ASSERT_EQ(h2.size(), 1u);
  EXPECT_NEAR(h2[0]["gap_ms"].get<double>(), 2.0, 1e-9);  // last setpoint 1.000 s, command 1.002 s
  EXPECT_EQ(h2[0]["altitude_loss_m"].get<double>(), 0.0);
}

// Two guidance processes report status; only the followed one's estimate_writer counts. The
// flown guidance computes from "estimator" until 2.000 s (run time) and from "standby" from
// 2.010 s; the unfollowed "standby-guidance" names "other" throughout, which must not show.
TEST(HandoverMetrics, EstimateHandoverOfTheFollowedGuidance) {
  RunData run;
  run.t0_ns = 1000 * kMs;
  for (int ms = 0; ms <= 4000; ms += 10) {
    const std::int64_t t = run.t0_ns + ms * kMs;
    add_motor(run, t, "guidance");
    for (const char* writer : {"guidance", "standby-guidance"}) {
      msg::GuidanceStatus st;
      st.stamp_ns(static_cast<std::uint64_t>(t));
      st.writer(writer);
      st.estimate_writer(std::string(writer) == "guidance" ? (ms <= 2000 ? "estimator" : "standby") : "other");
      run.status.push_back({t, t, st});
    }
  }
  const json h = compute_metrics(run)["estimate_handovers"];
  ASSERT_EQ(h.size(), 1u) << h.dump();
  EXPECT_EQ(h[0]["from"], "estimator");
  EXPECT_EQ(h[0]["to"], "standby");
  EXPECT_NEAR(h[0]["at_s"].get<double>(), 2.010, 1e-9);
}

TEST(HandoverMetrics, SurviveARecordingRoundTrip) {
  // The writer names must come back from a recording for the metric to exist at all.
  const std::string dir = test::fresh_dir("metrics_handover");
  const RunData src = handover_flight();
  {
    recorder::Recording rec(dir + "/recording.sqlite", recorder::Recording::Mode::ReadWrite);
    rec.set_meta("mode", "realtime");
    std::vector<recorder::RawSample> batch;
    auto put = [&](const std::string& topic, const auto& samples) {
      rec.add_topic(topic, TypeSupportOf<std::decay_t<decltype(samples.front().msg)>>::name);
      std::uint64_t seq = 0;
      for (const auto& s : samples) batch.push_back({topic, seq++, s.stamp_ns, s.recv_ns, serialize(s.msg)});
    };
    put(topics::kTruth, src.truth);
    put(topics::kAttitudeSetpoint, src.setpoints);
    put(topics::kMotorCommand, src.motors);
    rec.append(batch);  // one transaction
  }
  recorder::Recording rec(dir + "/recording.sqlite", recorder::Recording::Mode::ReadOnly);
  const json h = compute_metrics(load_run(rec))["handovers"];
  ASSERT_EQ(h.size(), 2u);
  EXPECT_NEAR(h[0]["gap_ms"].get<double>(), 46.0, 1e-9);
  EXPECT_NEAR(h[0]["altitude_loss_m"].get<double>(), 0.08, 1e-12);
  EXPECT_NEAR(h[1]["gap_ms"].get<double>(), 17.0, 1e-9);
}

TEST(TopicMetrics, LostCountsEverySeqGap) {
  RunData run;
  // seq 0..9, then 13 (3 lost), 14, 20 (5 lost), 21: of seq 0..21, 14 received and 8 lost.
  std::vector<RunData::SampleInfo>& v = run.samples["sim/imu"];
  std::int64_t t = 0;
  auto add = [&](std::uint64_t seq) {
    v.push_back({seq, t, t + 1000});
    t += 10 * kMs;
  };
  for (std::uint64_t s = 0; s < 10; ++s) add(s);
  for (std::uint64_t s : {13, 14, 20, 21}) add(s);
  // A topic without gaps, and one with a single sample.
  for (std::uint64_t s = 5; s < 8; ++s) run.samples["sim/truth"].push_back({s, std::int64_t(s) * kMs, 0});
  run.samples["estimator/state"].push_back({0, 0, 0});
  const json m = compute_metrics(run)["topics"];
  EXPECT_EQ(m["sim/imu"]["count"], 14);
  EXPECT_EQ(m["sim/imu"]["lost"], 8);
  EXPECT_NEAR(m["sim/imu"]["rate_hz"].get<double>(), 13.0 / 0.13, 1e-9);  // 13 intervals of 10 ms
  EXPECT_EQ(m["sim/truth"]["lost"], 0);
  EXPECT_EQ(m["estimator/state"]["lost"], 0);
  EXPECT_EQ(m["estimator/state"]["rate_hz"], 0.0);
}

TEST(TopicMetrics, LatencyPercentilesAreNearestRank) {
  RunData run;
  // 200 samples with latencies 1..200 us, shuffled by a fixed permutation (i * 7 mod 200):
  // nearest rank p50 = 100 us, p99 = 198 us, max = 200 us.
  std::vector<RunData::SampleInfo>& v = run.samples["guidance/attitude_setpoint"];
  for (std::uint64_t i = 0; i < 200; ++i) {
    const std::int64_t latency_us = std::int64_t((i * 7) % 200) + 1;
    const std::int64_t stamp = std::int64_t(i) * 5 * kMs;
    v.push_back({i, stamp, stamp + latency_us * 1000});
  }
  const json l = compute_metrics(run)["topics"]["guidance/attitude_setpoint"]["latency_us"];
  EXPECT_NEAR(l["p50"].get<double>(), 100.0, 1e-9);
  EXPECT_NEAR(l["p99"].get<double>(), 198.0, 1e-9);
  EXPECT_NEAR(l["max"].get<double>(), 200.0, 1e-9);
  // A single sample is every percentile; a negative latency (clocks apart) is kept, not hidden.
  RunData one;
  one.samples["x"].push_back({0, 10 * kMs, 10 * kMs - 250 * 1000});
  const json l1 = compute_metrics(one)["topics"]["x"]["latency_us"];
  EXPECT_NEAR(l1["p50"].get<double>(), -250.0, 1e-9);
  EXPECT_NEAR(l1["max"].get<double>(), -250.0, 1e-9);
}

TEST(EndToEndLatency, FromTheMocapOriginToTheMotorCommandReceipt) {
  RunData run = handover_flight();
  run.motors.clear();
  // 100 commands: origin 4 ms before the stamp, received 1..100 us after the stamp; so
  // e2e = 4001..4100 us: p50 4050, p99 4099, max 4100. Commands without an origin do not count.
  for (int i = 0; i < 100; ++i) {
    const std::int64_t stamp = 6000 * kMs + i * 2 * kMs;
    add_motor(run, stamp, "guidance", stamp - 4 * kMs, stamp + (i + 1) * 1000);
  }
  add_motor(run, 7000 * kMs, "guidance", 0, 7000 * kMs + 900 * kMs);
  const json e = compute_metrics(run)["e2e_latency_us"];
  ASSERT_TRUE(e.is_object()) << e.dump();
  EXPECT_NEAR(e["p50"].get<double>(), 4050.0, 1e-9);
  EXPECT_NEAR(e["p99"].get<double>(), 4099.0, 1e-9);
  EXPECT_NEAR(e["max"].get<double>(), 4100.0, 1e-9);
  // In lockstep there is no transport, so no end-to-end latency.
  run.meta["mode"] = "lockstep";
  EXPECT_TRUE(compute_metrics(run)["e2e_latency_us"].is_null());
}

TEST(NatNetHopLatency, FromTheServersSendToThePosePublication) {
  RunData run = handover_flight();
  // 100 poses sent 1..100 us before their publication: p50 50, p99 99, max 100. Poses without a
  // send time (the direct mocap path, a server with a clock of its own) do not count.
  for (int i = 0; i < 100; ++i) {
    const std::int64_t published = 6000 * kMs + i * 8 * kMs;
    msg::MocapPose p;
    p.sent_ns(static_cast<std::uint64_t>(published - (i + 1) * 1000));
    run.mocap.push_back({published - 2 * kMs, published + 50'000, p, published});
  }
  run.mocap.push_back({7000 * kMs, 7000 * kMs, msg::MocapPose{}, 7000 * kMs + 900 * kMs});
  const json h = compute_metrics(run)["natnet_hop_us"];
  ASSERT_TRUE(h.is_object()) << h.dump();
  EXPECT_NEAR(h["p50"].get<double>(), 50.0, 1e-9);
  EXPECT_NEAR(h["p99"].get<double>(), 99.0, 1e-9);
  EXPECT_NEAR(h["max"].get<double>(), 100.0, 1e-9);
  run.meta["mode"] = "lockstep";
  EXPECT_TRUE(compute_metrics(run)["natnet_hop_us"].is_null());
}

}  // namespace
}  // namespace swiftlet::report
