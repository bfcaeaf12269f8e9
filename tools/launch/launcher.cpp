// The launch: makes the run plan, prepares the run directory, starts the components under the
// supervisor, runs the launcher's own loop (the flightplan, the end conditions, `swiftlet ctl`,
// the progress line) until the run ends, and finishes the run directory.

#include "tools/launch/launcher.hpp"

#include "common/dds_node.hpp"
#include "common/eigen_msg.hpp"
#include "common/lockstep.hpp"
#include "common/params.hpp"
#include "common/paths.hpp"
#include "common/shm_segments.hpp"
#include "common/signals.hpp"
#include "common/tick_board.hpp"
#include "common/time.hpp"
#include "components/guidance/flightplan_msg.hpp"
#include "tools/inproc/inproc_launch.hpp"
#include "tools/launch/flight_end.hpp"
#include "tools/launch/run_directory.hpp"
#include "tools/launch/run_events.hpp"
#include "tools/launch/run_plan.hpp"
#include "tools/launch/run_supervisor.hpp"
#include "tools/launch/secured_start.hpp"
#include "tools/report/metrics.hpp"

#include <fcntl.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>

namespace swiftlet::launch {

namespace {

// Real time: how long the launcher waits for every component's first Health, and, in a secured
// run, after how long it restarts one side of each pair that has not found each other, and how
// many times.
constexpr std::chrono::seconds kHealthTimeout{30};
constexpr std::chrono::seconds kSecuredRestartAfter{10};
constexpr int kSecuredRestarts = 3;

// The launcher's DDS side: what its loop reads and writes.
struct LauncherTopics {
  LauncherTopics(Node& node, const RunPlan& plan) {
    status_sub = node.subscriber<msg::GuidanceStatus>(topics::kGuidanceStatus, "sensor", 0);
    truth_sub = node.subscriber<msg::GroundTruth>(topics::kTruth, "sensor", 0);
    plan_pub = node.publisher<msg::Flightplan>(topics::kFlightplan, "state");
    param_pub = node.publisher<msg::ParamRequest>(topics::kParamRequest, "service");
    if (!plan.lockstep) {
      // In lockstep the set of participants changes only at the ticks the scenario names.
      ctl_sub = node.subscriber<msg::ParamRequest>(topics::kParamRequest, "service", 32);
      ctl_pub = node.publisher<msg::ParamReply>(topics::kParamReply, "service");
    }
    for (const auto& c : plan.components) {
      health[c.spec.name] = node.subscriber<msg::Health>(topics::health(c.spec.name), "health", 0);
    }
  }
  bool has_health(const std::string& component) const {
    const auto h = health.find(component);
    return h != health.end() && h->second->received() > 0;
  }
  /// Each component's peers from its latest Health; nullopt for one not heard from.
  PeersSeen peers_seen(const std::vector<std::string>& components) const {
    PeersSeen out;
    for (const auto& c : components) {
      const auto h = health.find(c);
      const auto latest = h == health.end() ? std::nullopt : h->second->latest();
      if (!latest) {
        out[c] = std::nullopt;
        continue;
      }
      std::vector<std::string> names;
      for (const auto& p : latest->peers()) names.push_back(p.to_string());
      out[c] = std::move(names);
    }
    return out;
  }

  std::unique_ptr<Subscriber<msg::GuidanceStatus>> status_sub;
  std::unique_ptr<Subscriber<msg::GroundTruth>> truth_sub;
  std::unique_ptr<Publisher<msg::Flightplan>> plan_pub;
  std::unique_ptr<Publisher<msg::ParamRequest>> param_pub;
  std::unique_ptr<Subscriber<msg::ParamRequest>> ctl_sub;
  std::unique_ptr<Publisher<msg::ParamReply>> ctl_pub;
  std::map<std::string, std::unique_ptr<Subscriber<msg::Health>>> health;  // component -> its health
};

class Launcher {
 public:
  Launcher(const RunPlan& plan, const LaunchOptions& options)
      : plan_(plan), quiet_(options.quiet), report_(options.report), lockstep_timeout_s_(options.lockstep_timeout_s),
        events_(options.quiet), supervisor_(plan, events_, [this](const std::string& what) { end("aborted", what); }) {}

  int run();

 private:
  void fly(Node& node);
  /// Real time: until every component is heard from (secured: and every pair has found each
  /// other); "" then, else why not.
  std::string wait_for_health(const LauncherTopics& topics);
  void end(const std::string& outcome, const std::string& detail);
  void tick(std::int64_t now_ns);
  /// The end of the run from the truth and guidance's status: crashed, completed or timed out.
  bool check_end(std::int64_t now_ns, double t);
  void print_progress(double t);
  /// `swiftlet ctl` requests (real time): applied like faults, answered on param/reply.
  void take_ctl_requests();
  RunSummary summary() const;

  const RunPlan& plan_;
  const bool quiet_;
  const bool report_;
  const double lockstep_timeout_s_;
  RunEvents events_;
  RunSupervisor supervisor_;

  std::mutex mutex_;  // outcome_, outcome_detail_, and the executor/follower end() stops
  std::string outcome_, outcome_detail_;
  Executor* executor_ = nullptr;
  LockstepFollower* follower_ = nullptr;
  LauncherTopics* topics_ = nullptr;
  std::shared_ptr<TickBoard> board_;  // lockstep by the board: made before the components start

  std::int64_t t_start_ns_ = -1;
  std::int64_t done_at_ns_ = -1;
  std::map<std::uint64_t, msg::ParamReply> ctl_answered_;  // request_id -> reply (requests are resent)
  std::chrono::steady_clock::time_point wall_start_;
  std::chrono::steady_clock::time_point last_progress_;
  std::chrono::steady_clock::time_point first_step_wall_, last_step_wall_;  // the launcher's loop
  double last_step_t_s_ = 0.0;  // s of flight at its last step
};

void Launcher::end(const std::string& outcome, const std::string& detail) {
  {
    std::lock_guard lock(mutex_);
    if (!outcome_.empty()) return;
    outcome_ = outcome;
    outcome_detail_ = detail;
  }
  events_.add("end", outcome + (detail.empty() ? "" : ": " + detail));
  std::lock_guard lock(mutex_);
  if (follower_) follower_->request_stop();  // the master stops after this tick
  if (executor_) executor_->stop();
}

void Launcher::take_ctl_requests() {
  if (!topics_->ctl_sub) return;
  topics_->ctl_sub->drain([&](const msg::ParamRequest& r) {
    if (r.target().to_string() != kLauncherParticipant) return;
    if (const auto it = ctl_answered_.find(r.request_id()); it != ctl_answered_.end()) {
      topics_->ctl_pub->publish(it->second);  // a resent request: answer again, do not act again
      return;
    }
    msg::ParamReply reply;
    reply.stamp_ns(static_cast<std::uint64_t>(executor_->now_ns()));
    reply.request_id(r.request_id());
    reply.responder(kLauncherParticipant);
    reply.key(r.key());
    const std::string command = r.key().to_string();
    bool ok = false;
    std::string what;
    if (r.op() != msg::PARAM_SET || !(command == "swap" || command == "kill" || command == "stop" ||
                                      command == "start" || command == "restart")) {
      what = "launcher: '" + command + "' is no command; allowed: swap, kill, stop, start, restart";
    } else {
      what = supervisor_.request(command, r.value().to_string(), ok);
      events_.add("ctl", command + " " + r.value().to_string() + (ok ? "" : ": refused: " + what));
    }
    reply.ok(ok);
    if (ok) {
      reply.value(what);
    } else {
      reply.message(what.substr(0, 511));
    }
    ctl_answered_[r.request_id()] = reply;
    topics_->ctl_pub->publish(reply);
  });
}

void Launcher::tick(std::int64_t now_ns) {
  take_ctl_requests();
  const auto wall_now = std::chrono::steady_clock::now();
  if (t_start_ns_ < 0) {
    t_start_ns_ = now_ns;
    events_.start_clock(executor_, t_start_ns_);
    first_step_wall_ = wall_now;
    msg::Flightplan m = guidance::to_msg(plan_.flightplan);
    m.stamp_ns(static_cast<std::uint64_t>(now_ns));
    topics_->plan_pub->publish(m);
    events_.add("flightplan", plan_.scenario.flightplan + " (" + std::to_string(plan_.flightplan.waypoints.size()) +
                                  " waypoints, " + std::to_string(plan_.flightplan.laps) + " laps)");
  }
  const double t = ns_to_s(now_ns - t_start_ns_);
  last_step_wall_ = wall_now;
  last_step_t_s_ = t;
  supervisor_.step(now_ns, t);
  if (check_end(now_ns, t)) return;
  print_progress(t);
}

bool Launcher::check_end(std::int64_t now_ns, double t) {
  const auto status = topics_->status_sub->latest();
  if (status && status->plan_id() == plan_.flightplan.id && status->flightplan_done() && done_at_ns_ < 0) {
    done_at_ns_ = now_ns;
    events_.add("flightplan-done", "after " + std::to_string(t) + " s");
  }
  const auto truth = topics_->truth_sub->latest();
  const double done_for_s = done_at_ns_ < 0 ? -1.0 : ns_to_s(now_ns - done_at_ns_);
  const auto e = flight_end(plan_.scenario, truth ? &*truth : nullptr, t, done_for_s);
  if (e) end(e->outcome, e->detail);
  return e.has_value();
}

void Launcher::print_progress(double t) {
  const auto wall = std::chrono::steady_clock::now();
  if (quiet_ || wall - last_progress_ <= std::chrono::milliseconds(500)) return;
  last_progress_ = wall;
  const auto status = topics_->status_sub->latest();
  const double wall_s = std::chrono::duration<double>(wall - wall_start_).count();
  char line[200];
  std::snprintf(line, sizeof line, "\rlaunch: t %6.2f s  %5.1fx real time  waypoint %u/%zu  lap %u/%u  %s\033[K", t,
                plan_.lockstep && wall_s > 0 ? t / wall_s : 1.0, status ? status->waypoint_index() + 1 : 0,
                plan_.flightplan.waypoints.size(), status ? status->lap() + 1 : 0, plan_.flightplan.laps,
                status ? status->reason().c_str() : "waiting for guidance");
  std::cerr << line << std::flush;
}

std::string Launcher::wait_for_health(const LauncherTopics& topics) {
  if (plan_.lockstep) return {};  // the clock master waits for every follower itself
  using Clock = std::chrono::steady_clock;
  const bool secured = !plan_.keystore.empty();
  std::vector<std::string> started;
  for (const auto& c : plan_.components) {
    if (c.spec.start) started.push_back(c.spec.name);
  }
  auto last_start = Clock::now();
  auto deadline = last_start + kHealthTimeout;
  int restarts = 0;
  PeersSeen peers;
  while (Clock::now() < deadline) {
    {
      std::lock_guard lock(mutex_);
      if (!outcome_.empty()) return "the run ended while starting";
    }
    // Unsecured, being heard from is enough: discovery repeats until every pair has matched.
    // Secured, Fast DDS 2.9 does not repeat a lost handshake (docs/security.md): a lost pair
    // stays lost until one side is a new participant.
    if (!secured) {
      if (std::all_of(started.begin(), started.end(), [&](const auto& c) { return topics.has_health(c); })) return {};
    } else {
      peers = topics.peers_seen(started);
      if (components_to_restart(started, peers).empty()) return {};
    }
    // A restarted participant's own handshakes can be lost again (seen on the 2-core VM under
    // load, 2026-12-23): up to kSecuredRestarts rounds, kSecuredRestartAfter apart.
    if (secured && restarts < kSecuredRestarts && Clock::now() - last_start >= kSecuredRestartAfter) {
      ++restarts;
      const std::string why = std::to_string(kSecuredRestartAfter.count()) + " s after a secured start: " +
                              describe_lost_pairs(started, peers) + " (a lost DDS-Security handshake)";
      for (const auto& name : components_to_restart(started, peers)) supervisor_.restart_now(*plan_.find(name), why);
      last_start = Clock::now();
      deadline = last_start + kHealthTimeout;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const std::string within = " within " + std::to_string(kHealthTimeout.count()) + " s";
  if (!secured) return "not every component published its health" + within;
  return "not every pair of secured participants found each other" + within + ": " + describe_lost_pairs(started, peers);
}

// The run's DDS participant, executor and loop: from the components' start to the end of the
// loop. Everything of the node is gone when it returns; the components may still run.
void Launcher::fly(Node& node) {
  std::unique_ptr<Executor> executor;
  LockstepFollower* follower = nullptr;
  if (plan_.lockstep) {
    LockstepOptions lo;
    lo.timeout = std::chrono::nanoseconds(s_to_ns(lockstep_timeout_s_));
    lo.observe_acks = plan_.observe_acks;
    lo.board = board_;
    auto f = std::make_unique<LockstepFollower>(node, lo);
    follower = f.get();
    executor = std::move(f);
  } else {
    executor = std::make_unique<RealTimeExecutor>();
  }
  node.set_gated(plan_.lockstep);
  LauncherTopics topics(node, plan_);
  topics_ = &topics;
  supervisor_.attach(*executor, follower, *topics.param_pub,
                     [&topics](const std::string& c) { return topics.has_health(c); });
  {
    std::lock_guard lock(mutex_);
    executor_ = executor.get();
    follower_ = follower;
  }
  wall_start_ = std::chrono::steady_clock::now();
  supervisor_.start_all();
  const std::string not_discovered = wait_for_health(topics);
  const bool discovered = not_discovered.empty();
  if (!discovered) end("aborted", not_discovered);
  if (discovered && !plan_.lockstep) {
    // Start-up time to all-discovered: what security costs a run before it flies (docs/security.md).
    char detail[96];
    std::snprintf(detail, sizeof detail, "every component's health %.2f s after the first start",
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count());
    events_.add("discovered", detail);
  }
  bool go = false;
  {
    std::lock_guard lock(mutex_);
    go = outcome_.empty();
  }
  if (go) {
    executor->add_periodic("launcher", 50.0, [this](std::int64_t t) { tick(t); });
    try {
      executor->spin();
    } catch (const std::exception& e) {
      end("aborted", e.what());
    }
  }
  if (!quiet_) std::cerr << "\n";
  supervisor_.stop_watching();
  {
    std::lock_guard lock(mutex_);
    executor_ = nullptr;
    follower_ = nullptr;
  }
  events_.stop_clock();
  supervisor_.detach();
  topics_ = nullptr;
  // topics, then the executor (its clock reader and writer belong to the node), then the node.
}

RunSummary Launcher::summary() const {
  RunSummary s;
  s.outcome = outcome_;
  s.outcome_detail = outcome_detail_;
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  s.stepping_wall_s = std::chrono::duration<double>(last_step_wall_ - first_step_wall_).count();
  s.stepping_sim_s = last_step_t_s_;
  s.events = events_.all();
  return s;
}

int Launcher::run() {
  prepare_run_directory(plan_);
  if (!quiet_) {
    std::cerr << "launch: " << plan_.scenario.name << " ("
              << (!plan_.lockstep ? "real time" : plan_.lockstep_board.empty() ? "lockstep by DDS" : "lockstep by the tick board")
              << (plan_.compose ? ", composed in one process" : "")
              << (plan_.keystore.empty() ? "" : ", secured by " + plan_.keystore) << ", " << plan_.scenario.controller << ", seed "
              << plan_.scenario.seed << ") on DDS domain " << plan_.domain << " -> " << report::display_path(plan_.out_dir)
              << "\n";
  }
  ShutdownSignals signals([this](int) { end("interrupted", "SIGINT/SIGTERM to the launcher"); });
  if (!plan_.lockstep_board.empty()) board_ = TickBoard::create(plan_.lockstep_board);
  {
    Node node(NodeOptions{kLauncherParticipant, plan_.domain, "", 0, /*data_sharing=*/!plan_.compose,
                          Credentials{plan_.keystore, plan_.keystore.empty() ? "" : kLauncherParticipant}});
    fly(node);
  }
  supervisor_.end_all();
  board_.reset();  // removes it from /dev/shm
  if (const std::string log = supervisor_.failed_log(); !log.empty()) print_log_tail(plan_, log);
  return finish_run_directory(plan_, summary(), quiet_, report_);
}

// The launcher and the operator's tools are on the ground: a split run's launcher joins the
// ground namespace before it starts a thread (setns moves the calling thread only), and talks
// UDP as every process of the run does.
void enter_ground_host(const RunPlan& plan) {
  const std::string ns = netns_dir() + "/" + plan.scenario.hosts.ground;
  const int fd = ::open(ns.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::setns(fd, CLONE_NEWNET) != 0) {
    const std::string why = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    throw params::ParamError(plan.scenario.path + ": hosts.ground: cannot join network namespace " + ns + " (" + why +
                             "); a run on two hosts needs root (CAP_SYS_ADMIN)");
  }
  ::close(fd);
  ::setenv("SWIFTLET_TRANSPORT", "udp", 1);
}

}  // namespace

int run_launch(const LaunchOptions& options) {
  try {
    Scenario s = load_scenario(resolve_deploy_path(options.scenario));
    if (!options.compose && !options.inproc) {
      if (const std::string e = shm_space_error(); !e.empty()) {
        std::cerr << "launch: " << e << "\n";
        return params::kParamErrorExitCode;
      }
    }
    const int domain = choose_domain(options);
    const std::string out_dir = default_out_dir(s, options);
    const RunPlan plan = make_run_plan(std::move(s), options, domain, out_dir);
    if (plan.inproc) return inproc::run_inproc(plan, options);
    // Every enclave checked before anything starts: a refused one names its file here, not in
    // the log of a component that died at start.
    for (const auto& e : plan.keystore.empty() ? std::vector<std::string>{} : enclaves_of(plan)) {
      check_credentials(Credentials{plan.keystore, e});
    }
    if (plan.scenario.hosts.split()) enter_ground_host(plan);
    if (plan.scenario.discovery == "server") ::setenv("ROS_DISCOVERY_SERVER", plan.scenario.discovery_server.c_str(), 1);
    return Launcher(plan, options).run();
  } catch (const params::ParamError& e) {
    std::cerr << "launch: " << e.what() << "\n";
    return params::kParamErrorExitCode;
  } catch (const KeystoreError& e) {
    std::cerr << "launch: " << e.what() << "\n";
    return kNotPermittedExitCode;
  } catch (const std::exception& e) {
    std::cerr << "launch: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace swiftlet::launch
