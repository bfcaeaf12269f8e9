// Issue 14's acceptance check on real flights: the thesis's six Table III primitives, flown in
// lockstep with every controller and seeds 1 to 10, each have a time of arrival, overshoot and
// velocity error on their last leg; every reached waypoint of the rectangle has a time of
// arrival. The flights run composed (one process, --compose) and without plots (--no-report),
// one after another: composed lockstep flies what the processes fly
// (scenario.compose.matches_processes), about twice as fast. One test per controller (domains
// 77-79) and one for the rectangle (20), so that ctest -j spreads them.
#include "common/process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

namespace {

using namespace swiftlet;
namespace fs = std::filesystem;

// Flies one lockstep launch, composed; returns its metrics.json (null when there is none).
nlohmann::json fly(const std::string& scenario, const std::string& controller, int seed, const char* domain,
                   const fs::path& out, std::string* log_text) {
  fs::remove_all(out);
  fs::create_directories(out);
  const fs::path log = out.string() + ".log";
  fs::remove(log);
  ChildProcess p({std::string(SWIFTLET_BIN_DIR) + "/swiftlet", "launch",
                  std::string(SWIFTLET_SOURCE_DIR) + "/deploy/scenarios/" + scenario + ".yaml", "--lockstep", "--compose",
                  "--quiet", "--no-report", "--controller", controller, "--seed", std::to_string(seed), "--domain",
                  domain, "--out", out.string()},
                 {}, log.string());
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!p.poll() && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (!p.poll()) p.terminate();
  std::ifstream lf(log);
  *log_text = std::string((std::istreambuf_iterator<char>(lf)), std::istreambuf_iterator<char>());
  std::ifstream f(out / "metrics.json");
  return f ? nlohmann::json::parse(f, nullptr, false) : nlohmann::json();
}

fs::path out_root() { return fs::path(SWIFTLET_TEST_RUNS) / "arrival-coverage"; }

void every_primitive_last_leg(const std::string& controller, const char* domain) {
  const auto t0 = std::chrono::steady_clock::now();
  int flights = 0, retried = 0;
  for (const char* primitive : {"forward", "backward", "sideways", "forward-sideways", "forward-up", "forward-down"}) {
    for (int seed = 1; seed <= 10; ++seed) {
      const std::string name = std::string(primitive) + "-" + controller + "-" + std::to_string(seed);
      std::string log;
      nlohmann::json m = fly(primitive, controller, seed, domain, out_root() / "primitives" / name, &log);
      ++flights;
      // What is checked here is the metric, not the launcher: a composed lockstep flight on a
      // loaded machine has once aborted at take-off with samples lost in delivery ("received
      // 1258 of 2299 samples published before this tick"); such a flight is flown again, once.
      if (m.is_object() && m["outcome"] == "aborted") {
        std::cout << name << " aborted (" << m["outcome_detail"] << "), flying it again\n";
        ++retried;
        m = fly(primitive, controller, seed, domain, out_root() / "primitives" / name, &log);
      }
      ASSERT_TRUE(m.is_object()) << name << ": no metrics.json\n" << log;
      ASSERT_TRUE(m["legs"].is_array() && !m["legs"].empty()) << name << ": no legs, " << m["no_legs"] << "\n" << log;
      const nlohmann::json& last = m["legs"].back();
      for (const char* k : {"time_of_arrival_s", "overshoot_m", "velocity_error_mps"}) {
        EXPECT_TRUE(last[k].is_number()) << name << ": last leg has no " << k << " (" << last["no_arrival"] << ")\n"
                                         << last.dump(2);
      }
    }
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "ArrivalCoverage: " << flights << " " << controller << " flights in " << wall_s << " s, " << retried
            << " flown again after an abort\n";
}

TEST(ArrivalCoverage, PrimitivesBangbang) { every_primitive_last_leg("bangbang", "77"); }
TEST(ArrivalCoverage, PrimitivesBangbangComp) { every_primitive_last_leg("bangbang-comp", "78"); }
TEST(ArrivalCoverage, PrimitivesPid) { every_primitive_last_leg("pid", "79"); }

TEST(ArrivalCoverage, Rectangle) {
  for (const char* controller : {"bangbang", "pid"}) {
    const std::string name = std::string("rectangle-") + controller + "-7";
    std::string log;
    const nlohmann::json m = fly("rectangle", controller, 7, "20", out_root() / name, &log);
    ASSERT_TRUE(m.is_object()) << name << ": no metrics.json\n" << log;
    ASSERT_EQ(m["outcome"], "completed") << name << "\n" << log;
    // Take-off and four corners in each of three laps; the run completed, so every one was reached.
    ASSERT_EQ(m["legs"].size(), 13u) << name;
    for (const auto& leg : m["legs"]) {
      EXPECT_TRUE(leg["time_of_arrival_s"].is_number()) << name << ": " << leg.dump();
      EXPECT_TRUE(leg["velocity_error_mps"].is_number()) << name << ": " << leg.dump();
    }
  }
}

}  // namespace
