#include "tools/launch/run_plan.hpp"

#include "common/dds_node.hpp"
#include "common/dds_security.hpp"
#include "common/domain_ports.hpp"
#include "common/params.hpp"
#include "common/paths.hpp"
#include "common/tick_board.hpp"
#include "components/guidance/flightplan_file.hpp"
#include "tools/launch/flightplan_limits.hpp"
#include "tools/self_path.hpp"
#include "vehicle/vehicle_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <initializer_list>
#include <ctime>
#include <filesystem>

namespace swiftlet::launch {
namespace {

namespace fs = std::filesystem;
using params::ParamError;

// --rt-chain stages: on one CPU under SCHED_FIFO, a stage that preempts the one upstream of it
// takes a sample through the chain without waiting behind older work (docs/design-notes.md,
// rt-chain, has the measurements). The recorder stays under the default scheduler and free to
// use any CPU: it reads every topic, and at real-time priority a backlog of its own could take
// the CPU from the loops.
constexpr ExecutableRole kRoles[] = {
    // executable  vehicle seed_key      stage               clock  by_hand rt     control records
    {"plant",      true,   "imu.seed",   0,                  true,  false,  true,  false,  false},
    {"mocap",      false,  "mocap.seed", 0,                  false, true,   true,  false,  false},
    {"natnet",     false,  nullptr,      0,                  false, true,   true,  false,  false},
    {"estimator",  true,   nullptr,      1,                  false, true,   true,  false,  false},
    {"guidance",   true,   nullptr,      2,                  false, true,   true,  true,   false},
    {"attitude",   true,   nullptr,      kLastPipelineStage, false, true,   true,  false,  false},
    {"recorder",   false,  nullptr,      0,                  false, false,  false, false,  true},
};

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

// Whether a YAML parameter file sets a (dotted) key, of any type.
bool file_sets(const std::string& params_file, const std::string& key) {
  if (params_file.empty()) return false;
  try {
    return params::detail::find(YAML::LoadFile(resolve_deploy_path(params_file)), key).IsDefined();
  } catch (const YAML::Exception&) {
    return false;  // the component reports its own unreadable file
  }
}

std::string yaml_list(const double (&v)[3]) {
  return "[" + params::detail::fmt(v[0]) + ", " + params::detail::fmt(v[1]) + ", " + params::detail::fmt(v[2]) + "]";
}

std::string timestamp() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::localtime(&t));
  return buf;
}

void apply_options(Scenario& s, RunPlan& plan, const LaunchOptions& o) {
  plan.lockstep = (o.mode.empty() ? s.mode : o.mode) == "lockstep";
  plan.compose = o.compose;
  plan.inproc = o.inproc;
  if (!o.controller.empty()) s.controller = o.controller;
  if (o.seed) s.seed = *o.seed;
  if (!o.vehicle.empty()) s.vehicle = o.vehicle;
  for (const auto& kv : o.set) {
    const auto dot = kv.find('.');
    const auto eq = kv.find('=');
    if (dot == std::string::npos || eq == std::string::npos || dot > eq) {
      throw ParamError("--set '" + kv + "' is not of the form component.key=value");
    }
    const std::string comp = kv.substr(0, dot);
    if (!s.find(comp)) throw ParamError("--set '" + kv + "': the scenario has no component '" + comp + "'");
    plan.cli_sets[comp].push_back(kv.substr(dot + 1));
  }
}

// Guidance refuses bangbang-comp without the vehicle's fit too; saying so here spares starting the run.
void check_transition_fit(const RunPlan& plan) {
  const Scenario& s = plan.scenario;
  if (s.controller != "bangbang-comp") return;
  const std::string fit = vehicle::transition_fit_path(resolve_deploy_path(s.vehicle));
  bool named = false;
  for (const auto& c : s.components) {
    if (role_of(c.executable)->flies_controller) named = named || !plan.configured(c, "transition_file").empty();
  }
  if (!named && !fs::exists(fit)) {
    throw ParamError(resolve_deploy_path(s.vehicle) + ": bangbang-comp needs this vehicle's transition fit, and " + fit +
                     " does not exist; make it with: swiftlet fit-transition --generate runs/transition "
                     "--count 300 --vehicle " + s.vehicle + " --store (or fly --controller bangbang or pid)");
  }
}

// A PID tuning file named for guidance must exist (guidance refuses it too).
void check_pid_file(const RunPlan& plan) {
  for (const auto& c : plan.scenario.components) {
    if (!role_of(c.executable)->flies_controller) continue;
    const std::string named = plan.configured(c, "pid_file");
    if (!named.empty() && !fs::exists(resolve_deploy_path(named))) {
      throw ParamError("component '" + c.name + "': key 'pid_file': " + resolve_deploy_path(named) +
                       " does not exist; allowed: a PID tuning file, e.g. made by swiftlet tune-pid --vehicle " +
                       plan.scenario.vehicle + " -o FILE");
    }
  }
}

// Every component that models the vehicle flies the run's: a vehicle_file given to one of them
// (its parameter file, the scenario's set: or --set) must be that file.
void check_one_vehicle(const RunPlan& plan) {
  const Scenario& s = plan.scenario;
  const std::string run = same_file_key(s.vehicle);
  for (const auto& c : s.components) {
    if (!role_of(c.executable)->models_vehicle) continue;
    std::vector<std::pair<std::string, std::string>> given;  // (where, file)
    if (const std::string f = file_value(c.params, "vehicle_file"); !f.empty()) given.emplace_back(c.params, f);
    if (const std::string f = assigned(c.set, "vehicle_file"); !f.empty()) given.emplace_back("the scenario's set:", f);
    if (const auto it = plan.cli_sets.find(c.name); it != plan.cli_sets.end()) {
      if (const std::string f = assigned(it->second, "vehicle_file"); !f.empty()) given.emplace_back("--set", f);
    }
    for (const auto& [where, file] : given) {
      if (same_file_key(file) != run) {
        throw ParamError(s.path + ": component '" + c.name + "' is given vehicle_file " + file + " (in " + where +
                         ") but the run flies " + s.vehicle +
                         " (the scenario's vehicle: or --vehicle); every component of a run models the same "
                         "vehicle: drop the component's vehicle_file or use --vehicle " + file);
      }
    }
  }
}

// A split run (the scenario's hosts:) puts processes in network namespaces: real time, processes
// and namespaces that exist. Lockstep is refused: its barrier is reliable DDS delivery on one
// host, and over a network hop every tick would wait a round trip, so the run would no longer
// say anything about the link (docs/hosts.md, Lockstep).
void check_hosts(const RunPlan& plan) {
  const Scenario& s = plan.scenario;
  if (!s.hosts.split()) return;
  if (plan.compose) throw ParamError(s.path + ": hosts: a run on two hosts needs processes; drop --compose");
  if (plan.lockstep) {
    throw ParamError(s.path + ": hosts: a run on two hosts runs in real time only (lockstep has no barrier across a "
                     "network hop, docs/hosts.md); use --realtime");
  }
  if (ip_executable().empty()) throw ParamError(s.path + ": hosts: the ip tool (iproute2) is not installed");
  for (const auto& [key, ns] : {std::pair{"ground", s.hosts.ground}, std::pair{"vehicle", s.hosts.vehicle}}) {
    if (!fs::exists(netns_dir() + "/" + ns)) {
      throw ParamError(s.path + ": hosts." + key + ": network namespace '" + ns + "' does not exist (no " +
                       netns_dir() + "/" + ns + "); allowed: a namespace of ip netns list, made with ip netns add");
    }
  }
}

void check_options(const RunPlan& plan, const LaunchOptions& o) {
  const Scenario& s = plan.scenario;
  if (o.rt_chain && !(o.rt_priority >= 1 && o.rt_priority <= 99 - kLastPipelineStage)) {
    throw ParamError("--rt-chain needs --rt-priority N with N in [1, " + std::to_string(99 - kLastPipelineStage) +
                     "] (attitude runs at N+" + std::to_string(kLastPipelineStage) + "); got " +
                     std::to_string(o.rt_priority));
  }
  if (plan.compose) {
    // Fast DDS 2.9 between participants of one process, in real time: delivering discovery and
    // liveliness intra-process, two components' 25 ms liveliness assertions deadlocked each
    // other (gdb: each event thread in WLPListener waiting for the other's mutex); delivering
    // them by the transports instead, a writer delivered to a reader deleted a moment before
    // (SIGSEGV in StatelessWriter::intraprocess_delivery, 1 run in 4 as the run ended).
    // Lockstep's profiles assert no liveliness, and its components end between ticks.
    if (!plan.lockstep) throw ParamError("--compose runs lockstep only; a real-time run needs processes (drop --compose)");
    for (const auto& f : s.faults) {
      if (f.kind == "kill") {
        throw ParamError(s.path + ": a kill fault on '" + f.component + "' needs a process to kill; run without --compose");
      }
    }
  }
  if (plan.lockstep) {
    // A UDP hop has no lockstep barrier: nothing would tell the clock that a frame sent in one
    // tick was read before the next (docs/natnet.md, Lockstep).
    for (const auto& c : s.components) {
      if (c.executable == "natnet" || (c.executable == "mocap" && plan.configured(c, "output") == "natnet")) {
        throw ParamError(s.path + ": components." + c.name +
                         ": the NatNet path runs in real time only (a UDP hop has no lockstep barrier); use --realtime");
      }
    }
    for (const auto& f : s.faults) {
      const ComponentSpec* c = s.find(f.component);
      if (f.kind != "set" && c && role_of(c->executable)->clock_master) {
        throw ParamError(s.path + ": a " + f.kind + " fault on '" + f.component +
                         "': in lockstep the plant is the clock master and cannot leave the run; use --realtime");
      }
    }
  }
}

// The one place where a component's command line and environment are computed.
PlannedComponent plan_component(const ComponentSpec& c, const RunPlan& plan, const LaunchOptions& o) {
  const Scenario& s = plan.scenario;
  PlannedComponent pc;
  pc.spec = c;
  pc.role = role_of(c.executable);
  std::vector<std::string>& a = pc.argv;
  if (s.hosts.split()) a = {ip_executable(), "netns", "exec", s.hosts.netns_of(c.host)};
  a.insert(a.end(), {tools::sibling_executable("swiftlet_" + c.executable), "--name", c.name, "--domain",
                     std::to_string(plan.domain), "--log-dir", plan.logs_dir});
  if (!c.params.empty()) {
    a.push_back("--params");
    a.push_back(resolve_deploy_path(c.params));
  }
  auto set = [&](const std::string& kv) {
    a.push_back("--set");
    a.push_back(kv);
  };
  if (pc.role->flies_controller) {
    // The arena is guidance's geofence unless its parameter file names one; set: and --set come after.
    for (const auto& [key, corner] : {std::pair{"geofence.min_m", &s.arena_min}, std::pair{"geofence.max_m", &s.arena_max}}) {
      if (!file_sets(c.params, key)) set(std::string(key) + "=" + yaml_list(*corner));
    }
  }
  for (const auto& kv : c.set) set(kv);
  if (pc.role->models_vehicle) set("vehicle_file=" + resolve_deploy_path(s.vehicle));
  if (pc.role->seed_key) set(std::string(pc.role->seed_key) + "=" + std::to_string(s.seed));
  if (pc.role->flies_controller) {
    // The scenario's (or --controller's) controller, unless the scenario gives this guidance its own.
    const bool own = std::any_of(c.set.begin(), c.set.end(),
                                 [](const std::string& kv) { return kv.rfind("guidance.controller=", 0) == 0; });
    if (!own || !o.controller.empty()) set("guidance.controller=" + s.controller);
  } else if (pc.role->records) {
    set("file=" + plan.out_dir + "/recording.sqlite");
    std::string names = "launcher";
    for (const auto& other : s.components) names += "," + other.name;
    set("health_of=" + names);
  }
  if (const auto it = plan.cli_sets.find(c.name); it != plan.cli_sets.end()) {
    for (const auto& kv : it->second) set(kv);
  }
  if (!plan.keystore.empty()) a.insert(a.end(), {"--keystore", plan.keystore, "--enclave", c.name});
  if (pc.role->real_time_scheduled) {
    if (o.rt_priority > 0) {
      a.insert(a.end(), {"--rt-priority", std::to_string(o.rt_priority + (o.rt_chain ? pc.role->pipeline_stage : 0))});
    }
    if (!o.cpus.empty()) a.insert(a.end(), {"--cpus", o.cpus});
  }
  if (plan.lockstep) {
    if (pc.role->clock_master) {
      int followers = 1;  // the launcher
      for (const auto& other : s.components) followers += !role_of(other.executable)->clock_master && other.start ? 1 : 0;
      a.insert(a.end(), {"--lockstep-master", std::to_string(followers)});
    } else {
      a.push_back("--lockstep");
    }
    a.insert(a.end(), {"--lockstep-timeout", std::to_string(o.lockstep_timeout_s)});
    if (!plan.lockstep_board.empty()) a.insert(a.end(), {"--lockstep-board", plan.lockstep_board});
  }
  // No shared memory across hosts: shared-memory locators of a peer in another namespace would
  // still be reachable through /dev/shm and bypass the link.
  if (!plan.compose) pc.env["SWIFTLET_TRANSPORT"] = s.hosts.split() ? "udp" : c.transport;
  // Fast DDS makes every participant a client of the servers this names (no multicast SPDP).
  if (!plan.compose && s.discovery == "server") pc.env["ROS_DISCOVERY_SERVER"] = s.discovery_server;
  return pc;
}

}  // namespace

std::string netns_dir() {
  const char* env = std::getenv("SWIFTLET_NETNS_DIR");
  return env && *env ? env : "/run/netns";
}

namespace {

// The first of these paths that is an executable, or "".
std::string first_executable(std::initializer_list<const char*> paths) {
  for (const char* p : paths) {
    if (::access(p, X_OK) == 0) return p;
  }
  return {};
}

}  // namespace

std::string discovery_server_executable() {
  return first_executable({"/usr/bin/fast-discovery-server", "/usr/local/bin/fast-discovery-server"});
}

std::string ip_executable() { return first_executable({"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"}); }

const ExecutableRole* role_of(const std::string& executable) {
  for (const ExecutableRole& r : kRoles) {
    if (executable == r.executable) return &r;
  }
  return nullptr;
}

std::vector<std::string> executable_names() {
  std::vector<std::string> names;
  for (const ExecutableRole& r : kRoles) names.emplace_back(r.executable);
  return names;
}

const PlannedComponent* RunPlan::find(const std::string& name) const {
  for (const auto& c : components) {
    if (c.spec.name == name) return &c;
  }
  return nullptr;
}

std::string RunPlan::configured(const ComponentSpec& c, const std::string& key) const {
  std::string value = file_value(c.params, key);
  if (const std::string a = assigned(c.set, key); !a.empty()) value = a;
  if (const auto it = cli_sets.find(c.name); it != cli_sets.end()) {
    if (const std::string a = assigned(it->second, key); !a.empty()) value = a;
  }
  return value;
}

namespace {

// A secured run: the keystore exists, the run is one of processes (on threads of one process
// every component could read every other's private key, so an identity would separate nothing)
// in real time, and every process of the run has its enclave.
void plan_security(RunPlan& plan, const LaunchOptions& o) {
  const std::string& dir = o.secure.empty() ? plan.scenario.secure : o.secure;
  if (dir.empty()) return;
  const std::string where = o.secure.empty() ? plan.scenario.path + ": key 'secure'" : "--secure";
  if (!fs::is_directory(dir)) {
    throw ParamError(where + ": " + dir + " is no keystore directory; make one with: swiftlet keys create " + dir +
                     " --scenario " + plan.scenario.path);
  }
  if (plan.compose) {
    throw ParamError(where + ": a secured run needs processes (one identity per process); drop --compose");
  }
  // The lockstep start-up cannot restart a participant whose handshake Fast DDS lost (the clock
  // master would have to re-admit it), and simulation stays unsecured (docs/security.md).
  if (plan.lockstep) {
    throw ParamError(where + ": a secured run is a real-time one; run it with --realtime, or drop the keystore");
  }
  plan.keystore = fs::absolute(dir).lexically_normal().string();
  const auto have = keystore_enclaves(plan.keystore);
  for (const auto& e : enclaves_of(plan)) {
    if (!std::binary_search(have.begin(), have.end(), e)) {
      throw ParamError(where + ": keystore " + dir + " has no enclave '" + e + "' for this scenario's process '" + e +
                       "'; make a keystore for it: swiftlet keys create NEW_DIR --scenario " + plan.scenario.path);
    }
  }
}

}  // namespace

std::vector<std::string> enclaves_of(const RunPlan& plan) {
  std::vector<std::string> names{"launcher"};
  for (const auto& c : plan.scenario.components) names.push_back(c.name);
  return names;
}

RunPlan make_run_plan(Scenario s, const LaunchOptions& o, int domain, const std::string& out_dir) {
  RunPlan plan;
  apply_options(s, plan, o);
  plan.vehicle = vehicle::load_vehicle_file(resolve_deploy_path(s.vehicle));
  plan.scenario = std::move(s);
  check_transition_fit(plan);
  check_pid_file(plan);
  check_one_vehicle(plan);
  check_hosts(plan);
  check_options(plan, o);
  Scenario& sc = plan.scenario;
  if (!sc.find("recorder")) {
    sc.components.push_back(ComponentSpec{"recorder", "recorder", "", {}, true, "never", sc.transport, "ground"});
  }
  plan.flightplan = guidance::load_flightplan(resolve_deploy_path(sc.flightplan));
  // Kill, stop, restart and swap faults end a component after its ack. Watching every
  // follower's ack costs a delivery per follower and tick, so only where one is due.
  plan.observe_acks = plan.lockstep && std::any_of(sc.faults.begin(), sc.faults.end(), [](const Fault& f) {
    return f.kind == "kill" || f.kind == "stop" || f.kind == "restart" || f.kind == "swap";
  });
  plan.domain = domain;
  // Composed, DDS hands a tick to every follower on the master's own thread: no wake-up to save.
  const std::string sync = o.lockstep_sync.empty() ? (plan.compose ? "dds" : "board") : o.lockstep_sync;
  if (plan.lockstep && !plan.inproc && sync == "board") plan.lockstep_board = TickBoard::name_for(domain, static_cast<int>(getpid()));
  plan.out_dir = fs::absolute(out_dir).lexically_normal().string();
  plan.logs_dir = plan.out_dir + "/logs";
  plan_security(plan, o);
  for (const auto& c : sc.components) plan.components.push_back(plan_component(c, plan, o));
  check_flightplan_for_run(plan, plan.flightplan, sc.flightplan);
  if (sc.discovery == "server") {
    if (discovery_server_executable().empty()) {
      throw ParamError(sc.path + ": discovery: server needs Fast DDS's discovery server (fast-discovery-server); "
                       "install fastdds-tools (deploy/debian-packages.txt)");
    }
    const std::string& ds = sc.discovery_server;
    const auto colon = ds.rfind(':');
    if (sc.hosts.split()) plan.discovery_argv = {ip_executable(), "netns", "exec", sc.hosts.ground};
    plan.discovery_argv.insert(plan.discovery_argv.end(), {discovery_server_executable(), "-i", "0", "-l",
                                                           ds.substr(0, colon), "-p", ds.substr(colon + 1)});
  }
  return plan;
}

int choose_domain(const LaunchOptions& o) {
  if (o.domain >= 0) return o.domain;
  // Launches started side by side get different domains, all clear of the ephemeral ports.
  const auto eph = ephemeral_ports();
  const int clear = eph ? highest_clear_domain(*eph) : 232;
  return domain_from_env(clear >= 1 ? 1 + static_cast<int>(getpid() % clear) : 0);
}

std::string default_out_dir(const Scenario& s, const LaunchOptions& o) {
  if (!o.out_dir.empty()) return o.out_dir;
  const std::string controller = o.controller.empty() ? s.controller : o.controller;
  return deploy_dir() + "/../runs/" + s.name + "-" + controller + "-" + timestamp();
}

}  // namespace swiftlet::launch
