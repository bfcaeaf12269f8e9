#pragma once
// A scenario: which processes to start with which parameters, the flightplan, the mode, when
// the run ends, the faults to inject and what the run is expected to show.
// Reading and checking only: it starts nothing (tools/launch/run_plan.hpp plans the run).

#include <optional>
#include <string>
#include <vector>

namespace swiftlet::launch {

struct ComponentSpec {
  std::string name;                    // instance name (participant, log, <name>/health)
  std::string executable;              // swiftlet_<executable> in build/bin; default: the name
  std::string params;                  // parameter file (resolved like every deploy path); empty: defaults
  std::vector<std::string> set;        // key=value overrides, in order
  bool start = true;                   // false: started only by a `start` fault
  std::string restart = "never";       // never | on-failure
  std::string transport = "shm";       // shm | udp: SWIFTLET_TRANSPORT of the process (udp for one a fault kills)
  std::string host = "vehicle";        // ground | vehicle: the host of the scenario's hosts: it runs on
};

/// The scenario's hosts: the network namespaces that play the ground and the vehicle computer
/// (docs/hosts.md). Empty: every process on the launcher's host.
struct Hosts {
  std::string ground;                  // namespace of the launcher, the recorder and the mock Motive server
  std::string vehicle;                 // namespace of the onboard processes
  std::string link;                    // the ground's end of the link between them (link_down faults); may be empty

  bool split() const { return !ground.empty(); }
  const std::string& netns_of(const std::string& host) const { return host == "ground" ? ground : vehicle; }
};

struct Fault {
  double at_s = 0.0;                   // s of sim time (lockstep) or wall time since the flight began (real time)
  std::string kind;                    // kill | stop | start | restart | swap | set | link_down
  std::string assignment;              // set: key=value for the component (its runtime parameter service)
  std::string component;
  std::string to;                      // swap: the component started to replace `component`
  double restart_after_s = -1.0;       // kill: start it again after this long; < 0: never
  double link_down_s = 0.0;            // link_down: s the hosts' link stays down (component empty)
};

struct Expectation {
  std::string metric;                  // path into metrics.json: "outcome", "legs[1].overshoot_m", "laps.count"
  std::optional<double> min;
  std::optional<double> max;
  std::optional<std::string> equals;   // for text metrics such as outcome
};

struct Scenario {
  std::string path;
  std::string name;                    // file stem
  std::string description;
  std::string vehicle = "vehicles/bebop.yaml";
  std::string mode = "lockstep";       // lockstep | realtime
  std::uint64_t seed = 1;
  std::string controller = "bangbang"; // bangbang | bangbang-comp | pid
  std::string transport = "shm";       // shm | udp: every component's default (ComponentSpec::transport)
  std::string flightplan;              // flightplan file
  std::string end = "flightplan";      // flightplan: done + settle_s completes the run; duration: timeout_s does
  double timeout_s = 30.0;             // s, the run ends as "timeout" after this (end: flightplan)
  double settle_s = 1.0;               // s, recorded after the flightplan is done
  double crash_speed_mps = 3.0;        // m/s, a ground contact faster than this is a crash
  double arena_min[3] = {-50, -50, -30};  // m, NED box the vehicle must stay in
  double arena_max[3] = {50, 50, 0.5};
  Hosts hosts;
  std::string discovery = "multicast";  // multicast (Fast DDS's SPDP) | server: a Fast DDS discovery server
  std::string discovery_server = "127.0.0.1:11811";  // server: IPv4:port it listens on (on the ground host)
  std::vector<ComponentSpec> components;
  std::vector<Fault> faults;
  std::vector<Expectation> expect;
  std::string secure;                  // DDS-Security keystore every process runs with (docs/security.md); empty: unsecured
  bool record_mcap = false;            // record.mcap: also write recording.mcap at the end (docs/mcap.md)

  const ComponentSpec* find(const std::string& component) const;
};

/// Reads and validates a scenario; throws params::ParamError naming the file, the key and what
/// is allowed. Relative paths inside are resolved like every deploy path.
Scenario load_scenario(const std::string& path);

}  // namespace swiftlet::launch
