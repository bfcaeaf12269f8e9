// `swiftlet plan` through its command line: the JSON it prints (keys, statuses, values against
// answers computed here from the thesis's path model), and exit code 2 with a message naming
// the problem for bad input. No DDS.

#include "common/process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace swiftlet {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using nlohmann::json;

// The thesis's Table I vehicle (deploy/vehicles/bebop.yaml): path model constants.
constexpr double kPi = 3.14159265358979323846;
const double kA = 9.81 * std::tan(70.0 * kPi / 180.0);  // m/s^2, thrust acceleration at 70 deg
const double kK = 0.57 / 0.452;                          // 1/s, Cd / m
const double kV = kA / kK;                               // m/s, terminal speed

struct PlanRun {
  ExitStatus status;
  std::string out;  // stdout and stderr
};

PlanRun plan(std::vector<std::string> args, const std::string& tag) {
  const std::string out = (fs::path(::testing::TempDir()) / ("swiftlet_plan_" + tag + ".out")).string();
  fs::remove(out);
  std::vector<std::string> argv{std::string(SWIFTLET_BIN_DIR) + "/swiftlet", "plan"};
  argv.insert(argv.end(), args.begin(), args.end());
  PlanRun r;
  {
    ChildProcess child(argv, {}, out);
    const auto end = std::chrono::steady_clock::now() + 20s;
    while (!child.poll() && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(10ms);
    r.status = child.poll() ? *child.poll() : child.terminate();
  }
  std::ifstream f(out);
  r.out.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  return r;
}

std::string vehicle() { return std::string(SWIFTLET_SOURCE_DIR) + "/deploy/vehicles/bebop.yaml"; }

json solve(std::vector<std::string> args, const std::string& tag) {
  args.insert(args.begin(), {"--vehicle", vehicle()});
  const PlanRun r = plan(args, tag);
  EXPECT_TRUE(r.status.exited && r.status.code == 0) << r.status.describe() << "\n" << r.out;
  try {
    return json::parse(r.out);
  } catch (const json::exception& e) {
    ADD_FAILURE() << "not one JSON object: " << e.what() << "\n" << r.out;
    return json::object();
  }
}

// Root of f on [lo, hi] (f(lo) < 0 < f(hi)) by bisection.
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Thesis eq. (1a) from x = 0 with speed v0 and thrust acceleration a.
double x_of(double t, double v0, double a) { return (v0 - a / kK) / kK * (1.0 - std::exp(-kK * t)) + a / kK * t; }

TEST(PlanVerb, PrintsOneJsonObjectWithEveryKey) {
  const json j = solve({"--target", "30,0"}, "keys");
  std::set<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.insert(k);
  EXPECT_EQ(keys, (std::set<std::string>{"axis", "switch_time_s", "arrival_time_s", "saturation_angle_rad",
                                         "lateral_angle_rad", "evaluations", "status", "lateral_status",
                                         "desired_speed_mps"}));
  EXPECT_TRUE(j["switch_time_s"].is_number());
  EXPECT_TRUE(j["evaluations"].is_number_integer());
  EXPECT_GT(j["evaluations"].get<int>(), 0);
}

TEST(PlanVerb, RestToRestThirtyMetres) {
  // The thesis's Fig. 2 leg: switching time 1.917138 s (the RK4 oracle of
  // test_switching_oracle.cpp agrees to 1e-7 s), arrival 2.430639 s, full pitch of -70 deg.
  const json j = solve({"--target", "30,0"}, "rest");
  EXPECT_EQ(j["status"], "solved");
  EXPECT_EQ(j["axis"], "x");
  EXPECT_NEAR(j["switch_time_s"].get<double>(), 1.9171377, 2e-6);
  EXPECT_NEAR(j["arrival_time_s"].get<double>(), 2.4306392, 2e-6);
  EXPECT_NEAR(j["saturation_angle_rad"].get<double>(), -70.0 * kPi / 180.0, 1e-8);
  EXPECT_NEAR(j["lateral_angle_rad"].get<double>(), 0.0, 1e-12);
  EXPECT_EQ(j["desired_speed_mps"].get<double>(), 0.0);
  // The same leg to the north-east, and along y with a fixed heading: the same times.
  const json ne = solve({"--pos", "1,2", "--target", std::to_string(1 + 30 / std::sqrt(2.0)) + "," +
                                                         std::to_string(2 + 30 / std::sqrt(2.0))},
                        "ne");
  EXPECT_NEAR(ne["switch_time_s"].get<double>(), 1.9171377, 2e-5);
  const json y = solve({"--target", "0,30", "--heading-deg", "0"}, "y");
  EXPECT_EQ(y["axis"], "y");
  EXPECT_NEAR(y["switch_time_s"].get<double>(), 1.9171377, 2e-6);
  // The thesis's bisection: the same switch to its 0.01 s precision.
  const json b = solve({"--target", "30,0", "--solver", "bisection"}, "bisection");
  EXPECT_EQ(b["status"], "solved");
  EXPECT_NEAR(b["switch_time_s"].get<double>(), 1.9171377, 0.01);
  EXPECT_GT(b["evaluations"].get<int>(), j["evaluations"].get<int>());
}

TEST(PlanVerb, EveryStatusWithItsArrival) {
  // Too fast to stop: 15 m/s, 2.5 m to go; a full brake reaches 2.5 m at the root of eq. (1a).
  const json fast = solve({"--vel", "15,0", "--target", "2.5,0"}, "fast");
  EXPECT_EQ(fast["status"], "too_fast_to_stop");
  EXPECT_EQ(fast["switch_time_s"].get<double>(), 0.0);
  const double t_brake = bisect([](double t) { return x_of(t, 15.0, -kA) - 2.5; }, 0.0, 0.5);
  EXPECT_NEAR(fast["arrival_time_s"].get<double>(), t_brake, 2e-6);

  // Unreachable: 15 m/s wanted 2 m from rest; accelerating all the way reaches 2 m at t.
  const json slow = solve({"--target", "2,0", "--target-speed", "15"}, "unreachable");
  EXPECT_EQ(slow["status"], "desired_speed_unreachable");
  const double t_through = bisect([](double t) { return x_of(t, 0.0, kA) - 2.0; }, 0.0, 2.0);
  EXPECT_NEAR(slow["arrival_time_s"].get<double>(), t_through, 2e-6);
  EXPECT_EQ(slow["switch_time_s"].get<double>(), slow["arrival_time_s"].get<double>());
  EXPECT_EQ(slow["desired_speed_mps"].get<double>(), 15.0);

  // A desired speed above 0.95 of the terminal speed is clamped to it.
  const json clamped = solve({"--target", "100,0", "--target-speed", "50"}, "clamped");
  EXPECT_EQ(clamped["status"], "desired_speed_clamped");
  EXPECT_NEAR(clamped["desired_speed_mps"].get<double>(), 0.95 * kV, 1e-6);

  // Behind: moving away at 8 m/s from a target 10 m ahead; accelerate back, then brake. The
  // arrival replays to the target at rest (eq. (1a) and (1b) with the printed switch).
  const json away = solve({"--vel", "-8,0", "--target", "10,0"}, "behind");
  EXPECT_EQ(away["status"], "solved");
  const double ts = away["switch_time_s"].get<double>(), T = away["arrival_time_s"].get<double>();
  const double x1 = x_of(ts, -8.0, kA);
  const double v1 = kV + (-8.0 - kV) * std::exp(-kK * ts);
  EXPECT_NEAR(x1 + x_of(T - ts, v1, -kA), 10.0, 1e-5);
  EXPECT_NEAR(-kV + (v1 + kV) * std::exp(-kK * (T - ts)), 0.0, 1e-5);
}

TEST(PlanVerb, BadInputIsExitCode2AndSaysWhy) {
  struct Bad {
    std::vector<std::string> args;
    std::string says;
  };
  const std::string dir = (fs::path(::testing::TempDir()) / "swiftlet_plan_bad").string();
  fs::create_directories(dir);
  const std::string no_mass = dir + "/no_mass.yaml";
  std::ofstream(no_mass) << "drag_coefficient_kgps: 0.57\nmax_tilt_deg: 70\ngravity_mps2: 9.81\n";
  const std::string not_map = dir + "/list.yaml";
  std::ofstream(not_map) << "- 1\n- 2\n";
  const std::vector<Bad> cases = {
      {{"--vehicle", vehicle(), "--target", "1,x"}, "--target: '1,x' is not X,Y"},
      {{"--vehicle", vehicle(), "--target", "1,2,3"}, "--target: '1,2,3' is not X,Y"},
      {{"--vehicle", vehicle(), "--target", "1,2", "--vel", "nan,0"}, "--vel"},
      {{"--vehicle", vehicle(), "--target", "1,2", "--target-speed", "-1"}, "--target-speed"},
      {{"--vehicle", vehicle(), "--target", "1,2", "--solver", "newton"}, "--solver"},
      {{"--vehicle", vehicle(), "--target", "1,2", "--max-tilt-deg", "89"}, "--max-tilt-deg in (0, 89)"},
      {{"--vehicle", vehicle()}, "--target"},
      {{"--vehicle", dir + "/missing.yaml", "--target", "1,2"}, "cannot open the vehicle file"},
      {{"--vehicle", no_mass, "--target", "1,2"}, "key 'mass_kg' is missing"},
      {{"--vehicle", not_map, "--target", "1,2"}, "must be a map"},
  };
  int i = 0;
  for (const Bad& b : cases) {
    const PlanRun r = plan(b.args, "bad" + std::to_string(i++));
    EXPECT_TRUE(r.status.exited && r.status.code == 2) << b.says << ": " << r.status.describe() << "\n" << r.out;
    EXPECT_NE(r.out.find(b.says), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("\"status\""), std::string::npos) << "no JSON on bad input: " << r.out;
  }
}

}  // namespace
}  // namespace swiftlet
