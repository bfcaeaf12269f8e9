#include "components/attitude/lowpass2.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace swiftlet::attitude {
namespace {

TEST(Lowpass2, UnitDcGainAndMinusThreeDecibelsAtCutoff) {
  constexpr double fc = 25.0, dt = 1.0 / 2048.0;
  Lowpass2<1> f(fc);
  f.reset(Lowpass2<1>::Vec::Zero());
  for (int i = 0; i < 2048; ++i) f.update(Lowpass2<1>::Vec::Constant(3.0), dt);
  EXPECT_NEAR(f.value()[0], 3.0, 1e-9);
  EXPECT_NEAR(f.derivative()[0], 0.0, 1e-6);

  f.reset(Lowpass2<1>::Vec::Zero());
  double peak = 0.0;
  for (int i = 0; i < 4096; ++i) {
    f.update(Lowpass2<1>::Vec::Constant(std::sin(2.0 * std::numbers::pi * fc * i * dt)), dt);
    if (i > 2048) peak = std::max(peak, std::abs(f.value()[0]));
  }
  EXPECT_NEAR(peak, std::sqrt(0.5), 0.02);
}

TEST(Lowpass2, DerivativeTracksARampWhateverTheDt) {
  Lowpass2<2> f(25.0);
  f.reset(Lowpass2<2>::Vec::Zero());
  double t = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double dt = (i % 3 == 0) ? 1.5e-3 : 2.2e-3;  // jittered sample times
    t += dt;
    f.update(Lowpass2<2>::Vec(4.0 * t, -2.0 * t), dt);
  }
  EXPECT_NEAR(f.derivative()[0], 4.0, 0.05);
  EXPECT_NEAR(f.derivative()[1], -2.0, 0.05);
}

}  // namespace
}  // namespace swiftlet::attitude
