// The gap in metrics.json (docs/optimal.md, The gap in every report) and its cache.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "tools/optimal/flightplan_problems.hpp"
#include "tools/optimal/gap.hpp"

namespace swiftlet::optimal {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("swiftlet-optimal-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d.string();
}

guidance::Flightplan forward_plan() {
  guidance::Flightplan plan;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(2.5, 0, -1)}) {
    guidance::Waypoint w;
    w.p_W = p;
    w.speed_mps = 0.0;
    w.acceptance_radius_m = 0.15;
    w.heading_rad = 0.0;
    plan.waypoints.push_back(w);
  }
  return plan;
}

TEST(OptimalGap, ARestLegGainsBothOptimaAndTheFlownRatio) {
  GapInputs in;
  in.plan = forward_plan();
  in.max_tilt_deg = 30.0;
  in.cache_dir = fresh_dir("gap");
  json metrics = {{"legs", json::array({{{"from", "start"}, {"to", 0}, {"time_of_arrival_s", 1.0}},
                                        {{"from", 0}, {"to", 1}, {"lap", 0}, {"time_of_arrival_s", 1.5}}})}};
  add_gap(metrics, in);
  EXPECT_FALSE(metrics["legs"][0].contains("optimal"));
  const json& o = metrics["legs"][1]["optimal"];
  EXPECT_EQ(o["kind"], "rest-to-rest");
  Problem p = rest_leg_problem(in.plan, 0, ModelLevel::PointMass);
  p.max_tilt_deg = 30.0;
  const Solution direct = solve(p, in.vehicle, in.params);
  ASSERT_EQ(o["point-mass"]["status"], "optimal");
  EXPECT_DOUBLE_EQ(o["point-mass"]["time_s"].get<double>(), direct.time_s);
  EXPECT_DOUBLE_EQ(o["point-mass"]["ratio"].get<double>(), 1.5 / direct.time_s);
  ASSERT_EQ(o["rigid-body"]["status"], "optimal");
  EXPECT_GT(o["rigid-body"]["time_s"].get<double>(), direct.time_s);
  EXPECT_EQ(metrics["optimal"]["max_tilt_deg"], 30.0);
  fs::remove_all(in.cache_dir);
}

TEST(OptimalGap, TheCacheAnswersWhatItSolvedAndSurvivesADamagedEntry) {
  const vehicle::VehicleParams v;
  const std::string dir = fresh_dir("cache");
  Problem p = rest_leg_problem(forward_plan(), 0, ModelLevel::PointMass);
  const CachedOptimum first = cached_solve(p, v, {}, dir);
  ASSERT_EQ(first.status, Status::Optimal) << first.message;
  ASSERT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
  const fs::path entry = fs::directory_iterator(dir)->path();
  // A hit is the stored optimum, to the last bit.
  EXPECT_EQ(cached_solve(p, v, {}, dir).time_s, first.time_s);
  // A different vehicle is another entry (less drag per kg: another optimum).
  vehicle::VehicleParams heavier = v;
  heavier.mass_kg *= 1.2;
  EXPECT_NE(cached_solve(p, heavier, {}, dir).time_s, first.time_s);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 2);
  // A damaged entry is solved again and rewritten.
  std::ofstream(entry) << "{not json";
  EXPECT_NEAR(cached_solve(p, v, {}, dir).time_s, first.time_s, 1e-9);
  std::ifstream in(entry);
  json rewritten;
  EXPECT_NO_THROW(rewritten = json::parse(in));
  EXPECT_EQ(rewritten["status"], "optimal");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swiftlet::optimal
