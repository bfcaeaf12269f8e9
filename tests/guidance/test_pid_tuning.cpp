// The PID tuning search (tools/pid_tuning.hpp) on the shipped vehicles, in process: its result
// is the stiffest gain within the overshoot bound (one resolution step more overshoots), and
// the outcomes at either end of the interval.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tools/pid_tuning.hpp"
#include "vehicle/vehicle_file.hpp"

namespace swiftlet::tools {
namespace {

const std::string kDeploy = SWIFTLET_DEPLOY_DIR;

std::vector<TuningLeg> forward_leg() { return tuning_legs({kDeploy + "/flightplans/forward.yaml"}); }

sim::VehicleParams vehicle(const std::string& name) {
  return vehicle::load_vehicle_file(kDeploy + "/vehicles/" + name + ".yaml");
}

TEST(PidTuning, LowDragVehicleGetsTheStiffestGainWithinTheBound) {
  PidTuningOptions o;
  o.resolution_per_s = 0.05;  // a coarse grid keeps the test short; the bound is what is checked
  const PidTuning t = tune_pid(vehicle("crazyflie"), forward_leg(), o);
  ASSERT_EQ(t.status, PidTuningStatus::Tuned);
  EXPECT_GT(t.kp_pos_per_s, o.min_gain_per_s);
  EXPECT_LT(t.kp_pos_per_s, o.max_gain_per_s);
  ASSERT_EQ(t.legs.size(), 1u);
  EXPECT_LE(t.legs[0].overshoot_m, o.max_overshoot_m);
  EXPECT_GT(t.legs[0].arrival_s, 0.5);

  // One step stiffer is outside the bound: the search did not stop early.
  PidTuningOptions stiffer = o;
  stiffer.min_gain_per_s = t.kp_pos_per_s + o.resolution_per_s;
  stiffer.max_gain_per_s = stiffer.min_gain_per_s + o.resolution_per_s;
  const PidTuning s = tune_pid(vehicle("crazyflie"), forward_leg(), stiffer);
  EXPECT_EQ(s.status, PidTuningStatus::NoGainFits);
  EXPECT_GT(s.legs[0].overshoot_m, o.max_overshoot_m);
}

TEST(PidTuning, BebopDragBrakesItAtTheDefaultGain) {
  const PidTuning t = tune_pid(vehicle("bebop"), forward_leg(), PidTuningOptions{});
  EXPECT_EQ(t.status, PidTuningStatus::AtUpperBound);
  EXPECT_DOUBLE_EQ(t.kp_pos_per_s, 3.0);
  EXPECT_EQ(t.flights, 1);
}

TEST(PidTuning, NoGainFitsATooTightBound) {
  PidTuningOptions o;
  o.max_overshoot_m = 1e-6;
  o.min_gain_per_s = 2.9;
  const PidTuning t = tune_pid(vehicle("camera-quad"), forward_leg(), o);
  EXPECT_EQ(t.status, PidTuningStatus::NoGainFits);
}

TEST(PidTuning, OptionsOutOfRangeNameTheOption) {
  PidTuningOptions o;
  o.max_tilt_deg = 80.0;
  EXPECT_NE(o.validate().find("--tilt-deg"), std::string::npos);
  o = PidTuningOptions{};
  o.min_gain_per_s = 4.0;
  EXPECT_NE(o.validate().find("--min-gain"), std::string::npos);
  EXPECT_EQ(PidTuningOptions{}.validate(), "");
}

TEST(PidTuning, LegsAreRestToRest) {
  EXPECT_THROW(tuning_legs({kDeploy + "/flightplans/rectangle.yaml"}), std::exception);
  EXPECT_EQ(forward_leg()[0].name, "forward");
}

}  // namespace
}  // namespace swiftlet::tools
