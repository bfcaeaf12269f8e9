#pragma once
// The plant process's parameters (components/plant/plant_node.cpp) with their ranges and units;
// the plant library (sim/) never sees them. No DDS.
#include "sim/imu.hpp"
#include "vehicle/vehicle.hpp"

#include <Eigen/Core>

#include <string>

namespace swiftlet::sim {

/// Parameters of the plant process (the vehicle itself is in its own file).
struct PlantNodeParams {
  std::string vehicle_file = vehicle::kDefaultVehicleFile;  // path, relative to the working dir or deploy/
  double rate_hz = 512.0;                               // Hz, loop rate: one IMU and truth sample per tick
  int substeps = 4;                                     // RK4 steps per tick
  double motor_timeout_s = 0.5;                         // s, without a motor command for this long the rotors idle
  Eigen::Vector3d p_WB_initial{0.0, 0.0, 0.0};          // m, start position, NED (z = 0: on the ground)
  double yaw_initial_deg = 0.0;                         // deg, start heading
  ImuParams imu;

  template <class V>
  void visit(V& v) {
    v.text("vehicle_file", vehicle_file, "vehicle file the plant flies (deploy/vehicles/*.yaml; every key required)");
    v.number("rate_hz", rate_hz, 50.0, 8000.0, "Hz, plant loop rate; IMU and truth are published every tick");
    v.number("substeps", substeps, 1, 64, "RK4 integration steps per tick");
    v.number("motor_timeout_s", motor_timeout_s, 0.01, 10.0, "s, rotors idle when no motor command arrives for this long");
    v.vector("p_WB_initial", p_WB_initial, -1000.0, 0.0, "m, start position NED; z <= 0 (on or above the ground)");
    v.number("yaw_initial_deg", yaw_initial_deg, -180.0, 180.0, "deg, start heading");
    v.group("imu", imu);
  }
};

}  // namespace swiftlet::sim
