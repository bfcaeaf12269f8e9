#pragma once
// The attitude process's parameter file (components/attitude/attitude_node.cpp): the INDI
// controller's keys and how the node feeds it. Declarations only, no DDS.
#include "common/loop_params.hpp"
#include "components/attitude/failsafe.hpp"
#include "components/attitude/indi_params.hpp"

#include <string>

namespace swiftlet::attitude {

/// Parameters of the attitude process: the INDI controller's plus how the node feeds it.
struct AttitudeNodeParams {
  LoopParams loop{512.0};                              // control loop: rate_hz, trigger, ownership_lease_s
  std::string attitude_source = "estimator";           // where q_WB comes from: "estimator" or "truth" (sim/truth)
  double setpoint_timeout_s = 0.05;                    // s, setpoints older than this are stale: level and hover
  double input_timeout_s = 0.05;                       // s, IMU/attitude older than this: hold the last command
  std::string vehicle_file = vehicle::kDefaultVehicleFile;  // INDI's model, hover thrust and thrust limit
  FailsafeParams failsafe;
  IndiParams indi;

  template <class V>
  void visit(V& v) {
    loop.visit(v, {"rate_hz", 50.0, 4000.0, "Hz, control loop rate",
                   "periodic: run at the rate on the newest inputs; event: run on each estimator/state arrival (sensors/imu with attitude_source truth) and each guidance/attitude_setpoint arrival (real time; at most 4x the rate, and at the rate without input), which removes the wait for the next tick. Lockstep runs periodic either way",
                   "s, a guidance (setpoints) or estimator (estimates) not heard for this long loses its topic to the "
                   "next strongest writer (hot standby)"});
    v.choice("attitude_source", attitude_source, {"truth", "estimator"},
             "attitude input: estimator/state, or sim/truth (flying without an estimator, as the demo does)");
    v.number("setpoint_timeout_s", setpoint_timeout_s, 0.005, 5.0,
             "s, a setpoint older than this is stale: fly level at hover thrust");
    v.number("input_timeout_s", input_timeout_s, 0.005, 5.0, "s, IMU or attitude older than this: hold the last command");
    v.text("vehicle_file", vehicle_file, "vehicle file INDI's effectiveness, rotor limits, hover thrust and failsafe are built from");
    v.group("failsafe", failsafe);
    v.group("indi", indi);
  }
};

}  // namespace swiftlet::attitude
