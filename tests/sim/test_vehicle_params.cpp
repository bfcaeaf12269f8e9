#include "common/params.hpp"
#include "sim/vehicle_params.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <string>
#include <vector>

namespace swiftlet::sim {
namespace {

const std::string kBebop = std::string(SWIFTLET_DEPLOY_DIR) + "/vehicles/bebop.yaml";

void collect_keys(const YAML::Node& n, const std::string& prefix, std::vector<std::string>& out) {
  if (!n.IsMap()) {
    out.push_back(prefix);
    return;
  }
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    collect_keys(kv.second, prefix.empty() ? k : prefix + "." + k, out);
  }
}

TEST(VehicleParams, DefaultsAreValidAndMatchSeedTableI) {
  const VehicleParams p;
  EXPECT_EQ(params::check(p), "");
  EXPECT_DOUBLE_EQ(p.mass_kg, 0.452);
  EXPECT_NEAR(p.max_thrust_to_weight(), 3.0, 1e-3);
  EXPECT_NEAR(p.max_tilt_rad(), 70.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(p.max_roll_pitch_rate_radps(), 2.0 * M_PI, 1e-12);
  EXPECT_NEAR(p.max_yaw_rate_radps(), M_PI, 1e-12);
  const double w = p.hover_rotor_speed_radps();
  EXPECT_NEAR(4.0 * p.rotor_thrust_coefficient * w * w, p.weight_n(), 1e-12);
  // Full tilt at constant altitude must be reachable: W / cos(70 deg) <= max thrust.
  EXPECT_LE(p.weight_n() / std::cos(p.max_tilt_rad()), p.max_collective_thrust_n());
}

TEST(VehicleParams, BebopFileLoadsAndEqualsDefaults) {
  VehicleParams p;
  p.mass_kg = 1.0;
  ASSERT_NO_THROW(params::load_file(p, kBebop));
  const VehicleParams d;
  EXPECT_EQ(params::dump(p)["mass_kg"].as<double>(), 0.452);
  // The code defaults are the Bebop file: a node started without the file flies the same vehicle.
  std::vector<std::string> keys;
  collect_keys(params::dump(d), "", keys);
  const YAML::Node file = YAML::LoadFile(kBebop);
  std::vector<std::string> file_keys;
  collect_keys(file, "", file_keys);
  EXPECT_EQ(keys.size(), file_keys.size()) << "bebop.yaml must list every key";
  EXPECT_EQ(YAML::Dump(params::dump(p)), YAML::Dump(params::dump(d)));
}

TEST(VehicleParams, EveryBadKeyIsNamed) {
  std::vector<std::string> keys;
  collect_keys(params::dump(VehicleParams{}), "", keys);
  ASSERT_GE(keys.size(), 14u);
  for (const auto& key : keys) {
    const bool is_vector = params::detail::find(params::dump(VehicleParams{}), key).IsSequence();
    for (const std::string& bad : {std::string(is_vector ? "[1e9, 1e9, 1e9]" : "1e9"), std::string("nonsense")}) {
      VehicleParams p;
      try {
        params::apply_assignment(p, key + "=" + bad);
        ADD_FAILURE() << key << "=" << bad << " was accepted";
      } catch (const params::ParamError& e) {
        EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos) << e.what();
      }
    }
  }
}

TEST(VehicleParams, CrossFieldChecksNameTheKey) {
  VehicleParams p;
  p.rotor_speed_min_radps = 1300.0;
  EXPECT_NE(params::check(p).find("rotor_speed_min_radps"), std::string::npos);
  p = VehicleParams{};
  p.mass_kg = 2.0;  // max T/W drops below 1
  EXPECT_NE(params::check(p).find("rotor_thrust_coefficient"), std::string::npos);
  EXPECT_THROW(params::apply_assignment(p, "no_such_key=1"), params::ParamError);
}

TEST(VehicleParams, EffectivenessFollowsTheDocumentedLayout) {
  const VehicleParams p;
  const Eigen::Matrix4d B = p.effectiveness();
  const double a = p.arm_length_m / std::sqrt(2.0);
  // Left rotors (0, 3) roll right, front rotors (0, 1) pitch up, CCW rotors (1, 3) yaw right.
  EXPECT_NEAR(B(1, 0), a, 1e-15);
  EXPECT_NEAR(B(1, 1), -a, 1e-15);
  EXPECT_NEAR(B(2, 0), a, 1e-15);
  EXPECT_NEAR(B(2, 3), -a, 1e-15);
  EXPECT_GT(B(3, 1), 0.0);
  EXPECT_LT(B(3, 0), 0.0);
  const Eigen::Vector3d tau(0.01, -0.02, 0.003);
  const Eigen::Vector4d w = p.rotor_speeds_for(5.0, tau);
  const Eigen::Vector4d wrench = B * (p.rotor_thrust_coefficient * w.cwiseAbs2());
  EXPECT_NEAR(wrench[0], 5.0, 1e-9);
  EXPECT_NEAR((wrench.tail<3>() - tau).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace swiftlet::sim
