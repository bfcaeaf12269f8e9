#pragma once
// Parameters of the guidance component. The vehicle comes from the vehicle description
// (vehicle/vehicle.hpp); the defaults here are the original onboard settings (0.5 m PID handover radius, 10 m/s PID speed limit). Every struct
// declares its keys once in visit(); common/params.hpp loads and validates them from YAML.
// Declarations only, no DDS: common/params.hpp loads and checks them.

#include "vehicle/vehicle.hpp"

#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace swiftlet::guidance {

inline constexpr double kDegToRad = std::numbers::pi / 180.0;

/// The path prediction model: linear drag, perfect altitude hold (thesis Part I section III-A).
/// Only max_tilt_deg is a key (an operating limit); the vehicle's facts come from the vehicle
/// description through set_vehicle() and are NaN until then, so no airframe hides in a default.
struct VehicleParams {
  double mass_kg = kUnset;                // kg, as modelled (vehicle mass * model.mass_scale)
  double drag_coefficient_kgps = kUnset;  // kg/s, F_drag = -Cd v, as modelled (* model.drag_scale)
  double gravity_mps2 = kUnset;           // m/s^2
  double max_thrust_to_weight = kUnset;   // -, collective thrust limit over the modelled weight
  double max_tilt_deg = 0.0;              // deg, limit of |roll| and of |pitch|; 0: the vehicle's max_tilt_deg
  double max_tilt_rate_degps = kUnset;    // deg/s, the vehicle's largest roll/pitch rate

  double weight_n() const { return mass_kg * gravity_mps2; }
  double decay_rate_per_s() const { return drag_coefficient_kgps / mass_kg; }
  double max_tilt_rad() const { return max_tilt_deg * kDegToRad; }

  /// Takes mass, drag, gravity, thrust and tilt-rate limits from vehicle v as `scale` says guidance believes
  /// them, and the tilt limit: max_tilt_deg if set (it must not exceed the vehicle's), else the
  /// vehicle's. Returns "" or what is wrong, naming the key.
  std::string set_vehicle(const vehicle::VehicleParams& v, const vehicle::ModelScale& scale) {
    if (max_tilt_deg > v.max_tilt_deg) {
      std::ostringstream s;
      s << "key 'vehicle.max_tilt_deg': " << max_tilt_deg << " deg exceeds the vehicle's max_tilt_deg (" << v.max_tilt_deg
        << " deg); allowed: 0 (the vehicle's) or up to it";
      return s.str();
    }
    mass_kg = v.mass_kg * scale.mass_scale;
    drag_coefficient_kgps = v.drag_coefficient_kgps * scale.drag_scale;
    gravity_mps2 = v.gravity_mps2;
    max_thrust_to_weight = v.max_collective_thrust_n() / weight_n();
    max_tilt_rate_degps = v.max_roll_pitch_rate_degps;
    if (max_tilt_deg == 0.0) max_tilt_deg = v.max_tilt_deg;
    return {};
  }

  /// The model of vehicle v as it is (no model error), at the vehicle's tilt limit unless tilt_deg > 0.
  static VehicleParams of(const vehicle::VehicleParams& v, double tilt_deg = 0.0) {
    VehicleParams m;
    m.max_tilt_deg = tilt_deg;
    const std::string err = m.set_vehicle(v, {});
    if (!err.empty()) throw std::invalid_argument(err);
    return m;
  }

  template <class V>
  void visit(V& v) {
    v.number("max_tilt_deg", max_tilt_deg, 0.0, 89.0,
             "deg, limit of |roll| and of |pitch| commands; 0: the vehicle file's max_tilt_deg");
  }

  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
};

/// One linear transition-loss estimator: value = intercept + per_speed * v_switch + per_angle * rotation.
struct LinearLossParams {
  double intercept = 0.0;   // unit of the estimated quantity (s, m or m/s)
  double per_speed = 0.0;   // unit per (m/s) of speed toward the target at the switch
  double per_angle = 0.0;   // unit per rad of total rotation (accelerate angle + brake angle)

  double at(double speed_mps, double rotation_rad) const {
    return intercept + per_speed * speed_mps + per_angle * rotation_rad;
  }

  template <class V>
  void visit(V& v) {
    v.number("intercept", intercept, -100.0, 100.0, "intercept, in the unit of the estimate");
    v.number("per_speed", per_speed, -100.0, 100.0, "slope per m/s of speed at the switch");
    v.number("per_angle", per_angle, -100.0, 100.0, "slope per rad of total rotation");
  }
};

/// Time, position and speed lost in one kind of attitude transition (thesis Part I section V,
/// section VI-B, Table II); how they are measured: tools/transition_samples.hpp. Without
/// coefficients a model predicts no loss.
struct TransitionModelParams {
  LinearLossParams dt_s;     // s, time lost
  LinearLossParams dp_m;     // m, distance travelled toward the target
  LinearLossParams dv_mps;   // m/s, change of speed toward the target

  template <class V>
  void visit(V& v) {
    v.group("dt_s", dt_s);
    v.group("dp_m", dp_m);
    v.group("dv_mps", dv_mps);
  }
};

/// Used by the bangbang-comp controller variant only. The thesis fits its models to flight data
/// and does not publish the coefficients. They belong to a vehicle: the guidance node loads the
/// fit of the vehicle it flies (deploy/vehicles/<name>.transition.yaml, made by `swiftlet
/// fit-transition --generate ... --vehicle FILE`) and refuses bangbang-comp without one, so the
/// in-code defaults predict no loss. Each model is {dt_s, dp_m, dv_mps}, each {intercept,
/// per_speed, per_angle}.
struct TransitionCompensationParams {
  TransitionModelParams pitch_forward;
  TransitionModelParams pitch_backward;
  TransitionModelParams roll;

  template <class V>
  void visit(V& v) {
    v.group("pitch_forward", pitch_forward);
    v.group("pitch_backward", pitch_backward);
    v.group("roll", roll);
  }
};

/// Solver settings. The bisection keys reproduce the thesis's Algorithm 1 (the baseline).
struct SolverParams {
  std::string solver = "closed-form";     // production solver or the thesis's bisection
  double position_tolerance_m = 1e-6;     // m, |E| at which a root is accepted
  double time_tolerance_s = 1e-9;         // s, bracket width at which a root is accepted
  int max_iterations = 60;                // -, per solve
  double bisection_initial_guess_s = 5.0;    // s, t1 of Algorithm 1 (doubled while it undershoots)
  double bisection_time_tolerance_s = 0.01;  // s, the thesis's switching-time precision
  double bisection_position_tolerance_m = 0.0;  // m, E_T of Algorithm 1 (0: stop on time only)
  double bisection_angle_tolerance_deg = 0.01;  // deg, the thesis's lateral-angle precision

  template <class V>
  void visit(V& v) {
    v.choice("solver", solver, {"closed-form", "bisection"}, "switching-time and lateral solver");
    v.number("position_tolerance_m", position_tolerance_m, 1e-12, 1.0, "m, accepted position residual");
    v.number("time_tolerance_s", time_tolerance_s, 1e-15, 0.1, "s, accepted bracket width");
    v.number("max_iterations", max_iterations, 1, 200, "-, iterations per solve");
    v.number("bisection_initial_guess_s", bisection_initial_guess_s, 0.01, 100.0, "s, t1 of Algorithm 1");
    v.number("bisection_time_tolerance_s", bisection_time_tolerance_s, 1e-15, 1.0, "s, bisection bracket width");
    v.number("bisection_position_tolerance_m", bisection_position_tolerance_m, 0.0, 10.0, "m, E_T of Algorithm 1");
    v.number("bisection_angle_tolerance_deg", bisection_angle_tolerance_deg, 1e-12, 10.0,
             "deg, lateral-angle bisection bracket width");
  }
};

struct AltitudeParams {
  double kp_per_s2 = 4.0;            // 1/s^2, vertical acceleration per m of altitude error
  double ki_per_s3 = 1.0;            // 1/s^3
  double kd_per_s = 3.0;             // 1/s, on vertical speed error
  double integral_limit_mps2 = 2.0;  // m/s^2, |ki * integral| bound
  double max_vertical_accel_mps2 = 6.0;  // m/s^2, bound on the PID's vertical acceleration

  template <class V>
  void visit(V& v) {
    v.number("kp_per_s2", kp_per_s2, 0.0, 100.0, "1/s^2, vertical acceleration per m of altitude error");
    v.number("ki_per_s3", ki_per_s3, 0.0, 100.0, "1/s^3, integral gain");
    v.number("kd_per_s", kd_per_s, 0.0, 100.0, "1/s, vertical speed gain");
    v.number("integral_limit_mps2", integral_limit_mps2, 0.0, 20.0, "m/s^2, integral contribution bound");
    v.number("max_vertical_accel_mps2", max_vertical_accel_mps2, 0.1, 50.0, "m/s^2, vertical acceleration bound");
  }
};

/// The PID baseline (thesis Part I section VI-A): position -> velocity -> acceleration -> attitude,
/// one set of gains for every manoeuvre. Also the handover controller of bang-bang.
/// The gains were tuned in the plant + INDI closed loop (tests/guidance/test_closed_loop.cpp,
/// 30 deg max tilt, legs of 2 to 8 m forward and forward-sideways) for what the thesis's PID
/// shows in Table III: a high-gain velocity loop that barely overshoots (1-2 cm) and still
/// arrives. Linearised, e'' + (kp_vel + Cd/m) e' + kp_vel kp_pos e = 0 gives a damping of 0.8;
/// a stiffer position gain overshoots once braking saturates at the tilt limit. On vehicles with
/// less drag it saturates sooner: each vehicle's kp_pos_per_s is in <vehicle>.pid.yaml (`swiftlet
/// tune-pid`), which guidance applies over these defaults (docs/vehicles.md, PID gains per vehicle).
struct PidParams {
  double kp_pos_per_s = 3.0;          // 1/s, velocity command per m of position error
  double max_speed_mps = 10.0;        // m/s, horizontal velocity command limit (thesis: 10 m/s)
  double kp_vel_per_s = 5.0;          // 1/s, acceleration per m/s of velocity error
  double ki_vel_per_s2 = 0.5;         // 1/s^2
  double kd_vel = 0.05;               // -, acceleration per m/s^2 of velocity-error rate
  double integral_limit_mps2 = 2.0;   // m/s^2, |ki * integral| bound per axis

  template <class V>
  void visit(V& v) {
    v.number("kp_pos_per_s", kp_pos_per_s, 0.0, 100.0, "1/s, velocity command per m of position error");
    v.number("max_speed_mps", max_speed_mps, 0.1, 50.0, "m/s, horizontal velocity command limit");
    v.number("kp_vel_per_s", kp_vel_per_s, 0.0, 100.0, "1/s, acceleration per m/s of velocity error");
    v.number("ki_vel_per_s2", ki_vel_per_s2, 0.0, 100.0, "1/s^2, velocity integral gain");
    v.number("kd_vel", kd_vel, 0.0, 10.0, "-, acceleration per m/s^2 of velocity-error rate");
    v.number("integral_limit_mps2", integral_limit_mps2, 0.0, 20.0, "m/s^2, integral contribution bound");
  }
};

struct BangBangParams {
  double axis_hysteresis_m = 0.3;        // m, the other axis must lead by this to become critical
  double switch_threshold_s = 0.01;      // s, brake once the switching time is below this
  double max_speed_fraction = 0.95;      // -, desired speed clamp as a fraction of terminal speed
  double pid_handover_radius_m = 0.5;    // m, rest targets: PID takes over within this distance
  double rest_speed_mps = 0.05;          // m/s, desired speeds below this mean "end in rest"
  double min_leg_length_m = 0.01;        // m, shorter legs are held by PID

  template <class V>
  void visit(V& v) {
    v.number("axis_hysteresis_m", axis_hysteresis_m, 0.0, 10.0, "m, critical-axis switching margin");
    v.number("switch_threshold_s", switch_threshold_s, 0.0, 1.0, "s, brake when the switching time is below");
    v.number("max_speed_fraction", max_speed_fraction, 0.1, 0.999, "-, desired speed limit over terminal speed");
    v.number("pid_handover_radius_m", pid_handover_radius_m, 0.0, 10.0, "m, PID handover radius at rest targets");
    v.number("rest_speed_mps", rest_speed_mps, 0.0, 1.0, "m/s, desired speed treated as rest");
    v.number("min_leg_length_m", min_leg_length_m, 1e-4, 1.0, "m, legs shorter than this are held by PID");
  }
};

/// Everything the guidance component reads.
struct GuidanceParams {
  std::string controller = "bangbang";   // bangbang, bangbang-comp (with compensation) or pid
  double max_dt_s = 0.05;                // s, integrator step clamp when samples are late
  VehicleParams vehicle;              // the prediction model; set_vehicle() before use
  vehicle::ModelScale model;          // what guidance believes of the vehicle (1: the truth)
  SolverParams solver;
  BangBangParams bangbang;
  TransitionCompensationParams compensation;
  PidParams pid;
  AltitudeParams altitude;

  template <class V>
  void visit(V& v) {
    v.choice("controller", controller, {"bangbang", "bangbang-comp", "pid"}, "guidance law");
    v.number("max_dt_s", max_dt_s, 1e-4, 1.0, "s, integration step clamp");
    v.group("vehicle", vehicle);
    v.group("model", model);
    v.group("solver", solver);
    v.group("bangbang", bangbang);
    v.group("compensation", compensation);
    v.group("pid", pid);
    v.group("altitude", altitude);
  }

};

}  // namespace swiftlet::guidance
