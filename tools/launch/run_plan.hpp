#pragma once
// The run plan: from a scenario and the launch options, everything a launch will start (each
// component's command line, environment and start order) and the checks that refuse a run before
// anything starts. It reads the scenario's files (vehicle, flightplan, parameter files) but starts
// nothing, opens no DDS participant and writes nothing, so that tests can inspect it.

#include "components/guidance/mission.hpp"
#include "tools/launch/launcher.hpp"
#include "tools/launch/scenario.hpp"
#include "vehicle/vehicle.hpp"

#include <map>
#include <string>
#include <vector>

namespace swiftlet::launch {

/// What the launcher must know of an executable: the one place that tells them apart.
struct ExecutableRole {
  const char* executable;
  bool models_vehicle;        // given the run's vehicle_file
  const char* seed_key;       // given the scenario's seed under this key; nullptr: none
  int pipeline_stage;         // --rt-chain: priority offset, sensors (0) to motors (kLastPipelineStage)
  bool clock_master;          // the lockstep clock: cannot leave a lockstep run
  bool by_hand;               // `swiftlet ctl` may start and stop it
  bool real_time_scheduled;   // takes --rt-priority and --cpus
  bool flies_controller;      // given the run's guidance.controller (unless its scenario entry sets its own)
  bool records;               // the recorder: given the recording file and every component's health
};

inline constexpr int kLastPipelineStage = 3;

/// The role of an executable of ComponentSpec::executable; nullptr for an unknown one.
const ExecutableRole* role_of(const std::string& executable);
/// Every executable a scenario may name, in pipeline order.
std::vector<std::string> executable_names();

/// One component as the plan starts it.
struct PlannedComponent {
  ComponentSpec spec;
  const ExecutableRole* role = nullptr;
  /// Its command line (build/bin/swiftlet_<executable> and options) and, when it runs as a
  /// process, its environment; the supervisor adds the DDS participant id of each start.
  std::vector<std::string> argv;
  std::map<std::string, std::string> env;
};

struct RunPlan {
  Scenario scenario;            // with the options' overrides (controller, seed, vehicle) and the recorder
  bool lockstep = true;
  bool compose = false;         // components on threads of the launcher
  bool inproc = false;          // the components' libraries in one thread without DDS (tools/inproc/)
  bool observe_acks = false;    // lockstep: a fault ends a component after its ack, so acks are watched
  std::string lockstep_board;   // lockstep: the run's shared-memory tick board (common/tick_board.hpp); empty: by DDS
  int domain = 0;
  std::string out_dir;          // absolute
  std::string logs_dir;         // out_dir/logs
  vehicle::VehicleParams vehicle;
  guidance::Flightplan flightplan;
  std::map<std::string, std::vector<std::string>> cli_sets;  // component -> key=value from --set
  /// Every component of the scenario, in start order (scenario order, the recorder last unless
  /// the scenario names one); those with spec.start false wait for a fault.
  std::vector<PlannedComponent> components;
  /// discovery: server: the Fast DDS discovery server's command line (on the ground host),
  /// started before the components; empty with multicast discovery.
  std::vector<std::string> discovery_argv;
  /// Secured runs: the keystore (absolute); every process runs as the enclave of its instance
  /// name, the launcher as "launcher". Empty: unsecured.
  std::string keystore;

  const PlannedComponent* find(const std::string& name) const;
  /// The value a component is given for a dotted key (its parameter file, then the scenario's
  /// set:, then --set; the last wins), or "" when none sets it.
  std::string configured(const ComponentSpec& c, const std::string& key) const;
};

/// The plan of scenario s under options o on DDS domain `domain`, writing to out_dir. Throws
/// params::ParamError for a run that must not start (naming the file, key or option).
RunPlan make_run_plan(Scenario s, const LaunchOptions& o, int domain, const std::string& out_dir);

/// Where the network namespaces of ip netns live: SWIFTLET_NETNS_DIR (for tests), else /run/netns.
std::string netns_dir();
/// Fast DDS's discovery server (fast-discovery-server of fastdds-tools, which `fastdds discovery`
/// runs), or "" when it is not installed.
std::string discovery_server_executable();
/// The ip tool of iproute2 (an absolute path, for execv), or "" when it is not installed.
std::string ip_executable();

/// The enclave names a secured run needs: every component's, and the launcher's.
std::vector<std::string> enclaves_of(const RunPlan& plan);

/// The DDS domain of a launch: --domain, else SWIFTLET_DOMAIN, else one derived from the pid.
int choose_domain(const LaunchOptions& o);

/// The run directory: --out, else runs/<scenario>-<controller>-<local time>.
std::string default_out_dir(const Scenario& s, const LaunchOptions& o);

}  // namespace swiftlet::launch
