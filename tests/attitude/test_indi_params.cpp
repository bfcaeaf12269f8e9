#include "common/params.hpp"
#include "components/attitude/indi_params.hpp"
#include "sim/vehicle_params.hpp"

#include <gtest/gtest.h>

namespace swiftlet::attitude {
namespace {

TEST(IndiParams, DefaultsAreValidAndLinearisedAtBebopHover) {
  const IndiParams p;
  EXPECT_EQ(params::check(p), "");
  const sim::VehicleParams v;
  const double wh = v.hover_rotor_speed_radps();
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d r = v.rotor_position_B_m(i);
    const double s = sim::kRotorSpin[static_cast<std::size_t>(i)];
    const double dT = 2.0 * v.rotor_thrust_coefficient * wh;  // dT/dw at hover
    EXPECT_NEAR(p.g1_roll[i], -r.y() * dT / v.inertia_kgm2.x(), 1e-4 * std::abs(p.g1_roll[i])) << i;
    EXPECT_NEAR(p.g1_pitch[i], r.x() * dT / v.inertia_kgm2.y(), 1e-4 * std::abs(p.g1_pitch[i])) << i;
    EXPECT_NEAR(p.g1_yaw[i], -s * 2.0 * v.rotor_torque_coefficient * wh / v.inertia_kgm2.z(),
                1e-4 * std::abs(p.g1_yaw[i])) << i;
    EXPECT_NEAR(p.g2_yaw[i], -s * v.rotor_inertia_kgm2 / v.inertia_kgm2.z(), 1e-4 * std::abs(p.g2_yaw[i])) << i;
  }
  EXPECT_DOUBLE_EQ(p.rotor_thrust_coefficient, v.rotor_thrust_coefficient);
  EXPECT_DOUBLE_EQ(p.rotor_speed_min_radps, v.rotor_speed_min_radps);
  EXPECT_DOUBLE_EQ(p.rotor_speed_max_radps, v.rotor_speed_max_radps);
  EXPECT_DOUBLE_EQ(p.actuator_time_constant_s, v.rotor_time_constant_s);
  EXPECT_DOUBLE_EQ(p.max_tilt_deg, v.max_tilt_deg);
  EXPECT_DOUBLE_EQ(p.max_roll_pitch_rate_degps, v.max_roll_pitch_rate_degps);
  EXPECT_DOUBLE_EQ(p.max_yaw_rate_degps, v.max_yaw_rate_degps);
}

TEST(IndiParams, BadValuesNameTheKey) {
  for (const char* a : {"filter_cutoff_hz=0", "rate_gain_yaw=-1", "g1_roll=[1, 2, 3]", "max_tilt_deg=nonsense",
                        "actuator_time_constant_s=2"}) {
    IndiParams p;
    const std::string key = std::string(a).substr(0, std::string(a).find('='));
    try {
      params::apply_assignment(p, a);
      ADD_FAILURE() << a << " was accepted";
    } catch (const params::ParamError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos) << e.what();
    }
  }
  IndiParams p;
  p.g1_pitch = p.g1_roll;  // pitch indistinguishable from roll
  EXPECT_NE(params::check(p).find("g1_pitch"), std::string::npos);
  p = IndiParams{};
  p.rotor_speed_min_radps = 2000.0;
  EXPECT_NE(params::check(p).find("rotor_speed_min_radps"), std::string::npos);
}

}  // namespace
}  // namespace swiftlet::attitude
