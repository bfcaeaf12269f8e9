// The vehicle description: derived quantities, the shipped files, refusals of bad files, and
// every component's model built from one vehicle file.

#include "components/attitude/indi_params.hpp"
#include "components/estimator/estimator_types.hpp"
#include "components/guidance/params.hpp"
#include "sim/plant.hpp"
#include "vehicle/vehicle_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <string>

namespace swiftlet::vehicle {
namespace {

const std::string kDeploy = SWIFTLET_DEPLOY_DIR;
constexpr double kDeg = std::numbers::pi / 180.0;

// Every key, in a vehicle file's form. Values are a map so that one key can be changed or left out.
std::map<std::string, std::string> bebop_keys() {
  return {{"mass_kg", "0.452"},
          {"inertia_kgm2", "[1.8e-3, 1.9e-3, 3.3e-3]"},
          {"arm_length_m", "0.12"},
          {"rotor_azimuth_deg", "[-45, 45, 135, -135]"},
          {"rotor_spin", "[1, -1, 1, -1]"},
          {"rotor_thrust_coefficient", "2.3094e-6"},
          {"rotor_torque_coefficient", "3.7e-8"},
          {"rotor_inertia_kgm2", "5.0e-6"},
          {"rotor_time_constant_s", "0.02"},
          {"rotor_speed_min_radps", "300"},
          {"rotor_speed_max_radps", "1200"},
          {"drag_coefficient_kgps", "0.57"},
          {"max_tilt_deg", "70"},
          {"max_roll_pitch_rate_degps", "360"},
          {"max_yaw_rate_degps", "180"},
          {"gravity_mps2", "9.81"}};
}

std::string write(const std::string& name, const std::map<std::string, std::string>& keys) {
  const std::string path = ::testing::TempDir() + "/" + name + ".yaml";
  std::ofstream out(path);
  for (const auto& [k, v] : keys) out << k << ": " << v << "\n";
  return path;
}

// The message of the ParamError load_vehicle_file throws for `keys` ("" when it loads).
std::string refusal(const std::string& name, const std::map<std::string, std::string>& keys) {
  try {
    load_vehicle_file(write(name, keys));
  } catch (const params::ParamError& e) {
    return e.what();
  }
  return {};
}

TEST(Vehicle, BebopDerivedQuantities) {
  const VehicleParams v = load_vehicle_file(kDeploy + "/vehicles/bebop.yaml");
  // w_h = sqrt(m g / 4 k) = sqrt(0.452 * 9.81 / (4 * 2.3094e-6)).
  EXPECT_NEAR(v.hover_rotor_speed_radps(), 692.83, 0.01);
  EXPECT_NEAR(v.max_thrust_to_weight(), 3.0, 1e-3);
  EXPECT_NEAR(v.max_level_tilt_rad() / kDeg, std::acos(1.0 / v.max_thrust_to_weight()) / kDeg, 1e-12);
  EXPECT_NEAR(v.max_level_tilt_rad() / kDeg, 70.53, 0.01);
  // The X layout is exactly symmetric: rotor 0 front-left, at 45 deg on both axes.
  const Eigen::Vector3d r0 = v.rotor_position_B_m(0);
  EXPECT_EQ(r0.x(), -r0.y());
  EXPECT_EQ(r0.x(), 0.12 * std::numbers::sqrt2 / 2.0);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) sum += v.rotor_position_B_m(i);
  EXPECT_EQ(sum.norm(), 0.0);
  // G1 thrust row: 2 k w_h, N per rad/s.
  EXPECT_NEAR(v.indi_g1()(3, 0), 2.0 * 2.3094e-6 * v.hover_rotor_speed_radps(), 1e-15);
}

TEST(Vehicle, EveryShippedVehicleLoadsAndCanHoverAndSteer) {
  for (const char* name : {"bebop", "crazyflie", "camera-quad"}) {
    const VehicleParams v = load_vehicle_file(kDeploy + "/vehicles/" + name + ".yaml");
    EXPECT_GE(v.max_thrust_to_weight(), 1.2) << name;
    EXPECT_LE(v.max_tilt_rad(), v.max_level_tilt_rad()) << name;
    EXPECT_EQ(v.validate(), "") << name;
  }
  // The three are different vehicles: a ~30 g one, the Bebop, a 0.9 kg one with a lower thrust margin.
  const VehicleParams cf = load_vehicle_file(kDeploy + "/vehicles/crazyflie.yaml");
  const VehicleParams cam = load_vehicle_file(kDeploy + "/vehicles/camera-quad.yaml");
  EXPECT_NEAR(cf.mass_kg, 0.03, 0.005);
  EXPECT_NEAR(cf.max_thrust_to_weight(), 2.25, 0.01);
  EXPECT_NEAR(cam.max_thrust_to_weight(), 2.0, 0.01);
  EXPECT_LT(cam.max_level_tilt_rad(), 70.0 * kDeg);  // the Bebop's tilt limit could not be held
  EXPECT_LT(cam.drag_coefficient_kgps / cam.mass_kg, 0.57 / 0.452);
}

TEST(Vehicle, AFileWithEveryKeyLoads) {
  EXPECT_EQ(refusal("complete", bebop_keys()), "");
}

TEST(Vehicle, EveryMissingKeyIsNamedWithWhatIsAllowed) {
  for (const auto& [key, value] : bebop_keys()) {
    auto keys = bebop_keys();
    keys.erase(key);
    const std::string path = ::testing::TempDir() + "/missing.yaml";
    const std::string e = refusal("missing", keys);
    EXPECT_NE(e.find(path + ": key '" + key + "' is missing"), std::string::npos) << e;
    EXPECT_NE(e.find("allowed:"), std::string::npos) << e;
  }
}

TEST(Vehicle, BadValuesAreRefusedNamingFileKeyAndAllowed) {
  struct Case {
    const char* key;
    const char* value;
    const char* says;
  };
  for (const Case& c : {Case{"mass_kg", "-1", "allowed: [0.005, 50]"},
                        Case{"mass_kg", "heavy", "is not a number"},
                        Case{"mass_kg", "2.0", "cannot hover"},          // T/W 0.68
                        Case{"mass_kg", "1.2", "no margin to steer"},    // T/W 1.13
                        Case{"max_tilt_deg", "75", "allowed: at most acos(1 / (T/W)) = 70.5"},
                        Case{"rotor_spin", "[1, 1, -1, -1]", "cannot produce yaw"},
                        Case{"rotor_spin", "[1, -1, 1, 1]", "cannot hover without yawing"},
                        Case{"rotor_spin", "[1, -1, 0.5, -1]", "allowed: +1"},
                        Case{"rotor_torque_coefficient", "0", "cannot produce yaw"},
                        Case{"rotor_azimuth_deg", "[-45, 45, 120, -135]", "not balanced"},
                        Case{"inertia_kgm2", "[1e-3, 1e-3, 3e-3]", "not the inertia of a rigid body"},
                        Case{"inertia_kgm2", "[0, 1e-3, 1e-3]", "allowed: [1e-08, 10]"},
                        Case{"rotor_speed_min_radps", "1300", "must be below rotor_speed_max_radps"},
                        Case{"no_such_key", "1", "unknown key 'no_such_key'"}}) {
    auto keys = bebop_keys();
    keys[c.key] = c.value;
    const std::string e = refusal("bad", keys);
    const std::string path = ::testing::TempDir() + "/bad.yaml";
    EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << c.key << "=" << c.value << ": " << e;
    EXPECT_NE(e.find(c.key), std::string::npos) << c.key << "=" << c.value << ": " << e;
    EXPECT_NE(e.find(c.says), std::string::npos) << c.key << "=" << c.value << ": " << e;
  }
}

TEST(Vehicle, TransitionFitLivesBesideTheVehicle) {
  EXPECT_EQ(transition_fit_path("vehicles/bebop.yaml"), "vehicles/bebop.transition.yaml");
  EXPECT_EQ(transition_fit_path("/tmp/my"), "/tmp/my.transition.yaml");
}

// A vehicle that differs from the Bebop in every key: each component's model built from it must
// carry its values, not a default.
TEST(Vehicle, EveryComponentBuildsItsModelFromTheVehicleFile) {
  const std::map<std::string, std::string> other = {{"mass_kg", "0.8"},
                                                    {"inertia_kgm2", "[4e-3, 5e-3, 8e-3]"},
                                                    {"arm_length_m", "0.2"},
                                                    {"rotor_azimuth_deg", "[-40, 40, 140, -140]"},
                                                    {"rotor_spin", "[-1, 1, -1, 1]"},
                                                    {"rotor_thrust_coefficient", "4e-6"},
                                                    {"rotor_torque_coefficient", "8e-8"},
                                                    {"rotor_inertia_kgm2", "2e-5"},
                                                    {"rotor_time_constant_s", "0.03"},
                                                    {"rotor_speed_min_radps", "250"},
                                                    {"rotor_speed_max_radps", "1000"},
                                                    {"drag_coefficient_kgps", "0.25"},
                                                    {"max_tilt_deg", "50"},
                                                    {"max_roll_pitch_rate_degps", "250"},
                                                    {"max_yaw_rate_degps", "150"},
                                                    {"gravity_mps2", "9.8"}};
  const std::map<std::string, std::string> bebop = bebop_keys();
  for (const auto& [k, v] : other) ASSERT_NE(bebop.at(k), v) << k;
  const VehicleParams v = load_vehicle_file(write("other", other));
  const double w_h = std::sqrt(0.8 * 9.8 / (4.0 * 4e-6));
  EXPECT_NEAR(v.hover_rotor_speed_radps(), w_h, 1e-9);
  EXPECT_NEAR(v.max_thrust_to_weight(), 4.0 * 4e-6 * 1000.0 * 1000.0 / (0.8 * 9.8), 1e-12);

  // Plant.
  const sim::Plant plant(v);
  EXPECT_EQ(plant.params().mass_kg, 0.8);
  EXPECT_EQ(plant.params().rotor_spin, Eigen::Vector4d(-1, 1, -1, 1));

  // Estimator: the path model, with and without a deliberate error.
  const estimator::VehicleModel em = estimator::VehicleModel::of(v);
  EXPECT_EQ(em.mass_kg, 0.8);
  EXPECT_EQ(em.drag_coefficient_kgps, 0.25);
  EXPECT_EQ(em.gravity_mps2, 9.8);
  EXPECT_DOUBLE_EQ(estimator::VehicleModel::of(v, ModelScale{1.0, 2.0}).drag_coefficient_kgps, 0.5);

  // Guidance: prediction, lateral angle and altitude feedforward (mass, drag, gravity, T/W, tilt).
  guidance::GuidanceParams gp;
  ASSERT_EQ(gp.vehicle.set_vehicle(v, gp.model), "");
  EXPECT_EQ(gp.vehicle.mass_kg, 0.8);
  EXPECT_EQ(gp.vehicle.drag_coefficient_kgps, 0.25);
  EXPECT_EQ(gp.vehicle.gravity_mps2, 9.8);
  EXPECT_NEAR(gp.vehicle.max_thrust_to_weight, v.max_thrust_to_weight(), 1e-12);
  EXPECT_EQ(gp.vehicle.max_tilt_deg, 50.0);
  guidance::VehicleParams believed;
  ASSERT_EQ(believed.set_vehicle(v, ModelScale{2.0, 0.5}), "");
  EXPECT_DOUBLE_EQ(believed.mass_kg, 1.6);
  EXPECT_DOUBLE_EQ(believed.drag_coefficient_kgps, 0.125);
  EXPECT_NEAR(believed.max_thrust_to_weight, v.max_thrust_to_weight() / 2.0, 1e-12);  // thrust over believed weight
  guidance::VehicleParams too_steep;
  too_steep.max_tilt_deg = 60.0;
  EXPECT_NE(too_steep.set_vehicle(v, {}).find("'vehicle.max_tilt_deg'"), std::string::npos);

  // Attitude: INDI effectiveness from geometry and inertia at hover, rotor limits, thrust mapping.
  const attitude::IndiParams ip = attitude::IndiParams{}.with_vehicle(v);
  const double a = 40.0 * kDeg;
  const double dT = 2.0 * 4e-6 * w_h;
  // Rotor 0 at azimuth -40 deg: y = -0.2 sin 40, x = 0.2 cos 40; spin -1.
  EXPECT_NEAR(ip.g1_roll[0], 0.2 * std::sin(a) * dT / 4e-3, 1e-12);
  EXPECT_NEAR(ip.g1_pitch[0], 0.2 * std::cos(a) * dT / 5e-3, 1e-12);
  EXPECT_NEAR(ip.g1_yaw[0], +2.0 * 8e-8 * w_h / 8e-3, 1e-12);
  EXPECT_NEAR(ip.g2_yaw[0], +2e-5 / 8e-3, 1e-15);
  EXPECT_EQ(ip.rotor_thrust_coefficient, 4e-6);
  EXPECT_EQ(ip.rotor_speed_min_radps, 250.0);
  EXPECT_EQ(ip.rotor_speed_max_radps, 1000.0);
  EXPECT_EQ(ip.actuator_time_constant_s, 0.03);
  EXPECT_EQ(ip.max_tilt_deg, 50.0);
  EXPECT_EQ(ip.max_roll_pitch_rate_degps, 250.0);
  EXPECT_EQ(ip.max_yaw_rate_degps, 150.0);
}

}  // namespace
}  // namespace swiftlet::vehicle
