#pragma once
// Parameters of the state estimator. Defaults were tuned with the flight of
// tests/estimator/flight.hpp (Bebop plant, 6 m/s leg and a turn) for one set that holds at both
// 120 Hz and 10 Hz mocap, also with a 0.02 rad/s gyro bias: an alpha is a weight per mocap
// sample, so the same alpha is a faster filter at 120 Hz than at 10 Hz; 0.8 / 0.85 keep 10 Hz
// near 2 cm while 120 Hz noise (1 mm, differentiated: 0.17 m/s per sample) is still averaged.
// Declarations only, no DDS: common/params.hpp loads and checks them.

#include <cstdint>
#include <string>

namespace swiftlet::estimator {

/// Roll and pitch from gyro + accelerometer, heading from mocap.
struct AttitudeFilterParams {
  double accel_gain = 0.5;         // 1/s, accelerometer correction of roll and pitch
  double gyro_bias_gain = 0.3;     // 1/s^2, integral gain of the gyro bias estimate (0: no bias estimate)
  double gyro_bias_limit_radps = 0.1;  // rad/s, largest bias estimate per axis
  double alpha_heading = 0.9;      // -, weight of the predicted heading at each mocap sample

  template <class V>
  void visit(V& v) {
    v.number("accel_gain", accel_gain, 0.0, 50.0, "1/s, accelerometer correction gain of roll and pitch");
    v.number("gyro_bias_gain", gyro_bias_gain, 0.0, 10.0, "1/s^2, integral gain of the gyro bias estimate");
    v.number("gyro_bias_limit_radps", gyro_bias_limit_radps, 0.0, 1.0, "rad/s, clamp of the gyro bias estimate");
    v.number("alpha_heading", alpha_heading, 0.0, 1.0,
             "-, complementary weight of the predicted heading per mocap sample (1 - alpha of the mocap heading)");
  }
};

/// The thesis's complementary filter (eq. 4) for position and velocity.
struct ComplementaryParams {
  double alpha_position = 0.8;      // -, eq. 4c weight of the prediction per mocap sample
  double alpha_velocity = 0.85;     // -, eq. 4b weight of the prediction per mocap sample
  bool velocity_at_midpoint = true; // compare the differentiated velocity with the estimate mid-interval
  double velocity_max_gap_s = 0.25; // s, differentiate only samples at most this far apart
  double accel_reference_tau_s = 0.05;  // s, low-pass of the estimate's acceleration for the tilt reference; 0: gravity only
  double max_tilt_deg = 80.0;       // deg, tilt beyond which the hover-thrust model is held at this tilt
  double history_s = 0.5;           // s, states kept to apply late mocap samples at their stamp
  AttitudeFilterParams attitude;

  template <class V>
  void visit(V& v) {
    v.number("alpha_position", alpha_position, 0.0, 1.0,
             "-, eq. 4c: weight of the predicted position per mocap sample (1 - alpha of the measured)");
    v.number("alpha_velocity", alpha_velocity, 0.0, 1.0,
             "-, eq. 4b: weight of the predicted velocity per mocap sample (1 - alpha of the differentiated)");
    v.flag("velocity_at_midpoint", velocity_at_midpoint,
           "compare the differentiated mocap velocity (a mean over the interval) with the estimate at the "
           "interval's midpoint instead of at the newest stamp (removes a half-interval lag)");
    v.number("velocity_max_gap_s", velocity_max_gap_s, 0.001, 2.0,
             "s, two mocap samples further apart than this give no velocity measurement");
    v.number("accel_reference_tau_s", accel_reference_tau_s, 0.0, 5.0,
             "s, low-pass time constant of the estimate's acceleration that the accelerometer is compared with; "
             "0: compare with gravity alone");
    v.number("max_tilt_deg", max_tilt_deg, 10.0, 89.0, "deg, the hover-thrust model saturates at this tilt");
    v.number("history_s", history_s, 0.01, 5.0, "s, state history for applying late mocap samples at their stamp");
    v.group("attitude", attitude);
  }
};

/// Checks a mocap sample must pass before it reaches the filter.
struct MocapGateParams {
  double jump_gate_m = 1.0;           // m, largest distance from the last accepted sample ...
  double jump_gate_speed_mps = 10.0;  // m/s, ... plus this speed times the time since it
  double max_delay_s = 0.25;          // s, samples older than this behind the newest IMU are too late

  template <class V>
  void visit(V& v) {
    v.number("jump_gate_m", jump_gate_m, 0.01, 100.0,
             "m, a sample further than this (plus the speed allowance) from the last accepted one is a jump");
    v.number("jump_gate_speed_mps", jump_gate_speed_mps, 0.0, 100.0,
             "m/s, the jump gate grows by this speed times the time since the last accepted sample");
    v.number("max_delay_s", max_delay_s, 0.001, 5.0,
             "s, a sample stamped this much before the newest IMU sample is too late to use");
  }
};

/// When the position stops being trustworthy and when it is again.
struct OutageParams {
  double outage_s = 0.5;        // s, without an accepted mocap sample for this long: not trusted
  int recovery_samples = 5;     // -, consecutive accepted samples that restore trust

  template <class V>
  void visit(V& v) {
    v.number("outage_s", outage_s, 0.01, 60.0, "s, mocap age beyond which position_trusted is false");
    v.number("recovery_samples", recovery_samples, 1, 1000,
             "-, consecutive accepted mocap samples (gaps below outage_s, no rejection between) that restore trust");
  }
};

struct EstimatorParams {
  std::string type = "complementary";  // which Estimator implementation runs
  double dt_min_s = 1.0e-4;            // s, IMU dt clamp, low end
  double dt_max_s = 0.02;              // s, IMU dt clamp, high end (an IMU gap is not integrated in one step)
  ComplementaryParams complementary;
  MocapGateParams gate;
  OutageParams outage;

  template <class V>
  void visit(V& v) {
    v.choice("type", type, {"complementary"}, "estimator implementation");
    v.number("dt_min_s", dt_min_s, 1e-6, 0.01, "s, smallest IMU dt used (from stamps, clamped)");
    v.number("dt_max_s", dt_max_s, 1e-3, 0.5, "s, largest IMU dt used (from stamps, clamped)");
    v.group("complementary", complementary);
    v.group("gate", gate);
    v.group("outage", outage);
  }

  /// Cross-field checks: "" when valid.
  std::string validate() const;
};

}  // namespace swiftlet::estimator
