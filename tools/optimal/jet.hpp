#pragma once
// Second-order forward-mode automatic differentiation over N local variables: a Jet carries a
// value, its gradient and its Hessian, so one evaluation of a constraint gives the exact
// Jacobian row and the exact second derivatives IPOPT asks for. The collocation functions are
// small (at most a few dozen local variables), so the dense O(N^2) Hessian per operation is
// cheaper than any sparse bookkeeping.
// No DDS and no flight: the solver, Eigen and the standard library only.

#include <Eigen/Core>

#include <cmath>

namespace swiftlet::optimal {

template <int N>
struct Jet {
  using Grad = Eigen::Matrix<double, N, 1>;
  using Hess = Eigen::Matrix<double, N, N>;

  double v = 0.0;
  Grad g = Grad::Zero();
  Hess h = Hess::Zero();

  Jet() = default;
  Jet(double value) : v(value) {}  // NOLINT: constants mix freely with jets

  /// Local variable i with the given value.
  static Jet variable(double value, int i) {
    Jet j(value);
    j.g(i) = 1.0;
    return j;
  }
};

// f(a) from f, f' and f'' at a.v (the chain rule to second order).
template <int N>
Jet<N> chain(const Jet<N>& a, double f, double df, double d2f) {
  Jet<N> r(f);
  r.g = df * a.g;
  r.h = df * a.h + d2f * (a.g * a.g.transpose());
  return r;
}

template <int N>
Jet<N> operator+(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r(a.v + b.v);
  r.g = a.g + b.g;
  r.h = a.h + b.h;
  return r;
}
template <int N>
Jet<N> operator-(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r(a.v - b.v);
  r.g = a.g - b.g;
  r.h = a.h - b.h;
  return r;
}
template <int N>
Jet<N> operator-(const Jet<N>& a) {
  Jet<N> r(-a.v);
  r.g = -a.g;
  r.h = -a.h;
  return r;
}
template <int N>
Jet<N> operator*(const Jet<N>& a, const Jet<N>& b) {
  Jet<N> r(a.v * b.v);
  r.g = a.v * b.g + b.v * a.g;
  const typename Jet<N>::Hess cross = a.g * b.g.transpose();
  r.h = a.v * b.h + b.v * a.h + cross + cross.transpose();
  return r;
}
template <int N>
Jet<N> operator/(const Jet<N>& a, const Jet<N>& b) {
  return a * chain(b, 1.0 / b.v, -1.0 / (b.v * b.v), 2.0 / (b.v * b.v * b.v));
}
template <int N>
Jet<N> operator+(const Jet<N>& a, double c) {
  Jet<N> r = a;
  r.v += c;
  return r;
}
template <int N>
Jet<N> operator+(double c, const Jet<N>& a) {
  return a + c;
}
template <int N>
Jet<N> operator-(const Jet<N>& a, double c) {
  return a + (-c);
}
template <int N>
Jet<N> operator-(double c, const Jet<N>& a) {
  return (-a) + c;
}
template <int N>
Jet<N> operator*(const Jet<N>& a, double c) {
  Jet<N> r(a.v * c);
  r.g = c * a.g;
  r.h = c * a.h;
  return r;
}
template <int N>
Jet<N> operator*(double c, const Jet<N>& a) {
  return a * c;
}
template <int N>
Jet<N> operator/(const Jet<N>& a, double c) {
  return a * (1.0 / c);
}

template <int N>
Jet<N> sin(const Jet<N>& a) {
  const double s = std::sin(a.v);
  return chain(a, s, std::cos(a.v), -s);
}
template <int N>
Jet<N> cos(const Jet<N>& a) {
  const double c = std::cos(a.v);
  return chain(a, c, -std::sin(a.v), -c);
}
template <int N>
Jet<N> tan(const Jet<N>& a) {
  const double t = std::tan(a.v);
  const double sec2 = 1.0 + t * t;
  return chain(a, t, sec2, 2.0 * t * sec2);
}

// The model code calls sin/cos/tan unqualified, so doubles find these beside the jet overloads.
using std::cos;
using std::sin;
using std::tan;

}  // namespace swiftlet::optimal
