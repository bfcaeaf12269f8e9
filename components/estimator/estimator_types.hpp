#pragma once
// Inputs and outputs of the state estimator, and why an input was turned away.
// No DDS: Eigen and the standard library only; the node does the topics.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <limits>

#include "vehicle/vehicle.hpp"

namespace swiftlet::estimator {

/// One IMU sample (body FRD).
struct ImuInput {
  std::int64_t stamp_ns = 0;                       // ns, sample time
  Eigen::Vector3d w_WB_B{Eigen::Vector3d::Zero()};  // rad/s, measured body rate
  Eigen::Vector3d f_B{Eigen::Vector3d::Zero()};     // m/s^2, measured specific force; (0, 0, -g) level at rest
};

/// One mocap sample, already converted to NED by the mocap component.
struct MocapInput {
  std::int64_t stamp_ns = 0;                                 // ns, camera sample time
  std::uint64_t seq = 0;                                     // -, publisher's sample count
  Eigen::Vector3d p_WB{Eigen::Vector3d::Zero()};             // m, NED
  Eigen::Quaterniond q_WB{Eigen::Quaterniond::Identity()};   // body FRD -> world NED
  bool tracked = true;                                       // false: the mocap system lost the body
};

/// The vehicle constants of the path model (thesis eq. 1 and 4a). No defaults: build it from the
/// vehicle description with of().
struct VehicleModel {
  double mass_kg = std::numeric_limits<double>::quiet_NaN();                // kg
  double drag_coefficient_kgps = std::numeric_limits<double>::quiet_NaN();  // kg/s, F = -Cd v
  double gravity_mps2 = std::numeric_limits<double>::quiet_NaN();           // m/s^2

  /// The model of vehicle v, with mass and drag scaled by `scale` (a deliberate model error).
  static VehicleModel of(const vehicle::VehicleParams& v, const vehicle::ModelScale& scale = {}) {
    return VehicleModel{v.mass_kg * scale.mass_scale, v.drag_coefficient_kgps * scale.drag_scale, v.gravity_mps2};
  }
};

/// What a filter holds, at the stamp of the newest IMU sample it has seen.
struct FilterState {
  std::int64_t stamp_ns = 0;                                 // ns
  Eigen::Vector3d p_WB{Eigen::Vector3d::Zero()};             // m, NED
  Eigen::Vector3d v_WB_W{Eigen::Vector3d::Zero()};           // m/s, NED
  Eigen::Vector3d a_WB_W{Eigen::Vector3d::Zero()};           // m/s^2, modelled dv/dt, NED (0 in level hover)
  Eigen::Quaterniond q_WB{Eigen::Quaterniond::Identity()};   // body FRD -> world NED
  Eigen::Vector3d w_WB_B{Eigen::Vector3d::Zero()};           // rad/s, bias-corrected body rate, FRD
  Eigen::Vector3d gyro_bias_B{Eigen::Vector3d::Zero()};      // rad/s, estimated gyro bias, FRD
  bool attitude_initialized = false;                         // an IMU sample has been seen
  bool position_initialized = false;                         // a mocap sample has been applied
};

/// The estimate the node publishes: the filter state plus how far it can be trusted.
struct Estimate {
  FilterState filter;
  bool position_trusted = false;    // false before N good samples and after a mocap outage
  std::int64_t origin_ns = 0;       // ns, stamp of the newest accepted mocap sample; 0 before any
  double mocap_age_s = 0.0;         // s, filter stamp - origin; NaN before any sample
};

/// Fate of a mocap sample offered to the estimator.
enum class MocapResult {
  Accepted,
  Untracked,   // tracked == false
  Nan,         // non-finite position or quaternion, or a quaternion far from unit norm
  NoImu,       // no IMU sample yet: nothing to put it on
  SeqRepeat,   // same seq as the last accepted sample
  Stale,       // stamp not newer than the last accepted sample
  TooLate,     // older than max_delay_s behind the newest IMU sample
  Jump,        // moved further from the last accepted sample than the gate allows
};
inline constexpr int kMocapResultCount = 8;
const char* to_string(MocapResult r);

/// Fate of an IMU sample.
enum class ImuResult {
  Accepted,
  First,     // the first sample: initializes roll and pitch from gravity, no prediction
  Nan,       // a non-finite element
  Stale,     // stamp not newer than the previous sample
  Clamped,   // accepted, but dt was outside [dt_min_s, dt_max_s] and was clamped
};
const char* to_string(ImuResult r);

}  // namespace swiftlet::estimator
