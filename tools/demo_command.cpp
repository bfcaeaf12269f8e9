#include "tools/demo_command.hpp"

#include "common/dds_node.hpp"
#include "common/eigen_msg.hpp"
#include "common/executor.hpp"
#include "common/params.hpp"
#include "common/paths.hpp"
#include "common/process.hpp"
#include "common/signals.hpp"
#include "common/time.hpp"
#include "sim/vehicle_params.hpp"
#include "vehicle/vehicle_file.hpp"
#include "tools/attitude_steps.hpp"
#include "tools/launch/launcher.hpp"
#include "tools/report/compare.hpp"
#include "tools/report/metrics.hpp"
#include "tools/self_path.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <thread>

namespace swiftlet::tools {

namespace {

struct DemoOptions {
  bool steps = false;           // the attitude-step flight instead of the rectangle comparison
  std::string scenario = "scenarios/rectangle.yaml";
  std::string sequence = "sequences/attitude_steps.yaml";
  std::string vehicle;  // empty: the scenario's (comparison demo) or vehicles/bebop.yaml (--steps)
  std::string out_dir;
  int domain = -1;
  bool check = false;
  bool estimator = false;       // also run mocap and the estimator; fly on estimator/state
  double mocap_rate_hz = 120.0;
  std::vector<std::string> plant_set;
  std::vector<std::string> attitude_set;
  double discovery_timeout_s = 15.0;
};

std::string timestamp() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::localtime(&t));
  return buf;
}

std::string demo_out_dir(const DemoOptions& o) {
  return std::filesystem::path(o.out_dir.empty() ? deploy_dir() + "/../runs/demo-" + timestamp() : o.out_dir)
      .lexically_normal()
      .string();
}

// The default demo: the rectangle circuit in real time with bang-bang, then with PID, and the
// thesis's Table III comparison of the two.
int run_rectangle_demo(const DemoOptions& o) {
  const std::string out = demo_out_dir(o);
  std::vector<std::string> dirs;
  int rc = 0;
  for (const char* controller : {"bangbang", "pid"}) {
    launch::LaunchOptions lo;
    lo.scenario = o.scenario;
    lo.mode = "realtime";
    lo.controller = controller;
    lo.out_dir = out + "/" + controller;
    lo.domain = o.domain;
    lo.vehicle = o.vehicle;
    std::cout << "demo: flying " << o.scenario << " in real time with " << controller << "\n";
    const int r = launch::run_launch(lo);
    if (r == params::kParamErrorExitCode) return r;
    rc = rc ? rc : r;
    dirs.push_back(lo.out_dir);
  }
  std::vector<report::RunMetrics> runs;
  for (const auto& d : dirs) runs.push_back(report::read_run_metrics(d));
  const report::CompareTable table = report::compare_runs(runs);
  std::ofstream(out + "/compare.html") << report::compare_html(table, {}, dirs);
  std::cout << "\n" << report::compare_markdown(table) << "\n";
  for (const auto& d : dirs) std::cout << "demo: report " << report::display_path(d + "/report.html") << "\n";
  std::cout << "demo: comparison " << report::display_path(out + "/compare.html") << "\n";
  return rc;
}

using Children = std::vector<std::unique_ptr<ChildProcess>>;

// The plant and the attitude loop (and mocap and the estimator with --estimator), each with the
// vehicle file and the demo's overrides.
Children start_step_processes(const DemoOptions& o, int domain, const std::string& logs) {
  const std::vector<std::string> common = {"--domain", std::to_string(domain), "--log-dir", logs};
  auto start = [&](const std::string& name, const std::vector<std::string>& sets) {
    std::vector<std::string> argv = {sibling_executable("swiftlet_" + name)};
    argv.insert(argv.end(), common.begin(), common.end());
    for (const auto& s : sets) {
      argv.push_back("--set");
      argv.push_back(s);
    }
    return std::make_unique<ChildProcess>(argv, std::map<std::string, std::string>{}, logs + "/" + name + ".out");
  };
  std::vector<std::string> plant_set = o.plant_set;
  plant_set.insert(plant_set.begin(), "vehicle_file=" + resolve_deploy_path(o.vehicle));
  Children children;
  children.push_back(start("plant", plant_set));
  std::vector<std::string> attitude_set = o.attitude_set;
  attitude_set.insert(attitude_set.begin(), std::string("attitude_source=") + (o.estimator ? "estimator" : "truth"));
  attitude_set.insert(attitude_set.begin(), "vehicle_file=" + resolve_deploy_path(o.vehicle));
  children.push_back(start("attitude", attitude_set));
  if (o.estimator) {
    children.push_back(start("mocap", {"mocap.rate_hz=" + std::to_string(o.mocap_rate_hz)}));
    children.push_back(start("estimator", {"vehicle_file=" + resolve_deploy_path(o.vehicle)}));
  }
  return children;
}

// The first child that ended, in words; empty while every one runs.
std::string first_ended(Children& children, const std::string& logs) {
  for (auto& c : children) {
    if (auto s = c->poll()) return c->program() + " ended early (" + s->describe() + "); see " + logs;
  }
  return {};
}

// Polls until discovered() holds; false, having said why, when a child ends first, the wait
// times out or a signal stops the executor.
bool wait_for_discovery(const std::function<bool()>& discovered, Children& children, const std::string& logs,
                        const RealTimeExecutor& executor, double timeout_s, int domain) {
  const auto discovery_end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!discovered()) {
    if (const auto e = first_ended(children, logs); !e.empty()) {
      std::cerr << "demo: " << e << "\n";
      return false;
    }
    if (std::chrono::steady_clock::now() > discovery_end || executor.stopped()) {
      std::cerr << "demo: the plant and attitude processes were not discovered within " << timeout_s << " s (domain "
                << domain << ")\n";
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// What the vehicle is flown on: position m and velocity m/s in world NED, attitude body to world.
struct FlownState {
  Eigen::Vector3d p_WB;
  Eigen::Vector3d v_WB_W;
  Eigen::Quaterniond q_WB;
};

// From a StateEstimate or a GroundTruth, which name these fields alike.
template <class Sample>
FlownState flown_state(const Sample& s) {
  return {to_eigen(s.p_WB()), to_eigen(s.v_WB_W()), to_quat(s.q_WB())};
}

// The setpoints of the step sequence: each step's attitude (held over the start point when the
// sequence asks for it) with the thrust that holds its altitude.
class StepPilot {
 public:
  StepPilot(const StepSequence& seq, const sim::VehicleParams& vehicle, const Eigen::Vector3d& p_start)
      : seq_(seq), vehicle_(vehicle), p_start_(p_start) {}

  // m, NED: where the vehicle should be at t s into the sequence.
  Eigen::Vector3d hold_point(double t) const { return Eigen::Vector3d(p_start_.x(), p_start_.y(), seq_.z_ref(t)); }

  // The setpoint at t s into the sequence for the vehicle as flown; says when a new step begins.
  msg::AttitudeSetpoint setpoint(double t, std::int64_t now, const FlownState& flown) {
    const Eigen::Vector3d& p_WB = flown.p_WB;
    const Eigen::Vector3d& v_WB_W = flown.v_WB_W;
    const int step = seq_.step_at(t);
    if (step != last_step_ && step >= 0 && step < static_cast<int>(seq_.steps.size())) {
      std::cout << "demo: t = " << std::fixed << std::setprecision(1) << t << " s  "
                << seq_.steps[static_cast<std::size_t>(step)].name << "\n";
    }
    last_step_ = step;
    const Eigen::Quaterniond q_d = seq_.hold_position ? position_hold_attitude(seq_.q_WB_desired(t), p_WB, v_WB_W,
                                                                               hold_point(t), vehicle_.gravity_mps2)
                                                      : seq_.q_WB_desired(t);
    msg::AttitudeSetpoint sp;
    sp.stamp_ns(static_cast<std::uint64_t>(now));
    sp.q_WB(to_array(q_d));
    sp.thrust_n(altitude_hold_thrust_n(vehicle_.mass_kg, vehicle_.gravity_mps2, vehicle_.max_collective_thrust_n(),
                                       p_WB.z(), v_WB_W.z(), seq_.z_ref(t), flown.q_WB));
    sp.w_WB_B_ff(nan_array<3>());
    sp.source("demo-steps");
    return sp;
  }

 private:
  const StepSequence& seq_;
  const sim::VehicleParams& vehicle_;
  Eigen::Vector3d p_start_;
  int last_step_ = -2;
};

// Stops the children; false when one did not stop cleanly (said on stderr).
bool stop_children(Children& children) {
  bool clean = true;
  for (auto& c : children) {
    const ExitStatus s = c->terminate();
    if (!(s.exited && s.code == 0)) {
      std::cerr << "demo: " << c->program() << " did not stop cleanly: " << s.describe() << "\n";
      clean = false;
    }
  }
  return clean;
}

// steps.md, and the table on stdout; false when a step missed its limit.
bool write_step_results(const StepTracker& tracker, const std::string& out) {
  const auto results = tracker.results();
  const std::string table = format_results(results);
  std::ofstream(out + "/steps.md") << table;
  std::cout << "\n" << table << "\ndemo: results in " << report::display_path(out + "/steps.md") << "\n";
  bool passed = true;
  for (const auto& r : results) passed = passed && r.passed;
  return passed;
}

// --steps: the attitude-step sequence flown over the plant and the INDI loop, in real time.
int run_demo(const DemoOptions& options) {
  if (!options.steps) return run_rectangle_demo(options);
  DemoOptions o = options;
  if (o.vehicle.empty()) o.vehicle = vehicle::kDefaultVehicleFile;
  StepSequence seq;
  sim::VehicleParams vehicle;
  try {
    seq = load_sequence(resolve_deploy_path(o.sequence));
    vehicle = vehicle::load_vehicle_file(resolve_deploy_path(o.vehicle));
  } catch (const params::ParamError& e) {
    std::cerr << "demo: " << e.what() << "\n";
    return params::kParamErrorExitCode;
  }
  const int domain = o.domain >= 0 ? o.domain : domain_from_env(0);
  const std::string out = demo_out_dir(o);
  const std::string logs = out + "/logs";
  std::filesystem::create_directories(logs);

  RealTimeExecutor executor;
  ShutdownSignals signals([&](int) { executor.stop(); });
  Children children = start_step_processes(o, domain, logs);

  Node node(NodeOptions{"demo", domain, ""});
  auto setpoint_pub = node.publisher(topics::kAttitudeSetpoint);
  auto truth_sub = node.subscriber(topics::kTruth);
  auto state_sub = node.subscriber(topics::kState, 0);
  std::cout << "demo: plant, attitude" << (o.estimator ? ", mocap (" + std::to_string(o.mocap_rate_hz) + " Hz), estimator" : "")
            << " on DDS domain " << domain << ", logs in " << report::display_path(logs) << "\n";
  const auto discovered = [&] {
    return truth_sub->received() > 0 && setpoint_pub->matched_subscribers() > 0 && (!o.estimator || state_sub->received() > 0);
  };
  if (!wait_for_discovery(discovered, children, logs, executor, o.discovery_timeout_s, domain)) return 1;

  StepTracker tracker(seq);
  const std::int64_t t0 = executor.now_ns();
  StepPilot pilot(seq, vehicle, to_eigen(truth_sub->latest()->p_WB()));
  std::string failure;
  executor.add_periodic("setpoints", 512.0, [&](std::int64_t now) {
    const double t = ns_to_s(now - t0);
    if (t > seq.total_s()) {
      executor.stop();
      return;
    }
    truth_sub->drain([&](const msg::GroundTruth& s) {
      const double ts = ns_to_s(static_cast<std::int64_t>(s.stamp_ns()) - t0);
      const double p_error = seq.hold_position ? (to_eigen(s.p_WB()) - pilot.hold_point(ts)).norm() : 0.0;
      tracker.add(ts, to_quat(s.q_WB()), p_error);
    });
    // The vehicle is flown on what it would know: the estimate when one runs, else truth.
    const FlownState flown = o.estimator ? flown_state(*state_sub->latest()) : flown_state(*truth_sub->latest());
    msg::AttitudeSetpoint sp = pilot.setpoint(t, now, flown);
    setpoint_pub->publish(sp);
    if (const auto e = first_ended(children, logs); !e.empty()) {
      failure = e;
      executor.stop();
    }
  });
  std::cout << "demo: flying " << seq.steps.size() << " steps (" << seq.total_s() << " s, take-off included)\n";
  executor.spin();

  const bool clean = stop_children(children);
  if (!failure.empty()) {
    std::cerr << "demo: " << failure << "\n";
    return 1;
  }
  const bool passed = write_step_results(tracker, out);
  if (o.check && !passed) {
    std::cerr << "demo: a step missed its limit\n";
    return 1;
  }
  return clean ? 0 : 1;
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto o = std::make_shared<DemoOptions>();
  auto* cmd = app.add_subcommand(
      "demo", "fly the rectangle with bang-bang and PID in real time and compare them (--steps: attitude steps)");
  cmd->add_flag("--steps", o->steps, "fly attitude steps over the plant and the INDI loop instead");
  cmd->add_option("--scenario", o->scenario, "scenario of the comparison demo");
  cmd->add_option("--sequence", o->sequence, "attitude-step sequence (YAML)");
  cmd->add_option("--vehicle", o->vehicle, "vehicle file every component flies (default: the scenario's; with --steps vehicles/bebop.yaml)");
  cmd->add_option("--out", o->out_dir, "run directory (default: runs/demo-<time>)");
  cmd->add_option("--domain", o->domain, "DDS domain id (default: SWIFTLET_DOMAIN or 0)")->check(CLI::Range(0, 232));
  cmd->add_flag("--check", o->check, "exit non-zero when a step misses its max_error_deg");
  cmd->add_option("--plant-set", o->plant_set, "parameter override for the plant, key=value (repeatable)");
  cmd->add_option("--attitude-set", o->attitude_set, "parameter override for the attitude loop (repeatable)");
  cmd->add_option("--discovery-timeout", o->discovery_timeout_s, "s to wait for the processes");
  cmd->add_flag("--estimator", o->estimator, "also run mocap and the estimator, and fly on estimator/state");
  cmd->add_option("--mocap-rate", o->mocap_rate_hz, "mocap rate with --estimator, Hz")->check(CLI::Range(1.0, 1000.0));
  cmd->callback([o] { throw CLI::RuntimeError(run_demo(*o)); });
}

}  // namespace swiftlet::tools
