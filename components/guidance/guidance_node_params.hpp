#pragma once
// The guidance process's parameter file (components/guidance/guidance_node.cpp): the
// controllers' and the supervisor's keys and how the node feeds them. Declarations only, no DDS.
#include "common/loop_params.hpp"
#include "components/guidance/flightplan_check.hpp"
#include "components/guidance/mission.hpp"
#include "components/guidance/params.hpp"
#include "components/guidance/supervisor.hpp"

#include <string>

namespace swiftlet::guidance {

/// Parameters of the guidance process: the controllers' plus how the node feeds them.
struct GuidanceNodeParams {
  LoopParams loop{512.0};                 // control loop: rate_hz, trigger, ownership_lease_s
  std::string flightplan_file;            // flightplan flown from the start; empty: wait for mission/flightplan
  std::string vehicle_file = vehicle::kDefaultVehicleFile;  // the vehicle guidance models
  std::string transition_file;            // bangbang-comp's fit; empty: the vehicle's, <vehicle stem>.transition.yaml beside it
  std::string pid_file;                   // PID gains; empty: the vehicle's, <vehicle stem>.pid.yaml beside it
  double state_timeout_s = 0.1;           // s, without a fresher estimate no setpoint is published
  int vehicle_id = 0;                     // AttitudeSetpoint.vehicle_id: the vehicle the setpoints are for
  int ownership_strength = 20;            // exclusive-ownership strength of the setpoint writer
  double peer_wait_s = 0.0;               // s, how long a starting guidance listens for a peer's progress (hot standby)
  MissionParams mission;
  UntrustedParams untrusted;
  GeofenceParams geofence;                // the launcher passes the scenario's arena unless this is given
  GuidanceParams guidance;

  template <class V>
  void visit(V& v) {
    loop.visit(v, {"rate_hz", 10.0, 4000.0, "Hz, control loop rate",
                   "periodic: run at the rate on the newest inputs; event: run on each estimator/state arrival (real time; at most 4x the rate, and at the rate without input), which removes the wait for the next tick. Lockstep runs periodic either way",
                   "s, an estimator not heard for this long loses estimator/state to the next strongest (hot standby)"});
    v.text("flightplan_file", flightplan_file, "flightplan YAML flown from the start; empty: wait for the topic");
    v.text("vehicle_file", vehicle_file, "vehicle file the prediction, altitude feedforward and limits are built from");
    v.text("transition_file", transition_file,
           "transition-loss fit for bangbang-comp; empty: <vehicle file stem>.transition.yaml beside the vehicle file");
    v.text("pid_file", pid_file,
           "PID gains (guidance.pid keys) for this vehicle; empty: <vehicle file stem>.pid.yaml beside the vehicle file");
    v.number("state_timeout_s", state_timeout_s, 0.005, 5.0, "s, no setpoint is published from an older estimate");
    v.number("vehicle_id", vehicle_id, 0, 1 << 30, "vehicle the setpoints are for (AttitudeSetpoint.vehicle_id)");
    v.number("ownership_strength", ownership_strength, 0, 1 << 30,
             "exclusive-ownership strength of guidance/attitude_setpoint (primary 20, standby 10)");
    v.number("peer_wait_s", peer_wait_s, 0.0, 5.0,
             "s a starting guidance listens to guidance/status for another guidance flying the same flightplan, "
             "to continue at its waypoint (a restarted hot standby) instead of starting over; 0: never");
    v.group("mission", mission);
    v.group("untrusted", untrusted);
    v.group("geofence", geofence);
    v.group("guidance", guidance);
  }
};

}  // namespace swiftlet::guidance
