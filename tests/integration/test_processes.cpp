// The real component executables as a user starts them: bad parameters, shutdown, health, and
// bad input on their topics. Each test has its own DDS domain (tests/README.md).
#include "common/dds_node.hpp"
#include "common/eigen_msg.hpp"
#include "common/process.hpp"
#include "tests/common/wait_for.hpp"

#include <gtest/gtest.h>

#include <sched.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace {

using namespace swiftlet;
using namespace std::chrono_literals;

std::string bin(const std::string& name) { return std::string(SWIFTLET_BIN_DIR) + "/" + name; }

std::string temp_file(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "swiftlet_test_processes";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::filesystem::remove(path);
  return path.string();
}

std::string read_file(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

template <class Pred>
bool wait_for(Pred pred, std::chrono::milliseconds timeout) {
  return swiftlet::test::wait_for(pred, timeout, 5ms);
}

struct Finished {
  ExitStatus status;
  std::string output;
};

// Each run writes its own output file: ctest runs the cases in parallel.
Finished run_to_end(const std::vector<std::string>& argv, const std::string& tag) {
  const std::string out = temp_file(tag + ".out");
  ChildProcess p(argv, {{"SWIFTLET_LOG_DIR", ::testing::TempDir()}}, out);
  EXPECT_TRUE(wait_for([&] { return p.poll().has_value(); }, 30s)) << argv[0] << " did not exit";
  const ExitStatus s = p.terminate();
  return {s, read_file(out)};
}

struct BadParam {
  const char* name;
  const char* program;
  std::string assignment;
  std::vector<std::string> expected;  // parts of the message
};

class BadParameters : public ::testing::TestWithParam<BadParam> {};

TEST_P(BadParameters, ExitCode2WithMessageNamingKeyValueAndAllowed) {
  const BadParam& c = GetParam();
  const Finished r = run_to_end({bin(c.program), "--domain", "25", "--set", c.assignment}, c.name);
  EXPECT_TRUE(r.status.exited) << r.status.describe();
  EXPECT_EQ(r.status.code, 2) << r.output;
  for (const auto& part : c.expected) EXPECT_NE(r.output.find(part), std::string::npos) << part << " not in: " << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Components, BadParameters,
    ::testing::Values(
        BadParam{"PlantRateOutOfRange", "swiftlet_plant", "rate_hz=9000", {"--set", "key 'rate_hz'", "value 9000", "allowed: [50, 8000]"}},
        BadParam{"PlantRateNotANumber", "swiftlet_plant", "rate_hz=fast", {"key 'rate_hz'", "'fast' is not a number", "allowed: [50, 8000]"}},
        BadParam{"PlantUnknownKey", "swiftlet_plant", "rate=5", {"unknown key 'rate'", "known keys: vehicle_file, rate_hz"}},
        BadParam{"PlantSeedNegative", "swiftlet_plant", "imu.seed=-1", {"key 'imu.seed'", "allowed"}},
        BadParam{"PlantVehicleFileMissing", "swiftlet_plant", "vehicle_file=/nonexistent.yaml", {"/nonexistent.yaml: cannot open"}},
        BadParam{"AttitudeSourceNotAllowed", "swiftlet_attitude", "attitude_source=gps", {"key 'attitude_source'", "'gps'", "allowed: truth, estimator"}},
        BadParam{"AttitudeTriggerNotAllowed", "swiftlet_attitude", "trigger=sometimes", {"key 'trigger'", "'sometimes'", "allowed: periodic, event"}},
        BadParam{"GuidanceTriggerNotAllowed", "swiftlet_guidance", "trigger=fast", {"key 'trigger'", "'fast'", "allowed: periodic, event"}},
        BadParam{"EstimatorTriggerNotAllowed", "swiftlet_estimator", "trigger=1", {"key 'trigger'", "'1'", "allowed: periodic, event"}},
        BadParam{"AttitudeFilterCutoffZero", "swiftlet_attitude", "indi.filter_cutoff_hz=0", {"key 'indi.filter_cutoff_hz'", "value 0", "[1, 200]"}},
        BadParam{"PlantVectorWrongLength", "swiftlet_plant", "p_WB_initial=[1, 2]", {"key 'p_WB_initial'", "not a list of 3 numbers"}},
        BadParam{"AttitudeEffectivenessIsTheVehicles", "swiftlet_attitude", "indi.g1_roll=[1, 2, 3, 4]", {"unknown key 'indi.g1_roll'"}}),
    [](const ::testing::TestParamInfo<BadParam>& param_info) { return std::string(param_info.param.name); });

TEST(Processes, BadParameterFileNamesTheFile) {
  const std::string file = temp_file("bad_vehicle.yaml");
  std::ofstream(file) << "mass_kg: 0.452\nmas_kg: 1\n";
  const Finished r = run_to_end({bin("swiftlet_plant"), "--domain", "25", "--set", "vehicle_file=" + file}, "bad_file");
  EXPECT_EQ(r.status.code, 2) << r.output;
  EXPECT_NE(r.output.find(file + ": unknown key 'mas_kg'"), std::string::npos) << r.output;
}

TEST(Processes, UnknownFlagIsAUsageError) {
  const Finished r = run_to_end({bin("swiftlet_attitude"), "--no-such-flag"}, "bad_flag");
  EXPECT_EQ(r.status.code, 2) << r.output;
}

TEST(Processes, UnknownTransportIsNamedWithTheAllowedOnes) {
  const std::string out = temp_file("bad_transport.out");
  ChildProcess p({bin("swiftlet_plant"), "--domain", "25"},
                 {{"SWIFTLET_LOG_DIR", ::testing::TempDir()}, {"SWIFTLET_TRANSPORT", "tcp"}}, out);
  ASSERT_TRUE(wait_for([&] { return p.poll().has_value(); }, 30s));
  EXPECT_EQ(p.poll()->code, 1) << read_file(out);
  EXPECT_NE(read_file(out).find("SWIFTLET_TRANSPORT='tcp' is not a transport; allowed: shm, udp"), std::string::npos)
      << read_file(out);
}

TEST(Processes, BadCpuListIsAUsageErrorNamingWhatIsAllowed) {
  for (const std::string list : {"99999", "1-0", "a", ""}) {
    const Finished r = run_to_end({bin("swiftlet_attitude"), "--domain", "25", "--cpus", list}, "bad_cpus");
    EXPECT_EQ(r.status.code, 2) << list << ": " << r.output;
    EXPECT_NE(r.output.find("--cpus"), std::string::npos) << r.output;
    if (!list.empty()) {
      EXPECT_NE(r.output.find("allowed: CPU numbers 0 to"), std::string::npos) << r.output;
    }
  }
}

// Scheduling is applied before DDS starts its threads, so every thread of the process has it.
TEST(Processes, RtPriorityAndCpusApplyToEveryThread) {
  const std::string out = temp_file("sched.out");
  ChildProcess p({bin("swiftlet_mocap"), "--domain", "30", "--cpus", "0", "--rt-priority", "1"},
                 {{"SWIFTLET_LOG_DIR", ::testing::TempDir()}}, out);
  namespace fs = std::filesystem;
  const fs::path tasks = fs::path("/proc") / std::to_string(p.pid()) / "task";
  ASSERT_TRUE(wait_for([&] { return std::distance(fs::directory_iterator(tasks), fs::directory_iterator{}) >= 4; }, 20s))
      << "the DDS threads did not start";
  const bool fifo_allowed = read_file(out).find("running under the default scheduler") == std::string::npos;
  for (const auto& t : fs::directory_iterator(tasks)) {
    const std::string status = read_file((t.path() / "status").string());
    EXPECT_NE(status.find("Cpus_allowed_list:\t0\n"), std::string::npos) << t.path() << "\n" << status;
    const pid_t tid = static_cast<pid_t>(std::stoi(t.path().filename().string()));
    if (fifo_allowed) {
      EXPECT_EQ(sched_getscheduler(tid), SCHED_FIFO) << t.path();
    }
  }
  EXPECT_TRUE(p.terminate(10s).exited);
  if (!fifo_allowed) std::cout << "SCHED_FIFO not allowed here; the process said so and ran on\n";
}

TEST(Processes, PlantPublishesHealthAndStopsCleanlyOnSigterm) {
  ChildProcess plant({bin("swiftlet_plant"), "--domain", "26", "--health-rate", "10"},
                     {{"SWIFTLET_LOG_DIR", ::testing::TempDir()}}, temp_file("plant.out"));
  Node node(NodeOptions{"test", 26, ""});
  auto health = node.subscriber<msg::Health>("plant/health", "health");
  auto truth = node.subscriber<msg::GroundTruth>(topics::kTruth, "sensor");
  ASSERT_TRUE(wait_for([&] { return health->received() >= 3 && truth->received() > 100; }, 20s));
  const auto h = health->latest();
  const msg::LoopRate* loop = nullptr;
  for (const auto& l : h->loops()) {
    if (l.name() == "plant") loop = &l;
  }
  ASSERT_NE(loop, nullptr);
  EXPECT_EQ(loop->target_hz(), 512.0);
  EXPECT_GT(loop->achieved_hz(), 100.0);  // generous: 512 Hz nominal on a loaded machine
  EXPECT_EQ(h->state(), msg::HEALTH_STARTING);     // no motor commands yet
  EXPECT_TRUE(truth->latest()->on_ground());
  const auto t0 = std::chrono::steady_clock::now();
  const ExitStatus s = plant.terminate(10s);
  const double stop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(s.exited && s.code == 0) << s.describe();
  EXPECT_LT(stop_s, 5.0);  // the target is 1 s; the margin absorbs a loaded CI machine
  std::cout << "plant stopped " << stop_s << " s after SIGTERM\n";
}

TEST(Processes, PlantDropsAndCountsBadMotorCommands) {
  ChildProcess plant({bin("swiftlet_plant"), "--domain", "27", "--health-rate", "10"},
                     {{"SWIFTLET_LOG_DIR", ::testing::TempDir()}}, temp_file("plant_bad.out"));
  Node node(NodeOptions{"test", 27, ""});
  auto health = node.subscriber<msg::Health>("plant/health", "health");
  auto cmd = node.publisher<msg::MotorCommand>(topics::kMotorCommand, "command");
  ASSERT_TRUE(wait_for([&] { return cmd->matched_subscribers() > 0 && health->received() > 0; }, 20s));
  auto count = [&](const std::string& reason) -> std::uint64_t {
    const auto h = health->latest();
    for (const auto& d : h->drops()) {
      if (d.topic() == topics::kMotorCommand && d.reason() == reason) return d.count();
    }
    return 0;
  };
  for (int i = 0; i < 3; ++i) {
    msg::MotorCommand c;
    c.rotor_speed_radps({700.0, std::nan(""), 700.0, 700.0});
    cmd->publish(c);
    msg::MotorCommand big;
    big.rotor_speed_radps({700.0, 1e6, 700.0, 700.0});
    cmd->publish(big);
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_TRUE(wait_for([&] { return count("nan") >= 1 && count("out-of-range") >= 1; }, 10s));
  const ExitStatus s = plant.terminate(10s);
  EXPECT_TRUE(s.exited && s.code == 0) << s.describe();  // still alive and well
}

TEST(Processes, AttitudeDropsBadSetpointsAndFailsSafeWhenTheyStop) {
  ChildProcess plant({bin("swiftlet_plant"), "--domain", "28"}, {{"SWIFTLET_LOG_DIR", ::testing::TempDir()}},
                     temp_file("plant_fs.out"));
  ChildProcess attitude({bin("swiftlet_attitude"), "--domain", "28", "--health-rate", "10", "--set",
                         "attitude_source=truth"},
                        {{"SWIFTLET_LOG_DIR", ::testing::TempDir()}}, temp_file("attitude_fs.out"));
  Node node(NodeOptions{"test", 28, ""});
  auto health = node.subscriber<msg::Health>("attitude/health", "health");
  auto motors = node.subscriber<msg::MotorCommand>(topics::kMotorCommand, "command");
  auto sp_pub = node.publisher<msg::AttitudeSetpoint>(topics::kAttitudeSetpoint, "command");
  ASSERT_TRUE(wait_for([&] { return sp_pub->matched_subscribers() > 0 && motors->received() > 0; }, 20s));
  auto drops = [&](const std::string& reason) -> std::uint64_t {
    const auto h = health->latest();
    if (!h) return 0;
    for (const auto& d : h->drops()) {
      if (d.topic() == topics::kAttitudeSetpoint && d.reason() == reason) return d.count();
    }
    return 0;
  };
  msg::AttitudeSetpoint bad;
  bad.q_WB({std::nan(""), 0, 0, 0});
  bad.thrust_n(4.0);
  msg::AttitudeSetpoint huge;
  huge.q_WB({1, 0, 0, 0});
  huge.thrust_n(1e4);
  for (int i = 0; i < 3; ++i) {
    sp_pub->publish(bad);
    sp_pub->publish(huge);
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_TRUE(wait_for([&] { return drops("nan") >= 1 && drops("out-of-range") >= 1; }, 10s));
  EXPECT_FALSE(motors->latest()->failsafe());  // no valid setpoint yet: idle, not failsafe

  // Valid setpoints for a moment, then silence: the loop must fail safe (level, hover thrust).
  for (int i = 0; i < 100; ++i) {
    msg::AttitudeSetpoint ok;
    ok.q_WB({1, 0, 0, 0});
    ok.thrust_n(4.0);
    ok.w_WB_B_ff(nan_array<3>());
    sp_pub->publish(ok);
    std::this_thread::sleep_for(2ms);
  }
  EXPECT_TRUE(wait_for([&] { return motors->latest()->failsafe(); }, 10s));
  EXPECT_TRUE(wait_for([&] { return health->latest() && health->latest()->state() == msg::HEALTH_FAILSAFE; }, 10s));
  EXPECT_TRUE(attitude.terminate(10s).code == 0);
  EXPECT_TRUE(plant.terminate(10s).code == 0);
}

TEST(Processes, ParamSetIsValidatedAsAtStartUpAndGetReadsIt) {
  ChildProcess mocap({bin("swiftlet_mocap"), "--domain", "29"}, {{"SWIFTLET_LOG_DIR", ::testing::TempDir()}},
                     temp_file("mocap_param.out"));
  const std::string cli = std::string(SWIFTLET_BIN_DIR) + "/swiftlet";
  auto param = [&](std::vector<std::string> args, const std::string& tag) {
    args.insert(args.begin(), {cli, "param"});
    args.insert(args.end(), {"--domain", "29", "--timeout", "20"});
    return run_to_end(args, tag);
  };
  Finished r = param({"get", "mocap.mocap.rate_hz"}, "param_get_1");
  EXPECT_EQ(r.status.code, 0) << r.output;
  EXPECT_NE(r.output.find("mocap.mocap.rate_hz: 120"), std::string::npos) << r.output;

  r = param({"set", "mocap.mocap.rate_hz", "10"}, "param_set_ok");
  EXPECT_EQ(r.status.code, 0) << r.output;
  EXPECT_NE(r.output.find("mocap.mocap.rate_hz: 10"), std::string::npos) << r.output;

  // The same message as a bad --set at start-up, and nothing changes.
  r = param({"set", "mocap.mocap.rate_hz", "5000"}, "param_set_bad");
  EXPECT_EQ(r.status.code, 2) << r.output;
  EXPECT_NE(r.output.find("key 'mocap.rate_hz': value 5000 is out of range; allowed: [1, 1000]"), std::string::npos)
      << r.output;
  r = param({"get", "mocap.mocap.rate_hz"}, "param_get_2");
  EXPECT_NE(r.output.find("mocap.mocap.rate_hz: 10"), std::string::npos) << r.output;

  // A key read once at start-up is refused while the component runs, and keeps its value.
  r = param({"set", "mocap.loop_rate_hz", "256"}, "param_set_startup_only");
  EXPECT_NE(r.status.code, 0) << r.output;
  EXPECT_NE(r.output.find("loop_rate_hz applies at start-up only"), std::string::npos) << r.output;
  r = param({"get", "mocap.loop_rate_hz"}, "param_get_startup_only");
  EXPECT_EQ(r.status.code, 0) << r.output;
  EXPECT_NE(r.output.find("mocap.loop_rate_hz: 1000"), std::string::npos) << r.output;

  r = param({"get", "mocap.no_such_key"}, "param_get_unknown");
  EXPECT_EQ(r.status.code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown key 'no_such_key'; known keys: loop_rate_hz, output, mocap.rate_hz"), std::string::npos)
      << r.output;
  EXPECT_TRUE(mocap.terminate(10s).code == 0);
}

}  // namespace
