#include "common/params.hpp"
#include "components/attitude/indi_params.hpp"
#include "sim/vehicle_params.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace swiftlet::attitude {
namespace {

// The effectiveness INDI flew with before it was derived from the vehicle: hand-linearised at
// hover for deploy/vehicles/bebop.yaml and written with five significant digits.
constexpr double kRollBefore = 0.15085, kPitchBefore = 0.14291, kYawBefore = 0.015536, kG2Before = 0.0015152;

TEST(IndiParams, EffectivenessDerivedForTheBebopMatchesTheHandLinearisedValues) {
  const IndiParams p = IndiParams{}.with_vehicle(sim::VehicleParams{});
  const Eigen::Vector4d sx{+1, -1, -1, +1}, sy{+1, +1, -1, -1}, spin{+1, -1, +1, -1};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(p.g1_roll[i], sx[i] * kRollBefore, 5e-5 * kRollBefore) << i;
    EXPECT_NEAR(p.g1_pitch[i], sy[i] * kPitchBefore, 5e-5 * kPitchBefore) << i;
    EXPECT_NEAR(p.g1_yaw[i], -spin[i] * kYawBefore, 5e-5 * kYawBefore) << i;
    EXPECT_NEAR(p.g2_yaw[i], -spin[i] * kG2Before, 5e-5 * kG2Before) << i;
  }
}

TEST(IndiParams, TheVehicleFillsTheModelAndTheScaleIsApplied) {
  sim::VehicleParams v;
  v.max_tilt_deg = 55.0;
  v.rotor_time_constant_s = 0.03;
  IndiParams k;
  k.effectiveness_scale = 0.5;
  const IndiParams p = k.with_vehicle(v);
  const IndiParams truth = IndiParams{}.with_vehicle(v);
  EXPECT_DOUBLE_EQ(p.g1_roll[0], 0.5 * truth.g1_roll[0]);
  EXPECT_DOUBLE_EQ(p.g2_yaw[1], 0.5 * truth.g2_yaw[1]);
  EXPECT_DOUBLE_EQ(p.max_tilt_deg, 55.0);  // 0: the vehicle's
  EXPECT_DOUBLE_EQ(p.actuator_time_constant_s, 0.03);
  EXPECT_DOUBLE_EQ(p.rotor_thrust_coefficient, v.rotor_thrust_coefficient);
  EXPECT_DOUBLE_EQ(p.rotor_speed_max_radps, v.rotor_speed_max_radps);
  EXPECT_DOUBLE_EQ(p.max_roll_pitch_rate_degps, v.max_roll_pitch_rate_degps);
  k.max_tilt_deg = 40.0;
  EXPECT_DOUBLE_EQ(k.with_vehicle(v).max_tilt_deg, 40.0);
  // Nothing about an airframe before with_vehicle.
  EXPECT_TRUE(std::isnan(IndiParams{}.rotor_thrust_coefficient));
  EXPECT_TRUE(std::isnan(IndiParams{}.g1_roll[0]));
}

TEST(IndiParams, BadValuesNameTheKey) {
  for (const char* a : {"filter_cutoff_hz=0", "rate_gain_yaw=-1", "effectiveness_scale=0", "max_tilt_deg=nonsense",
                        "g1_roll=[1, 2, 3, 4]"}) {
    IndiParams p;
    const std::string key = std::string(a).substr(0, std::string(a).find('='));
    try {
      params::apply_assignment(p, a);
      ADD_FAILURE() << a << " was accepted";
    } catch (const params::ParamError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace swiftlet::attitude
