#pragma once
// The estimator tests' flight in the simulation harness (tools/sim_harness.hpp), no DDS: plant
// (RK4, 2048 Hz) <- INDI (512 Hz) <- a position PD on truth following a scripted profile (hover,
// a fast straight leg north, a half-circle turn with the nose along the path, hover). The noisy
// IMU and the mocap model feed the estimator, which flies nothing: its errors against truth are
// what is measured.

#include "components/estimator/attitude_filter.hpp"
#include "tools/sim_harness.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>

namespace swiftlet::estimator::testing {

inline constexpr std::int64_t kImuPeriod_ns = 1'953'125;  // 1/512 s exactly
inline constexpr double kImuDt_s = 1.0 / 512.0;

struct Reference {
  Eigen::Vector3d p{Eigen::Vector3d::Zero()};  // m, NED
  Eigen::Vector3d v{Eigen::Vector3d::Zero()};  // m/s
  Eigen::Vector3d a{Eigen::Vector3d::Zero()};  // m/s^2
  double yaw = 0.0;                            // rad
};

// Smooth rest-to-rest progress s in [0, 1] over [0, T] with its first two derivatives
// (1 - cos velocity profile).
inline void smooth_step(double tau, double T, double& s, double& ds, double& dds) {
  tau = std::clamp(tau, 0.0, T);
  const double w = 2.0 * M_PI / T;
  s = tau / T - std::sin(w * tau) / (2.0 * M_PI);
  ds = (1.0 - std::cos(w * tau)) / T;
  dds = w * std::sin(w * tau) / T;
}

inline constexpr double kAltitude_m = -2.0;
inline constexpr double kLegStart_s = 2.0, kLegTime_s = 4.0, kLegLength_m = 12.0;  // peak 6 m/s
inline constexpr double kTurnStart_s = 6.5, kTurnTime_s = 4.0, kTurnRadius_m = 2.5;  // half circle, peak 3.9 m/s
inline constexpr double kFlightEnd_s = 12.5;

/// The profile: hover at the origin, 12 m north in 4 s, half a circle to the east and back
/// (turning the nose with it), hover.
inline Reference reference(double t) {
  Reference r;
  double s, ds, dds;
  smooth_step(t - kLegStart_s, kLegTime_s, s, ds, dds);
  r.p = Eigen::Vector3d(kLegLength_m * s, 0.0, kAltitude_m);
  r.v = Eigen::Vector3d(kLegLength_m * ds, 0.0, 0.0);
  r.a = Eigen::Vector3d(kLegLength_m * dds, 0.0, 0.0);
  if (t > kTurnStart_s) {
    smooth_step(t - kTurnStart_s, kTurnTime_s, s, ds, dds);
    // Circle centred east of the leg's end; theta from -pi/2 (at the leg's end) through pi.
    const double th = -M_PI / 2.0 + M_PI * s, dth = M_PI * ds, ddth = M_PI * dds;
    const Eigen::Vector3d c(kLegLength_m, kTurnRadius_m, kAltitude_m);
    const Eigen::Vector3d u(std::cos(th), std::sin(th), 0.0), du(-std::sin(th), std::cos(th), 0.0);
    r.p = c + kTurnRadius_m * u;
    r.v = kTurnRadius_m * dth * du;
    r.a = kTurnRadius_m * (ddth * du - dth * dth * u);
    r.yaw = M_PI * s;
  }
  return r;
}

struct FlightResult {
  double pos_rms_m = 0.0, vel_rms_mps = 0.0;     // over the whole measured flight
  double pos_max_m = 0.0, vel_max_mps = 0.0;
  double tilt_rms_rad = 0.0, yaw_rms_rad = 0.0;
  double max_speed_mps = 0.0;                    // truth
  double untrusted_s = 0.0;                      // s of measured flight with position_trusted false
  std::uint64_t mocap_delivered = 0;
  std::uint64_t mocap_accepted = 0;
};

struct FlightConfig {
  mocap::MocapParams mocap;
  EstimatorParams estimator;
  sim::ImuParams imu;
  double measure_from_s = 0.5;   // s, errors before this are not counted (start-up)
  double duration_s = kFlightEnd_s;
  /// Called after every IMU step with the time and the estimate (for extra checks).
  std::function<void(double, const Estimate&, const sim::PlantState&)> observe;
};

inline Eigen::Quaterniond attitude_for(const Eigen::Vector3d& z_B_W, double yaw) {
  const Eigen::Vector3d x_c(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d y_B = z_B_W.cross(x_c).normalized();
  const Eigen::Vector3d x_B = y_B.cross(z_B_W);
  Eigen::Matrix3d R;
  R << x_B, y_B, z_B_W;
  return Eigen::Quaterniond(R).normalized();
}

inline FlightResult fly(const FlightConfig& cfg) {
  const sim::VehicleParams vp;
  tools::HarnessConfig hc;
  hc.vehicle = vp;
  hc.imu = cfg.imu;
  hc.p_start_WB = Eigen::Vector3d(0.0, 0.0, kAltitude_m);
  tools::SimHarness harness(hc);
  harness.add_estimation(tools::EstimationConfig{cfg.mocap, cfg.estimator});

  const double kp = 6.0, kd = 4.0;  // 1/s^2, 1/s: position PD on truth
  FlightResult r;
  double se_p = 0.0, se_v = 0.0, se_tilt = 0.0, se_yaw = 0.0;
  std::uint64_t n = 0;
  const auto steps = static_cast<std::int64_t>(std::llround(cfg.duration_s / kImuDt_s));
  for (std::int64_t i = 0; i <= steps; ++i) {
    harness.step([&](const tools::HarnessTick& tick) {
      const double t = double(tick.index * kImuPeriod_ns) * 1e-9;
      const sim::PlantState& x = tick.truth;
      const Estimate e = harness.estimator().estimate();
      if (cfg.observe) cfg.observe(t, e, x);
      if (t >= cfg.measure_from_s && e.filter.position_initialized) {
        const double ep = (e.filter.p_WB - x.p_WB).norm(), ev = (e.filter.v_WB_W - x.v_WB_W).norm();
        const Eigen::Vector3d z_est = e.filter.q_WB * Eigen::Vector3d::UnitZ(), z_true = x.q_WB * Eigen::Vector3d::UnitZ();
        const double et = std::acos(std::clamp(z_est.dot(z_true), -1.0, 1.0));
        const double ey = wrap_pi(yaw_of(e.filter.q_WB) - yaw_of(x.q_WB));
        se_p += ep * ep;
        se_v += ev * ev;
        se_tilt += et * et;
        se_yaw += ey * ey;
        r.pos_max_m = std::max(r.pos_max_m, ep);
        r.vel_max_mps = std::max(r.vel_max_mps, ev);
        r.max_speed_mps = std::max(r.max_speed_mps, x.v_WB_W.norm());
        if (!e.position_trusted) r.untrusted_s += kImuDt_s;
        ++n;
      }
      // Position PD on truth with the drag and gravity compensated: thrust vector and attitude.
      const Reference ref = reference(t);
      const Eigen::Vector3d a_cmd = ref.a + kp * (ref.p - x.p_WB) + kd * (ref.v - x.v_WB_W);
      const Eigen::Vector3d thrust_W =
          vp.mass_kg * (a_cmd - Eigen::Vector3d(0.0, 0.0, vp.gravity_mps2)) + vp.drag_coefficient_kgps * x.v_WB_W;
      attitude::AttitudeSetpoint sp;
      sp.thrust_n = thrust_W.norm();
      sp.q_sp_WB = attitude_for(-thrust_W / sp.thrust_n, ref.yaw);
      return sp;
    });
  }
  r.mocap_delivered = harness.mocap_delivered();
  r.mocap_accepted = harness.mocap_accepted();
  const double nn = double(std::max<std::uint64_t>(n, 1));
  r.pos_rms_m = std::sqrt(se_p / nn);
  r.vel_rms_mps = std::sqrt(se_v / nn);
  r.tilt_rms_rad = std::sqrt(se_tilt / nn);
  r.yaw_rms_rad = std::sqrt(se_yaw / nn);
  return r;
}

}  // namespace swiftlet::estimator::testing
