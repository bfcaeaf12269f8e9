#pragma once
// A flightplan YAML file as a Flightplan (components/guidance/mission.hpp). Reading and checking
// only: no DDS, and the rules of flying it stay in mission.hpp.
#include "components/guidance/mission.hpp"

#include <string>

namespace swiftlet::guidance {

/// Reads a flightplan YAML file (deploy/flightplans/): `id`, `laps`, `loop_start` (laps restart at
/// this waypoint) and `waypoints`, each with
/// `p_W` [north, east, down] m, `speed_mps`, `acceptance_radius_m`, optional `heading_deg` and
/// `controller`. Throws params::ParamError naming the file, the key and what is allowed.
Flightplan load_flightplan(const std::string& path);

}  // namespace swiftlet::guidance
