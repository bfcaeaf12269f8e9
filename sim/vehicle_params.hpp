#pragma once
// The plant flies the one vehicle description (vehicle/vehicle.hpp); the rotor layout and spin
// directions are documented there.
// No DDS: Eigen and the standard library only; components/plant/ does the topics.

#include "vehicle/vehicle.hpp"

namespace swiftlet::sim {

using VehicleParams = vehicle::VehicleParams;

}  // namespace swiftlet::sim
