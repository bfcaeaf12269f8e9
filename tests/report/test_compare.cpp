// swiftlet compare: Table III cells and --expect parsing and evaluation.
#include "synthetic.hpp"
#include "tools/report/compare.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace swiftlet::report {
namespace {

using nlohmann::json;

RunMetrics run(const std::string& controller, const std::string& scenario, double toa, double overshoot, double verr,
               std::vector<double> laps = {}) {
  json m;
  m["controller"] = controller;
  m["scenario"] = scenario;
  // A take-off leg first: compare must use the last leg.
  m["legs"] = json::array({json{{"time_of_arrival_s", 99.0}, {"overshoot_m", 99.0}, {"velocity_error_mps", 99.0}},
                           json{{"time_of_arrival_s", toa}, {"overshoot_m", overshoot}, {"velocity_error_mps", verr}}});
  m["laps"] = json::array();
  for (double l : laps) m["laps"].push_back(json{{"lap_time_s", l}});
  return {controller + "-" + scenario, m};
}

std::vector<RunMetrics> runs() {
  return {run("pid", "forward", 2.0, 0.05, 0.1),           run("bangbang", "forward", 1.2, 0.4, 1.0),
          run("bangbang", "forward", 1.4, 0.6, 2.0),       run("bangbang-comp", "forward", 1.3, 0.1, 0.5),
          run("bangbang", "sideways", 1.5, 0.3, 1.0),      run("pid", "sideways", 2.5, 0.02, 0.1),
          run("bangbang", "rectangle", 0.9, 0.1, 0.2, {6.0, 6.4}), run("pid", "rectangle", 1.0, 0.1, 0.2, {8.0})};
}

TEST(Compare, CellsAreMeansOfTheLastLeg) {
  const auto t = compare_runs(runs());
  EXPECT_EQ(t.controllers, (std::vector<std::string>{"bangbang", "bangbang-comp", "pid"}));
  EXPECT_EQ(t.manoeuvres, (std::vector<std::string>{"forward", "sideways", "rectangle"}));
  const auto c = t.cell("time_of_arrival_s", "bangbang", "forward");
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->mean, 1.3, 1e-12);
  EXPECT_EQ(c->n, 2u);
  EXPECT_NEAR(t.cell("overshoot_m", "bangbang", "forward")->mean, 0.5, 1e-12);
  EXPECT_NEAR(t.cell("velocity_error_mps", "bangbang", "forward")->mean, 1.5, 1e-12);
  EXPECT_FALSE(t.cell("time_of_arrival_s", "bangbang-comp", "sideways"));
  EXPECT_TRUE(t.has_laps);
  EXPECT_NEAR(t.cell("lap_time_s", "bangbang", "rectangle")->mean, 6.2, 1e-12);
  EXPECT_EQ(t.cell("lap_time_s", "bangbang", "rectangle")->n, 2u);

  const std::string md = compare_markdown(t);
  EXPECT_NE(md.find("| | forward | sideways | rectangle |\n|---|---|---|---|\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| **Mean Time of Arrival [s]** |"), std::string::npos) << md;
  EXPECT_NE(md.find("| bangbang | 1.30 (n=2) | 1.50 (n=1) | 0.90 (n=1) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| bangbang-comp | 1.30 (n=1) |  |  |"), std::string::npos) << md;
  EXPECT_NE(md.find("| **Mean Lap Time [s]** |"), std::string::npos) << md;
  EXPECT_NE(md.find("| bangbang |  |  | 6.20 (n=2) |"), std::string::npos) << md;
  // Groups in Table III order.
  EXPECT_LT(md.find("Time of Arrival"), md.find("Overshoot"));
  EXPECT_LT(md.find("Overshoot"), md.find("Velocity Error"));
  EXPECT_LT(md.find("Velocity Error"), md.find("Lap Time"));

  const std::string html = compare_html(t, {}, {"a", "b"});
  EXPECT_NE(html.find("<td>1.30 (n=2)</td>"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);
}

TEST(Compare, NoLapGroupWithoutLaps) {
  const auto t = compare_runs({run("pid", "forward", 2.0, 0.05, 0.1), run("bangbang", "forward", 1.2, 0.4, 1.0)});
  EXPECT_FALSE(t.has_laps);
  EXPECT_EQ(compare_markdown(t).find("Lap Time"), std::string::npos);
}

TEST(Compare, RunWithoutArrivalCountsAsMissing) {
  auto r = run("pid", "forward", 2.0, 0.05, 0.1);
  r.metrics["legs"][1]["time_of_arrival_s"] = nullptr;
  const auto t = compare_runs({r, run("pid", "forward", 1.0, 0.05, 0.1)});
  const auto c = t.cell("time_of_arrival_s", "pid", "forward");
  EXPECT_EQ(c->n, 1u);
  EXPECT_EQ(c->missing, 1u);
  EXPECT_NE(compare_markdown(t).find("1.00 (n=1, 1 without)"), std::string::npos);
}

TEST(Compare, ParseExpectation) {
  const auto e = parse_order_expectation("bangbang.time_of_arrival_s < pid.time_of_arrival_s");
  EXPECT_EQ(e.lhs_controller, "bangbang");
  EXPECT_EQ(e.lhs_metric, "time_of_arrival_s");
  EXPECT_EQ(e.op, "<");
  EXPECT_EQ(e.rhs_controller, "pid");
  EXPECT_EQ(parse_order_expectation("  bangbang-comp.overshoot_m<=bangbang.overshoot_m ").op, "<=");
  EXPECT_EQ(parse_order_expectation("pid.lap_time_s >= bangbang.lap_time_s").op, ">=");
  for (const char* bad : {"", "bangbang < pid", "bangbang.time_of_arrival_s", "bangbang.time_of_arrival_s = pid.time_of_arrival_s",
                          "bangbang.time_of_arrival_s << pid.time_of_arrival_s", "bangbang.speed < pid.speed",
                          "bangbang.time_of_arrival_s < pid.time_of_arrival_s extra"}) {
    try {
      parse_order_expectation(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& ex) {
      EXPECT_NE(std::string(ex.what()).find("CONTROLLER.METRIC OP CONTROLLER.METRIC"), std::string::npos) << ex.what();
      EXPECT_NE(std::string(ex.what()).find("time_of_arrival_s, overshoot_m, velocity_error_mps, lap_time_s"),
                std::string::npos);
    }
  }
}

TEST(Compare, EvaluateOnEveryManoeuvreWithBoth) {
  const auto t = compare_runs(runs());
  auto r = evaluate(parse_order_expectation("bangbang.time_of_arrival_s < pid.time_of_arrival_s"), t);
  ASSERT_EQ(r.checks.size(), 3u);  // forward, sideways, rectangle
  EXPECT_TRUE(r.held);
  EXPECT_EQ(r.checks[0].manoeuvre, "forward");
  EXPECT_NEAR(r.checks[0].lhs, 1.3, 1e-12);
  EXPECT_NEAR(r.checks[0].rhs, 2.0, 1e-12);
  EXPECT_NE(describe(r).find("bangbang.time_of_arrival_s < pid.time_of_arrival_s on forward: 1.300 < 2.000  ok"),
            std::string::npos)
      << describe(r);

  r = evaluate(parse_order_expectation("bangbang-comp.overshoot_m < bangbang.overshoot_m"), t);
  ASSERT_EQ(r.checks.size(), 1u);  // only forward has both
  EXPECT_TRUE(r.held);

  r = evaluate(parse_order_expectation("pid.overshoot_m < bangbang-comp.overshoot_m"), t);
  EXPECT_TRUE(r.held);  // 0.05 < 0.1

  r = evaluate(parse_order_expectation("bangbang.lap_time_s < pid.lap_time_s"), t);
  ASSERT_EQ(r.checks.size(), 1u);  // only the rectangle has laps
  EXPECT_TRUE(r.held);

  r = evaluate(parse_order_expectation("pid.time_of_arrival_s < bangbang.time_of_arrival_s"), t);
  EXPECT_FALSE(r.held);
  EXPECT_NE(describe(r).find("FAILED"), std::string::npos);

  // Nothing to compare is a failure, not a silent pass (a misspelt controller).
  r = evaluate(parse_order_expectation("bangbng.time_of_arrival_s < pid.time_of_arrival_s"), t);
  EXPECT_TRUE(r.checks.empty());
  EXPECT_FALSE(r.held);
  EXPECT_NE(describe(r).find("no manoeuvre has values for both"), std::string::npos);
}

TEST(Compare, ReadRunMetricsErrorsNameTheFile) {
  const std::string dir = test::fresh_dir("compare_bad");
  EXPECT_THROW(read_run_metrics(dir), std::runtime_error);
  std::ofstream(dir + "/metrics.json") << "{not json";
  try {
    read_run_metrics(dir);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/metrics.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace swiftlet::report
