#pragma once
// What the attitude loop flies when its setpoints go stale: level at hover thrust, then, after a
// while, a controlled descent. Eigen and the standard library only.

#include <algorithm>
#include <cmath>

namespace swiftlet::attitude {

struct FailsafeParams {
  double descend_after_s = 1.0;      // s of stale setpoints spent hovering before the descent
  double descent_rate_mps = 0.5;     // m/s, descent speed
  double vertical_gain_per_s = 3.0;  // 1/s, vertical acceleration per m/s of descent-speed error

  template <class V>
  void visit(V& v) {
    v.number("descend_after_s", descend_after_s, 0.0, 600.0, "s of stale setpoints hovering level before descending");
    v.number("descent_rate_mps", descent_rate_mps, 0.05, 5.0, "m/s, failsafe descent speed");
    v.number("vertical_gain_per_s", vertical_gain_per_s, 0.1, 50.0, "1/s, failsafe descent-speed gain");
  }
};

/// Collective thrust (N) while setpoints have been stale for stale_s: hover thrust, then the
/// thrust that holds descent_rate_mps. vz_mps is the vertical velocity (NED, + down); cos_tilt
/// the cosine of the tilt, so that the vertical part of the thrust is what is controlled;
/// drag_coefficient_kgps the vehicle's linear drag (F = -Cd v), whose vertical part the descent
/// thrust cancels so that the descent-speed error decays at vertical_gain_per_s and the descent
/// settles at descent_rate_mps rather than below it.
inline double failsafe_thrust_n(const FailsafeParams& p, double stale_s, double mass_kg, double gravity_mps2,
                                double vz_mps, double cos_tilt, double drag_coefficient_kgps) {
  const double c = std::max(cos_tilt, 0.5);
  if (stale_s < p.descend_after_s || !std::isfinite(vz_mps)) return mass_kg * gravity_mps2 / c;
  const double a_up = gravity_mps2 - drag_coefficient_kgps / mass_kg * vz_mps +
                      p.vertical_gain_per_s * (vz_mps - p.descent_rate_mps);
  return std::clamp(mass_kg * a_up / c, 0.3 * mass_kg * gravity_mps2, 1.5 * mass_kg * gravity_mps2);
}

}  // namespace swiftlet::attitude
