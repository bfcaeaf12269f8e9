#pragma once
// The bang-bang MPC of the thesis (Part I section III, Part III 4.2): a bang-bang manoeuvre on
// the critical axis, a minimum-effort constant angle on the other, re-solved every update.
// No DDS: Eigen and the standard library only; the node does the topics.

#include <optional>

#include "components/guidance/altitude.hpp"
#include "components/guidance/axis.hpp"
#include "components/guidance/lateral.hpp"
#include "components/guidance/leg.hpp"
#include "components/guidance/params.hpp"
#include "components/guidance/pid.hpp"
#include "components/guidance/switching.hpp"
#include "components/guidance/types.hpp"

namespace swiftlet::guidance {

/// The horizontal situation of one leg in the leg frame L (x forward, y right, z down).
struct LegState {
  Eigen::Vector2d p_BT_L = Eigen::Vector2d::Zero();   // m, target minus vehicle position, in L
  Eigen::Vector2d v_WB_L = Eigen::Vector2d::Zero();   // m/s, vehicle velocity in world, in L
  double desired_speed_mps = 0.0;                     // m/s, at the target along the critical axis
  double pitch_rad = 0.0;                             // rad, measured pitch: the 1/cos(theta) coupling
                                                      // of a roll-critical leg (thesis Part III 4.2.1)
};

enum class SolverKind { ClosedForm, Bisection };

struct PlanSettings {
  VehicleParams vehicle;
  SolverParams solver;
  double max_speed_fraction = 0.95;                    // -, desired-speed clamp over terminal speed
  std::optional<TransitionCompensationParams> compensation;  // set: bangbang-comp
};

/// One full solve: critical axis (switching time) and lateral axis (constant angle).
struct Plan {
  Axis axis = Axis::X;
  double direction = 1.0;                // -, +1 when the target lies along +axis
  SwitchResult critical;
  LateralResult lateral;
  TransitionLoss loss;                   // applied to the braking segment (zero without compensation)
  double accel_mps2 = 0.0;               // m/s^2, critical-axis thrust acceleration magnitude
  double saturation_angle_rad = 0.0;     // rad, critical-axis command while accelerating (pitch or roll)
  double lateral_angle_rad = 0.0;        // rad, other-axis command (roll or pitch)
  double desired_speed_mps = 0.0;        // m/s, after clamping
  bool desired_speed_clamped = false;
  int evaluations = 0;                   // -, closed-form evaluations, both axes
  int iterations = 0;                    // -, solver iterations, both axes
};

/// Plans a leg on the given critical axis. Pure: no state, no allocation.
Plan plan_leg(const LegState& leg, Axis axis, const PlanSettings& settings,
              SolverKind solver = SolverKind::ClosedForm);

/// Critical-axis braking acceleration (m/s^2) of a signed tilt angle.
double critical_accel(const VehicleParams& v, Axis axis, double tilt_rad, double pitch_rad);

/// The bang-bang controller; variants "bangbang" and "bangbang-comp" (params.controller).
class BangBangController {
 public:
  explicit BangBangController(const GuidanceParams& params);

  /// command = controller.update(state, target); t_s is the sample time (s), used for dt and
  /// for the length of a paused transition.
  GuidanceOutput update(const GuidanceState& state, const Target& target, double t_s);
  void reset();
  Mode mode() const { return mode_; }

 private:
  GuidanceOutput accelerate(const LegState& leg, double t_s, GuidanceStatus& st);
  GuidanceOutput brake(const LegState& leg, GuidanceStatus& st, bool& leg_done);
  GuidanceOutput attitude(Axis axis, double critical_rad, double lateral_rad) const;

  GuidanceParams params_;
  PlanSettings settings_;
  SolverKind solver_;
  PidController pid_;
  AltitudeController altitude_;
  LegTracker leg_;
  Mode mode_ = Mode::Accelerate;
  std::optional<Axis> axis_;
  double direction_ = 1.0;             // -, sign of the target along the locked axis
  double transition_end_s_ = 0.0;      // s, sample time at which a paused transition ends
  double held_lateral_rad_ = 0.0;      // rad, lateral command held through a transition
  double held_brake_rad_ = 0.0;        // rad, critical command held through a transition
  bool pid_latched_ = false;
  double last_t_s_ = 0.0;
  bool have_t_ = false;
};

}  // namespace swiftlet::guidance
