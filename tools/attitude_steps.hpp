#pragma once
// The attitude-step sequence of `swiftlet demo`: what to command when, and how well it was
// tracked. No DDS in here; the demo command wires it to topics.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

namespace swiftlet::tools {

struct AttitudeStep {
  std::string name;
  double duration_s = 1.0;                 // s, how long the attitude is held
  double settle_s = 0.5;                   // s, errors are judged after this
  double roll_rad = 0.0;                   // rad, desired roll (ZYX Euler)
  double pitch_rad = 0.0;                  // rad, desired pitch
  double yaw_rad = 0.0;                    // rad, desired yaw
  std::optional<double> max_error_rad;     // rad, largest allowed attitude error after settling
  std::optional<double> max_position_error_m;  // m, largest allowed distance from the hold point after settling
};

struct StepSequence {
  double altitude_m = 1.0;                 // m above ground held by the thrust loop
  double takeoff_s = 3.0;                  // s, level climb before the first step
  bool hold_position = false;              // a horizontal PD on position tilts the vehicle back to its start
  std::vector<AttitudeStep> steps;

  double total_s() const;
  /// Index of the step active at time t_s since start; -1 during take-off; steps.size() after.
  int step_at(double t_s) const;
  /// Desired attitude at t_s (level during take-off and after the end).
  Eigen::Quaterniond q_WB_desired(double t_s) const;
  /// Desired altitude (NED z, m) at t_s: a ramp during take-off, then constant.
  double z_ref(double t_s) const;
};

/// Reads a sequence file; throws params::ParamError naming the file, the key and what is allowed.
StepSequence load_sequence(const std::string& path);

/// Collective thrust (N) that holds z_ref with a PD loop and tilt compensation W/(cos roll cos pitch).
double altitude_hold_thrust_n(double mass_kg, double gravity_mps2, double max_thrust_n, double z_m, double vz_mps,
                              double z_ref_m, const Eigen::Quaterniond& q_WB);

/// The sequence's attitude tilted by a horizontal position hold toward p_hold_W (PD, 10 deg limit).
Eigen::Quaterniond position_hold_attitude(const Eigen::Quaterniond& q_sequence, const Eigen::Vector3d& p_WB,
                                          const Eigen::Vector3d& v_WB_W, const Eigen::Vector3d& p_hold_W,
                                          double gravity_mps2);

struct StepResult {
  std::string name;
  std::size_t samples = 0;                 // samples judged (after settling)
  double rms_error_deg = 0.0;              // deg, attitude error after settling
  double max_error_deg = 0.0;              // deg
  double max_position_error_m = 0.0;       // m, from the hold point after settling (hold_position only)
  std::optional<double> position_limit_m;  // m, the step's max_position_error_m
  double rise_time_s = 0.0;                // s, to 90 % of a step of the stepped axis; NaN if no step
  double overshoot_pct = 0.0;              // %, beyond the target on the stepped axis; NaN if no step
  std::optional<double> limit_deg;         // deg, the step's max_error_deg
  bool passed = true;                      // within the limit and judged on samples
};

/// Collects measured attitudes during the sequence and judges each step.
class StepTracker {
 public:
  explicit StepTracker(const StepSequence& seq);
  /// p_error_m: distance from the hold point (0 without position hold).
  void add(double t_s, const Eigen::Quaterniond& q_WB, double p_error_m = 0.0);
  std::vector<StepResult> results() const;

 private:
  struct Sample {
    double t_s;
    Eigen::Quaterniond q_WB;
    double p_error_m;
  };
  const StepSequence& seq_;
  std::vector<std::vector<Sample>> per_step_;
};

/// A Markdown table of the results.
std::string format_results(const std::vector<StepResult>& results);

}  // namespace swiftlet::tools
