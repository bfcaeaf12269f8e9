// Metrics of known synthetic trajectories (tools/report/metrics.cpp) and metric_at paths.
#include "synthetic.hpp"
#include "tools/report/metrics.hpp"
#include "tools/report/report.hpp"
#include "tools/report/run_data.hpp"

#include <gtest/gtest.h>

namespace swiftlet::report {
namespace {

using nlohmann::json;

json metrics_of(const std::string& path) {
  recorder::Recording rec(path, recorder::Recording::Mode::ReadOnly);
  std::uint64_t bad = 99;
  const RunData run = load_run(rec, &bad);
  EXPECT_EQ(bad, 0u);
  return compute_metrics(run);
}

TEST(Metrics, ForwardLegsOfAKnownTrajectory) {
  const std::string dir = test::fresh_dir("metrics_forward");
  test::write_forward(dir + "/recording.sqlite");
  const json m = metrics_of(dir + "/recording.sqlite");
  EXPECT_EQ(m["scenario"], "forward");
  EXPECT_EQ(m["controller"], "bangbang");
  EXPECT_EQ(m["mode"], "lockstep");
  EXPECT_EQ(m["outcome"], "completed");
  EXPECT_NEAR(m["sim_time_s"].get<double>(), 4.0, 1e-12);
  ASSERT_EQ(m["legs"].size(), 2u);

  const json& takeoff = m["legs"][0];
  EXPECT_EQ(takeoff["from"], "start");
  EXPECT_EQ(takeoff["to"], 0);
  EXPECT_NEAR(takeoff["length_m"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(takeoff["time_of_arrival_s"].get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(takeoff["velocity_error_mps"].get<double>(), 0.0, 1e-9);  // hovering when it crossed z = -1

  const json& leg = m["legs"][1];
  EXPECT_EQ(leg["from"], 0);
  EXPECT_EQ(leg["to"], 1);
  EXPECT_NEAR(leg["start_s"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(leg["length_m"].get<double>(), 2.0, 1e-12);
  EXPECT_NEAR(leg["time_of_arrival_s"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(leg["overshoot_m"].get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(leg["velocity_error_mps"].get<double>(), 4.0, 1e-9);
  EXPECT_NEAR(leg["min_distance_m"].get<double>(), 0.0, 1e-9);

  // A rest-to-rest primitive (one lap, loop_start 0) is not a circuit: no lap times.
  EXPECT_TRUE(m["laps"].empty());

  // Lockstep: no transport latency; topic rates from the stamps.
  EXPECT_TRUE(m["e2e_latency_us"].is_null());
  EXPECT_NEAR(m["topics"]["sim/truth"]["rate_hz"].get<double>(), 100.0, 1e-9);
  EXPECT_EQ(m["topics"]["sim/truth"]["count"], 401);
  EXPECT_EQ(m["topics"]["sim/truth"]["lost"], 0);
  EXPECT_NEAR(m["topics"]["estimator/state"]["latency_us"]["p50"].get<double>(), 2000.0, 1e-9);
}

TEST(Metrics, RealTimeEndToEndLatency) {
  const std::string dir = test::fresh_dir("metrics_realtime");
  test::write_forward(dir + "/recording.sqlite", "pid", "realtime");
  const json m = metrics_of(dir + "/recording.sqlite");
  ASSERT_TRUE(m["e2e_latency_us"].is_object());
  EXPECT_NEAR(m["e2e_latency_us"]["p50"].get<double>(), 1000.0, 1e-9);
  EXPECT_NEAR(m["e2e_latency_us"]["max"].get<double>(), 1000.0, 1e-9);
}

TEST(Metrics, CircuitLapTimes) {
  const std::string dir = test::fresh_dir("metrics_circuit");
  test::write_circuit(dir + "/recording.sqlite");
  const json m = metrics_of(dir + "/recording.sqlite");
  ASSERT_EQ(m["laps"].size(), 2u);
  EXPECT_NEAR(m["laps"][0]["lap_time_s"].get<double>(), 2.5, 1e-9);
  EXPECT_NEAR(m["laps"][1]["lap_time_s"].get<double>(), 1.5, 1e-9);
  // Closest approach to waypoints 1 (3, 0) and 2 (0, 4) while hovering at the origin.
  ASSERT_EQ(m["laps"][0]["min_distance_m"].size(), 2u);
  EXPECT_NEAR(m["laps"][0]["min_distance_m"][0].get<double>(), 3.0, 1e-12);
  EXPECT_NEAR(m["laps"][0]["min_distance_m"][1].get<double>(), 4.0, 1e-12);
  EXPECT_EQ(m["legs"].size(), 5u);  // take-off, 1, 2, 1, 2
}

TEST(Metrics, MalformedMetaDoesNotThrow) {
  const std::string dir = test::fresh_dir("metrics_meta");
  test::write_circuit(dir + "/recording.sqlite");
  {
    recorder::Recording rec(dir + "/recording.sqlite", recorder::Recording::Mode::ReadWrite);
    rec.set_meta("seed", "not-a-number");
    rec.set_meta("wall_time_s", "");
  }
  const json m = metrics_of(dir + "/recording.sqlite");
  EXPECT_TRUE(m["seed"].is_null());
  EXPECT_TRUE(m["wall_time_s"].is_null());
}

TEST(MetricAt, Paths) {
  const json m = json::parse(R"({"outcome": "completed", "legs": [{"overshoot_m": 0.1}, {"overshoot_m": 0.25, "to": 1}],
                                 "laps": [{"lap_time_s": 3}], "topics": {"sim/truth": {"rate_hz": 512}}})");
  EXPECT_EQ(metric_at(m, "outcome"), "completed");
  EXPECT_EQ(metric_at(m, "legs[1].overshoot_m"), 0.25);
  EXPECT_EQ(metric_at(m, "legs[0].overshoot_m"), 0.1);
  EXPECT_EQ(metric_at(m, "legs[-1].to"), 1);
  EXPECT_EQ(metric_at(m, "legs[-2].overshoot_m"), 0.1);
  EXPECT_EQ(metric_at(m, "legs.length"), 2);
  EXPECT_EQ(metric_at(m, "laps.length"), 1);
  EXPECT_EQ(metric_at(m, "laps.count"), 1);  // the spelling scenario.hpp documents
  EXPECT_EQ(metric_at(m, "laps[0].lap_time_s"), 3);
  EXPECT_EQ(metric_at(m, "topics.sim/truth.rate_hz"), 512);
  EXPECT_TRUE(metric_at(m, "legs[2].overshoot_m").is_null());
  EXPECT_TRUE(metric_at(m, "legs[-3].overshoot_m").is_null());
  EXPECT_TRUE(metric_at(m, "legs[x].overshoot_m").is_null());
  EXPECT_TRUE(metric_at(m, "legs[1x].overshoot_m").is_null());
  EXPECT_TRUE(metric_at(m, "legs[1").is_null());
  EXPECT_TRUE(metric_at(m, "nope").is_null());
  EXPECT_TRUE(metric_at(m, "outcome.x").is_null());
  EXPECT_TRUE(metric_at(m, "legs[99999999999999999999]").is_null());
}

TEST(Expectations, MetricsForRunMarksAFailedExpectation) {
  const std::string dir = test::fresh_dir("metrics_expect");
  test::write_forward(dir + "/recording.sqlite");
  recorder::Recording rec(dir + "/recording.sqlite", recorder::Recording::Mode::ReadOnly);
  const RunData run = load_run(rec);
  launch::Scenario s;
  s.expect.push_back({"legs[1].overshoot_m", std::nullopt, 0.6, std::nullopt});
  json m = metrics_for_run(run, 0, &s);
  EXPECT_EQ(m["outcome"], "completed");
  EXPECT_EQ(m["expectations"][0]["held"], true);
  s.expect.push_back({"legs[1].overshoot_m", std::nullopt, 0.4, std::nullopt});
  m = metrics_for_run(run, 0, &s);
  EXPECT_EQ(m["outcome"], "failed-expectation");
  EXPECT_EQ(m["expectations"][1]["held"], false);
  EXPECT_EQ(metrics_for_run(run, 3, nullptr)["undecodable_samples"], 3);
}

}  // namespace
}  // namespace swiftlet::report
