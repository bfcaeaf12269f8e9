// The estimator against the plant: RMS position and velocity errors over a flight with hover, a
// 6 m/s straight leg and a turn, for 120 Hz, 10 Hz and lossy 120 Hz mocap.

#include "tests/estimator/flight.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace swiftlet::estimator {
namespace {

using testing::fly;
using testing::FlightConfig;
using testing::FlightResult;

FlightConfig config(double rate_hz, double dropout, std::uint64_t seed = 11) {
  FlightConfig c;
  c.mocap.rate_hz = rate_hz;
  c.mocap.position_noise_m = 0.001;
  c.mocap.dropout_probability = dropout;
  c.mocap.seed = seed;
  c.imu.seed = seed + 100;
  return c;
}

void report(const char* name, const FlightResult& r) {
  std::printf(
      "[ metrics  ] %s: position RMS %.4f m (max %.4f), velocity RMS %.4f m/s (max %.4f), tilt RMS %.2f deg, "
      "yaw RMS %.2f deg, top speed %.1f m/s, mocap %llu delivered / %llu accepted, untrusted %.3f s\n",
      name, r.pos_rms_m, r.pos_max_m, r.vel_rms_mps, r.vel_max_mps, r.tilt_rms_rad * 180.0 / M_PI,
      r.yaw_rms_rad * 180.0 / M_PI, r.max_speed_mps, static_cast<unsigned long long>(r.mocap_delivered),
      static_cast<unsigned long long>(r.mocap_accepted), r.untrusted_s);
}

TEST(EstimatorFlight, Mocap120HzMeetsTwoCentimetres) {
  const FlightResult r = fly(config(120.0, 0.0));
  report("120 Hz, 1 mm", r);
  EXPECT_GT(r.max_speed_mps, 5.0);  // the profile really is fast
  EXPECT_LT(r.pos_rms_m, 0.02);
  EXPECT_LT(r.vel_rms_mps, 0.15);
}

TEST(EstimatorFlight, Mocap10HzMeetsTenCentimetres) {
  const FlightResult r = fly(config(10.0, 0.0));
  report("10 Hz, 1 mm", r);
  EXPECT_LT(r.pos_rms_m, 0.10);
  EXPECT_LT(r.vel_rms_mps, 0.4);
}

TEST(EstimatorFlight, Mocap120HzWithThirtyPercentDropoutStaysBelowTheTenHzFigures) {
  const FlightResult r = fly(config(120.0, 0.3));
  report("120 Hz, 1 mm, 30 % dropout", r);
  EXPECT_LT(r.pos_rms_m, 0.10);
  EXPECT_LT(r.vel_rms_mps, 0.4);
}

TEST(EstimatorFlight, GyroBiasIsLearnedWellEnoughFor10Hz) {
  FlightConfig c = config(10.0, 0.0);
  c.imu.gyro_bias_radps = Eigen::Vector3d(0.02, -0.02, 0.01);
  const FlightResult r = fly(c);
  report("10 Hz, 1 mm, gyro bias 0.02 rad/s", r);
  EXPECT_LT(r.pos_rms_m, 0.10);
  EXPECT_LT(r.vel_rms_mps, 0.4);
}

TEST(EstimatorFlight, OutageDuringTheLegIsFlaggedAndRecovered) {
  // One second without mocap from 3 s, mid-leg at full speed.
  FlightConfig c = config(120.0, 0.0);
  c.mocap.outages = "3.0:1.0";
  bool untrusted_in_outage = false, trusted_before = false, trusted_after = false;
  double max_age_s = 0.0;
  c.observe = [&](double t, const Estimate& e, const sim::PlantState&) {
    if (t > 2.5 && t < 3.0) trusted_before = e.position_trusted;
    if (t > 3.6 && t < 4.0 && !e.position_trusted) untrusted_in_outage = true;
    if (t > 4.0 && t < 4.01) {
      EXPECT_FALSE(e.position_trusted) << "at " << t;
    }
    if (t > 4.2) trusted_after = e.position_trusted;
    max_age_s = std::max(max_age_s, e.mocap_age_s);
  };
  const FlightResult r = fly(c);
  report("120 Hz, 1 s outage at full speed", r);
  EXPECT_TRUE(trusted_before);
  EXPECT_TRUE(untrusted_in_outage);
  EXPECT_TRUE(trusted_after);
  EXPECT_GT(max_age_s, 0.99);
  // Trust off from 0.5 s into the outage to 5 samples after it: about 0.54 s.
  EXPECT_NEAR(r.untrusted_s, 0.5 + 5.0 / 120.0 + 0.012, 0.02);
}

}  // namespace
}  // namespace swiftlet::estimator
