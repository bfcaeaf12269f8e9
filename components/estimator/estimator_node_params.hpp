#pragma once
// The estimator process's parameter file (components/estimator/estimator_node.cpp): the
// estimator's keys and how the node feeds it. Declarations only, no DDS.
#include "common/loop_params.hpp"
#include "components/estimator/estimator_params.hpp"
#include "vehicle/vehicle.hpp"

#include <string>

namespace swiftlet::estimator {

/// Parameters of the estimator process: the estimator's plus how the node feeds it.
struct EstimatorNodeParams {
  LoopParams loop{1024.0};                           // node loop (loop_rate_hz, trigger); one estimate per new IMU sample batch
  std::string vehicle_file = vehicle::kDefaultVehicleFile;  // mass, drag coefficient and gravity of the path model
  vehicle::ModelScale model;                         // deliberate error of that model (1: the truth)
  int ownership_strength = 20;                       // exclusive-ownership strength of the estimator/state writer
  EstimatorParams estimator;

  template <class V>
  void visit(V& v) {
    loop.visit(v, {"loop_rate_hz", 50.0, 8000.0,
                   "Hz, node loop; it predicts with every new IMU sample and publishes one estimate per tick with new IMU "
                   "data (twice the IMU rate keeps the added delay under half an IMU period)",
                   "periodic: run at the rate on the newest inputs; event: run on each sensors/imu or mocap/pose arrival and publish an estimate for each accepted mocap sample too (real time; at most 4x the rate, and at the rate without input), which removes the wait for the next tick. Lockstep runs periodic either way"});
    v.number("ownership_strength", ownership_strength, 0, 1 << 30,
             "exclusive-ownership strength of estimator/state (primary 20, a hot standby 10)");
    v.text("vehicle_file", vehicle_file, "vehicle file the path model takes mass_kg, drag_coefficient_kgps, gravity_mps2 from");
    v.group("model", model);
    v.group("estimator", estimator);
  }

  std::string validate() const {
    const std::string e = estimator.validate();
    return e.empty() ? e : "in group 'estimator': " + e;
  }
};

}  // namespace swiftlet::estimator
