#include "tools/launch/launcher.hpp"
#include "tools/report/metrics.hpp"

#include "tools/launch/hosted_component.hpp"

#include "common/dds_node.hpp"
#include "common/domain_ports.hpp"
#include "common/eigen_msg.hpp"
#include "common/lockstep.hpp"
#include "common/params.hpp"
#include "common/paths.hpp"
#include "common/process.hpp"
#include "common/shm_segments.hpp"
#include "common/signals.hpp"
#include "common/time.hpp"
#include "components/guidance/flightplan_file.hpp"
#include "components/recorder/recording.hpp"
#include "tools/mcap/mcap_export.hpp"
#include "tools/report/report.hpp"
#include "tools/self_path.hpp"
#include "vehicle/vehicle_file.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

namespace swiftlet::launch {

namespace {

namespace fs = std::filesystem;

// --rt-chain: a component's place in the pipeline from the sensors to the motors. On one CPU
// under SCHED_FIFO, a stage that preempts the one upstream of it takes a sample through the
// chain without waiting behind older work (docs/design-notes.md, rt-chain, has the measurements).
constexpr int kLastStage = 3;
// The components that model the vehicle: each is given the run's vehicle file.
bool models_vehicle(const std::string& executable) {
  return executable == "plant" || executable == "estimator" || executable == "guidance" || executable == "attitude";
}

std::string same_file_key(const std::string& path) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(fs::absolute(resolve_deploy_path(path)), ec);
  return ec ? path : c.string();
}

// The value of `key=` in a list of key=value overrides (the last one wins), or "".
std::string assigned(const std::vector<std::string>& sets, const std::string& key) {
  std::string v;
  for (const auto& kv : sets) {
    if (kv.rfind(key + "=", 0) == 0) v = kv.substr(key.size() + 1);
  }
  return v;
}

// The scalar at a dotted key of a YAML parameter file, or "".
std::string file_value(const std::string& params_file, const std::string& key) {
  if (params_file.empty()) return {};
  YAML::Node root;
  try {
    root = YAML::LoadFile(resolve_deploy_path(params_file));
  } catch (const YAML::Exception&) {
    return {};  // the component reports its own unreadable file
  }
  const YAML::Node n = params::detail::find(root, key);
  return n.IsDefined() && n.IsScalar() ? n.Scalar() : std::string();
}

int pipeline_stage(const std::string& executable) {
  if (executable == "estimator") return 1;
  if (executable == "guidance") return 2;
  if (executable == "attitude") return kLastStage;
  return 0;  // plant and mocap: the simulated world
}

std::string timestamp() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::localtime(&t));
  return buf;
}

msg::Flightplan to_msg(const guidance::Flightplan& plan) {
  msg::Flightplan m;
  m.plan_id(plan.id);
  m.laps(plan.laps);
  m.loop_start(plan.loop_start);
  for (const auto& w : plan.waypoints) {
    msg::Waypoint x;
    x.p_W(to_array(w.p_W));
    x.speed_mps(w.speed_mps);
    x.acceptance_radius_m(w.acceptance_radius_m);
    x.heading_rad(w.heading_rad);
    x.controller(w.controller);
    m.waypoints().push_back(x);
  }
  return m;
}

struct Child {
  const ComponentSpec* spec = nullptr;
  std::unique_ptr<ChildProcess> proc;      // run as a process
  std::unique_ptr<HostedComponent> hosted;  // or on a thread of the launcher (--compose)
  bool stopping = false;      // the launcher ended it on purpose
  int restarts = 0;
  int participant_id = -1;    // of the running component; -1: probed

  bool running() const { return proc || hosted; }
  std::optional<ExitStatus> poll() { return proc ? proc->poll() : hosted->poll(); }
  ExitStatus terminate(std::chrono::milliseconds grace) {
    return proc ? proc->terminate(grace) : hosted->terminate(grace);
  }
  void reset() {
    proc.reset();
    hosted.reset();
  }
};

class Launcher {
 public:
  Launcher(Scenario scenario, LaunchOptions options) : s_(std::move(scenario)), o_(std::move(options)) {}

  int run();

 private:
  // Every component that models the vehicle flies the run's: a vehicle_file given to one of them
  // (its parameter file, the scenario's set: or --set) must be that file. Throws ParamError.
  void check_one_vehicle() const;
  // model.yaml in the run directory: the vehicle, and what each component was told to believe
  // of it (the model-error keys, 1 when not given).
  void write_model_record(const vehicle::VehicleParams& v) const;
  std::vector<std::string> argv_for(const ComponentSpec& c) const;
  void start(const ComponentSpec& c);
  void event(const std::string& kind, const std::string& detail);
  void end(const std::string& outcome, const std::string& detail);
  void watch_children();
  void tick(std::int64_t now_ns);
  void apply_fault(const Fault& f);
  bool running(const ComponentSpec* c);
  /// `swiftlet ctl` requests (real time): applied like faults, answered on param/reply.
  void take_ctl_requests();
  std::string ctl(const std::string& command, const std::string& args, bool& ok);
  void print_log_tail(const std::string& log) const;
  /// After ch's process ended: a killed or crashed one left its data-sharing segments behind.
  void remove_segments_of(const Child& ch, const ExitStatus& st);
  int finish();

  Scenario s_;
  LaunchOptions o_;
  bool lockstep_ = true;
  int domain_ = 0;
  std::string out_, logs_;
  guidance::Flightplan plan_;
  std::map<std::string, std::vector<std::string>> cli_sets_;

  std::mutex mutex_;  // children_, events_, outcome_
  std::vector<Child> children_;
  std::vector<recorder::Recording::Event> events_;
  std::string outcome_, outcome_detail_;
  std::string failed_log_;  // the log of the first component that exited unexpectedly

  Executor* executor_ = nullptr;
  LockstepFollower* follower_ = nullptr;
  std::atomic<bool> finished_{false};
  std::int64_t t_start_ns_ = -1;
  std::int64_t done_at_ns_ = -1;
  std::size_t next_fault_ = 0;
  std::vector<std::pair<std::int64_t, const ComponentSpec*>> pending_restarts_;
  struct PendingStop {
    const ComponentSpec* old;
    const ComponentSpec* replacement;
    std::chrono::steady_clock::time_point deadline;
  };
  std::vector<PendingStop> pending_stops_;  // real-time swaps waiting for the replacement
  std::map<std::string, std::unique_ptr<Subscriber<msg::Health>>> health_;  // component -> its health
  int next_participant_id_ = 1;  // the launcher is 0
  std::unique_ptr<Subscriber<msg::GuidanceStatus>> status_sub_;
  std::unique_ptr<Subscriber<msg::GroundTruth>> truth_sub_;
  std::unique_ptr<Publisher<msg::Flightplan>> plan_pub_;
  std::unique_ptr<Publisher<msg::ParamRequest>> param_pub_;
  std::unique_ptr<Subscriber<msg::ParamRequest>> ctl_sub_;
  std::unique_ptr<Publisher<msg::ParamReply>> ctl_pub_;
  std::map<std::uint64_t, msg::ParamReply> ctl_answered_;  // request_id -> reply (requests are resent)
  std::chrono::steady_clock::time_point wall_start_;
  std::chrono::steady_clock::time_point last_progress_;
  std::chrono::steady_clock::time_point first_step_wall_, last_step_wall_;  // the launcher's loop
  double last_step_t_s_ = 0.0;  // s of flight at its last step
};

std::vector<std::string> Launcher::argv_for(const ComponentSpec& c) const {
  std::vector<std::string> a = {tools::sibling_executable("swiftlet_" + c.executable), "--name", c.name, "--domain",
                                std::to_string(domain_), "--log-dir", logs_};
  if (!c.params.empty()) {
    a.push_back("--params");
    a.push_back(resolve_deploy_path(c.params));
  }
  auto set = [&](const std::string& kv) {
    a.push_back("--set");
    a.push_back(kv);
  };
  for (const auto& kv : c.set) set(kv);
  const std::string seed = std::to_string(s_.seed);
  if (models_vehicle(c.executable)) set("vehicle_file=" + resolve_deploy_path(s_.vehicle));
  if (c.executable == "plant") {
    set("imu.seed=" + seed);
  } else if (c.executable == "mocap") {
    set("mocap.seed=" + seed);
  } else if (c.executable == "guidance") {
    const bool explicit_controller =
        std::any_of(c.set.begin(), c.set.end(), [](const std::string& kv) { return kv.rfind("guidance.controller=", 0) == 0; });
    if (!explicit_controller || !o_.controller.empty()) set("guidance.controller=" + s_.controller);
  } else if (c.executable == "recorder") {
    set("file=" + out_ + "/recording.sqlite");
    std::string names = "launcher";
    for (const auto& other : s_.components) names += "," + other.name;
    set("health_of=" + names);
  }
  if (const auto it = cli_sets_.find(c.name); it != cli_sets_.end()) {
    for (const auto& kv : it->second) set(kv);
  }
  // The recorder stays under the default scheduler and free to use any CPU: it reads every
  // topic, and at real-time priority a backlog of its own could take the CPU from the loops.
  if (c.executable != "recorder") {
    if (o_.rt_priority > 0) {
      const int p = o_.rt_priority + (o_.rt_chain ? pipeline_stage(c.executable) : 0);
      a.insert(a.end(), {"--rt-priority", std::to_string(p)});
    }
    if (!o_.cpus.empty()) a.insert(a.end(), {"--cpus", o_.cpus});
  }
  if (lockstep_) {
    if (c.executable == "plant") {
      int followers = 1;  // the launcher
      for (const auto& other : s_.components) followers += other.executable != "plant" && other.start ? 1 : 0;
      a.insert(a.end(), {"--lockstep-master", std::to_string(followers)});
    } else {
      a.push_back("--lockstep");
    }
    a.insert(a.end(), {"--lockstep-timeout", std::to_string(o_.lockstep_timeout_s)});
  }
  return a;
}

void Launcher::check_one_vehicle() const {
  const std::string run = same_file_key(s_.vehicle);
  if (s_.controller == "bangbang-comp") {
    // Guidance refuses it too; saying so here spares starting the run.
    const std::string fit = vehicle::transition_fit_path(resolve_deploy_path(s_.vehicle));
    bool named = false;
    for (const auto& c : s_.components) {
      if (c.executable != "guidance") continue;
      named = named || !file_value(c.params, "transition_file").empty() || !assigned(c.set, "transition_file").empty();
      if (const auto it = cli_sets_.find(c.name); it != cli_sets_.end()) {
        named = named || !assigned(it->second, "transition_file").empty();
      }
    }
    if (!named && !fs::exists(fit)) {
      throw params::ParamError(resolve_deploy_path(s_.vehicle) + ": bangbang-comp needs this vehicle's transition fit, and " +
                               fit + " does not exist; make it with: swiftlet fit-transition --generate runs/transition "
                               "--count 300 --vehicle " + s_.vehicle + " --store (or fly --controller bangbang or pid)");
    }
  }
  for (const auto& c : s_.components) {
    if (!models_vehicle(c.executable)) continue;
    std::vector<std::pair<std::string, std::string>> given;  // (where, file)
    if (const std::string f = file_value(c.params, "vehicle_file"); !f.empty()) given.emplace_back(c.params, f);
    if (const std::string f = assigned(c.set, "vehicle_file"); !f.empty()) given.emplace_back("the scenario's set:", f);
    if (const auto it = cli_sets_.find(c.name); it != cli_sets_.end()) {
      if (const std::string f = assigned(it->second, "vehicle_file"); !f.empty()) given.emplace_back("--set", f);
    }
    for (const auto& [where, file] : given) {
      if (same_file_key(file) != run) {
        throw params::ParamError(s_.path + ": component '" + c.name + "' is given vehicle_file " + file + " (in " + where +
                                 ") but the run flies " + s_.vehicle +
                                 " (the scenario's vehicle: or --vehicle); every component of a run models the same "
                                 "vehicle: drop the component's vehicle_file or use --vehicle " + file);
      }
    }
  }
}

void Launcher::write_model_record(const vehicle::VehicleParams& v) const {
  struct Key {
    const char* component;
    const char* key;
  };
  static constexpr Key kKeys[] = {{"estimator", "model.mass_scale"},          {"estimator", "model.drag_scale"},
                                  {"guidance", "guidance.model.mass_scale"},  {"guidance", "guidance.model.drag_scale"},
                                  {"guidance", "guidance.vehicle.max_tilt_deg"}, {"attitude", "indi.effectiveness_scale"},
                                  {"attitude", "indi.max_tilt_deg"}};
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "vehicle_file" << YAML::Value << resolve_deploy_path(s_.vehicle);
  e << YAML::Key << "mass_kg" << YAML::Value << v.mass_kg;
  e << YAML::Key << "drag_coefficient_kgps" << YAML::Value << v.drag_coefficient_kgps;
  e << YAML::Key << "hover_rotor_speed_radps" << YAML::Value << v.hover_rotor_speed_radps();
  e << YAML::Key << "max_thrust_to_weight" << YAML::Value << v.max_thrust_to_weight();
  e << YAML::Key << "components" << YAML::Value << YAML::BeginMap;
  for (const auto& c : s_.components) {
    if (!models_vehicle(c.executable) || c.executable == "plant") continue;
    e << YAML::Key << c.name << YAML::Value << YAML::BeginMap;
    for (const Key& k : kKeys) {
      if (c.executable != k.component) continue;
      std::string value = file_value(c.params, k.key);
      if (const std::string a = assigned(c.set, k.key); !a.empty()) value = a;
      if (const auto it = cli_sets_.find(c.name); it != cli_sets_.end()) {
        if (const std::string a = assigned(it->second, k.key); !a.empty()) value = a;
      }
      const bool is_tilt = std::string(k.key).find("max_tilt_deg") != std::string::npos;
      e << YAML::Key << k.key << YAML::Value << (value.empty() ? (is_tilt ? "0" : "1") : value);
    }
    e << YAML::EndMap;
  }
  e << YAML::EndMap << YAML::EndMap;
  std::ofstream(out_ + "/model.yaml") << "# The run's vehicle and what each component believes of it (model-error keys;\n"
                                          "# scales are 1 and tilt limits 0 = the vehicle's unless set). docs/vehicles.md.\n"
                                       << e.c_str() << "\n";
}

void Launcher::event(const std::string& kind, const std::string& detail) {
  const std::int64_t t = executor_ && t_start_ns_ >= 0 ? executor_->now_ns() - t_start_ns_ : 0;
  std::lock_guard lock(mutex_);
  events_.push_back({t, kind, detail});
  if (!o_.quiet) std::cerr << "\rlaunch: " << kind << ": " << detail << "\033[K\n";
}

void Launcher::start(const ComponentSpec& c) {
  // Participant ids: the launcher 0, then one per component started, never reused: the peers of
  // a killed process keep its shared-memory port open until its lease expires, and a new process
  // on that port was seen not to hear from them. Past the last id, Fast DDS probes for one.
  const int participant_id = next_participant_id_ <= kMaxParticipantId ? next_participant_id_++ : -1;
  std::unique_ptr<ChildProcess> proc;
  std::unique_ptr<HostedComponent> hosted;
  if (o_.compose) {
    auto argv = argv_for(c);
    if (participant_id >= 0) argv.insert(argv.end(), {"--participant-id", std::to_string(participant_id)});
    hosted = std::make_unique<HostedComponent>(component_entry(c.executable), std::move(argv));
  } else {
    std::map<std::string, std::string> env;
    if (participant_id >= 0) env["SWIFTLET_PARTICIPANT_ID"] = std::to_string(participant_id);
    env["SWIFTLET_TRANSPORT"] = c.transport;
    proc = std::make_unique<ChildProcess>(argv_for(c), env, logs_ + "/" + c.name + ".out");
  }
  std::lock_guard lock(mutex_);
  for (auto& ch : children_) {
    if (ch.spec == &c) {
      ch.proc = std::move(proc);
      ch.hosted = std::move(hosted);
      ch.stopping = false;
      ch.participant_id = participant_id;
      return;
    }
  }
  children_.push_back(Child{&c, std::move(proc), std::move(hosted), false, 0, participant_id});
}

void Launcher::end(const std::string& outcome, const std::string& detail) {
  {
    std::lock_guard lock(mutex_);
    if (!outcome_.empty()) return;
    outcome_ = outcome;
    outcome_detail_ = detail;
  }
  event("end", outcome + (detail.empty() ? "" : ": " + detail));
  if (follower_) {
    follower_->request_stop();  // the master stops after this tick
  }
  if (executor_) executor_->stop();
}

void Launcher::watch_children() {
  while (!finished_.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::vector<std::string> failed;
    std::vector<const ComponentSpec*> restart;
    {
      std::lock_guard lock(mutex_);
      for (auto& ch : children_) {
        if (!ch.running() || ch.stopping) continue;
        if (auto st = ch.poll()) {
          const std::string log = "logs/" + ch.spec->name + (ch.hosted ? ".log" : ".out");
          const std::string what = ch.spec->name + " exited unexpectedly (" + st->describe() + "); see " + log;
          remove_segments_of(ch, *st);
          ch.reset();
          if (ch.spec->restart == "on-failure" && !lockstep_ && ch.restarts < 5) {
            ++ch.restarts;
            restart.push_back(ch.spec);
            events_.push_back({0, "component-exit", what + "; restarting"});
          } else if (lockstep_ && ch.spec->executable == "plant" && st->exited && st->code == 0) {
            // The clock master ends a lockstep run when asked to; nothing failed.
          } else {
            failed.push_back(what);
            if (failed_log_.empty()) failed_log_ = log;
          }
        }
      }
    }
    for (const auto* c : restart) start(*c);
    if (!failed.empty()) end("aborted", failed.front());
  }
}

void Launcher::apply_fault(const Fault& f) {
  const ComponentSpec* c = s_.find(f.component);
  if (f.kind == "set") {
    const auto eq = f.assignment.find('=');
    msg::ParamRequest r;
    r.stamp_ns(static_cast<std::uint64_t>(executor_->now_ns()));
    r.request_id(next_fault_);
    r.target(f.component);
    r.op(msg::PARAM_SET);
    r.key(f.assignment.substr(0, eq));
    r.value(f.assignment.substr(eq + 1));
    param_pub_->publish(r);
    event("fault", "set " + f.component + "." + f.assignment);
    return;
  }
  if (f.kind == "start") {
    event("fault", "start " + f.component);
    start(*c);
    if (follower_) follower_->announce_join(c->name);
    return;
  }
  if (f.kind == "swap") {
    event("fault", "swap " + f.component + " for " + f.to);
    const ComponentSpec* to = s_.find(f.to);
    start(*to);
    if (follower_) {
      follower_->announce_join(to->name);
    } else {
      // Real time: the old one stops once the new one is up (its first Health), so that the
      // handover gap is the ownership change, not a process start.
      pending_stops_.push_back({c, to, std::chrono::steady_clock::now() + std::chrono::seconds(10)});
      return;
    }
  } else {
    event("fault", f.kind + " " + f.component);
  }
  auto end_it = [this, c, kill = f.kind == "kill"] {
    std::lock_guard lock(mutex_);
    for (auto& ch : children_) {
      if (ch.spec != c || !ch.running()) continue;
      ch.stopping = true;
      if (kill) {  // never hosted: run() refuses kill faults with --compose
        ch.proc->kill_now();
        remove_segments_of(ch, *ch.proc->poll());
      } else {
        remove_segments_of(ch, ch.terminate(std::chrono::milliseconds(1500)));
      }
      ch.reset();
    }
  };
  // In lockstep the process ends between two ticks, after it has answered this one, so it
  // leaves the run at the same sim time every run.
  if (follower_) {
    follower_->end_after_tick(c->name, end_it);
  } else {
    end_it();
  }
  if (f.kind == "restart") {
    pending_restarts_.push_back({executor_->now_ns(), c});
  } else if (f.kind == "kill" && f.restart_after_s >= 0) {
    pending_restarts_.push_back({executor_->now_ns() + s_to_ns(f.restart_after_s), c});
  }
}

bool Launcher::running(const ComponentSpec* c) {
  std::lock_guard lock(mutex_);
  return std::any_of(children_.begin(), children_.end(), [&](const Child& ch) { return ch.spec == c && ch.running(); });
}

std::string Launcher::ctl(const std::string& command, const std::string& args, bool& ok) {
  ok = false;
  std::string names;
  for (const auto& c : s_.components) names += (names.empty() ? "" : ", ") + c.name;
  std::istringstream in(args);
  std::string a, b;
  in >> a >> b;
  const ComponentSpec* ca = s_.find(a);
  const ComponentSpec* cb = b.empty() ? nullptr : s_.find(b);
  if (!ca) return "no component '" + a + "' in scenario " + s_.name + "; allowed: " + names;
  if (command == "swap" && !cb) return "swap " + a + ": no replacement '" + b + "' in scenario " + s_.name + "; allowed: " + names;
  if (ca->executable == "plant" || ca->executable == "recorder") {
    return command + " " + a + ": the " + ca->executable + " cannot be " + (command == "start" ? "started" : "stopped") +
           " by hand; allowed: the other components";
  }
  const bool a_up = running(ca);
  Fault f;
  f.kind = command;
  f.component = a;
  if (command == "start") {
    if (a_up) return "start " + a + ": it is running already";
  } else if (!a_up) {
    return command + " " + a + ": it is not running";
  }
  if (command == "swap") {
    if (running(cb)) return "swap " + a + " " + b + ": " + b + " is running already";
    f.to = b;
  }
  apply_fault(f);
  ok = true;
  return command == "swap" ? "started " + b + "; " + a + " stops once " + b + " publishes its health"
                           : command + " " + a + ": done";
}

void Launcher::take_ctl_requests() {
  if (!ctl_sub_) return;
  ctl_sub_->drain([&](const msg::ParamRequest& r) {
    if (r.target().to_string() != "launcher") return;
    if (const auto it = ctl_answered_.find(r.request_id()); it != ctl_answered_.end()) {
      ctl_pub_->publish(it->second);  // a resent request: answer again, do not act again
      return;
    }
    msg::ParamReply reply;
    reply.stamp_ns(static_cast<std::uint64_t>(executor_->now_ns()));
    reply.request_id(r.request_id());
    reply.responder("launcher");
    reply.key(r.key());
    const std::string command = r.key().to_string();
    bool ok = false;
    std::string what;
    if (r.op() != msg::PARAM_SET || !(command == "swap" || command == "kill" || command == "stop" ||
                                      command == "start" || command == "restart")) {
      what = "launcher: '" + command + "' is no command; allowed: swap, kill, stop, start, restart";
    } else {
      what = ctl(command, r.value().to_string(), ok);
      event("ctl", command + " " + r.value().to_string() + (ok ? "" : ": refused: " + what));
    }
    reply.ok(ok);
    if (ok) {
      reply.value(what);
    } else {
      reply.message(what.substr(0, 511));
    }
    ctl_answered_[r.request_id()] = reply;
    ctl_pub_->publish(reply);
  });
}

void Launcher::tick(std::int64_t now_ns) {
  take_ctl_requests();
  const auto wall_now = std::chrono::steady_clock::now();
  if (t_start_ns_ < 0) {
    t_start_ns_ = now_ns;
    first_step_wall_ = wall_now;
    msg::Flightplan m = to_msg(plan_);
    m.stamp_ns(static_cast<std::uint64_t>(now_ns));
    plan_pub_->publish(m);
    event("flightplan", s_.flightplan + " (" + std::to_string(plan_.waypoints.size()) + " waypoints, " +
                            std::to_string(plan_.laps) + " laps)");
  }
  const double t = ns_to_s(now_ns - t_start_ns_);
  last_step_wall_ = wall_now;
  last_step_t_s_ = t;
  while (next_fault_ < s_.faults.size() && t >= s_.faults[next_fault_].at_s) apply_fault(s_.faults[next_fault_++]);
  for (auto it = pending_stops_.begin(); it != pending_stops_.end();) {
    const auto h = health_.find(it->replacement->name);
    const bool up = h != health_.end() && h->second->received() > 0;
    if (up || std::chrono::steady_clock::now() > it->deadline) {
      if (!up) event("swap", it->replacement->name + " published no health within 10 s; stopping " + it->old->name + " anyway");
      Fault stop;
      stop.kind = "stop";
      stop.component = it->old->name;
      apply_fault(stop);
      it = pending_stops_.erase(it);
    } else {
      ++it;
    }
  }
  // A restart starts on a later tick than its stop: in lockstep the old one ends only after it
  // has acknowledged this tick, and starting now would end it mid-tick.
  for (auto it = pending_restarts_.begin(); it != pending_restarts_.end();) {
    if (now_ns > it->first) {
      event("restart", it->second->name);
      start(*it->second);
      if (follower_) follower_->announce_join(it->second->name);
      it = pending_restarts_.erase(it);
    } else {
      ++it;
    }
  }

  if (const auto truth = truth_sub_->latest()) {
    const auto& p = truth->p_WB();
    for (int i = 0; i < 3; ++i) {
      if (p[static_cast<std::size_t>(i)] < s_.arena_min[i] || p[static_cast<std::size_t>(i)] > s_.arena_max[i]) {
        end("crashed", "left the arena at (" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " +
                           std::to_string(p[2]) + ") m");
        return;
      }
    }
    if (std::isfinite(truth->touchdown_speed_mps()) && truth->touchdown_speed_mps() > s_.crash_speed_mps) {
      end("crashed", "hit the ground at " + std::to_string(truth->touchdown_speed_mps()) + " m/s");
      return;
    }
  }
  const auto status = status_sub_->latest();
  if (status && status->plan_id() == plan_.id && status->flightplan_done() && done_at_ns_ < 0) {
    done_at_ns_ = now_ns;
    event("flightplan-done", "after " + std::to_string(t) + " s");
  }
  if (s_.end == "duration" && t >= s_.timeout_s) {
    end("completed", "");
    return;
  }
  if (s_.end == "flightplan" && done_at_ns_ >= 0 && ns_to_s(now_ns - done_at_ns_) >= s_.settle_s) {
    end("completed", "");
    return;
  }
  if (t >= s_.timeout_s) {
    end("timeout", "the flightplan was not done after " + std::to_string(s_.timeout_s) + " s");
    return;
  }
  const auto wall = std::chrono::steady_clock::now();
  if (!o_.quiet && wall - last_progress_ > std::chrono::milliseconds(500)) {
    last_progress_ = wall;
    const double wall_s = std::chrono::duration<double>(wall - wall_start_).count();
    char line[200];
    std::snprintf(line, sizeof line, "\rlaunch: t %6.2f s  %5.1fx real time  waypoint %u/%zu  lap %u/%u  %s\033[K", t,
                  lockstep_ && wall_s > 0 ? t / wall_s : 1.0, status ? status->waypoint_index() + 1 : 0,
                  plan_.waypoints.size(), status ? status->lap() + 1 : 0, plan_.laps,
                  status ? status->reason().c_str() : "waiting for guidance");
    std::cerr << line << std::flush;
  }
}

int Launcher::run() {
  lockstep_ = (o_.mode.empty() ? s_.mode : o_.mode) == "lockstep";
  if (!o_.controller.empty()) s_.controller = o_.controller;
  if (o_.seed) s_.seed = *o_.seed;
  if (!o_.vehicle.empty()) s_.vehicle = o_.vehicle;
  const vehicle::VehicleParams vehicle = vehicle::load_vehicle_file(resolve_deploy_path(s_.vehicle));
  for (const auto& kv : o_.set) {
    const auto dot = kv.find('.');
    const auto eq = kv.find('=');
    if (dot == std::string::npos || eq == std::string::npos || dot > eq) {
      throw params::ParamError("--set '" + kv + "' is not of the form component.key=value");
    }
    const std::string comp = kv.substr(0, dot);
    if (!s_.find(comp)) throw params::ParamError("--set '" + kv + "': the scenario has no component '" + comp + "'");
    cli_sets_[comp].push_back(kv.substr(dot + 1));
  }
  check_one_vehicle();
  if (o_.rt_chain && !(o_.rt_priority >= 1 && o_.rt_priority <= 99 - kLastStage)) {
    throw params::ParamError("--rt-chain needs --rt-priority N with N in [1, " + std::to_string(99 - kLastStage) +
                             "] (attitude runs at N+" + std::to_string(kLastStage) + "); got " +
                             std::to_string(o_.rt_priority));
  }
  if (o_.compose) {
    // Fast DDS 2.9 between participants of one process, in real time: delivering discovery and
    // liveliness intra-process, two components' 25 ms liveliness assertions deadlocked each
    // other (gdb: each event thread in WLPListener waiting for the other's mutex); delivering
    // them by the transports instead, a writer delivered to a reader deleted a moment before
    // (SIGSEGV in StatelessWriter::intraprocess_delivery, 1 run in 4 as the run ended).
    // Lockstep's profiles assert no liveliness, and its components end between ticks.
    if (!lockstep_) {
      throw params::ParamError("--compose runs lockstep only; a real-time run needs processes (drop --compose)");
    }
    for (const auto& f : s_.faults) {
      if (f.kind == "kill") {
        throw params::ParamError(s_.path + ": a kill fault on '" + f.component +
                                 "' needs a process to kill; run without --compose");
      }
    }
  }
  if (lockstep_) {
    for (const auto& f : s_.faults) {
      const ComponentSpec* c = s_.find(f.component);
      if (f.kind != "set" && c && c->executable == "plant") {
        throw params::ParamError(s_.path + ": a " + f.kind + " fault on '" + f.component +
                                 "': in lockstep the plant is the clock master and cannot leave the run; use --realtime");
      }
    }
  }
  if (!s_.find("recorder")) {
    s_.components.push_back(ComponentSpec{"recorder", "recorder", "", {}, true, "never", s_.transport});
  }
  plan_ = guidance::load_flightplan(resolve_deploy_path(s_.flightplan));
  if (o_.domain >= 0) {
    domain_ = o_.domain;
  } else {
    // Launches started side by side get different domains, all clear of the ephemeral ports.
    const auto eph = ephemeral_ports();
    const int clear = eph ? highest_clear_domain(*eph) : 232;
    domain_ = domain_from_env(clear >= 1 ? 1 + static_cast<int>(getpid() % clear) : 0);
  }
  out_ = o_.out_dir.empty() ? deploy_dir() + "/../runs/" + s_.name + "-" + s_.controller + "-" + timestamp() : o_.out_dir;
  out_ = fs::absolute(out_).lexically_normal().string();
  logs_ = out_ + "/logs";
  fs::create_directories(logs_);
  fs::remove(out_ + "/recording.sqlite");
  fs::remove(out_ + "/recording.sqlite-wal");
  fs::remove(out_ + "/recording.sqlite-shm");
  fs::copy_file(s_.path, out_ + "/scenario.yaml", fs::copy_options::overwrite_existing);
  fs::copy_file(resolve_deploy_path(s_.vehicle), out_ + "/vehicle.yaml", fs::copy_options::overwrite_existing);
  write_model_record(vehicle);
  if (!o_.quiet) {
    std::cerr << "launch: " << s_.name << " (" << (lockstep_ ? "lockstep" : "real time")
              << (o_.compose ? ", composed in one process" : "") << ", " << s_.controller
              << ", seed " << s_.seed << ") on DDS domain " << domain_ << " -> " << report::display_path(out_) << "\n";
  }

  std::unique_ptr<Executor> executor;
  std::mutex signal_mutex;
  ShutdownSignals signals([&](int) {
    std::lock_guard lock(signal_mutex);
    end("interrupted", "SIGINT/SIGTERM to the launcher");
  });
  {
    Node node(NodeOptions{"launcher", domain_, "", 0, /*data_sharing=*/!o_.compose});
    if (lockstep_) {
      LockstepOptions lo;
      lo.timeout = std::chrono::nanoseconds(s_to_ns(o_.lockstep_timeout_s));
      // Kill, stop, restart and swap faults end a component after its ack. Watching every
      // follower's ack costs a delivery per follower and tick, so only where one is due.
      lo.observe_acks = std::any_of(s_.faults.begin(), s_.faults.end(), [](const Fault& f) {
        return f.kind == "kill" || f.kind == "stop" || f.kind == "restart" || f.kind == "swap";
      });
      auto f = std::make_unique<LockstepFollower>(node, lo);
      follower_ = f.get();
      executor = std::move(f);
    } else {
      executor = std::make_unique<RealTimeExecutor>();
    }
    node.set_gated(lockstep_);
    status_sub_ = node.subscriber<msg::GuidanceStatus>(topics::kGuidanceStatus, "sensor", 0);
    truth_sub_ = node.subscriber<msg::GroundTruth>(topics::kTruth, "sensor", 0);
    plan_pub_ = node.publisher<msg::Flightplan>(topics::kFlightplan, "state");
    param_pub_ = node.publisher<msg::ParamRequest>(topics::kParamRequest, "service");
    if (!lockstep_) {
      // In lockstep the set of participants changes only at the ticks the scenario names.
      ctl_sub_ = node.subscriber<msg::ParamRequest>(topics::kParamRequest, "service", 32);
      ctl_pub_ = node.publisher<msg::ParamReply>(topics::kParamReply, "service");
    }
    for (const auto& c : s_.components) health_[c.name] = node.subscriber<msg::Health>(topics::health(c.name), "health", 0);
    {
      std::lock_guard lock(signal_mutex);
      executor_ = executor.get();
    }
    wall_start_ = std::chrono::steady_clock::now();
    for (const auto& c : s_.components) {
      if (c.start) start(c);
    }
    std::thread watchdog([this] { watch_children(); });
    bool discovered = lockstep_;  // the clock master waits for every follower itself
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!discovered && outcome_.empty() && std::chrono::steady_clock::now() < deadline) {
      discovered = std::all_of(s_.components.begin(), s_.components.end(),
                               [&](const ComponentSpec& c) { return !c.start || health_.at(c.name)->received() > 0; });
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (!discovered && outcome_.empty()) end("aborted", "not every component published its health within 30 s");
    if (outcome_.empty()) {
      executor->add_periodic("launcher", 50.0, [this](std::int64_t t) { tick(t); });
      try {
        executor->spin();
      } catch (const std::exception& e) {
        end("aborted", e.what());
      }
    }
    if (!o_.quiet) std::cerr << "\n";
    {
      std::lock_guard lock(mutex_);
      for (auto& ch : children_) ch.stopping = true;
    }
    finished_.store(true);
    watchdog.join();
    {
      std::lock_guard lock(signal_mutex);
      executor_ = nullptr;
    }
    status_sub_.reset();
    truth_sub_.reset();
    plan_pub_.reset();
    param_pub_.reset();
    ctl_sub_.reset();
    ctl_pub_.reset();
    health_.clear();
    executor.reset();  // its clock reader and writer belong to the node
    follower_ = nullptr;
  }
  // Every component is told to stop at once, so none waits on another's clock; stragglers that
  // are processes get SIGKILL.
  {
    std::lock_guard lock(mutex_);
    for (auto& ch : children_) {
      if (ch.proc && !ch.proc->poll()) ::kill(ch.proc->pid(), SIGTERM);
      if (ch.hosted) ch.hosted->request_stop();
    }
    for (auto& ch : children_) {
      if (!ch.running()) continue;
      const ExitStatus st = ch.terminate(std::chrono::milliseconds(3000));
      if (!(st.exited && st.code == 0)) {
        events_.push_back({0, "component-exit", ch.spec->name + " ended with " + st.describe()});
      }
      remove_segments_of(ch, st);
      ch.reset();
    }
  }
  if (!failed_log_.empty()) print_log_tail(failed_log_);
  return finish();
}

void Launcher::print_log_tail(const std::string& log) const {
  // Test runs and CI keep only what the launcher prints, so the cause of an abort is shown here.
  constexpr std::size_t kLines = 20;
  std::ifstream in(out_ + "/" + log);
  std::vector<std::string> tail;
  for (std::string line; std::getline(in, line);) {
    tail.push_back(std::move(line));
    if (tail.size() > kLines) tail.erase(tail.begin());
  }
  std::cerr << "launch: the last " << tail.size() << " lines of " << log << ":\n";
  for (const auto& line : tail) std::cerr << "  | " << line << "\n";
}

void Launcher::remove_segments_of(const Child& ch, const ExitStatus& st) {
  if (st.exited || ch.participant_id < 0 || !ch.proc) return;  // hosted ones end by returning
  remove_data_sharing_segments(ch.proc->pid(), ch.participant_id);
}

// record.mcap: recording.mcap beside recording.sqlite, after metrics.json (which it attaches).
// A run whose MCAP file could not be written completely does not succeed.
int write_recording_mcap(const std::string& out, int rc) {
  const auto r = mcap::export_run(out, out + "/recording.mcap");
  for (const auto& p : r.problems) std::cerr << "launch: recording.mcap: " << p << "\n";
  return r.problems.empty() || rc != 0 ? rc : 1;
}

int Launcher::finish() {
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  const std::string db = out_ + "/recording.sqlite";
  if (!fs::exists(db)) {
    std::cerr << "launch: no recording was written (" << db << "): " << outcome_ << " " << outcome_detail_ << "\n";
    std::ofstream(out_ + "/metrics.json") << nlohmann::json{{"outcome", outcome_.empty() ? "aborted" : outcome_},
                                                              {"outcome_detail", outcome_detail_}}
                                                 .dump(2)
                                          << "\n";
    return 1;
  }
  {
    recorder::Recording rec(db, recorder::Recording::Mode::ReadWrite);
    rec.set_meta("scenario", s_.name);
    rec.set_meta("mode", lockstep_ ? "lockstep" : "realtime");
    rec.set_meta("deployment", o_.compose ? "composed" : "processes");
    rec.set_meta("controller", s_.controller);
    rec.set_meta("seed", std::to_string(s_.seed));
    rec.set_meta("outcome", outcome_.empty() ? "aborted" : outcome_);
    rec.set_meta("outcome_detail", outcome_detail_);
    rec.set_meta("wall_time_s", std::to_string(wall_s));
    rec.set_meta("stepping_wall_s",
                 std::to_string(std::chrono::duration<double>(last_step_wall_ - first_step_wall_).count()));
    rec.set_meta("stepping_sim_s", std::to_string(last_step_t_s_));
    rec.set_meta("flightplan", s_.flightplan);
    for (const auto& e : events_) rec.add_event(e.t_ns, e.kind, e.detail);
  }
  const int rc = report::finish_run(out_, s_, o_.quiet, o_.report);
  return s_.record_mcap ? write_recording_mcap(out_, rc) : rc;
}

}  // namespace

int run_launch(const LaunchOptions& options) {
  try {
    Scenario s = load_scenario(resolve_deploy_path(options.scenario));
    if (!options.compose) {
      if (const std::string e = shm_space_error(); !e.empty()) {
        std::cerr << "launch: " << e << "\n";
        return params::kParamErrorExitCode;
      }
    }
    return Launcher(std::move(s), options).run();
  } catch (const params::ParamError& e) {
    std::cerr << "launch: " << e.what() << "\n";
    return params::kParamErrorExitCode;
  } catch (const std::exception& e) {
    std::cerr << "launch: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace swiftlet::launch
