#include "tools/launch/run_supervisor.hpp"

#include "common/shm_segments.hpp"
#include "common/time.hpp"

#include <signal.h>
#include <spawn.h>
#include <unistd.h>
#include <sys/wait.h>

#include <algorithm>
#include <sstream>

namespace swiftlet::launch {

struct RunSupervisor::Child {
  const PlannedComponent* component = nullptr;
  std::unique_ptr<ChildProcess> proc;       // run as a process
  std::unique_ptr<HostedComponent> hosted;  // or on a thread of the launcher (--compose)
  bool stopping = false;                    // the launcher ended it on purpose
  int restarts = 0;
  int participant_id = -1;                  // of the running component; -1: probed

  bool running() const { return proc || hosted; }
  std::optional<ExitStatus> poll() { return proc ? proc->poll() : hosted->poll(); }
  ExitStatus terminate(std::chrono::milliseconds grace) { return proc ? proc->terminate(grace) : hosted->terminate(grace); }
  /// After the process ended: a killed or crashed one left its data-sharing segments behind, and
  /// so did one that ended without its destructors (an AddressSanitizer report is an _exit(1)).
  /// A process that closed its participant left none, and there is nothing to remove.
  void remove_segments() const {
    if (participant_id < 0 || !proc) return;  // hosted ones end by returning
    remove_data_sharing_segments(proc->pid(), participant_id);
  }
  void reset() {
    proc.reset();
    hosted.reset();
  }
};

namespace {

// `ip -n GROUND link set LINK up|down`: the hosts' link, from the ground's end. Waited for, so
// that the fault's event is written after the link changed; "" or why it failed.
std::string set_link(const Hosts& hosts, const char* state) {
  std::vector<std::string> args = {ip_executable(), "-n", hosts.ground, "link", "set", hosts.link, state};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return "cannot start " + args[0];
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return "ip -n " + hosts.ground + " link set " + hosts.link + " " + state + " failed";
  }
  return {};
}

}  // namespace

RunSupervisor::RunSupervisor(const RunPlan& plan, RunEvents& events, std::function<void(const std::string&)> on_failure)
    : plan_(plan), events_(events), on_failure_(std::move(on_failure)) {}

RunSupervisor::~RunSupervisor() {
  finished_.store(true);
  if (watchdog_.joinable()) watchdog_.join();
}

void RunSupervisor::attach(const Executor& executor, LockstepFollower* follower, Publisher<msg::ParamRequest>& param_pub,
                           std::function<bool(const std::string&)> is_up) {
  executor_ = &executor;
  follower_ = follower;
  param_pub_ = &param_pub;
  is_up_ = std::move(is_up);
}

void RunSupervisor::detach() {
  executor_ = nullptr;
  follower_ = nullptr;
  param_pub_ = nullptr;
  is_up_ = nullptr;
}

void RunSupervisor::start_all() {
  // Clients ping the server until it answers, so the components need not wait for it.
  if (!plan_.discovery_argv.empty()) {
    discovery_server_ = std::make_unique<ChildProcess>(plan_.discovery_argv, std::map<std::string, std::string>{},
                                                       plan_.logs_dir + "/discovery-server.out");
    events_.add("discovery", "Fast DDS discovery server on " + plan_.scenario.discovery_server);
  }
  for (const auto& c : plan_.components) {
    if (c.spec.start) start(c);
  }
  watchdog_ = std::thread([this] { watch(); });
}

void RunSupervisor::start(const PlannedComponent& c) {
  // Participant ids: the launcher 0, then one per component started, never reused: the peers of
  // a killed process keep its shared-memory port open until its lease expires, and a new process
  // on that port was seen not to hear from them. Past the last id, Fast DDS probes for one.
  const int participant_id = next_participant_id_ <= kMaxParticipantId ? next_participant_id_++ : -1;
  std::unique_ptr<ChildProcess> proc;
  std::unique_ptr<HostedComponent> hosted;
  std::vector<std::string> argv = c.argv;
  if (plan_.compose) {
    if (participant_id >= 0) argv.insert(argv.end(), {"--participant-id", std::to_string(participant_id)});
    hosted = std::make_unique<HostedComponent>(component_entry(c.spec.executable), std::move(argv));
  } else {
    std::map<std::string, std::string> env = c.env;
    if (participant_id >= 0) env["SWIFTLET_PARTICIPANT_ID"] = std::to_string(participant_id);
    proc = std::make_unique<ChildProcess>(argv, env, plan_.logs_dir + "/" + c.spec.name + ".out");
  }
  std::lock_guard lock(mutex_);
  for (auto& ch : children_) {
    if (ch->component == &c) {
      ch->proc = std::move(proc);
      ch->hosted = std::move(hosted);
      ch->stopping = false;
      ch->participant_id = participant_id;
      return;
    }
  }
  children_.push_back(std::make_unique<Child>(Child{&c, std::move(proc), std::move(hosted), false, 0, participant_id}));
}

void RunSupervisor::watch() {
  while (!finished_.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::vector<std::string> failed;
    std::vector<const PlannedComponent*> restart;
    {
      std::lock_guard lock(mutex_);
      for (auto& ch : children_) {
        if (!ch->running() || ch->stopping) continue;
        const auto st = ch->poll();
        if (!st) continue;
        const ComponentSpec& spec = ch->component->spec;
        const std::string log = "logs/" + spec.name + (ch->hosted ? ".log" : ".out");
        const std::string what = spec.name + " exited unexpectedly (" + st->describe() + "); see " + log;
        ch->remove_segments();
        ch->reset();
        if (spec.restart == "on-failure" && !plan_.lockstep && ch->restarts < 5) {
          ++ch->restarts;
          restart.push_back(ch->component);
          events_.note("component-exit", what + "; restarting");
        } else if (plan_.lockstep && ch->component->role->clock_master && st->exited && st->code == 0) {
          // The clock master ends a lockstep run when asked to; nothing failed.
        } else {
          failed.push_back(what);
          if (failed_log_.empty()) failed_log_ = log;
        }
      }
    }
    for (const auto* c : restart) start(*c);
    if (!failed.empty()) on_failure_(failed.front());
  }
}

void RunSupervisor::end_component(const PlannedComponent* c, bool kill) {
  std::lock_guard lock(mutex_);
  for (auto& ch : children_) {
    if (ch->component != c || !ch->running()) continue;
    ch->stopping = true;
    if (kill) {  // never hosted: the run plan refuses kill faults with --compose
      ch->proc->kill_now();
      ch->remove_segments();
    } else {
      ch->terminate(std::chrono::milliseconds(1500));
      ch->remove_segments();
    }
    ch->reset();
  }
}

void RunSupervisor::restart_now(const PlannedComponent& c, const std::string& why) {
  events_.add("restart", c.spec.name + ": " + why);
  end_component(&c, false);
  start(c);
}

void RunSupervisor::apply_fault(const Fault& f) {
  const PlannedComponent* c = plan_.find(f.component);
  if (f.kind == "link_down") {
    const std::string error = set_link(plan_.scenario.hosts, "down");
    events_.add("fault", "link " + plan_.scenario.hosts.link + " down for " + std::to_string(f.link_down_s) + " s" +
                             (error.empty() ? "" : ": " + error));
    pending_link_ups_.push_back(executor_->now_ns() + s_to_ns(f.link_down_s));
    return;
  }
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
    events_.add("fault", "set " + f.component + "." + f.assignment);
    return;
  }
  if (f.kind == "start") {
    events_.add("fault", "start " + f.component);
    start(*c);
    if (follower_) follower_->announce_join(c->spec.name);
    return;
  }
  if (f.kind == "swap") {
    events_.add("fault", "swap " + f.component + " for " + f.to);
    const PlannedComponent* to = plan_.find(f.to);
    start(*to);
    if (follower_) {
      follower_->announce_join(to->spec.name);
    } else {
      // Real time: the old one stops once the new one is up (its first Health), so that the
      // handover gap is the ownership change, not a process start.
      pending_stops_.push_back({c, to, std::chrono::steady_clock::now() + std::chrono::seconds(10)});
      return;
    }
  } else {
    events_.add("fault", f.kind + " " + f.component);
  }
  // In lockstep the process ends between two ticks, after it has answered this one, so it
  // leaves the run at the same sim time every run.
  const bool kill = f.kind == "kill";
  if (follower_) {
    follower_->end_after_tick(c->spec.name, [this, c, kill] { end_component(c, kill); });
  } else {
    end_component(c, kill);
  }
  if (f.kind == "restart") {
    pending_restarts_.push_back({executor_->now_ns(), c});
  } else if (kill && f.restart_after_s >= 0) {
    pending_restarts_.push_back({executor_->now_ns() + s_to_ns(f.restart_after_s), c});
  }
}

void RunSupervisor::step(std::int64_t now_ns, double t_s) {
  const auto& faults = plan_.scenario.faults;
  while (next_fault_ < faults.size() && t_s >= faults[next_fault_].at_s) apply_fault(faults[next_fault_++]);
  for (auto it = pending_stops_.begin(); it != pending_stops_.end();) {
    const bool up = is_up_(it->replacement->spec.name);
    if (up || std::chrono::steady_clock::now() > it->deadline) {
      if (!up) {
        events_.add("swap", it->replacement->spec.name + " published no health within 10 s; stopping " +
                                it->old->spec.name + " anyway");
      }
      Fault stop;
      stop.kind = "stop";
      stop.component = it->old->spec.name;
      apply_fault(stop);
      it = pending_stops_.erase(it);
    } else {
      ++it;
    }
  }
  for (auto it = pending_link_ups_.begin(); it != pending_link_ups_.end();) {
    if (now_ns >= *it) {
      const std::string error = set_link(plan_.scenario.hosts, "up");
      events_.add("link", plan_.scenario.hosts.link + " up" + (error.empty() ? "" : ": " + error));
      it = pending_link_ups_.erase(it);
    } else {
      ++it;
    }
  }
  // A restart starts on a later tick than its stop: in lockstep the old one ends only after it
  // has acknowledged this tick, and starting now would end it mid-tick.
  for (auto it = pending_restarts_.begin(); it != pending_restarts_.end();) {
    if (now_ns > it->first) {
      events_.add("restart", it->second->spec.name);
      start(*it->second);
      if (follower_) follower_->announce_join(it->second->spec.name);
      it = pending_restarts_.erase(it);
    } else {
      ++it;
    }
  }
}

bool RunSupervisor::running(const PlannedComponent* c) {
  std::lock_guard lock(mutex_);
  return std::any_of(children_.begin(), children_.end(), [&](const auto& ch) { return ch->component == c && ch->running(); });
}

std::string RunSupervisor::request(const std::string& command, const std::string& args, bool& ok) {
  ok = false;
  const Scenario& s = plan_.scenario;
  std::string names;
  for (const auto& c : plan_.components) names += (names.empty() ? "" : ", ") + c.spec.name;
  std::istringstream in(args);
  std::string a, b;
  in >> a >> b;
  const PlannedComponent* ca = plan_.find(a);
  const PlannedComponent* cb = b.empty() ? nullptr : plan_.find(b);
  if (!ca) return "no component '" + a + "' in scenario " + s.name + "; allowed: " + names;
  if (command == "swap" && !cb) return "swap " + a + ": no replacement '" + b + "' in scenario " + s.name + "; allowed: " + names;
  if (!ca->role->by_hand) {
    return command + " " + a + ": the " + ca->spec.executable + " cannot be " + (command == "start" ? "started" : "stopped") +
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

void RunSupervisor::stop_watching() {
  {
    std::lock_guard lock(mutex_);
    for (auto& ch : children_) ch->stopping = true;
  }
  finished_.store(true);
  if (watchdog_.joinable()) watchdog_.join();
}

void RunSupervisor::end_all() {
  stop_watching();
  // A run that ends while the link is down leaves it up, as it found it.
  if (!pending_link_ups_.empty()) {
    set_link(plan_.scenario.hosts, "up");
    pending_link_ups_.clear();
  }
  std::lock_guard lock(mutex_);
  for (auto& ch : children_) {
    if (ch->proc && !ch->proc->poll()) ::kill(ch->proc->pid(), SIGTERM);
    if (ch->hosted) ch->hosted->request_stop();
  }
  for (auto& ch : children_) {
    if (!ch->running()) continue;
    const ExitStatus st = ch->terminate(std::chrono::milliseconds(3000));
    if (!(st.exited && st.code == 0)) events_.note("component-exit", ch->component->spec.name + " ended with " + st.describe());
    ch->remove_segments();
    ch->reset();
  }
  if (discovery_server_) discovery_server_->terminate(std::chrono::milliseconds(3000));
  discovery_server_.reset();
}

std::string RunSupervisor::failed_log() const {
  std::lock_guard lock(mutex_);
  return failed_log_;
}

}  // namespace swiftlet::launch
