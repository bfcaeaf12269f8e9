#pragma once
// The analytical path prediction of the thesis (Part I equations (1) and (2), Appendix A):
// along one horizontal axis of the leg frame L, with a constant attitude and perfect altitude
// hold, m x'' = F - Cd x', where F = W tan(theta) along x and F = W tan(phi) / cos(theta)
// along y (ZYX Euler angles, Appendix B.2). With a = F / m and k = Cd / m:
//   x(t)  = c1 e^{-k t} + c2 + (a / k) t        (1a)
//   x'(t) = -k c1 e^{-k t} + a / k              (1b)
//   c1 = -(x0' - a / k) / k,  c2 = x0 - c1      (Appendix A, t0 = 0)
// No DDS: Eigen and the standard library only; the node does the topics.

#include <cmath>

namespace swiftlet::guidance {

/// Counts closed-form evaluations of the model (one per position, velocity or explicit
/// time-from-speed evaluation), so a solve can report its cost the way the thesis does.
struct ModelEvaluations {
  int count = 0;  // -, closed-form evaluations
  void add(int n = 1) { count += n; }
};

/// Horizontal acceleration (m/s^2) along the leg x axis (forward) of a forward tilt alpha_x
/// (rad, alpha_x = -pitch in FRD/NED).
inline double accel_x_from_tilt(double alpha_x_rad, double g_mps2) { return g_mps2 * std::tan(alpha_x_rad); }

/// Horizontal acceleration (m/s^2) along the leg y axis (right) of roll phi at pitch theta.
inline double accel_y_from_tilt(double phi_rad, double theta_rad, double g_mps2) {
  return g_mps2 * std::tan(phi_rad) / std::cos(theta_rad);
}

/// One constant-attitude segment of the prediction along one axis, starting at t = 0.
struct Segment {
  double p0_m = 0.0;        // m, position at t = 0
  double v0_mps = 0.0;      // m/s, velocity at t = 0
  double accel_mps2 = 0.0;  // m/s^2, thrust acceleration a (drag excluded)
  double k_per_s = 1.0;     // 1/s, Cd / m

  /// Terminal velocity a / k (m/s).
  double terminal_mps() const { return accel_mps2 / k_per_s; }
  /// c1 of Appendix A (m).
  double c1() const { return -(v0_mps - terminal_mps()) / k_per_s; }
  /// c2 of Appendix A (m).
  double c2() const { return p0_m - c1(); }

  /// Equation (1a). Written as p0 + c1 (e^{-kt} - 1) + (a/k) t, which equals c1 e^{-kt} + c2 +
  /// (a/k) t but keeps full precision for small k t.
  double position(double t_s, ModelEvaluations& n) const {
    n.add();
    return p0_m + c1() * std::expm1(-k_per_s * t_s) + terminal_mps() * t_s;
  }
  /// Equation (1b).
  double velocity(double t_s, ModelEvaluations& n) const {
    n.add();
    return terminal_mps() + (v0_mps - terminal_mps()) * std::exp(-k_per_s * t_s);
  }
  /// Equation (1b) solved for t: when the velocity reaches v_mps. Negative when v_mps lies
  /// behind (the continuation of the segment into the past), NaN when the segment never
  /// attains it in either direction.
  double time_to_velocity(double v_mps, ModelEvaluations& n) const {
    n.add();
    const double vt = terminal_mps();
    return std::log((v0_mps - vt) / (v_mps - vt)) / k_per_s;
  }
};

/// (1 - e^{-kT}) / k (s), via expm1 so that it keeps full precision for small k T.
inline double drag_horizon_s(double k_per_s, double t_s) { return -std::expm1(-k_per_s * t_s) / k_per_s; }

/// m, the distance to rest from speed v_mps under a full brake: m v' = -F - Cd v, so with a = F / m
/// and k = Cd / m, d = v / k - (a / k^2) ln(1 + k v / a) (v^2 / 2a without drag).
inline double braking_distance_m(double v_mps, double accel_mps2, double k_per_s) {
  if (k_per_s <= 0.0) return v_mps * v_mps / (2.0 * accel_mps2);
  return v_mps / k_per_s - accel_mps2 / (k_per_s * k_per_s) * std::log1p(k_per_s * v_mps / accel_mps2);
}

}  // namespace swiftlet::guidance
