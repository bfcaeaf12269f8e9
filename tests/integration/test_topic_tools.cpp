// `swiftlet topic list|hz|delay|echo`: the YAML printer and the profile inference on their own,
// then each verb against a real launch of the rectangle in real time (domains 56-59).
#include "common/process.hpp"
#include "tools/topic/echo_yaml.hpp"
#include "tools/topic/monitor.hpp"
#include "tools/topic/qos_profile.hpp"
#include "tools/topic/topic_list.hpp"
#include "tools/topic/topic_stats.hpp"
#include "tools/topic/topic_types.hpp"

#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

namespace {

using namespace swiftlet;
using namespace swiftlet::tools;
using namespace std::chrono_literals;
namespace fs = std::filesystem;
namespace dds = eprosima::fastdds::dds;

const std::string kQosFile = std::string(SWIFTLET_SOURCE_DIR) + "/deploy/dds/swiftlet_qos.xml";

// ---- YAML printer -------------------------------------------------------------------------

TEST(TopicYaml, GuidanceStatusHasEveryFieldByItsIdlName) {
  msg::GuidanceStatus s;
  s.stamp_ns(1'000'000'123);
  s.seq(7);
  s.controller("bangbang");
  s.mode(msg::GUIDANCE_BRAKE);
  s.saturated_axis('x');
  s.switch_time_s(NAN);
  s.arrival_time_s(1.25);
  s.reason("ok \"quoted\"");
  const std::string y = to_yaml(s);
  EXPECT_NE(y.find("stamp_ns: 1000000123\n"), std::string::npos) << y;
  EXPECT_NE(y.find("seq: 7\n"), std::string::npos) << y;
  EXPECT_NE(y.find("controller: \"bangbang\"\n"), std::string::npos) << y;
  EXPECT_NE(y.find("mode: GUIDANCE_BRAKE\n"), std::string::npos) << y;
  EXPECT_NE(y.find("saturated_axis: \"x\"\n"), std::string::npos) << y;
  EXPECT_NE(y.find("switch_time_s: .nan\n"), std::string::npos) << y;
  EXPECT_NE(y.find("arrival_time_s: 1.25\n"), std::string::npos) << y;
  EXPECT_NE(y.find("reason: \"ok \\\"quoted\\\"\"\n"), std::string::npos) << y;
  for (const char* key : {"origin_ns", "plan_id", "waypoint_index", "lap", "flightplan_done", "saturation_angle_rad",
                          "lateral_angle_rad", "evaluations", "solve_time_ns"}) {
    EXPECT_NE(y.find(std::string("\n") + key + ": "), std::string::npos) << key << "\n" << y;
  }
}

TEST(TopicYaml, ArraysAreFlowListsAndNumbersRoundTrip) {
  msg::GroundTruth t;
  t.p_WB({1.0, 2.5, -3.0});
  t.q_WB({1.0, 0.0, 0.0, 0.0});
  t.touchdown_speed_mps(-INFINITY);
  t.on_ground(true);
  const std::string y = to_yaml(t);
  EXPECT_NE(y.find("p_WB: [1, 2.5, -3]\n"), std::string::npos) << y;
  EXPECT_NE(y.find("q_WB: [1, 0, 0, 0]\n"), std::string::npos) << y;
  EXPECT_NE(y.find("on_ground: true\n"), std::string::npos) << y;
  EXPECT_NE(y.find("touchdown_speed_mps: -.inf\n"), std::string::npos) << y;
  EXPECT_EQ(std::stod(yaml_number(0.1 + 0.2)), 0.1 + 0.2);
  EXPECT_EQ(yaml_number(1e-300), "1e-300");
}

TEST(TopicYaml, SequencesOfStructsAreBlockLists) {
  msg::Flightplan p;
  p.plan_id(3);
  msg::Waypoint a;
  a.p_W({1, 2, -1});
  a.speed_mps(2);
  a.acceptance_radius_m(0.7);
  a.heading_rad(NAN);
  a.controller("pid");
  p.waypoints().push_back(a);
  p.waypoints().push_back(a);
  const std::string y = to_yaml(p);
  const std::string item =
      "  - p_W: [1, 2, -1]\n"
      "    speed_mps: 2\n"
      "    acceptance_radius_m: 0.7\n"
      "    heading_rad: .nan\n"
      "    controller: \"pid\"\n";
  EXPECT_NE(y.find("waypoints:\n" + item + item), std::string::npos) << y;

  msg::Health h;
  h.name("plant");
  h.state(msg::HEALTH_DEGRADED);
  const std::string hy = to_yaml(h);
  EXPECT_NE(hy.find("state: HEALTH_DEGRADED\n"), std::string::npos) << hy;
  EXPECT_NE(hy.find("loops: []\n"), std::string::npos) << hy;
  EXPECT_NE(hy.find("drops: []\n"), std::string::npos) << hy;
  EXPECT_EQ(enum_name(static_cast<msg::HealthState>(42)), "UNKNOWN(42)");
}

template <class... Ts>
void expect_every_type_prints(TypeList<Ts...>) {
  (
      [] {
        const std::string y = to_yaml(Ts{});
        EXPECT_NE(y.find("stamp_ns: 0\n"), std::string::npos) << type_name_of<Ts>() << "\n" << y;
        EXPECT_NE(y.find("seq: 0\n"), std::string::npos) << type_name_of<Ts>() << "\n" << y;
      }(),
      ...);
}

TEST(TopicYaml, EveryTopicTypeHasAPrinter) { expect_every_type_prints(TopicTypes{}); }

// ---- topics table and dispatch -------------------------------------------------------------

TEST(TopicTypes, KnownTopicsDispatchToTheirTypes) {
  for (const auto& t : known_topics()) {
    std::string seen;
    EXPECT_TRUE(dispatch_type(t.type, [&](auto tag) { seen = type_name_of<typename decltype(tag)::type>(); }))
        << t.name;
    EXPECT_EQ(seen, t.type);
  }
  ASSERT_NE(find_topic("plant/health"), nullptr);
  EXPECT_EQ(find_topic("plant/health")->type, "Health");
  EXPECT_EQ(find_topic("sim/truth")->type, "GroundTruth");
  EXPECT_EQ(find_topic("/health"), nullptr);
  EXPECT_EQ(find_topic("sim/thruth"), nullptr);
  EXPECT_NE(known_topic_names().find("guidance/status"), std::string::npos);
}

// ---- profile inference ---------------------------------------------------------------------

QosSignature sig(bool reliable, bool transient_local, bool exclusive, std::optional<double> deadline_s = {}) {
  return QosSignature{reliable, transient_local, exclusive, deadline_s};
}

TEST(TopicProfiles, InferredFromTheQosFile) {
  const auto profiles = load_named_profiles(kQosFile);
  ASSERT_EQ(profiles.size(), swiftlet_profile_names().size());
  const auto sensor = sig(false, false, false);
  EXPECT_EQ(infer_profile(sensor, true, profiles, "sensor"), "sensor");
  // sensor and health differ only in history, which discovery does not carry: the topic decides.
  EXPECT_EQ(infer_profile(sensor, true, profiles, "health"), "health");
  EXPECT_EQ(infer_profile(sensor, true, profiles, ""), "sensor|health");
  EXPECT_EQ(infer_profile(sig(false, false, true, 0.020), true, profiles, "command"), "command");
  EXPECT_EQ(infer_profile(sig(false, false, true, 0.020), false, profiles, "command"), "command");
  EXPECT_EQ(infer_profile(sig(true, true, false), true, profiles, "state"), "state");
  // The lockstep variants look alike (reliable, transient local, shared) and like state.
  EXPECT_EQ(infer_profile(sig(true, true, false), true, profiles, "sensor"), "sensor_lockstep");
  EXPECT_EQ(infer_profile(sig(true, true, false), true, profiles, "command"), "command_lockstep");
  EXPECT_EQ(infer_profile(sig(true, true, false), true, profiles, "state"), "state");
  EXPECT_EQ(infer_profile(sig(true, false, false), true, profiles, "lockstep"), "lockstep");
  EXPECT_EQ(infer_profile(sig(true, true, true), true, profiles, ""), "custom(reliable, transient-local, exclusive)");
  EXPECT_EQ(infer_profile(sig(false, false, true, 0.05), true, profiles, "command"),
            "custom(best-effort, volatile, exclusive, deadline 50 ms)");
}

TEST(TopicProfiles, MonitorReaderRequestsNothingAWriterMustOffer) {
  for (const bool exclusive : {false, true}) {
    const dds::DataReaderQos q = monitor_reader_qos(exclusive);
    const QosSignature s = signature_of(q.reliability(), q.durability(), q.ownership(), q.deadline());
    EXPECT_EQ(s, sig(false, false, exclusive));
    EXPECT_EQ(q.liveliness().lease_duration, eprosima::fastrtps::c_TimeInfinite);
    // A keyed topic (AttitudeSetpoint) needs room for instances within max_samples.
    EXPECT_GE(q.resource_limits().max_samples,
              q.resource_limits().max_instances * q.resource_limits().max_samples_per_instance);
  }
  const dds::DataReaderQos state = monitor_reader_qos(false, true);
  EXPECT_EQ(state.reliability().kind, dds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(state.durability().kind, dds::TRANSIENT_LOCAL_DURABILITY_QOS);
}

TEST(TopicProfiles, TableGroupsEndpointsByTopic) {
  const auto profiles = load_named_profiles(kQosFile);
  std::vector<DiscoveredEndpoint> e{
      {"sim/truth", "swiftlet::msg::GroundTruth", "plant", true, sig(false, false, false)},
      {"sim/truth", "swiftlet::msg::GroundTruth", "mocap", false, sig(false, false, false)},
      {"sim/truth", "swiftlet::msg::GroundTruth", "recorder", false, sig(false, false, false)},
      {"guidance/attitude_setpoint", "swiftlet::msg::AttitudeSetpoint", "guidance", true, sig(false, false, true, 0.02)},
      {"guidance/attitude_setpoint", "swiftlet::msg::AttitudeSetpoint", "swiftlet-topic", false, sig(false, false, true)},
  };
  const auto rows = summarize_topics(e, profiles);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].topic, "guidance/attitude_setpoint");
  EXPECT_EQ(rows[0].qos, "command (readers: custom(best-effort, volatile, exclusive))");
  EXPECT_EQ(rows[1].type, "GroundTruth");
  EXPECT_EQ(rows[1].qos, "sensor");
  EXPECT_EQ(rows[1].publishers, std::vector<std::string>{"plant"});
  EXPECT_EQ(rows[1].subscribers, (std::vector<std::string>{"mocap", "recorder"}));
  const std::string table = format_topic_table(rows);
  EXPECT_NE(table.find("TOPIC"), std::string::npos);
  EXPECT_TRUE(std::regex_search(table, std::regex("sim/truth +GroundTruth +sensor +plant +mocap,recorder"))) << table;
}

// ---- statistics ----------------------------------------------------------------------------

TEST(TopicStats, RateIntervalsAndSeqGapsPerWriter) {
  HzStats hz(1.0);
  const WriterKey a{1}, b{2};
  std::uint64_t seq = 0;
  for (int i = 0; i < 500; ++i) {
    if (i == 100) seq += 3;  // three samples lost from a
    hz.add(i * 2'000'000LL, a, seq++);
    hz.add(i * 2'000'000LL + 1'000'000, b, static_cast<std::uint64_t>(1000 + i));
  }
  const HzReport r = hz.report(999'000'000);
  EXPECT_NEAR(r.rate_hz, 1000.0, 1e-6);
  EXPECT_NEAR(r.min_interval_s, 1e-3, 1e-12);
  EXPECT_NEAR(r.max_interval_s, 1e-3, 1e-12);
  EXPECT_EQ(r.lost, 3u);
  EXPECT_EQ(r.writers, 2u);
  // A window later the old samples are gone, the total stays.
  const HzReport later = hz.report(3'000'000'000LL);
  EXPECT_EQ(later.samples, 0u);
  EXPECT_EQ(later.lost_total, 3u);
  EXPECT_NE(format_hz("t", later, 1.0, 0).find("no samples"), std::string::npos);
}

TEST(TopicStats, DelayPercentiles) {
  DelayStats d(10.0, true);
  for (int i = 1; i <= 100; ++i) d.add(i, i * 1'000'000LL, i % 2 ? std::optional<std::int64_t>(20'000'000) : std::nullopt);
  const DelayReport r = d.report(101);
  ASSERT_TRUE(r.stamp && r.origin);
  EXPECT_DOUBLE_EQ(r.stamp->p50_s, 0.050);
  EXPECT_DOUBLE_EQ(r.stamp->p99_s, 0.099);
  EXPECT_DOUBLE_EQ(r.stamp->max_s, 0.100);
  EXPECT_DOUBLE_EQ(r.origin->p50_s, 0.020);
  const std::string line = format_delay("estimator/state", r, 10.0, 1);
  EXPECT_NE(line.find("now-stamp p50 50.000 p99 99.000 max 100.000 ms"), std::string::npos) << line;
  EXPECT_NE(line.find("now-origin (mocap to here) p50 20.000"), std::string::npos) << line;
}

// ---- the verbs as processes ----------------------------------------------------------------

struct ToolRun {
  ExitStatus status;
  std::string output;
};

// Runs `swiftlet args...` to completion (killed after timeout) and returns its stdout+stderr.
ToolRun run_tool(const std::vector<std::string>& args, const std::string& tag,
                 std::chrono::seconds timeout = 20s, const std::map<std::string, std::string>& env = {}) {
  const std::string out = (fs::path(::testing::TempDir()) / ("swiftlet_topic_" + tag + ".out")).string();
  fs::remove(out);
  std::vector<std::string> argv{std::string(SWIFTLET_BIN_DIR) + "/swiftlet"};
  argv.insert(argv.end(), args.begin(), args.end());
  ToolRun r;
  {
    ChildProcess child(argv, env, out);
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (!child.poll() && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(20ms);
    r.status = child.poll() ? *child.poll() : child.terminate();
  }
  std::ifstream f(out);
  r.output.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  return r;
}

TEST(TopicTools, BadTopicOrArgumentIsExitCode2WithTheAllowedValues) {
  const auto unknown = run_tool({"topic", "hz", "sim/thruth", "--domain", "57"}, "unknown");
  EXPECT_TRUE(unknown.status.exited && unknown.status.code == 2) << unknown.status.describe();
  EXPECT_NE(unknown.output.find("unknown topic 'sim/thruth'"), std::string::npos) << unknown.output;
  EXPECT_NE(unknown.output.find("sim/truth, sensors/imu"), std::string::npos) << unknown.output;
  EXPECT_NE(unknown.output.find("NAME/health"), std::string::npos) << unknown.output;

  const auto window = run_tool({"topic", "delay", "sim/truth", "--window", "0", "--domain", "57"}, "window");
  EXPECT_TRUE(window.status.exited && window.status.code == 2) << window.status.describe();
  EXPECT_NE(window.output.find("--window"), std::string::npos) << window.output;

  const auto env = run_tool({"topic", "echo", "sim/truth"}, "env", 20s, {{"SWIFTLET_DOMAIN", "999"}});
  EXPECT_TRUE(env.status.exited && env.status.code == 2) << env.status.describe();
  EXPECT_NE(env.output.find("SWIFTLET_DOMAIN='999'"), std::string::npos) << env.output;
}

TEST(TopicTools, NothingPublishedSaysSo) {
  const auto r = run_tool({"topic", "hz", "plant/health", "--count", "1", "--domain", "57"}, "empty");
  EXPECT_TRUE(r.status.exited && r.status.code == 0) << r.status.describe() << r.output;
  EXPECT_NE(r.output.find("plant/health: no samples in the last 1 s"), std::string::npos) << r.output;
}

// Component processes (swiftlet_<name>) started with "--domain <domain>", other than except. A
// child the launcher has forked but not yet exec'd carries the launcher's command line, so the
// executable's name is checked too: counting those, the wait below once saw six processes that
// were five a moment later.
std::size_t processes_on_domain(int domain, pid_t except) {
  std::size_t n = 0;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos || std::stoi(name) == except) continue;
    std::ifstream f(entry.path() / "cmdline");
    std::string all((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    const std::string exe = fs::path(all.substr(0, all.find('\0'))).filename().string();
    if (exe.rfind("swiftlet_", 0) != 0) continue;
    if (all.find(std::string("--domain") + '\0' + std::to_string(domain) + '\0') != std::string::npos) ++n;
  }
  return n;
}

TEST(TopicTools, EveryVerbOnARunningLaunch) {
  constexpr int kDomain = 56;
  const std::string d = std::to_string(kDomain);
  const std::string run = (fs::path(::testing::TempDir()) / "swiftlet_topic_launch").string();
  fs::remove_all(run);
  fs::create_directories(run);
  ChildProcess launcher({std::string(SWIFTLET_BIN_DIR) + "/swiftlet", "launch",
                         std::string(SWIFTLET_SOURCE_DIR) + "/deploy/scenarios/rectangle.yaml", "--realtime", "--quiet",
                         "--domain", d, "--out", run},
                        {}, run + ".log");
  const auto flying_by = std::chrono::steady_clock::now() + 30s;
  while (processes_on_domain(kDomain, launcher.pid()) < 6 && std::chrono::steady_clock::now() < flying_by) {
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_GE(processes_on_domain(kDomain, launcher.pid()), 6u) << "the launch did not start its processes";
  std::this_thread::sleep_for(3s);
  ASSERT_FALSE(launcher.poll()) << "the launch ended early; see " << run << ".log";

  const auto list = run_tool({"topic", "list", "--domain", d}, "list");
  EXPECT_TRUE(list.status.exited && list.status.code == 0) << list.status.describe();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(list.output, m, std::regex("(^|\n)sim/truth +GroundTruth +sensor +plant +[^\n]*")))
      << list.output;
  EXPECT_NE(m.str().find("mocap"), std::string::npos) << m.str();
  EXPECT_TRUE(std::regex_search(list.output, std::regex("\nguidance/attitude_setpoint +AttitudeSetpoint +command +guidance")))
      << list.output;
  EXPECT_TRUE(std::regex_search(list.output, std::regex("\nmission/flightplan +Flightplan +state ")))
      << list.output;
  EXPECT_TRUE(std::regex_search(list.output, std::regex("\nplant/health +Health +health +plant"))) << list.output;

  const auto hz = run_tool({"topic", "hz", "sim/truth", "--count", "2", "--domain", d}, "hz");
  EXPECT_TRUE(hz.status.exited && hz.status.code == 0) << hz.status.describe();
  const std::regex hz_line("sim/truth: rate ([0-9.]+) Hz .* samples ([0-9]+)  lost ([0-9]+) ");
  int reports = 0;
  for (auto it = std::sregex_iterator(hz.output.begin(), hz.output.end(), hz_line); it != std::sregex_iterator(); ++it) {
    ++reports;
    const double rate = std::stod((*it)[1]);
    const double samples = std::stod((*it)[2]);
    const double lost = std::stod((*it)[3]);
    EXPECT_GT(rate, 200.0) << it->str();
    EXPECT_LT(rate, 800.0) << it->str();
    // Best effort on a loaded two-core machine may lose a few; more than 5 % is a bug.
    EXPECT_LE(lost, 0.05 * samples + 2) << it->str();
  }
  EXPECT_EQ(reports, 2) << hz.output;

  // The domain from SWIFTLET_DOMAIN this time.
  const auto delay = run_tool({"topic", "delay", "estimator/state", "--count", "2"}, "delay", 20s,
                              {{"SWIFTLET_DOMAIN", d}});
  EXPECT_TRUE(delay.status.exited && delay.status.code == 0) << delay.status.describe();
  // Stamps and the monitor share the host's clock: every delay is >= 0 (the pattern allows no
  // sign, so a report with a negative delay does not count), and the percentiles are ordered.
  // Two reports were asked for.
  const std::regex delay_line("estimator/state: now-stamp p50 ([0-9.]+) p99 ([0-9.]+) max ([0-9.]+) ms  "
                              "now-origin \\(mocap to here\\) p50 ([0-9.]+) p99 ([0-9.]+) max ([0-9.]+) ms");
  int delay_reports = 0;
  for (auto it = std::sregex_iterator(delay.output.begin(), delay.output.end(), delay_line);
       it != std::sregex_iterator(); ++it) {
    ++delay_reports;
    for (int k : {1, 4}) {
      const double p50 = std::stod((*it)[k]), p99 = std::stod((*it)[k + 1]), max = std::stod((*it)[k + 2]);
      EXPECT_LE(p50, p99) << it->str();
      EXPECT_LE(p99, max) << it->str();
    }
  }
  EXPECT_EQ(delay_reports, 2) << delay.output;

  const auto echo = run_tool({"topic", "echo", "guidance/status", "--once", "--domain", d}, "echo");
  EXPECT_TRUE(echo.status.exited && echo.status.code == 0) << echo.status.describe();
  EXPECT_NE(echo.output.find("\ncontroller: \"bangbang\"\n"), std::string::npos) << echo.output;
  EXPECT_TRUE(std::regex_search(echo.output, std::regex("\nmode: GUIDANCE_[A-Z]+\n"))) << echo.output;
  EXPECT_NE(echo.output.find("\n---\n"), std::string::npos) << echo.output;

  // A command topic: keyed, exclusive ownership; the monitor reader must still match.
  const auto setpoint = run_tool({"topic", "hz", "guidance/attitude_setpoint", "--count", "1", "--domain", d}, "setpoint");
  EXPECT_TRUE(setpoint.status.exited && setpoint.status.code == 0) << setpoint.status.describe() << setpoint.output;
  EXPECT_TRUE(std::regex_search(setpoint.output, std::regex("guidance/attitude_setpoint: rate [0-9.]+ Hz")))
      << setpoint.output;
  // A state topic published once: the writer's kept sample reaches the late-joining monitor.
  const auto plan = run_tool({"topic", "echo", "mission/flightplan", "--once", "--domain", d}, "plan", 10s);
  EXPECT_TRUE(plan.status.exited && plan.status.code == 0) << plan.status.describe() << plan.output;
  EXPECT_NE(plan.output.find("\nwaypoints:\n  - p_W: ["), std::string::npos) << plan.output;

  // Watching did not disturb the flight: it is still going, and Ctrl-C ends it as usual.
  EXPECT_FALSE(launcher.poll()) << "the launch ended while the tools ran; see " << run << ".log";
  ::kill(launcher.pid(), SIGINT);
  const auto end = std::chrono::steady_clock::now() + 30s;
  while (!launcher.poll() && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(50ms);
  EXPECT_TRUE(launcher.poll().has_value());
}

}  // namespace
