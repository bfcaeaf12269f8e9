#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "components/guidance/params.hpp"
#include "components/guidance/switching.hpp"
#include "random_count.hpp"

namespace swiftlet::guidance {
namespace {

constexpr double kMass = 0.452;  // kg, Table I
constexpr double kCd = 0.57;     // kg/s, Table I
constexpr double kG = 9.81;      // m/s^2

SwitchProblem table_one(double distance, double v0, double vd, double tilt_deg = 70.0) {
  SwitchProblem p;
  p.distance_m = distance;
  p.speed_mps = v0;
  p.desired_speed_mps = vd;
  p.k_per_s = kCd / kMass;
  p.accel_mps2 = kG * std::tan(tilt_deg * kDegToRad);
  return p;
}

// Replays a solution through the closed form, independently of the solver: accelerate to ts,
// apply the transition loss, brake for the remaining time. Returns position and speed at T.
void replay(const SwitchProblem& p, double ts, double arrival, double& pos, double& vel) {
  ModelEvaluations n;
  const Segment acc{0.0, p.speed_mps, p.accel_mps2, p.k_per_s};
  const double vs = acc.velocity(ts, n);
  const Segment brk{acc.position(ts, n) + p.loss.dp(vs), vs + p.loss.dv(vs), -p.accel_mps2, p.k_per_s};
  const double tb = arrival - ts - p.loss.dt(vs);
  pos = brk.position(tb, n);
  vel = brk.velocity(tb, n);
}

SwitchProblem random_problem(std::mt19937_64& rng, bool with_loss) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SwitchProblem p;
  const double mass = 0.1 + 1.9 * u(rng);
  const double cd = 0.05 + 1.5 * u(rng);
  p.k_per_s = cd / mass;
  p.accel_mps2 = kG * std::tan((10.0 + 60.0 * u(rng)) * kDegToRad);
  p.distance_m = 0.2 + 60.0 * u(rng);
  const double vt = p.accel_mps2 / p.k_per_s;
  p.speed_mps = (-0.5 + 1.3 * u(rng)) * std::min(vt, 20.0);
  p.desired_speed_mps = u(rng) < 0.3 ? 0.0 : 0.9 * u(rng) * std::min(vt, 15.0);
  if (with_loss) {
    p.loss.dt0_s = 0.3 * u(rng);
    p.loss.dt_per_mps = 0.01 * u(rng);
    p.loss.dp0_m = 0.2 * u(rng);
    p.loss.dp_per_mps = 0.4 * u(rng);
    p.loss.dv0_mps = -0.2 * u(rng);
    p.loss.dv_per_mps = -0.5 * u(rng);
  }
  return p;
}

TEST(Switching, ThirtyMetreRestToRestMatchesThesisFigure2) {
  // Thesis Part I Fig. 2: "switching times ... converge to a value of 1.9 seconds".
  const SwitchProblem p = table_one(30.0, 0.0, 0.0);
  const SwitchResult r = solve_switch(p);
  ASSERT_EQ(r.status, SwitchStatus::Solved);
  EXPECT_NEAR(r.switch_time_s, 1.9171377, 1e-6);  // computed: 1.917137652 s
  EXPECT_NEAR(r.switch_time_s, 1.9, 0.05);
  EXPECT_NEAR(r.arrival_time_s, 2.4306392, 1e-6);
  double pos = 0.0, vel = 0.0;
  replay(p, r.switch_time_s, r.arrival_time_s, pos, vel);
  EXPECT_NEAR(pos, 30.0, 1e-9);
  EXPECT_NEAR(vel, 0.0, 1e-9);
  EXPECT_EQ(r.evaluations.count, 5);

  // The thesis's bisection: 0.01 s precision from a 5 s initial bracket in 9 steps.
  const SwitchResult b = solve_switch_bisection(p);
  EXPECT_EQ(b.iterations, 9);
  EXPECT_NEAR(b.switch_time_s, r.switch_time_s, 0.01);
  EXPECT_EQ(b.evaluations.count, 4 * 9 + 4);  // + the check of the initial guess
}

TEST(Switching, RandomSolutionsReplayToTargetAtDesiredSpeed) {
  std::mt19937_64 rng(20210301);
  std::map<SwitchStatus, int> seen;
  const int count = test::random_count();
  for (int i = 0; i < count; ++i) {
    const bool with_loss = (i % 2) == 1;
    const SwitchProblem p = random_problem(rng, with_loss);
    const SwitchResult r = solve_switch(p);
    ++seen[r.status];
    ASSERT_TRUE(std::isfinite(r.switch_time_s) && std::isfinite(r.arrival_time_s)) << i;
    ModelEvaluations n;
    if (r.status == SwitchStatus::Solved) {
      double pos = 0.0, vel = 0.0;
      replay(p, r.switch_time_s, r.arrival_time_s, pos, vel);
      ASSERT_NEAR(pos, p.distance_m, 1e-6 * std::max(1.0, p.distance_m)) << i;
      ASSERT_NEAR(vel, p.desired_speed_mps, 1e-6) << i;
      ASSERT_GE(r.switch_time_s, 0.0);
      ASSERT_LE(r.switch_time_s, r.arrival_time_s);
    } else if (r.status == SwitchStatus::TooFastToStop) {
      // Braking now is already late.
      ASSERT_EQ(r.switch_time_s, 0.0);
      ASSERT_GT(switch_error(p, 0.0, n), 0.0) << i;
      // (With losses the transition alone may carry the vehicle past the target.)
      if (!with_loss) {
        ASSERT_GT(r.arrival_speed_mps, p.desired_speed_mps) << i;
      }
    } else if (r.status == SwitchStatus::DesiredSpeedUnreachable) {
      // Accelerating the whole way arrives slower than desired.
      const Segment acc{0.0, p.speed_mps, p.accel_mps2, p.k_per_s};
      ASSERT_NEAR(acc.position(r.arrival_time_s, n), p.distance_m, 1e-5) << i;
      // Without losses the desired speed lies beyond the target; with them, braking would also
      // take the speed below it during the transition.
      if (!with_loss) {
        ASSERT_LT(acc.velocity(r.arrival_time_s, n), p.desired_speed_mps + 1e-9) << i;
      }
    } else {
      FAIL() << "case " << i << ": " << to_string(r.status);
    }
  }
  // The generator must exercise every outcome, otherwise this suite proves little.
  EXPECT_GT(seen[SwitchStatus::Solved], count / 4);
  EXPECT_GT(seen[SwitchStatus::TooFastToStop], 0);
  EXPECT_GT(seen[SwitchStatus::DesiredSpeedUnreachable], 0);
}

TEST(Switching, ProductionSolverMatchesBisectionToMicroseconds) {
  std::mt19937_64 rng(7);
  BisectionSettings tight;
  tight.time_tolerance_s = 1e-12;
  tight.max_iterations = 200;
  const int count = test::random_count();
  int compared = 0;
  for (int i = 0; i < count; ++i) {
    const SwitchProblem p = random_problem(rng, (i % 3) == 0);
    const SwitchResult fast = solve_switch(p);
    const SwitchResult slow = solve_switch_bisection(p, tight);
    ASSERT_EQ(fast.status, slow.status) << i;
    ASSERT_NEAR(fast.switch_time_s, slow.switch_time_s, 1e-6) << i;
    ASSERT_NEAR(fast.arrival_time_s, slow.arrival_time_s, 1e-6) << i;
    ASSERT_LT(fast.evaluations.count, slow.evaluations.count) << i;
    ++compared;
  }
  EXPECT_EQ(compared, count);
}

TEST(Switching, CompensationShiftsThePredictionAsTheModelSays) {
  const SwitchProblem plain = table_one(15.0, 0.0, 0.0);
  const SwitchResult r0 = solve_switch(plain);
  ASSERT_EQ(r0.status, SwitchStatus::Solved);

  // A pure time loss changes nothing but the arrival, by exactly that time.
  SwitchProblem dt_only = plain;
  dt_only.loss.dt0_s = 0.128;  // s, the value measured in the thesis's Part III 4.5
  const SwitchResult r1 = solve_switch(dt_only);
  EXPECT_NEAR(r1.switch_time_s, r0.switch_time_s, 1e-9);
  EXPECT_NEAR(r1.arrival_time_s, r0.arrival_time_s + 0.128, 1e-9);

  // Distance lost during the rotation: brake earlier (thesis Fig. 8), and the braking segment
  // starts exactly dp beyond where the switch leaves the vehicle.
  SwitchProblem dp = plain;
  dp.loss.dp_per_mps = 0.3;  // s
  const SwitchResult r2 = solve_switch(dp);
  ASSERT_EQ(r2.status, SwitchStatus::Solved);
  EXPECT_LT(r2.switch_time_s, r0.switch_time_s - 0.05);
  ModelEvaluations n;
  const Segment acc{0.0, 0.0, plain.accel_mps2, plain.k_per_s};
  const double vs = acc.velocity(r2.switch_time_s, n);
  EXPECT_NEAR(r2.switch_speed_mps, vs, 1e-12);
  const Segment brk{acc.position(r2.switch_time_s, n) + 0.3 * vs, vs, -plain.accel_mps2, plain.k_per_s};
  const double tb = brk.time_to_velocity(0.0, n);
  EXPECT_NEAR(brk.position(tb, n), 15.0, 1e-6);

  // Speed lost during the rotation: brake later.
  SwitchProblem dv = plain;
  dv.loss.dv_per_mps = -0.2;
  EXPECT_GT(solve_switch(dv).switch_time_s, r0.switch_time_s + 0.01);
}

TEST(Switching, EdgeCasesGiveReasonsAndFiniteResults) {
  // Too fast to stop: 15 m/s with 2.5 m to go (a full brake needs 2.88 m).
  const SwitchResult fast = solve_switch(table_one(2.5, 15.0, 0.0));
  EXPECT_EQ(fast.status, SwitchStatus::TooFastToStop);
  EXPECT_EQ(fast.switch_time_s, 0.0);
  EXPECT_GT(fast.residual_m, 0.0);
  EXPECT_TRUE(std::isfinite(fast.arrival_time_s));

  // Moving away from the target at 8 m/s: accelerate toward it first; still solved.
  const SwitchProblem away = table_one(10.0, -8.0, 0.0);
  const SwitchResult a = solve_switch(away);
  EXPECT_EQ(a.status, SwitchStatus::Solved);
  double pos = 0.0, vel = 0.0;
  replay(away, a.switch_time_s, a.arrival_time_s, pos, vel);
  EXPECT_NEAR(pos, 10.0, 1e-6);
  EXPECT_NEAR(vel, 0.0, 1e-6);

  // Faster away than the terminal speed.
  const SwitchResult a2 = solve_switch(table_one(10.0, -40.0, 0.0));
  EXPECT_EQ(a2.status, SwitchStatus::Solved);
  EXPECT_TRUE(std::isfinite(a2.switch_time_s));

  // 15 m/s desired after 2 m from rest: accelerate through.
  const SwitchResult u = solve_switch(table_one(2.0, 0.0, 15.0));
  EXPECT_EQ(u.status, SwitchStatus::DesiredSpeedUnreachable);
  EXPECT_LT(u.arrival_speed_mps, 15.0);
  EXPECT_NEAR(u.switch_time_s, u.arrival_time_s, 1e-12);

  // Very long leg: no overflow.
  const SwitchResult far = solve_switch(table_one(5000.0, 0.0, 0.0));
  EXPECT_EQ(far.status, SwitchStatus::Solved);
  EXPECT_TRUE(std::isfinite(far.switch_time_s));

  // Invalid input is reported, not computed.
  for (SwitchProblem bad : {table_one(0.0, 0.0, 0.0), table_one(NAN, 0.0, 0.0), table_one(5.0, NAN, 0.0),
                            table_one(5.0, 0.0, -1.0), table_one(5.0, 0.0, 0.0, 0.0)}) {
    EXPECT_FALSE(validate(bad).empty());
    EXPECT_EQ(solve_switch(bad).status, SwitchStatus::InvalidInput);
    EXPECT_EQ(solve_switch_bisection(bad).status, SwitchStatus::InvalidInput);
  }
  EXPECT_NE(validate(table_one(NAN, 0, 0)).find("distance_m"), std::string::npos);
}

TEST(Braking, ReoptimizedAngleReachesTargetAfterAnEarlyBrake) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int count = test::random_count();
  int solved = 0;
  for (int i = 0; i < count; ++i) {
    SwitchProblem p = table_one(2.0 + 30.0 * u(rng), 0.0, u(rng) < 0.5 ? 0.0 : 3.0 * u(rng), 20.0 + 50.0 * u(rng));
    const SwitchResult plan = solve_switch(p);
    if (plan.status != SwitchStatus::Solved || plan.switch_time_s < 0.2) continue;
    // Brake early by up to 0.2 s: the braking angle must come out below the full angle.
    const double early = plan.switch_time_s - 0.2 * u(rng) - 1e-3;
    ModelEvaluations n;
    const Segment acc{0.0, 0.0, p.accel_mps2, p.k_per_s};
    SwitchProblem b = p;
    b.distance_m = p.distance_m - acc.position(early, n);
    b.speed_mps = acc.velocity(early, n);
    const BrakeResult r = solve_brake(b);
    if (b.speed_mps <= b.desired_speed_mps) {
      ASSERT_EQ(r.status, BrakeStatus::Arrived) << i;
      continue;
    }
    if (r.status == BrakeStatus::BrakingEarly) {
      // Drag alone gets there: coasting reaches the desired speed before the target.
      ASSERT_LE((b.speed_mps - b.desired_speed_mps) / b.k_per_s, b.distance_m) << i;
      ASSERT_EQ(r.accel_mps2, 0.0);
      continue;
    }
    ASSERT_EQ(r.status, BrakeStatus::Solved) << i;
    ASSERT_LT(r.accel_mps2, p.accel_mps2) << i;
    ASSERT_GT(r.accel_mps2, 0.0) << i;
    const Segment brk{0.0, b.speed_mps, -r.accel_mps2, p.k_per_s};
    ASSERT_NEAR(brk.position(r.arrival_time_s, n), b.distance_m, 1e-5) << i;
    ASSERT_NEAR(brk.velocity(r.arrival_time_s, n), p.desired_speed_mps, 1e-9) << i;
    ++solved;
  }
  EXPECT_GT(solved, count / 3);
}

TEST(Braking, LateBrakeIsFullBrakeAndEarlyCoastIsReported) {
  SwitchProblem late = table_one(1.0, 12.0, 0.0);
  const BrakeResult r = solve_brake(late);
  EXPECT_EQ(r.status, BrakeStatus::TooFastToStop);
  EXPECT_EQ(r.accel_mps2, late.accel_mps2);
  SwitchProblem early = table_one(50.0, 3.0, 0.0);  // drag alone stops within 2.4 m
  const BrakeResult e = solve_brake(early);
  EXPECT_EQ(e.status, BrakeStatus::BrakingEarly);
  EXPECT_EQ(e.accel_mps2, 0.0);
  SwitchProblem slow = table_one(5.0, 1.0, 2.0);
  EXPECT_EQ(solve_brake(slow).status, BrakeStatus::Arrived);
  EXPECT_EQ(to_string(BrakeStatus::BrakingEarly), "braking_early");
  EXPECT_EQ(to_string(SwitchStatus::TooFastToStop), "too_fast_to_stop");
}

}  // namespace
}  // namespace swiftlet::guidance
