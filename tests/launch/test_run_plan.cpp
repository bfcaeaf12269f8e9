// The launcher's run plan (tools/launch/run_plan.hpp) without starting anything: each
// component's command line, environment and start order from a shipped scenario and the launch
// options, the refusals before a run, and model.yaml from the run directory writer.

#include "tools/launch/run_plan.hpp"

#include "common/params.hpp"
#include "common/paths.hpp"
#include "tools/launch/run_directory.hpp"
#include "tools/self_path.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace swiftlet::launch {
namespace {

using Args = std::vector<std::string>;

RunPlan plan_of(const std::string& scenario, LaunchOptions o = {}) {
  return make_run_plan(load_scenario(resolve_deploy_path("scenarios/" + scenario + ".yaml")), o, 131, "/tmp/rooms-plan");
}

std::vector<std::string> names(const RunPlan& p) {
  std::vector<std::string> n;
  for (const auto& c : p.components) n.push_back(c.spec.name);
  return n;
}

// The options after the executable's path and the common ones (--name, --domain, --log-dir).
Args options_of(const PlannedComponent& c) { return Args(c.argv.begin() + 7, c.argv.end()); }

std::string deploy(const std::string& path) { return resolve_deploy_path(path); }

TEST(RunPlan, LockstepCommandLines) {
  const RunPlan p = plan_of("forward-sideways");
  EXPECT_TRUE(p.lockstep);
  EXPECT_EQ(names(p), (Args{"plant", "mocap", "estimator", "guidance", "attitude", "recorder"}));
  const PlannedComponent& plant = *p.find("plant");
  EXPECT_EQ(Args(plant.argv.begin(), plant.argv.begin() + 7),
            (Args{tools::sibling_executable("swiftlet_plant"), "--name", "plant", "--domain", "131", "--log-dir",
                  "/tmp/rooms-plan/logs"}));
  const std::string vehicle = "vehicle_file=" + deploy("vehicles/bebop.yaml");
  // The launcher's tick board: its name has the domain and the launcher's pid (this test's).
  const std::string board = "swiftlet_lockstep_d131_p" + std::to_string(getpid());
  EXPECT_EQ(p.lockstep_board, board);
  // The plant is the clock master of six followers: the other five components and the launcher.
  EXPECT_EQ(options_of(plant), (Args{"--set", vehicle, "--set", "imu.seed=1", "--lockstep-master", "6",
                                     "--lockstep-timeout", "10.000000", "--lockstep-board", board}));
  EXPECT_EQ(options_of(*p.find("mocap")), (Args{"--params", deploy("params/mocap.yaml"), "--set", "mocap.seed=1",
                                                "--lockstep", "--lockstep-timeout", "10.000000", "--lockstep-board",
                                                board}));
  // The scenario's arena is guidance's geofence.
  EXPECT_EQ(options_of(*p.find("guidance")),
            (Args{"--params", deploy("params/guidance_indoor.yaml"), "--set", "geofence.min_m=[-6, -6, -4]", "--set",
                  "geofence.max_m=[6, 6, 0.5]", "--set", vehicle, "--set", "guidance.controller=bangbang",
                  "--lockstep", "--lockstep-timeout", "10.000000", "--lockstep-board", board}));
  EXPECT_EQ(options_of(*p.find("recorder")),
            (Args{"--set", "file=/tmp/rooms-plan/recording.sqlite", "--set",
                  "health_of=launcher,plant,mocap,estimator,guidance,attitude,recorder", "--lockstep",
                  "--lockstep-timeout", "10.000000", "--lockstep-board", board}));
  for (const auto& c : p.components) {
    EXPECT_EQ(c.env, (std::map<std::string, std::string>{{"SWIFTLET_TRANSPORT", "shm"}})) << c.spec.name;
  }
  EXPECT_FALSE(p.observe_acks);
}

TEST(RunPlan, OptionsOverrideTheScenario) {
  LaunchOptions o;
  o.mode = "realtime";
  o.seed = 42;
  o.controller = "pid";
  o.set = {"guidance.rate_hz=256", "mocap.mocap.rate_hz=60"};
  const RunPlan p = plan_of("forward-sideways", o);
  EXPECT_FALSE(p.lockstep);
  EXPECT_EQ(p.scenario.controller, "pid");
  EXPECT_EQ(options_of(*p.find("mocap")),
            (Args{"--params", deploy("params/mocap.yaml"), "--set", "mocap.seed=42", "--set", "mocap.rate_hz=60"}));
  // --set comes after what the launcher sets, so it wins.
  const Args g = options_of(*p.find("guidance"));
  EXPECT_EQ(Args(g.end() - 4, g.end()), (Args{"--set", "guidance.controller=pid", "--set", "rate_hz=256"}));
  EXPECT_EQ(p.configured(p.find("guidance")->spec, "rate_hz"), "256");
}

TEST(RunPlan, AStandbyKeepsItsOwnControllerUnlessTheOptionsSayOtherwise) {
  const RunPlan p = plan_of("hot-standby");
  EXPECT_EQ(names(p), (Args{"plant", "mocap", "estimator", "guidance", "pid", "attitude", "recorder"}));
  EXPECT_FALSE(p.find("pid")->spec.start);  // started by a fault or `swiftlet ctl` only
  const Args standby = options_of(*p.find("pid"));
  EXPECT_EQ(std::count(standby.begin(), standby.end(), "guidance.controller=pid"), 1);
  EXPECT_EQ(std::count(standby.begin(), standby.end(), "guidance.controller=bangbang"), 0);
  LaunchOptions o;
  o.controller = "bangbang";
  const Args forced = options_of(*plan_of("hot-standby", o).find("pid"));
  EXPECT_EQ(std::count(forced.begin(), forced.end(), "guidance.controller=bangbang"), 1);
}

TEST(RunPlan, RealTimeChainPrioritiesAndCpus) {
  LaunchOptions o;
  o.mode = "realtime";
  o.rt_priority = 10;
  o.rt_chain = true;
  o.cpus = "1";
  const RunPlan p = plan_of("forward-sideways", o);
  const std::pair<const char*, const char*> expected[] = {
      {"plant", "10"}, {"mocap", "10"}, {"estimator", "11"}, {"guidance", "12"}, {"attitude", "13"}};
  for (const auto& [name, priority] : expected) {
    const Args a = options_of(*p.find(name));
    EXPECT_EQ(Args(a.end() - 4, a.end()), (Args{"--rt-priority", priority, "--cpus", "1"})) << name;
  }
  const Args rec = options_of(*p.find("recorder"));  // default scheduler, any CPU
  EXPECT_EQ(std::find(rec.begin(), rec.end(), "--rt-priority"), rec.end());
  EXPECT_EQ(std::find(rec.begin(), rec.end(), "--cpus"), rec.end());
}

TEST(RunPlan, KillFaultsWatchAcksAndRunOnUdp) {
  const RunPlan p = plan_of("failover");
  EXPECT_TRUE(p.observe_acks);
  for (const auto& c : p.components) EXPECT_EQ(c.env.at("SWIFTLET_TRANSPORT"), "udp") << c.spec.name;
}

// The tick board is the default as processes; composed, or asked for, the clock goes by DDS.
TEST(RunPlan, TheLockstepClockGoesByTheBoardOrByDds) {
  const auto has_board_option = [](const RunPlan& p) {
    return std::any_of(p.components.begin(), p.components.end(), [](const PlannedComponent& c) {
      return std::find(c.argv.begin(), c.argv.end(), "--lockstep-board") != c.argv.end();
    });
  };
  LaunchOptions o;
  o.lockstep_sync = "dds";
  EXPECT_TRUE(plan_of("forward-sideways", o).lockstep_board.empty());
  EXPECT_FALSE(has_board_option(plan_of("forward-sideways", o)));
  o = {};
  o.compose = true;
  EXPECT_TRUE(plan_of("forward-sideways", o).lockstep_board.empty());
  o.lockstep_sync = "board";
  EXPECT_TRUE(has_board_option(plan_of("forward-sideways", o)));
  o = {};
  o.mode = "realtime";
  EXPECT_TRUE(plan_of("forward-sideways", o).lockstep_board.empty());
  EXPECT_FALSE(has_board_option(plan_of("forward-sideways", o)));
}

TEST(RunPlan, ComposedComponentsHaveNoEnvironment) {
  LaunchOptions o;
  o.compose = true;
  for (const auto& c : plan_of("forward-sideways", o).components) EXPECT_TRUE(c.env.empty()) << c.spec.name;
}

std::string refusal(const std::string& scenario, const LaunchOptions& o) {
  try {
    plan_of(scenario, o);
  } catch (const params::ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(RunPlan, RefusesRunsThatMustNotStart) {
  LaunchOptions o;
  o.set = {"guidance"};
  EXPECT_EQ(refusal("forward-sideways", o), "--set 'guidance' is not of the form component.key=value");
  o.set = {"autopilot.rate_hz=5"};
  EXPECT_EQ(refusal("forward-sideways", o), "--set 'autopilot.rate_hz=5': the scenario has no component 'autopilot'");
  o = {};
  o.set = {"guidance.vehicle_file=vehicles/crazyflie.yaml"};
  EXPECT_NE(refusal("forward-sideways", o).find("component 'guidance' is given vehicle_file vehicles/crazyflie.yaml (in --set)"),
            std::string::npos);
  o = {};
  o.rt_chain = true;
  o.rt_priority = 97;
  EXPECT_EQ(refusal("forward-sideways", o),
            "--rt-chain needs --rt-priority N with N in [1, 96] (attitude runs at N+3); got 97");
  o = {};
  o.compose = true;
  o.mode = "realtime";
  EXPECT_EQ(refusal("forward-sideways", o), "--compose runs lockstep only; a real-time run needs processes (drop --compose)");
  o.mode = "";
  EXPECT_NE(refusal("failover", o).find("a kill fault on 'guidance' needs a process to kill"), std::string::npos);
  o = {};
  o.mode = "lockstep";
  o.secure = std::filesystem::temp_directory_path().string();  // a directory: the mode is refused first
  EXPECT_EQ(refusal("forward-sideways", o), "--secure: a secured run is a real-time one; run it with --realtime, or drop the keystore");
  o = {};
  o.mode = "lockstep";
  EXPECT_NE(refusal("forward-natnet", o).find("components.mocap: the NatNet path runs in real time only"),
            std::string::npos)
      << refusal("forward-natnet", o);
  o.set = {"mocap.output=dds"};
  EXPECT_NE(refusal("forward-natnet", o).find("components.natnet: the NatNet path runs in real time only"),
            std::string::npos);
  o = {};
  EXPECT_EQ(refusal("forward-natnet", o), "");  // its own mode: realtime
}

TEST(RunPlan, ExecutableRolesAreTheOnlyList) {
  for (const char* e : {"plant", "mocap", "natnet", "estimator", "guidance", "attitude", "recorder"}) {
    ASSERT_NE(role_of(e), nullptr) << e;
  }
  EXPECT_EQ(role_of("autopilot"), nullptr);
  EXPECT_TRUE(role_of("plant")->clock_master);
  EXPECT_FALSE(role_of("plant")->by_hand);
  EXPECT_FALSE(role_of("recorder")->by_hand);
  EXPECT_FALSE(role_of("recorder")->real_time_scheduled);
  EXPECT_EQ(role_of("attitude")->pipeline_stage, kLastPipelineStage);
}

TEST(RunDirectory, ModelRecordSaysWhatEachComponentBelieves) {
  LaunchOptions o;
  o.set = {"guidance.guidance.model.mass_scale=1.2", "attitude.indi.max_tilt_deg=25"};
  const std::string m = model_record(plan_of("forward-sideways", o));
  // The estimator's and guidance's parameter files give 1.0 and 30 deg; attitude's scale is given
  // nowhere: 1. The plant is the vehicle itself, and mocap models none of it.
  const std::size_t at = m.find("components:\n");
  ASSERT_NE(at, std::string::npos) << m;
  EXPECT_EQ(m.substr(at),
            "components:\n"
            "  estimator:\n    model.mass_scale: 1.0\n    model.drag_scale: 1.0\n"
            "  guidance:\n    guidance.model.mass_scale: 1.2\n    guidance.model.drag_scale: 1.0\n"
            "    guidance.vehicle.max_tilt_deg: 30\n"
            "  attitude:\n    indi.effectiveness_scale: 1\n    indi.max_tilt_deg: 25\n");
}

// A scenario and its flightplan written to a temporary directory, and what make_run_plan says.
class ScenarioFlightplan : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("swiftlet-fp-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string refusal_of(const std::string& flightplan_yaml, const std::string& scenario_extra = "") {
    std::ofstream(dir_ / "plan.yaml") << flightplan_yaml;
    std::ofstream(dir_ / "scenario.yaml") << "description: test\nflightplan: " << (dir_ / "plan.yaml").string()
                                          << "\narena: {min: [-6, -6, -4], max: [6, 6, 0.5]}\n"
                                          << "components:\n  plant: {}\n  estimator: {}\n  guidance: {params: params/guidance_indoor.yaml"
                                          << scenario_extra << "}\n  attitude: {}\n";
    try {
      make_run_plan(load_scenario((dir_ / "scenario.yaml").string()), {}, 131, "/tmp/rooms-plan");
    } catch (const params::ParamError& e) {
      return e.what();
    }
    return "";
  }
  std::filesystem::path dir_;
};

const char* kTakeOff = "id: 2\nwaypoints:\n  - {p_W: [0, 0, -1]}\n";

TEST_F(ScenarioFlightplan, EachRuleIsRefusedBeforeTheRunNamingTheRuleAndTheWaypoint) {
  EXPECT_EQ(refusal_of(std::string(kTakeOff) + "  - {p_W: [5.9, 0, -1], speed_mps: 2}\n"), "");
  std::string r = refusal_of(std::string(kTakeOff) + "  - {p_W: [6.1, 0, -1]}\n");  // the arena
  EXPECT_NE(r.find("refused for component 'guidance'"), std::string::npos) << r;
  EXPECT_NE(r.find("outside-geofence at waypoint 1: p_W [6.1, 0, -1] is outside the geofence; allowed: from [-6, -6, -4] "
                   "to [6, 6, 0.5] m (NED)"), std::string::npos) << r;
  r = refusal_of(std::string(kTakeOff) + "  - {p_W: [1, 0, 5]}\n");
  EXPECT_NE(r.find("below-ground at waypoint 1"), std::string::npos) << r;
  // 30 deg on the Bebop: 0.95 * 9.81 tan(30 deg) * 0.452 / 0.57 = 4.267 m/s.
  EXPECT_EQ(refusal_of(std::string(kTakeOff) + "  - {p_W: [1, 0, -1], speed_mps: 4.26}\n"), "");
  r = refusal_of(std::string(kTakeOff) + "  - {p_W: [1, 0, -1], speed_mps: 4.27}\n");
  EXPECT_NE(r.find("too-fast at waypoint 1: speed_mps 4.27 is above what the vehicle reaches; allowed: 0 to 4.26"),
            std::string::npos) << r;
  r = refusal_of(std::string(kTakeOff) + "  - {p_W: [.nan, 0, -1]}\n");
  EXPECT_NE(r.find("not-finite at waypoint 1"), std::string::npos) << r;
}

TEST_F(ScenarioFlightplan, AGeofenceOfGuidanceReplacesTheArena) {
  const std::string plan = std::string(kTakeOff) + "  - {p_W: [5.9, 0, -1]}\n";
  const std::string r = refusal_of(plan, ", set: {geofence.max_m: [5, 5, 0.5]}");
  EXPECT_NE(r.find("outside-geofence at waypoint 1: p_W [5.9, 0, -1] is outside the geofence; allowed: from [-6, -6, -4] "
                   "to [5, 5, 0.5] m (NED)"), std::string::npos) << r;
}

// Network namespaces as ip netns keeps them: a file per name in SWIFTLET_NETNS_DIR.
class Hosts : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("swiftlet-netns-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    ::setenv("SWIFTLET_NETNS_DIR", dir_.c_str(), 1);
  }
  void TearDown() override {
    ::unsetenv("SWIFTLET_NETNS_DIR");
    std::filesystem::remove_all(dir_);
  }
  void make_namespaces() {
    for (const char* ns : {"swiftlet-ground", "swiftlet-vehicle"}) std::ofstream(dir_ / ns).put('\n');
  }
  // A scenario file written from `yaml` (its relative paths resolve to deploy/).
  std::string scenario(const std::string& yaml) {
    const std::string path = (dir_ / "scenario.yaml").string();
    std::ofstream(path) << yaml;
    return path;
  }
  std::string refusal_of(const std::string& scenario_path, const LaunchOptions& o = {}) {
    try {
      make_run_plan(load_scenario(scenario_path), o, 131, "/tmp/rooms-plan");
    } catch (const params::ParamError& e) {
      return e.what();
    }
    return "";
  }
  std::filesystem::path dir_;
};

const char* kSplit =
    "description: two hosts\nmode: realtime\nflightplan: flightplans/rectangle-lap.yaml\n"
    "hosts: {ground: swiftlet-ground, vehicle: swiftlet-vehicle, link: swiftlet-g}\n";

TEST_F(Hosts, EachComponentRunsInItsHostsNamespaceOnUdp) {
  make_namespaces();
  const RunPlan p = plan_of("rectangle-hosts");
  ASSERT_TRUE(p.scenario.hosts.split());
  EXPECT_EQ(names(p), (Args{"plant", "mocap", "natnet", "estimator", "guidance", "attitude", "recorder"}));
  const std::string ip = ip_executable();
  ASSERT_FALSE(ip.empty());
  for (const auto& c : p.components) {
    // The mock Motive server and the recorder (the launcher's) on the ground, the rest on board.
    const bool ground = c.spec.name == "mocap" || c.spec.name == "recorder";
    EXPECT_EQ(Args(c.argv.begin(), c.argv.begin() + 6),
              (Args{ip, "netns", "exec", ground ? "swiftlet-ground" : "swiftlet-vehicle",
                    tools::sibling_executable("swiftlet_" + c.spec.executable), "--name"}))
        << c.spec.name;
    // No shared memory across hosts, whatever the component's transport says.
    EXPECT_EQ(c.env, (std::map<std::string, std::string>{{"SWIFTLET_TRANSPORT", "udp"}})) << c.spec.name;
  }
  const RunPlan faulted = plan_of("rectangle-hosts-link-down");
  ASSERT_EQ(faulted.scenario.faults.size(), 1u);
  EXPECT_EQ(faulted.scenario.faults[0].kind, "link_down");
  EXPECT_EQ(faulted.scenario.faults[0].link_down_s, 0.5);
  EXPECT_EQ(faulted.scenario.hosts.link, "swiftlet-g");
}

TEST_F(Hosts, ADiscoveryServerRunsOnTheGroundAndEveryProcessIsItsClient) {
  if (discovery_server_executable().empty()) GTEST_SKIP() << "fastdds-tools is not installed";
  make_namespaces();
  const RunPlan p = plan_of("rectangle-hosts-discovery-server");
  EXPECT_EQ(p.discovery_argv, (Args{ip_executable(), "netns", "exec", "swiftlet-ground", discovery_server_executable(),
                                    "-i", "0", "-l", "10.77.0.1", "-p", "11811"}));
  for (const auto& c : p.components) EXPECT_EQ(c.env.at("ROS_DISCOVERY_SERVER"), "10.77.0.1:11811") << c.spec.name;
  EXPECT_TRUE(plan_of("rectangle-hosts").discovery_argv.empty());
  const std::string bad = scenario("flightplan: flightplans/rectangle-lap.yaml\ndiscovery: server\n"
                                   "discovery_server: 10.77.0.1\ncomponents: {plant: {}}\n");
  EXPECT_EQ(refusal_of(bad), bad + ": key 'discovery_server': value '10.77.0.1' is not allowed; allowed: IPv4:PORT, "
                                   "e.g. 10.77.0.1:11811");
}

TEST_F(Hosts, RefusesRunsThatCannotBeSplit) {
  const std::string shipped = deploy("scenarios/rectangle-hosts.yaml");
  EXPECT_EQ(refusal_of(shipped), shipped + ": hosts.ground: network namespace 'swiftlet-ground' does not exist (no " +
                                     dir_.string() + "/swiftlet-ground); allowed: a namespace of ip netns list, made "
                                     "with ip netns add");
  make_namespaces();
  EXPECT_EQ(refusal_of(shipped), "");
  LaunchOptions o;
  o.compose = true;
  EXPECT_EQ(refusal_of(shipped, o), shipped + ": hosts: a run on two hosts needs processes; drop --compose");
  o = {};
  o.mode = "lockstep";
  EXPECT_NE(refusal_of(shipped, o).find(": hosts: a run on two hosts runs in real time only"), std::string::npos);
  const std::string sky = scenario(std::string(kSplit) + "components: {plant: {host: sky}}\n");
  EXPECT_EQ(refusal_of(sky), sky + ": components.plant: key 'host': value 'sky' is not allowed; allowed: ground, vehicle");
  const std::string no_hosts =
      scenario("flightplan: flightplans/rectangle-lap.yaml\ncomponents: {plant: {host: ground}}\n");
  EXPECT_EQ(refusal_of(no_hosts),
            no_hosts + ": components.plant: key 'host' needs the scenario's hosts: {ground: NETNS, vehicle: NETNS}");
  const std::string half = scenario("flightplan: flightplans/rectangle-lap.yaml\nhosts: {ground: g}\n"
                                    "components: {plant: {}}\n");
  EXPECT_EQ(refusal_of(half), half + ": hosts: ground and vehicle must both name a network namespace (ip netns "
                                     "list); got ''");
  const std::string no_link =
      scenario("flightplan: flightplans/rectangle-lap.yaml\nhosts: {ground: a, vehicle: b}\n"
               "components: {plant: {}}\nfaults: [{at_s: 1, link_down: 0.5}]\n");
  EXPECT_EQ(refusal_of(no_link),
            no_link + ": faults[0]: link_down needs the scenario's hosts: {ground, vehicle, link: INTERFACE}");
}

}  // namespace
}  // namespace swiftlet::launch
