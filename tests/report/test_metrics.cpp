// Metrics of known synthetic trajectories (tools/report/metrics.cpp) and metric_at paths.
#include "synthetic.hpp"
#include "tools/report/metrics.hpp"
#include "tools/report/report.hpp"
#include "tools/report/run_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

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
  // Within 0.05 m of z = -1 at the 0.48 s sample (z = -0.96), still climbing at 2 m/s.
  EXPECT_EQ(takeoff["arrival_by"], "tolerance");
  EXPECT_NEAR(takeoff["time_of_arrival_s"].get<double>(), 0.48, 1e-9);
  EXPECT_NEAR(takeoff["velocity_error_mps"].get<double>(), 2.0, 1e-9);

  const json& leg = m["legs"][1];
  EXPECT_EQ(leg["from"], 0);
  EXPECT_EQ(leg["to"], 1);
  EXPECT_NEAR(leg["start_s"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(leg["length_m"].get<double>(), 2.0, 1e-12);
  // Within 0.05 m at the 1.99 s sample (x = 1.9602 m, 3.96 m/s), before the plane at 2 s.
  EXPECT_EQ(leg["arrival_by"], "tolerance");
  EXPECT_NEAR(leg["time_of_arrival_s"].get<double>(), 0.99, 1e-9);
  EXPECT_NEAR(leg["overshoot_m"].get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(leg["velocity_error_mps"].get<double>(), 3.96, 1e-9);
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

// A run in memory, sampled every 10 ms over [0, end_ms]: position(t) and velocity(t) of the
// vehicle, the waypoint guidance flies at t (or -1 once it declared the plan done).
struct Trajectory {
  std::vector<msg::Waypoint> waypoints;
  int end_ms = 3000;
  std::function<Eigen::Vector3d(double)> p_W;
  std::function<Eigen::Vector3d(double)> v_W;
  std::function<int(double)> waypoint;
};

msg::Waypoint waypoint(double x, double speed_mps, double radius_m) {
  msg::Waypoint w;
  w.p_W({x, 0, -1});
  w.speed_mps(speed_mps);
  w.acceptance_radius_m(radius_m);
  return w;
}

RunData run_of(const Trajectory& tr) {
  RunData run;
  msg::Flightplan plan;
  plan.plan_id(3);
  plan.laps(1);
  plan.waypoints(tr.waypoints);
  run.flightplans.push_back(plan);
  for (int ms = 0; ms <= tr.end_ms; ms += 10) {
    const double t = ms * 1e-3;
    const std::int64_t ns = test::ms_to_ns(ms);
    msg::GroundTruth g;
    g.stamp_ns(static_cast<std::uint64_t>(ns));
    const Eigen::Vector3d p = tr.p_W(t), v = tr.v_W(t);
    g.p_WB({p.x(), p.y(), p.z()});
    g.v_WB_W({v.x(), v.y(), v.z()});
    g.touchdown_speed_mps(NAN);
    run.truth.push_back({ns, ns, g});
    msg::GuidanceStatus s;
    s.stamp_ns(g.stamp_ns());
    s.plan_id(3);
    const int w = tr.waypoint(t);
    s.waypoint_index(static_cast<std::uint32_t>(w < 0 ? tr.waypoints.size() - 1 : w));
    s.flightplan_done(w < 0);
    run.status.push_back({ns, ns, s});
  }
  return run;
}

// Waypoint 0 at x = 0 is the start (the first leg has no length); the manoeuvre is leg 1.
TEST(Arrival, RestWaypointWithinToleranceWithoutCrossing) {
  // Overdamped towards x = 2: x = 2 - 2 exp(-4 t) never reaches the plane, comes within 0.05 m
  // when exp(-4 t) <= 0.025, t >= ln(40) / 4 = 0.922 s, so at the 0.93 s sample.
  Trajectory tr;
  tr.waypoints = {waypoint(0, 0, 0.15), waypoint(2, 0, 0.15)};
  tr.p_W = [](double t) { return Eigen::Vector3d(t < 0.5 ? 0.0 : 2.0 - 2.0 * std::exp(-4.0 * (t - 0.5)), 0, -1); };
  tr.v_W = [](double t) { return Eigen::Vector3d(t < 0.5 ? 0.0 : 8.0 * std::exp(-4.0 * (t - 0.5)), 0, 0); };
  tr.waypoint = [](double t) { return t < 0.5 ? 0 : t < 2.0 ? 1 : -1; };
  const json m = compute_metrics(run_of(tr));
  ASSERT_EQ(m["legs"].size(), 2u);
  const json& leg = m["legs"][1];
  EXPECT_EQ(leg["arrival_by"], "tolerance");
  EXPECT_NEAR(leg["time_of_arrival_s"].get<double>(), 0.93, 1e-9);
  EXPECT_EQ(leg["overshoot_m"], 0.0);  // never past the plane
  EXPECT_NEAR(leg["velocity_error_mps"].get<double>(), 8.0 * std::exp(-4.0 * 0.93), 1e-9);
  EXPECT_TRUE(leg["no_arrival"].is_null());
  EXPECT_EQ(m["metric_params"]["arrival_tolerance_m"], 0.05);

  // A tighter tolerance: within 0.01 m when exp(-4 t) <= 0.005, t >= 1.3246 s.
  MetricParams tight;
  tight.arrival_tolerance_m = 0.01;
  EXPECT_NEAR(compute_metrics(run_of(tr), tight)["legs"][1]["time_of_arrival_s"].get<double>(), 1.33, 1e-9);
}

TEST(Arrival, RestWaypointCrossingBeforeTolerance) {
  // At 10 m/s from t = 0.8 s through x = 2 at t = 1 s: the 0.99 s sample is 0.1 m short (outside
  // the tolerance), the 1 s sample on the plane; then it brakes to stop 1 m past at 1.2 s.
  Trajectory tr;
  tr.waypoints = {waypoint(0, 0, 0.15), waypoint(2, 0, 0.15)};
  tr.p_W = [](double t) {
    if (t < 0.8) return Eigen::Vector3d(0, 0, -1);
    if (t < 1.0) return Eigen::Vector3d(10.0 * (t - 0.8), 0, -1);
    const double u = std::min(t - 1.0, 0.2);
    return Eigen::Vector3d(2.0 + 10.0 * u - 25.0 * u * u, 0, -1);  // stops 1 m past at t = 1.2 s
  };
  tr.v_W = [](double t) { return Eigen::Vector3d(t < 0.8 ? 0.0 : t < 1.0 ? 10.0 : std::max(0.0, 10.0 - 50.0 * (t - 1.0)), 0, 0); };
  tr.waypoint = [](double t) { return t < 0.8 ? 0 : 1; };  // guidance never counts it reached
  const json m = compute_metrics(run_of(tr));
  const json& leg = m["legs"][1];
  EXPECT_EQ(leg["arrival_by"], "plane");
  EXPECT_NEAR(leg["time_of_arrival_s"].get<double>(), 0.2, 1e-9);
  EXPECT_NEAR(leg["velocity_error_mps"].get<double>(), 10.0, 1e-9);
  EXPECT_NEAR(leg["overshoot_m"].get<double>(), 1.0, 1e-9);
}

TEST(Arrival, PassThroughWaypointReachedByRadius) {
  // Waypoint 1 at x = 2 passed at 2 m/s with a 0.7 m radius, x = 2 t from t = 0: guidance
  // counts it reached at 0.7 s (0.62 m short) and flies on to waypoint 2.
  Trajectory tr;
  tr.waypoints = {waypoint(0, 0, 0.15), waypoint(2, 2, 0.7), waypoint(2, 0, 0.7)};
  tr.waypoints[2].p_W({2, 3, -1});
  tr.end_ms = 2000;
  tr.p_W = [](double t) { return Eigen::Vector3d(t < 0.01 ? 0.0 : 2.0 * (t - 0.01), 0, -1); };
  tr.v_W = [](double t) { return Eigen::Vector3d(t < 0.01 ? 0.0 : 2.0, 0, 0); };
  tr.waypoint = [](double t) { return t < 0.01 ? 0 : t < 0.7 ? 1 : 2; };
  const json m = compute_metrics(run_of(tr));
  ASSERT_EQ(m["legs"].size(), 3u);
  const json& leg = m["legs"][1];
  EXPECT_EQ(leg["arrival_by"], "guidance");
  EXPECT_NEAR(leg["time_of_arrival_s"].get<double>(), 0.69, 1e-9);
  EXPECT_NEAR(leg["arrival_distance_m"].get<double>(), 2.0 - 2.0 * 0.69, 1e-9);
  EXPECT_NEAR(leg["velocity_error_mps"].get<double>(), 0.0, 1e-9);
  EXPECT_EQ(leg["overshoot_m"], 0.0);
  // The last leg (a rest waypoint at (2, 3)) is never reached: null, with the reason.
  const json& last = m["legs"][2];
  EXPECT_TRUE(last["time_of_arrival_s"].is_null());
  EXPECT_TRUE(last["overshoot_m"].is_null());
  EXPECT_TRUE(last["velocity_error_mps"].is_null());
  EXPECT_NE(last["no_arrival"].get<std::string>().find("not reached"), std::string::npos) << last["no_arrival"];
  EXPECT_NE(format_summary(m).find("arrival - (not reached"), std::string::npos) << format_summary(m);
}

TEST(Arrival, RestWaypointGuidanceCountedReachedShortOfTolerance) {
  // Settles 0.1 m short of x = 2 (outside 0.05 m, never past the plane); guidance, with a
  // 0.15 m radius, declares the plan done at t = 1.5 s: arrival then, overshoot 0.
  Trajectory tr;
  tr.waypoints = {waypoint(0, 0, 0.15), waypoint(2, 0, 0.15)};
  tr.p_W = [](double t) { return Eigen::Vector3d(t < 0.5 ? 0.0 : 1.9 - 1.9 * std::exp(-4.0 * (t - 0.5)), 0, -1); };
  tr.v_W = [](double t) { return Eigen::Vector3d(t < 0.5 ? 0.0 : 7.6 * std::exp(-4.0 * (t - 0.5)), 0, 0); };
  tr.waypoint = [](double t) { return t < 0.5 ? 0 : t < 1.5 ? 1 : -1; };
  const json leg = compute_metrics(run_of(tr))["legs"][1];
  EXPECT_EQ(leg["arrival_by"], "guidance");
  EXPECT_NEAR(leg["time_of_arrival_s"].get<double>(), 1.0, 1e-9);
  EXPECT_EQ(leg["overshoot_m"], 0.0);
  EXPECT_NEAR(leg["velocity_error_mps"].get<double>(), 7.6 * std::exp(-4.0), 1e-9);
}

TEST(Arrival, MissingTopicsGiveAReason) {
  RunData empty;
  json m = compute_metrics(empty);
  EXPECT_TRUE(m["legs"].empty());
  EXPECT_EQ(m["no_legs"], "no flightplan in the recording");
  EXPECT_NE(format_summary(m).find("no legs: no flightplan"), std::string::npos);
  Trajectory tr;
  tr.waypoints = {waypoint(0, 0, 0.15)};
  tr.p_W = [](double) { return Eigen::Vector3d(0, 0, -1); };
  tr.v_W = [](double) { return Eigen::Vector3d::Zero(); };
  tr.waypoint = [](double) { return 0; };
  RunData no_status = run_of(tr);
  no_status.status.clear();
  m = compute_metrics(no_status);
  EXPECT_EQ(m["no_legs"], "no guidance/status in the recording");
  RunData no_truth = run_of(tr);
  no_truth.truth.clear();
  EXPECT_EQ(compute_metrics(no_truth)["no_legs"], "no ground truth (sim/truth) in the recording");
}

TEST(Summary, RoundedWithUnitsAndRelativePaths) {
  const std::string dir = test::fresh_dir("metrics_summary");
  test::write_forward(dir + "/recording.sqlite");
  const std::string text = format_summary(metrics_of(dir + "/recording.sqlite"));
  EXPECT_NE(text.find("completed, sim 4.00 s in 1.50 s wall\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  leg 0 -> 1: arrival 0.99 s (within tolerance), overshoot 0.50 m, velocity error 3.96 m/s, "
                      "closest 0.00 m\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("null"), std::string::npos) << text;
  EXPECT_EQ(format_value(1.3222634420000001, 2, "s"), "1.32 s");
  EXPECT_EQ(format_value(json(), 2, "s"), "-");
  EXPECT_EQ(display_path("deploy/../runs/x"), "runs/x");
  EXPECT_EQ(display_path(std::filesystem::current_path().string() + "/a/../b"), "b");
  EXPECT_EQ(display_path("/nowhere/deploy/../runs"), "/nowhere/runs");
}

TEST(Summary, CircuitShowsLapTableAndTheLastLap) {
  const std::string dir = test::fresh_dir("metrics_summary_circuit");
  test::write_circuit(dir + "/recording.sqlite");
  const std::string text = format_summary(metrics_of(dir + "/recording.sqlite"));
  EXPECT_NE(text.find("  leg start -> 0: "), std::string::npos) << text;
  EXPECT_NE(text.find("  lap  time     closest approach per waypoint\n  0    2.50 s   3.00 4.00 m\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("  last lap (1):\n  leg 2 -> 1 (lap 1): "), std::string::npos) << text;
  EXPECT_NE(text.find("  2 legs of earlier laps in metrics.json"), std::string::npos) << text;
  EXPECT_EQ(text.find("leg 0 -> 1:"), std::string::npos) << text;  // lap 0's legs are not listed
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

TEST(Summary, LegsAndLapsShowTheirTimeOptimalReferences) {
  json m;
  m["outcome"] = "completed";
  m["legs"] = json::array({{{"from", 0}, {"to", 1}, {"lap", 0}, {"time_of_arrival_s", 1.27}, {"arrival_by", "tolerance"},
                            {"overshoot_m", 0.4}, {"velocity_error_mps", 2.6}, {"min_distance_m", 0.0},
                            {"optimal", {{"kind", "rest-to-rest"},
                                         {"point-mass", {{"time_s", 1.408}, {"ratio", 0.902}, {"status", "optimal"}}},
                                         {"rigid-body", {{"time_s", nullptr}, {"ratio", nullptr}, {"status", "infeasible"}}}}}}});
  const std::string text = format_summary(m);
  EXPECT_NE(text.find(", optimum a 1.41 s (x0.90), b - (infeasible)"), std::string::npos) << text;
}

}  // namespace
}  // namespace swiftlet::report

namespace swiftlet::report {
namespace {

TEST(Summary, OptimumSummaryGivesBothLevelsAndTheirRatios) {
  const nlohmann::json lap = nlohmann::json::parse(R"({"lap": 0, "lap_time_s": 4.9, "optimal": {
      "point-mass": {"ratio": 1.5009, "status": "optimal", "time_s": 3.2660},
      "rigid-body": {"ratio": null, "status": "infeasible", "time_s": null}}})");
  EXPECT_EQ(optimum_summary(lap), "a 3.27 s (x1.50), b - (infeasible)");
  EXPECT_EQ(optimum_summary(nlohmann::json::parse(R"({"lap": 0})")), "");
}

}  // namespace
}  // namespace swiftlet::report
