#pragma once
// Guidance flown in the simulation harness (tools/sim_harness.hpp) without an estimator: plant
// RK4 at 2048 Hz, IMU and INDI at 512 Hz, guidance at 512 Hz on the TRUE state. The guidance
// closed-loop tests and `swiftlet fit-transition --generate` fly it.
// No DDS: everything flies in process, on simulated time.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "components/guidance/controller.hpp"
#include "components/guidance/params.hpp"
#include "tools/sim_harness.hpp"

namespace swiftlet::tools {

/// The harness (guidance runs at its control rate) and the controller under test.
struct SimFlightConfig : HarnessConfig {
  guidance::GuidanceParams guidance;  // the controller under test (guidance.controller)
};

/// A consistent configuration for `vehicle`: guidance and INDI build their models from the plant's
/// vehicle (no model error), and max_tilt_deg (deg, at most the vehicle's) is applied to the plant,
/// the guidance model and INDI. INDI limits the TOTAL tilt of its setpoint, so it gets the tilt of
/// both axes saturated at max_tilt_deg and never reshapes a command inside the guidance envelope.
SimFlightConfig make_sim_flight_config(const sim::VehicleParams& vehicle, double max_tilt_deg,
                                       const std::string& controller);

/// One control tick: the true state at t_s and what guidance commanded from it.
struct FlightSample {
  double t_s = 0.0;                                  // s since the start
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();    // m, NED
  Eigen::Vector3d v_WB_W = Eigen::Vector3d::Zero();  // m/s, NED
  double roll_rad = 0.0;                             // rad, ZYX Euler of the true attitude
  double pitch_rad = 0.0;                            // rad
  double yaw_rad = 0.0;                              // rad
  guidance::GuidanceOutput command;                  // setpoint and status of this tick
};

class SimFlight {
 public:
  /// Starts in hover at config.p_start_WB: level, still, rotors at hover speed.
  explicit SimFlight(const SimFlightConfig& config);

  /// One control period toward `target`: guidance and INDI on the state at time_s(), then the
  /// plant to time_s() + 1 / control_rate_hz. Returns the state and command at the tick's start.
  FlightSample step(const guidance::Target& target);

  /// Steps toward `target` for duration_s (s) of simulated time.
  std::vector<FlightSample> fly(const guidance::Target& target, double duration_s);

  double time_s() const { return static_cast<double>(harness_.ticks()) / config_.control_rate_hz; }
  const sim::Plant& plant() const { return harness_.plant(); }
  const SimFlightConfig& config() const { return config_; }

 private:
  SimFlightConfig config_;
  SimHarness harness_;
  std::unique_ptr<guidance::Controller> guidance_;
};

/// The thesis's Table III metrics of one leg from p_start_WB to target (a straight line in 3-D).
struct LegMetrics {
  double arrival_s = std::numeric_limits<double>::quiet_NaN();  // s, first crossing of the plane
                                                                // through the target, normal to the leg
  double overshoot_m = 0.0;           // m, largest along-track distance past the target afterwards
  double velocity_error_mps = std::numeric_limits<double>::quiet_NaN();  // m/s, |v - desired| at arrival
  double final_error_m = 0.0;         // m, distance to the target at the last sample
  double final_speed_mps = 0.0;       // m/s, speed at the last sample
};

/// Metrics of a trace; the crossing is interpolated linearly between ticks. The desired velocity
/// is target.desired_speed_mps along the leg.
LegMetrics measure_leg(const std::vector<FlightSample>& trace, const Eigen::Vector3d& p_start_WB,
                       const guidance::Target& target);

}  // namespace swiftlet::tools
