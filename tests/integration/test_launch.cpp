// The launcher as a user runs it: Ctrl-C and a crashing component both end the run with every
// process gone and a run directory that says what happened; --compose runs every component on a
// thread of the launcher, faults that stop and start one included; --rt-chain gives each stage
// of the pipeline its own priority.
#include "common/dds_node.hpp"
#include "common/process.hpp"
#include "common/shm_segments.hpp"
#include "tests/common/wait_for.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

namespace {

using namespace swiftlet;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

// Processes (other than `except`) started with "--domain <domain>" on their command line.
// A /proc file of a process that ends while it is read fails the read (ESRCH), and libstdc++
// throws from the stream buffer: such a process is gone, so its file reads as empty.
std::string read_proc(const fs::path& p) {
  try {
    std::ifstream f(p);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  } catch (const std::exception&) {
    return "";
  }
}

std::vector<pid_t> processes_on_domain(int domain, pid_t except = -1) {
  std::vector<pid_t> out;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string all = read_proc(entry.path() / "cmdline");
    std::vector<std::string> args;
    std::stringstream ss(all);
    for (std::string a; std::getline(ss, a, '\0');) args.push_back(a);
    for (std::size_t i = 0; i + 1 < args.size(); ++i) {
      if (args[i] == "--domain" && args[i + 1] == std::to_string(domain)) {
        const pid_t pid = std::stoi(name);
        // A zombie is gone already; only its exit status is left to collect.
        const std::string s = read_proc(entry.path() / "stat");
        const auto close = s.rfind(')');
        const bool zombie = close != std::string::npos && close + 2 < s.size() && s[close + 2] == 'Z';
        if (pid != except && !zombie) out.push_back(pid);
        break;
      }
    }
  }
  return out;
}

// The component executables (swiftlet_<name>) on the domain. Not any process: a child the
// launcher spawns (gnuplot, by posix_spawnp's walk along PATH) shows the launcher's command line
// until its exec succeeds.
std::vector<pid_t> components_on_domain(int domain) {
  std::vector<pid_t> out;
  for (pid_t pid : processes_on_domain(domain)) {
    const std::string cmdline = read_proc("/proc/" + std::to_string(pid) + "/cmdline");
    if (fs::path(cmdline.substr(0, cmdline.find('\0'))).filename().string().rfind("swiftlet_", 0) == 0) out.push_back(pid);
  }
  return out;
}

pid_t find_component(int domain, const std::string& executable) {
  for (pid_t pid : processes_on_domain(domain)) {
    const std::string cmdline = read_proc("/proc/" + std::to_string(pid) + "/cmdline");
    const std::string arg0 = cmdline.substr(0, cmdline.find('\0'));
    if (fs::path(arg0).filename() == executable) return pid;
  }
  return -1;
}

// Every 20 ms: what these tests wait for are whole launches.
template <class Pred>
bool wait_for(Pred pred, std::chrono::milliseconds timeout) {
  return swiftlet::test::wait_for(pred, timeout, 20ms);
}

std::string read_file(const fs::path& p) {
  std::ifstream f(p);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// An empty directory of its own for one test's files.
fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

nlohmann::json read_metrics(const std::string& dir) {
  std::ifstream f(dir + "/metrics.json");
  return nlohmann::json::parse(f, nullptr, false);
}

struct LaunchRun {
  std::string out;
  std::unique_ptr<ChildProcess> launcher;
};

LaunchRun start_rectangle(int domain, const std::string& tag, const std::map<std::string, std::string>& env = {}) {
  LaunchRun r;
  r.out = (fs::path(::testing::TempDir()) / ("swiftlet_launch_" + tag)).string();
  fs::remove_all(r.out);
  fs::create_directories(r.out);
  r.launcher = std::make_unique<ChildProcess>(
      std::vector<std::string>{std::string(SWIFTLET_BIN_DIR) + "/swiftlet", "launch",
                               std::string(SWIFTLET_SOURCE_DIR) + "/deploy/scenarios/rectangle.yaml", "--realtime",
                               "--quiet", "--domain", std::to_string(domain), "--out", r.out},
      env, r.out + ".log");
  // Flying: all six processes up and the plant logging for a while.
  const pid_t self = r.launcher->pid();
  EXPECT_TRUE(wait_for([&] { return processes_on_domain(domain, self).size() >= 6; }, 30s));
  std::this_thread::sleep_for(3s);
  return r;
}

TEST(Launch, CtrlCStopsEveryProcessAndSaysSo) {
  LaunchRun r = start_rectangle(54, "sigint");
  ASSERT_FALSE(r.launcher->poll()) << "the launcher ended before Ctrl-C";
  ::kill(r.launcher->pid(), SIGINT);
  ASSERT_TRUE(wait_for([&] { return r.launcher->poll().has_value(); }, 30s));
  const ExitStatus s = *r.launcher->poll();
  EXPECT_TRUE(s.exited && s.code == 1) << s.describe();
  EXPECT_TRUE(wait_for([] { return processes_on_domain(54).empty(); }, 5s)) << "processes left behind";
  const auto m = read_metrics(r.out);
  ASSERT_TRUE(m.is_object()) << "no metrics.json in " << r.out;
  EXPECT_EQ(m["outcome"], "interrupted");
  EXPECT_GT(m["sim_time_s"].get<double>(), 1.0);
  EXPECT_TRUE(fs::exists(r.out + "/logs/plant.log"));
  EXPECT_TRUE(fs::exists(r.out + "/recording.sqlite"));
}

std::set<std::string> sockets_of(pid_t pid) {
  std::set<std::string> out;
  std::error_code dir_ec;
  for (const auto& fd : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", dir_ec)) {
    std::error_code ec;
    const std::string target = fs::read_symlink(fd.path(), ec).string();
    if (!ec && target.rfind("socket:", 0) == 0) out.insert(target);
  }
  return out;
}

TEST(Launch, CrashingComponentEndsTheRunAndIsNamed) {
  // Under AddressSanitizer (./swiftlet sanitize address) a SIGSEGV would be its report and exit
  // code 1; the crash this is about is the signal.
  const char* asan = std::getenv("ASAN_OPTIONS");
  LaunchRun r = start_rectangle(55, "crash", {{"ASAN_OPTIONS", std::string(asan ? asan : "") + ":handle_segv=0"}});
  const pid_t guidance = find_component(55, "swiftlet_guidance");
  ASSERT_GT(guidance, 0);
  // A component holds its own sockets only, none of the launcher's DDS sockets.
  const auto launcher_sockets = sockets_of(r.launcher->pid());
  EXPECT_FALSE(launcher_sockets.empty());
  for (const auto& s : sockets_of(guidance)) EXPECT_EQ(launcher_sockets.count(s), 0u) << s << " is the launcher's";
  ::kill(guidance, SIGSEGV);  // what a crash looks like from outside
  ASSERT_TRUE(wait_for([&] { return r.launcher->poll().has_value(); }, 30s));
  const ExitStatus s = *r.launcher->poll();
  EXPECT_TRUE(s.exited && s.code == 1) << s.describe();
  EXPECT_TRUE(wait_for([] { return processes_on_domain(55).empty(); }, 5s)) << "processes left behind";
  const auto m = read_metrics(r.out);
  ASSERT_TRUE(m.is_object());
  EXPECT_EQ(m["outcome"], "aborted");
  const std::string detail = m["outcome_detail"];
  EXPECT_NE(detail.find("guidance exited unexpectedly (signal 11"), std::string::npos) << detail;
  // The launcher removed what the crashed process left in /dev/shm (any participant id it had).
  std::size_t left = 0;
  for (int id = 0; id <= kMaxParticipantId; ++id) left += remove_data_sharing_segments(guidance, id);
  EXPECT_EQ(left, 0u) << "data-sharing segments of the crashed guidance were left in /dev/shm";
  // What the launcher printed shows the end of the crashed component's log.
  const std::string text = read_file(r.out + ".log");
  EXPECT_NE(text.find("lines of logs/guidance.out:\n  | "), std::string::npos) << text;
}

TEST(Launch, ScenarioTransportMustBeShmOrUdp) {
  const fs::path dir = fresh_dir("swiftlet_launch_transport");
  const std::string scenario = (dir / "bad.yaml").string();
  std::ofstream(scenario) << "flightplan: flightplans/forward.yaml\ncomponents:\n  plant: {transport: tcp}\n";
  ChildProcess p({std::string(SWIFTLET_BIN_DIR) + "/swiftlet", "launch", scenario, "--quiet", "--out", (dir / "run").string()},
                 {}, (dir / "launch.log").string());
  ASSERT_TRUE(wait_for([&] { return p.poll().has_value(); }, 30s));
  const ExitStatus s = *p.poll();
  const std::string log = read_file(dir / "launch.log");
  EXPECT_TRUE(s.exited && s.code == 2) << s.describe() << "\n" << log;
  EXPECT_NE(log.find("key 'transport': value 'tcp' is not allowed; allowed: shm, udp"), std::string::npos) << log;
}

// A copy of the failover scenario whose primary guidance is restarted (stopped, then started
// again) rather than killed; faults as given.
std::string restart_scenario(const fs::path& dir, const std::string& faults) {
  std::string text = read_file(std::string(SWIFTLET_SOURCE_DIR) + "/deploy/scenarios/failover.yaml");
  const auto at = text.find("faults:");
  const auto end = text.find("expect:");
  text = text.substr(0, at) + "faults:\n" + faults + text.substr(end);
  // Paths in a scenario are relative to deploy/.
  const std::string path = (dir / "restart.yaml").string();
  std::ofstream(path) << text;
  return path;
}

TEST(Launch, ComposedRunIsOneProcessAndStopsAndStartsComponents) {
  const fs::path dir = fresh_dir("swiftlet_launch_compose");
  const std::string scenario = restart_scenario(dir, "  - {at_s: 2.5, restart: guidance}\n");
  const std::string out = (dir / "run").string();
  ChildProcess p({std::string(SWIFTLET_BIN_DIR) + "/swiftlet", "launch", scenario, "--compose", "--quiet", "--domain",
                  "62", "--out", out},
                 {}, (dir / "launch.log").string());
  bool only_the_launcher = true;
  ASSERT_TRUE(wait_for(
      [&] {
        only_the_launcher = only_the_launcher && components_on_domain(62).empty();
        return p.poll().has_value();
      },
      120s));
  const ExitStatus s = *p.poll();
  const std::string log = read_file(dir / "launch.log");
  EXPECT_TRUE(s.exited && s.code == 0) << s.describe() << "\n" << log;
  EXPECT_TRUE(only_the_launcher) << "a component ran as a process of its own";
  const auto m = read_metrics(out);
  ASSERT_TRUE(m.is_object()) << log;
  EXPECT_EQ(m["outcome"], "completed");
  EXPECT_EQ(m["deployment"], "composed");
  // The standby took over while the primary was gone, and the restarted primary took back.
  ASSERT_EQ(m["handovers"].size(), 2u) << m.dump(2);
  EXPECT_EQ(m["handovers"][0]["to"], "standby");
  EXPECT_EQ(m["handovers"][1]["to"], "guidance");
  // Each component wrote its own log, and nothing else of it reached the launcher's output.
  EXPECT_NE(read_file(out + "/logs/guidance.log").find("stopping"), std::string::npos);
  EXPECT_EQ(log.find("[guidance]"), std::string::npos) << log;
}

TEST(Launch, ComposeRefusesAKillFault) {
  const fs::path dir = fresh_dir("swiftlet_launch_compose_kill");
  const std::string scenario = restart_scenario(dir, "  - {at_s: 2.5, kill: guidance}\n");
  ChildProcess p({std::string(SWIFTLET_BIN_DIR) + "/swiftlet", "launch", scenario, "--compose", "--quiet", "--out",
                  (dir / "run").string()},
                 {}, (dir / "launch.log").string());
  ASSERT_TRUE(wait_for([&] { return p.poll().has_value(); }, 30s));
  const ExitStatus s = *p.poll();
  const std::string log = read_file(dir / "launch.log");
  EXPECT_TRUE(s.exited && s.code == 2) << s.describe() << "\n" << log;
  EXPECT_NE(log.find("a kill fault on 'guidance' needs a process to kill; run without --compose"), std::string::npos)
      << log;
}

TEST(Launch, ComposeRefusesRealTime) {
  const fs::path dir = fresh_dir("swiftlet_launch_compose_realtime");
  ChildProcess p({std::string(SWIFTLET_BIN_DIR) + "/swiftlet", "launch",
                  std::string(SWIFTLET_SOURCE_DIR) + "/deploy/scenarios/forward.yaml", "--realtime", "--compose",
                  "--quiet", "--out", (dir / "run").string()},
                 {}, (dir / "launch.log").string());
  ASSERT_TRUE(wait_for([&] { return p.poll().has_value(); }, 30s));
  const ExitStatus s = *p.poll();
  const std::string log = read_file(dir / "launch.log");
  EXPECT_TRUE(s.exited && s.code == 2) << s.describe() << "\n" << log;
  EXPECT_NE(log.find("--compose runs lockstep only; a real-time run needs processes"), std::string::npos) << log;
}

// Whether a component's log says it asked for SCHED_FIFO at priority p: granted, or refused
// where the machine allows no real-time scheduling (the component runs on and says why).
bool asked_for_priority(const std::string& log, int p) {
  return log.find("SCHED_FIFO priority " + std::to_string(p) + "\n") != std::string::npos ||
         log.find("--rt-priority " + std::to_string(p) + ":") != std::string::npos;
}

TEST(Launch, RtChainRaisesEachStageAboveTheOneUpstream) {
  const fs::path dir = fresh_dir("swiftlet_launch_rt_chain");
  // Priority 1 and lockstep: short, and below every real-time thread a parallel test may have.
  ChildProcess p({std::string(SWIFTLET_BIN_DIR) + "/swiftlet", "launch",
                  std::string(SWIFTLET_SOURCE_DIR) + "/deploy/scenarios/forward.yaml", "--lockstep", "--quiet",
                  "--domain", "76", "--rt-priority", "1", "--rt-chain", "--out", (dir / "run").string()},
                 {}, (dir / "launch.log").string());
  ASSERT_TRUE(wait_for([&] { return p.poll().has_value(); }, 120s));
  const ExitStatus s = *p.poll();
  EXPECT_TRUE(s.exited && s.code == 0) << s.describe() << "\n" << read_file(dir / "launch.log");
  const std::map<std::string, int> expected = {{"plant", 1}, {"mocap", 1}, {"estimator", 2}, {"guidance", 3},
                                               {"attitude", 4}};
  for (const auto& [name, prio] : expected) {
    const std::string log = read_file(dir / "run" / "logs" / (name + ".log"));
    EXPECT_TRUE(asked_for_priority(log, prio)) << name << " should run at " << prio << ":\n" << log;
  }
  const std::string recorder = read_file(dir / "run" / "logs" / "recorder.log");
  EXPECT_EQ(recorder.find("SCHED_FIFO"), std::string::npos) << "the recorder stays under the default scheduler";
  EXPECT_EQ(recorder.find("--rt-priority"), std::string::npos) << recorder;
}

TEST(Launch, RtChainNeedsRoomForItsStages) {
  const fs::path dir = fresh_dir("swiftlet_launch_rt_chain_bad");
  for (const std::vector<std::string>& prio : {std::vector<std::string>{}, {"--rt-priority", "97"}}) {
    std::vector<std::string> argv = {std::string(SWIFTLET_BIN_DIR) + "/swiftlet", "launch",
                                     std::string(SWIFTLET_SOURCE_DIR) + "/deploy/scenarios/forward.yaml",
                                     "--rt-chain", "--quiet", "--out", (dir / "run").string()};
    argv.insert(argv.end(), prio.begin(), prio.end());
    ChildProcess p(argv, {}, (dir / "launch.log").string());
    ASSERT_TRUE(wait_for([&] { return p.poll().has_value(); }, 30s));
    const ExitStatus s = *p.poll();
    const std::string log = read_file(dir / "launch.log");
    EXPECT_TRUE(s.exited && s.code == 2) << s.describe() << "\n" << log;
    EXPECT_NE(log.find("--rt-chain needs --rt-priority N with N in [1, 96]"), std::string::npos) << log;
  }
}

}  // namespace
