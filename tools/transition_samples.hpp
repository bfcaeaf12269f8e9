#pragma once
// Transition-loss samples (thesis Part I sections V and VI-B): what one accelerate -> brake switch
// of a real (here: simulated) flight cost, measured against the instantaneous switch the path
// prediction assumes; the file format that holds them (RUN_DIR/transitions.csv); and the seeded
// in-process flights that produce them until recordings arrive.
// No DDS: everything flies in process, on simulated time.
//
// What is measured. The solver (components/guidance/switching.cpp) applies the losses as new
// initial conditions of the braking segment: with an instantaneous rotation the vehicle brakes
// at full thrust from (y_s, v_s) at the switch time t_s; with the losses it brakes from
// (y_s + dy, v_s + dv) at t_s + dt. So for each switch:
//   dt = t_e - t_s, where t_e is when the measured critical-axis tilt has completed
//        kRotationDoneFraction of the rotation (the thesis: "the time it takes to switch from one
//        extreme saturation angle to the other");
//   (y_e, v_e) = the state at t_e of the full-brake model segment that passes through the real
//        state kSettleWindowS later (the model, (1a)/(1b), propagated backward), so that the
//        last, slow part of the rotation is charged to the losses instead of being lost;
//   dy = y_e - y_s and dv = v_e - v_s, along the critical axis toward the target.
// The prediction with these losses then coincides with the real flight once it brakes fully.
// The rotation is the planned one, accelerate angle + brake angle = 2 x saturation angle, as
// the controller evaluates the model (make_transition_loss).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "components/guidance/params.hpp"
#include "tools/sim_flight.hpp"

namespace swiftlet::tools {

enum class TransitionModel { PitchForward, PitchBackward, Roll };
inline constexpr TransitionModel kTransitionModels[] = {TransitionModel::PitchForward, TransitionModel::PitchBackward,
                                                        TransitionModel::Roll};
/// The key in guidance.compensation and in the CSV: pitch_forward, pitch_backward, roll.
std::string_view to_string(TransitionModel m);
std::optional<TransitionModel> transition_model_from(std::string_view name);

struct TransitionSample {
  TransitionModel model = TransitionModel::PitchForward;
  double switch_speed_mps = 0.0;  // m/s, toward the target along the critical axis, at the switch
  double rotation_rad = 0.0;      // rad, accelerate angle + brake angle
  double dt_s = 0.0;              // s, transition time
  double dp_m = 0.0;              // m, distance moved toward the target (the thesis's dy)
  double dv_mps = 0.0;            // m/s, change of speed toward the target
};

/// Fraction of the rotation after which a transition counts as done.
inline constexpr double kRotationDoneFraction = 0.9;
/// s, how long after t_e the real state is taken to place the equivalent braking segment (less
/// when the full brake ends earlier).
inline constexpr double kSettleWindowS = 0.15;

/// The first accelerate -> brake switch of a flight, measured as described above, with
/// `vehicle` the guidance model (its drag and tilt limit). nullopt, with the reason in *why,
/// when the flight has no usable switch: no switch, the first bang did not saturate, the brake
/// was not full through the measurement window, or the trace ended too early.
std::optional<TransitionSample> measure_transition(const std::vector<FlightSample>& trace,
                                                   const guidance::VehicleParams& vehicle, std::string* why = nullptr);

/// The randomized measurement flights of `fit-transition --generate`.
struct TransitionFlightPlan {
  int count = 200;                   // -, flights (one switch each)
  std::uint64_t seed = 1;            // seeds the legs and each flight's IMU noise
  double min_length_m = 3.0;         // m, leg length range
  double max_length_m = 10.0;        // m
  double max_offset_m = 0.5;         // m, |cross-track offset| of the target
  double min_tilt_deg = 20.0;        // deg, max tilt range (the thesis's indoor flights: 25-35)
  double max_tilt_deg = 40.0;        // deg
  double max_desired_speed_mps = 2.5;  // m/s; half the legs end in rest, the rest pass at up to this
};

/// One flown leg and what it gave.
struct TransitionFlight {
  int index = 0;
  TransitionModel model = TransitionModel::PitchForward;  // the leg's direction
  double length_m = 0.0;               // m
  double max_tilt_deg = 0.0;           // deg
  double desired_speed_mps = 0.0;      // m/s
  std::optional<TransitionSample> sample;
  std::string rejected;                // why there is no sample
};

/// Flies plan.count seeded legs from hover with plain bang-bang on `vehicle` (the plant) and
/// measures each first switch. Heading is fixed at 0 so that legs toward -x are pitch-backward
/// and legs toward +-y roll. The PID handover radius is 0: the braking bang runs out. Legs whose
/// full brake ends before the rotation completes (short brakes: slow or passing legs) give no
/// sample; with the default plan about a third.
std::vector<TransitionFlight> fly_transition_flights(const sim::VehicleParams& vehicle,
                                                     const TransitionFlightPlan& plan);

/// Column names of transitions.csv, in the order they are written.
inline constexpr const char* kTransitionColumns[] = {"model", "switch_speed_mps", "rotation_rad",
                                                     "dt_s",  "dp_m",             "dv_mps"};

/// transitions.csv: '#' comment lines, a header naming at least kTransitionColumns (any
/// order; further columns are kept for people and ignored), then one row per sample.
std::string write_transition_csv(const std::vector<TransitionFlight>& flights, const std::string& comment);

struct CsvProblem {
  int line = 0;        // 1-based
  int column = 0;      // 1-based character column of the field (0: the whole line)
  std::string message;
};

struct TransitionCsv {
  std::vector<TransitionSample> samples;
  int rows = 0;                       // data rows seen
  std::vector<CsvProblem> problems;   // one per rejected row (and header problems)
  bool header_ok = false;
};

/// Parses transitions.csv text. Never throws: rows that are not usable are skipped and
/// reported with their line and column.
TransitionCsv parse_transition_csv(const std::string& text);

}  // namespace swiftlet::tools
