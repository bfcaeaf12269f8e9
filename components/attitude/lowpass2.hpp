#pragma once
// Second-order low-pass filter (Butterworth, zeta = 1/sqrt(2)) on N channels, discretised
// exactly (zero-order hold) for each sample's own dt, giving the filtered value and its
// derivative from the same state: INDI needs the derivative of the filtered gyro and the
// filtered actuator state delayed identically.
// No DDS: Eigen and the standard library only; the node does the topics.

#include <Eigen/Core>

#include <cmath>
#include <numbers>

namespace swiftlet::attitude {

template <int N>
class Lowpass2 {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  explicit Lowpass2(double cutoff_hz = 25.0) : wn_(2.0 * std::numbers::pi * cutoff_hz) {}

  /// Starts at rest on `value` (derivative zero).
  void reset(const Vec& value) {
    x_ = value;
    xdot_.setZero();
  }

  void update(const Vec& u, double dt_s) {
    if (dt_s != dt_s_) discretise(dt_s);
    const Vec x = x_;
    x_ = phi00_ * x + phi01_ * xdot_ + (1.0 - phi00_) * u;
    xdot_ = phi10_ * x + phi11_ * xdot_ - phi10_ * u;
  }

  const Vec& value() const { return x_; }
  const Vec& derivative() const { return xdot_; }

 private:
  void discretise(double dt_s) {
    dt_s_ = dt_s;
    constexpr double kZeta = std::numbers::sqrt2 / 2.0;
    const double sigma = kZeta * wn_, wd = wn_ * std::sqrt(1.0 - kZeta * kZeta);
    const double e = std::exp(-sigma * dt_s), c = std::cos(wd * dt_s), s = std::sin(wd * dt_s);
    phi00_ = e * (c + sigma / wd * s);
    phi01_ = e * s / wd;
    phi10_ = -e * wn_ * wn_ / wd * s;
    phi11_ = e * (c - sigma / wd * s);
  }

  double wn_;
  double dt_s_ = -1.0;
  double phi00_ = 1.0, phi01_ = 0.0, phi10_ = 0.0, phi11_ = 1.0;
  Vec x_{Vec::Zero()};
  Vec xdot_{Vec::Zero()};
};

}  // namespace swiftlet::attitude
