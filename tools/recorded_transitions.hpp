#pragma once
// Transition-loss samples from a launcher recording: the flight of a recorded run cut into the
// traces measure_transition takes (tools/transition_samples.hpp), so that `fit-transition
// RUN_DIR` fits a run flown by the launcher (any vehicle, any scenario with bang-bang legs), not
// only the in-process generator's legs.
// No DDS participant: it reads and writes files only.

#include <string>
#include <vector>

#include "tools/report/run_data.hpp"
#include "tools/sim_flight.hpp"
#include "tools/transition_samples.hpp"

namespace swiftlet::tools {

/// One trace per leg of the run: a new leg starts where guidance's status changes waypoint or
/// lap. Each tick is a guidance status with the setpoint of the same stamp and the true state
/// nearest in time (the plant's sim/truth); statuses without a setpoint are skipped.
std::vector<std::vector<FlightSample>> recorded_legs(const report::RunData& run);

/// What the legs of a recording gave: their samples and, per leg without one, the reason.
struct RecordedTransitions {
  std::vector<TransitionSample> samples;
  std::vector<int> sample_legs;      // the leg of each sample
  std::vector<std::string> skipped;  // "leg N: <reason>"
  int legs = 0;
};

/// Measures each leg's first switch with `vehicle` (the run's vehicle file) as the model and,
/// per leg, the tilt limit that leg's accelerate ticks flew (the largest |saturation angle|).
RecordedTransitions recorded_transitions(const report::RunData& run, const sim::VehicleParams& vehicle);

}  // namespace swiftlet::tools
