// fit-transition's pieces (tools/transition_fit.hpp, tools/transition_samples.hpp): the least
// squares, the CSV reader's error reports, the YAML it writes, and the shipped fit.
#include "vehicle/vehicle_file.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "common/params.hpp"
#include "components/guidance/params.hpp"
#include "tools/transition_fit.hpp"
#include "tools/transition_samples.hpp"

namespace swiftlet::tools {
namespace {

const std::string kDeploy = SWIFTLET_DEPLOY_DIR;

guidance::LinearLossParams loss(double c0, double cv, double ca) { return {c0, cv, ca}; }

void expect_coefficients(const guidance::LinearLossParams& got, const guidance::LinearLossParams& want,
                         double tol = 1e-10) {
  EXPECT_NEAR(got.intercept, want.intercept, tol);
  EXPECT_NEAR(got.per_speed, want.per_speed, tol);
  EXPECT_NEAR(got.per_angle, want.per_angle, tol);
}

// Synthetic samples that follow known models exactly, speeds 0.5-6 m/s, rotations 0.7-1.4 rad.
std::vector<TransitionSample> synthetic(const guidance::TransitionCompensationParams& truth, int per_model,
                                        std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> speed(0.5, 6.0), angle(0.7, 1.4);
  std::vector<TransitionSample> out;
  for (TransitionModel m : kTransitionModels) {
    const guidance::TransitionModelParams& p = m == TransitionModel::PitchForward    ? truth.pitch_forward
                                               : m == TransitionModel::PitchBackward ? truth.pitch_backward
                                                                                     : truth.roll;
    for (int i = 0; i < per_model; ++i) {
      TransitionSample s;
      s.model = m;
      s.switch_speed_mps = speed(rng);
      s.rotation_rad = angle(rng);
      s.dt_s = p.dt_s.at(s.switch_speed_mps, s.rotation_rad);
      s.dp_m = p.dp_m.at(s.switch_speed_mps, s.rotation_rad);
      s.dv_mps = p.dv_mps.at(s.switch_speed_mps, s.rotation_rad);
      out.push_back(s);
    }
  }
  return out;
}

guidance::TransitionCompensationParams known_models() {
  guidance::TransitionCompensationParams t;
  t.pitch_forward = {loss(0.03, 0.01, 0.16), loss(-0.2, 0.31, 0.12), loss(0.4, -0.45, -0.3)};
  t.pitch_backward = {loss(0.05, -0.02, 0.14), loss(0.1, 0.28, -0.05), loss(-0.1, -0.5, 0.2)};
  t.roll = {loss(0.02, 0.0, 0.2), loss(-0.3, 0.35, 0.3), loss(0.2, -0.4, -0.1)};
  return t;
}

void expect_models(const guidance::TransitionCompensationParams& got,
                   const guidance::TransitionCompensationParams& want, double tol) {
  expect_coefficients(got.pitch_forward.dt_s, want.pitch_forward.dt_s, tol);
  expect_coefficients(got.pitch_forward.dp_m, want.pitch_forward.dp_m, tol);
  expect_coefficients(got.pitch_forward.dv_mps, want.pitch_forward.dv_mps, tol);
  expect_coefficients(got.pitch_backward.dt_s, want.pitch_backward.dt_s, tol);
  expect_coefficients(got.pitch_backward.dp_m, want.pitch_backward.dp_m, tol);
  expect_coefficients(got.pitch_backward.dv_mps, want.pitch_backward.dv_mps, tol);
  expect_coefficients(got.roll.dt_s, want.roll.dt_s, tol);
  expect_coefficients(got.roll.dp_m, want.roll.dp_m, tol);
  expect_coefficients(got.roll.dv_mps, want.roll.dv_mps, tol);
}

TEST(TransitionFit, LeastSquaresRecoversKnownCoefficientsExactly) {
  const auto truth = known_models();
  const TransitionFit fit = fit_transitions(synthetic(truth, 25, 7));
  expect_models(fit.params, truth, 1e-10);
  ASSERT_EQ(fit.models.size(), 3u);
  for (const ModelFit& m : fit.models) {
    EXPECT_EQ(m.dt_s.rows, 25);
    EXPECT_LT(m.dt_s.rmse, 1e-12);
    EXPECT_LT(m.dp_m.rmse, 1e-12);
    EXPECT_LT(m.dv_mps.rmse, 1e-12);
    EXPECT_TRUE(m.dv_mps.per_speed_fitted && m.dv_mps.per_angle_fitted);
  }
}

TEST(TransitionFit, NoiseGivesTheNoiseAsRmse) {
  // Residuals of +-0.01 alternate: the fit stays close and the RMSE is the noise.
  std::vector<double> v, a, y;
  for (int i = 0; i < 400; ++i) {
    v.push_back(0.5 + 0.013 * i);
    a.push_back(0.7 + 0.7 * ((i * 37) % 100) / 100.0);
    y.push_back(0.1 + 0.2 * v.back() - 0.3 * a.back() + (i % 2 ? 0.01 : -0.01));
  }
  const LinearFit f = fit_linear(v, a, y);
  expect_coefficients(f.coefficients, loss(0.1, 0.2, -0.3), 2e-3);
  EXPECT_NEAR(f.rmse, 0.01, 1e-3);
}

TEST(TransitionFit, ARegressorWithoutSpreadIsDroppedNotFittedToNoise) {
  // Every flight at one max tilt (as the thesis's): the angle cannot be told from the intercept.
  std::vector<double> v{1.0, 2.0, 3.0, 4.0}, a(4, 1.0472), y;
  for (double s : v) y.push_back(0.05 + 0.1 * s + 0.2 * 1.0472);
  const LinearFit f = fit_linear(v, a, y);
  EXPECT_FALSE(f.per_angle_fitted);
  EXPECT_TRUE(f.per_speed_fitted);
  expect_coefficients(f.coefficients, loss(0.05 + 0.2 * 1.0472, 0.1, 0.0), 1e-12);
  // One row: the mean.
  const LinearFit one = fit_linear({2.0}, {1.0}, {0.3});
  EXPECT_FALSE(one.per_speed_fitted || one.per_angle_fitted);
  EXPECT_DOUBLE_EQ(one.coefficients.intercept, 0.3);
}

TEST(TransitionFit, AMissingModelIsAnErrorThatNamesIt) {
  auto samples = synthetic(known_models(), 5, 3);
  std::erase_if(samples, [](const TransitionSample& s) { return s.model == TransitionModel::Roll; });
  try {
    fit_transitions(samples);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("roll"), std::string::npos) << e.what();
  }
}

TEST(TransitionCsv, ReadsColumnsInAnyOrderWithExtrasCommentsAndCrlf) {
  const std::string text =
      "# a comment\r\n"
      "flight,dv_mps,model,switch_speed_mps,rotation_rad,dt_s,dp_m,note\r\n"
      "\r\n"
      "3,-0.5,roll,2.5,1.0,0.2,0.45,x\r\n"
      "  # indented comment\n"
      "4,-0.6, pitch_backward ,+3,1.2,0.25,6e-1,y\n";
  const TransitionCsv csv = parse_transition_csv(text);
  ASSERT_TRUE(csv.header_ok);
  EXPECT_TRUE(csv.problems.empty()) << csv.problems.front().message;
  ASSERT_EQ(csv.samples.size(), 2u);
  EXPECT_EQ(csv.samples[0].model, TransitionModel::Roll);
  EXPECT_DOUBLE_EQ(csv.samples[0].dv_mps, -0.5);
  EXPECT_DOUBLE_EQ(csv.samples[0].dp_m, 0.45);
  EXPECT_EQ(csv.samples[1].model, TransitionModel::PitchBackward);
  EXPECT_DOUBLE_EQ(csv.samples[1].switch_speed_mps, 3.0);
  EXPECT_DOUBLE_EQ(csv.samples[1].dp_m, 0.6);
}

TEST(TransitionCsv, BadRowsAreReportedWithLineAndColumnAndSkipped) {
  const std::string text =
      "model,switch_speed_mps,rotation_rad,dt_s,dp_m,dv_mps\n"  // line 1
      "pitch_forward,3.0,1.05,0.2,0.5,-0.6\n"                   // 2: good
      "yaw,3.0,1.05,0.2,0.5,-0.6\n"                             // 3: unknown model
      "roll,fast,1.05,0.2,0.5,-0.6\n"                           // 4: not a number, column 6
      "roll,3.0,1.05,0.2\n"                                     // 5: too few fields
      "roll,3.0,nan,0.2,0.5,-0.6\n"                             // 6: not finite
      "roll,3.0,1.05,-0.2,0.5,-0.6\n"                           // 7: negative time
      "roll,3.0,7.5,0.2,0.5,-0.6\n"                             // 8: rotation out of range
      "roll,2.0,1.05,0.2,0.5,-0.6\n";                           // 9: good
  const TransitionCsv csv = parse_transition_csv(text);
  ASSERT_TRUE(csv.header_ok);
  EXPECT_EQ(csv.rows, 8);
  EXPECT_EQ(csv.samples.size(), 2u);
  ASSERT_EQ(csv.problems.size(), 6u);
  EXPECT_EQ(csv.problems[0].line, 3);
  EXPECT_EQ(csv.problems[0].column, 1);
  EXPECT_NE(csv.problems[0].message.find("pitch_forward|pitch_backward|roll"), std::string::npos);
  EXPECT_EQ(csv.problems[1].line, 4);
  EXPECT_EQ(csv.problems[1].column, 6);
  EXPECT_NE(csv.problems[1].message.find("switch_speed_mps"), std::string::npos);
  EXPECT_EQ(csv.problems[2].line, 5);
  EXPECT_NE(csv.problems[2].message.find("4 fields"), std::string::npos);
  EXPECT_EQ(csv.problems[3].line, 6);
  EXPECT_NE(csv.problems[3].message.find("rotation_rad"), std::string::npos);
  EXPECT_EQ(csv.problems[4].line, 7);
  EXPECT_NE(csv.problems[4].message.find("dt_s"), std::string::npos);
  EXPECT_EQ(csv.problems[5].line, 8);
}

TEST(TransitionCsv, AHeaderWithoutARequiredColumnStopsTheFile) {
  const TransitionCsv csv = parse_transition_csv("model,switch_speed_mps,rotation_rad,dt_s,dp_m\nroll,1,1,1,1\n");
  EXPECT_FALSE(csv.header_ok);
  ASSERT_EQ(csv.problems.size(), 1u);
  EXPECT_EQ(csv.problems[0].line, 1);
  EXPECT_NE(csv.problems[0].message.find("dv_mps"), std::string::npos);
  EXPECT_FALSE(parse_transition_csv("").header_ok);
  EXPECT_FALSE(parse_transition_csv("\x01\x02,\xff\n").header_ok);  // garbage: reported, no crash
}

TEST(TransitionFit, WrittenYamlLoadsThroughParamsIntoTransitionCompensationParams) {
  const auto truth = known_models();
  const TransitionFit fit = fit_transitions(synthetic(truth, 10, 11));
  const std::string yaml = transition_yaml(fit, "a header\nwith two lines");
  EXPECT_EQ(yaml.rfind("# a header\n# with two lines\n", 0), 0u);
  guidance::TransitionCompensationParams loaded;
  loaded.pitch_forward = loaded.pitch_backward = loaded.roll = {};
  params::apply_yaml(loaded, YAML::Load(yaml), "generated");
  expect_models(loaded, truth, 1e-5);  // written with 6 significant digits
  // And as the guidance component reads it, under guidance.compensation.
  guidance::GuidanceParams gp;
  YAML::Node root;
  root["compensation"] = YAML::Load(yaml);
  params::apply_yaml(gp, root, "generated");
  expect_models(gp.compensation, truth, 1e-5);
}

TEST(TransitionFit, EveryShippedVehicleHasAFitBesideIt) {
  for (const char* name : {"bebop", "crazyflie", "camera-quad"}) {
    const std::string fit = vehicle::transition_fit_path(kDeploy + "/vehicles/" + name + ".yaml");
    EXPECT_EQ(fit, kDeploy + "/vehicles/" + name + ".transition.yaml");
    guidance::TransitionCompensationParams shipped;
    params::load_file(shipped, fit);
    // A fit, not the no-loss defaults: every transition takes time.
    for (const auto* m : {&shipped.pitch_forward, &shipped.pitch_backward, &shipped.roll}) {
      EXPECT_GT(m->dt_s.at(1.0, 1.0), 0.0) << name;
    }
  }
}

TEST(TransitionSamples, GeneratedFlightsAreSeededAndRoundTripThroughTheCsv) {
  const sim::VehicleParams vehicle = vehicle::load_vehicle_file(kDeploy + "/vehicles/bebop.yaml");
  TransitionFlightPlan plan;
  plan.count = 6;
  plan.seed = 5;
  const auto a = fly_transition_flights(vehicle, plan);
  const auto b = fly_transition_flights(vehicle, plan);
  const std::string csv_a = write_transition_csv(a, "test");
  EXPECT_EQ(csv_a, write_transition_csv(b, "test")) << "the same seed must give the same samples";
  plan.count = 3;
  const std::string prefix = write_transition_csv(fly_transition_flights(vehicle, plan), "test");
  // A larger count extends a smaller one (header and the first three flights are the same).
  EXPECT_EQ(csv_a.substr(0, prefix.size()), prefix);

  const TransitionCsv back = parse_transition_csv(csv_a);
  ASSERT_TRUE(back.header_ok);
  EXPECT_TRUE(back.problems.empty());
  std::size_t k = 0;
  for (const TransitionFlight& f : a) {
    if (!f.sample) {
      EXPECT_FALSE(f.rejected.empty());
      continue;
    }
    ASSERT_LT(k, back.samples.size());
    const TransitionSample& s = back.samples[k++];
    EXPECT_EQ(s.model, f.sample->model);
    EXPECT_NEAR(s.dp_m, f.sample->dp_m, 1e-8);
    EXPECT_NEAR(s.dv_mps, f.sample->dv_mps, 1e-8);
  }
  EXPECT_EQ(k, back.samples.size());
  EXPECT_GT(k, 0u);
}

TEST(TransitionSamples, ShippedModelPredictsAFreshFlightsLosses) {
  // A leg outside the generated set (seed 99): the Bebop's shipped fit predicts its losses within
  // a few RMSE.
  const sim::VehicleParams vehicle = vehicle::load_vehicle_file(kDeploy + "/vehicles/bebop.yaml");
  SimFlightConfig c = make_sim_flight_config(vehicle, 30.0, "bangbang");
  c.guidance.bangbang.pid_handover_radius_m = 0.0;
  c.imu.seed = 99;
  SimFlight sim(c);
  guidance::Target t;
  t.p_WT = c.p_start_WB + Eigen::Vector3d(7.0, 0.0, 0.0);
  std::string why;
  const auto s = measure_transition(sim.fly(t, 4.0), c.guidance.vehicle, &why);
  ASSERT_TRUE(s) << why;
  EXPECT_EQ(s->model, TransitionModel::PitchForward);
  EXPECT_NEAR(s->rotation_rad, 2.0 * 30.0 * guidance::kDegToRad, 1e-12);
  EXPECT_GT(s->switch_speed_mps, 3.0);
  // Losing time, moving on toward the target and slowing down while rotating.
  EXPECT_GT(s->dt_s, 0.1);
  EXPECT_GT(s->dp_m, 0.0);
  EXPECT_LT(s->dv_mps, 0.0);
  guidance::TransitionCompensationParams shipped;
  params::load_file(shipped, vehicle::transition_fit_path(kDeploy + "/vehicles/bebop.yaml"));
  const guidance::TransitionModelParams m = shipped.pitch_forward;
  EXPECT_NEAR(s->dt_s, m.dt_s.at(s->switch_speed_mps, s->rotation_rad), 0.01);
  EXPECT_NEAR(s->dp_m, m.dp_m.at(s->switch_speed_mps, s->rotation_rad), 0.06);
  EXPECT_NEAR(s->dv_mps, m.dv_mps.at(s->switch_speed_mps, s->rotation_rad), 0.06);
}

}  // namespace
}  // namespace swiftlet::tools
