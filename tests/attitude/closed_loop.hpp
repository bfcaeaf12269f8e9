#pragma once
// The attitude tests' loop in the simulation harness (tools/sim_harness.hpp): plant (RK4,
// 2048 Hz) <- INDI (512 Hz) <- noisy IMU, on simulated time; the attitude fed back is the true one.
// No DDS.

#include "common/rotations.hpp"
#include "tools/sim_harness.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <functional>
#include <vector>

namespace swiftlet::attitude::testing {

inline constexpr double kControlDt = 1.0 / 512.0;  // s
inline constexpr int kPlantSubsteps = 4;             // plant at 2048 Hz

/// Gains of the default IndiParams, with G1 and G2 scaled by `effectiveness_scale`.
inline IndiParams scaled_params(double effectiveness_scale) {
  IndiParams p;
  p.effectiveness_scale = effectiveness_scale;
  return p;
}

struct Trace {
  std::vector<double> t_s;
  std::vector<Eigen::Vector3d> rpy;  // rad
  std::vector<Eigen::Quaterniond> q_WB;
  std::vector<IndiStatus> status;
};

class ClosedLoop {
 public:
  explicit ClosedLoop(const IndiParams& ip = IndiParams{}, const sim::VehicleParams& vp = sim::VehicleParams{},
                      std::uint64_t imu_seed = 42)
      : harness_(config(ip, vp, imu_seed)) {}

  /// Flies setpoint(t) for duration_s of simulated time, t from 0 at the call.
  Trace run(double duration_s, const std::function<AttitudeSetpoint(double)>& setpoint) {
    Trace tr;
    const int n = static_cast<int>(std::lround(duration_s / kControlDt));
    for (int i = 0; i < n; ++i) {
      const double t = i * kControlDt;
      const IndiOutput out = harness_.step([&](const tools::HarnessTick&) { return setpoint(t); });
      const sim::PlantState& x = harness_.plant().state();
      tr.t_s.push_back(t + kControlDt);
      tr.rpy.push_back(rpy_from_quaternion(x.q_WB));
      tr.q_WB.push_back(x.q_WB);
      tr.status.push_back(out.status);
    }
    return tr;
  }

  sim::Plant& plant() { return harness_.plant(); }
  IndiController& controller() { return harness_.indi(); }
  const sim::VehicleParams& vehicle() const { return harness_.config().vehicle; }

 private:
  static tools::HarnessConfig config(const IndiParams& ip, const sim::VehicleParams& vp, std::uint64_t seed) {
    tools::HarnessConfig c;
    c.vehicle = vp;
    c.imu.seed = seed;
    c.indi = ip;
    c.control_rate_hz = 1.0 / kControlDt;
    c.plant_substeps = kPlantSubsteps;
    c.p_start_WB = Eigen::Vector3d(0.0, 0.0, -20.0);
    return c;
  }
  tools::SimHarness harness_;
};

struct StepMetrics {
  double settling_time_s;  // last time the error was outside the band, s
  double overshoot;        // largest excursion past the target as a fraction of the step
  double final_error;      // |error| at the end, as a fraction of the step
};

/// Step metrics of one angle channel (0 roll, 1 pitch, 2 yaw) for a step from `from` to `to`.
inline StepMetrics step_metrics(const Trace& tr, int axis, double from, double to, double band = 0.05) {
  const double step = to - from;
  StepMetrics m{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < tr.t_s.size(); ++i) {
    const double frac = (tr.rpy[i][axis] - from) / step;
    m.overshoot = std::max(m.overshoot, frac - 1.0);
    if (std::abs(frac - 1.0) > band) m.settling_time_s = tr.t_s[i];
  }
  m.final_error = std::abs((tr.rpy.back()[axis] - from) / step - 1.0);
  return m;
}

/// Step metrics of the thrust-axis direction z_B, from z_start_W to the setpoint's: settling on
/// the angle to the setpoint axis, overshoot on the progress along the great circle between them.
inline StepMetrics tilt_metrics(const Trace& tr, const Eigen::Vector3d& z_start_W, const Eigen::Quaterniond& q_sp_WB,
                                double band = 0.05) {
  const Eigen::Vector3d z_sp = q_sp_WB * Eigen::Vector3d::UnitZ();
  const double initial = std::acos(std::clamp(z_start_W.dot(z_sp), -1.0, 1.0));
  const Eigen::Vector3d n = z_start_W.cross(z_sp).normalized();
  StepMetrics m{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < tr.t_s.size(); ++i) {
    const Eigen::Vector3d z = tr.q_WB[i] * Eigen::Vector3d::UnitZ();
    const double err = std::acos(std::clamp(z.dot(z_sp), -1.0, 1.0)) / initial;
    const double progress = std::atan2(n.dot(z_start_W.cross(z)), z_start_W.dot(z)) / initial;
    if (err > band) m.settling_time_s = tr.t_s[i];
    m.overshoot = std::max(m.overshoot, progress - 1.0);
    m.final_error = err;
  }
  return m;
}

}  // namespace swiftlet::attitude::testing
