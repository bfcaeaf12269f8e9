#pragma once
// Trapezoidal direct collocation of a minimum-time Problem as an IPOPT NLP, for either model
// level. Variables: the state and input at every knot, then one duration per leg (the legs are
// the phases between consecutive pass points, each with the same number of intervals, so a pass
// point is always a knot). Constraints: the trapezoidal defects, the model's path constraint at
// every knot, the acceptance spheres, and for a lap the end state equal to the start state.
// Fixed positions, velocities and the level attitude of a rest are variable bounds. Every
// derivative is exact: jets (tools/optimal/jet.hpp) for the defects and path constraints, by
// hand for the quadratic and linear rest.
// No DDS and no flight: the solver, Eigen and the standard library only.

#include <IpTNLP.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "tools/optimal/jet.hpp"
#include "tools/optimal/problem.hpp"

namespace swiftlet::optimal {

template <class Model>
class CollocationNlp final : public Ipopt::TNLP {
 public:
  static constexpr int NX = Model::kStates;
  static constexpr int NU = Model::kInputs;
  static constexpr int NP = Model::kPath;
  static constexpr int NK = NX + NU;       // variables per knot
  static constexpr int NL = 2 * NK + 1;    // local variables of one interval: two knots and the duration

  /// start: a full initial iterate (knots then durations), as from initial_guess() or a coarser mesh.
  /// altitude_band_m: for a model with an altitude state, how far it may leave the points' altitudes.
  CollocationNlp(const Model& model, const Problem& problem, int intervals_per_leg, double altitude_band_m,
                 std::vector<double> start)
      : model_(model), p_(problem), n_(intervals_per_leg), altitude_band_m_(altitude_band_m), start_(std::move(start)) {
    legs_ = static_cast<int>(p_.points.size()) - 1;
    knots_ = legs_ * n_ + 1;
    for (int i = 0; i < static_cast<int>(p_.points.size()); ++i) {
      if (p_.points[i].acceptance_radius_m > 0.0 && !(p_.periodic && i == 0)) sphere_points_.push_back(i);
    }
  }

  int knots() const { return knots_; }
  int variables() const { return knots_ * NK + legs_; }
  int knot_index(int knot, int i) const { return knot * NK + i; }
  int duration_index(int leg) const { return knots_ * NK + leg; }
  int leg_of_interval(int k) const { return k / n_; }

  /// Straight lines between the points at a guessed duration per leg, hovering inputs.
  static std::vector<double> initial_guess(const Model& model, const Problem& p, int intervals_per_leg,
                                           double accel_guess_mps2) {
    const int legs = static_cast<int>(p.points.size()) - 1;
    const int knots = legs * intervals_per_leg + 1;
    std::vector<double> z(static_cast<std::size_t>(knots * NK + legs), 0.0);
    const auto hover = model.hover_inputs();
    for (int j = 0; j < legs; ++j) {
      const Eigen::Vector3d d = p.points[j + 1].p_W - p.points[j].p_W;
      const double dist = Model::kPosDims == 2 ? d.head<2>().norm() : d.norm();
      const double duration = std::max(0.1, 2.0 * std::sqrt(dist / accel_guess_mps2));
      z[static_cast<std::size_t>(knots * NK + j)] = duration;
      for (int s = 0; s <= intervals_per_leg; ++s) {
        const int knot = j * intervals_per_leg + s;
        const double f = static_cast<double>(s) / intervals_per_leg;
        const Eigen::Vector3d pos = p.points[j].p_W + f * d;
        double* zk = &z[static_cast<std::size_t>(knot * NK)];
        for (int i = 0; i < Model::kPosDims; ++i) {
          zk[i] = pos(i);
          zk[Model::kVelIndex + i] = d(i) / duration;
        }
        for (int i = 0; i < NU; ++i) zk[NX + i] = hover[static_cast<std::size_t>(i)];
      }
    }
    return z;
  }

  const std::vector<double>& result() const { return result_; }
  Ipopt::SolverReturn solver_return() const { return solver_return_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = variables();
    m = constraints();
    nnz_jac_g = (knots_ - 1) * NX * NL + knots_ * NP * NK + static_cast<int>(sphere_points_.size()) * Model::kPosDims +
                (p_.periodic ? 2 * NX : 0);
    nnz_h_lag = (knots_ - 1) * NL * (NL + 1) / 2 + knots_ * NK * (NK + 1) / 2 +
                static_cast<int>(sphere_points_.size()) * Model::kPosDims;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    for (int k = 0; k < knots_; ++k) {
      for (int i = 0; i < NX; ++i) {
        const Bounds b = model_.state_bounds(i);
        x_l[knot_index(k, i)] = b.lower;
        x_u[knot_index(k, i)] = b.upper;
      }
      if (Model::kPosDims == 3) {
        double lowest = 1e19, highest = -1e19;
        for (const auto& q : p_.points) {
          lowest = std::min(lowest, q.p_W.z());
          highest = std::max(highest, q.p_W.z());
        }
        x_l[knot_index(k, 2)] = std::max(x_l[knot_index(k, 2)], lowest - altitude_band_m_);
        x_u[knot_index(k, 2)] = std::min(x_u[knot_index(k, 2)], highest + altitude_band_m_);
      }
      for (int i = 0; i < NU; ++i) {
        const Bounds b = model_.input_bounds(i);
        x_l[knot_index(k, NX + i)] = b.lower;
        x_u[knot_index(k, NX + i)] = b.upper;
      }
    }
    for (int i = 0; i < static_cast<int>(p_.points.size()); ++i) {
      if (p_.points[i].acceptance_radius_m > 0.0) continue;
      for (int d = 0; d < Model::kPosDims; ++d) fix(x_l, x_u, knot_index(i * n_, d), p_.points[i].p_W(d));
    }
    fix_velocity(x_l, x_u, 0, p_.v_start_W);
    fix_velocity(x_l, x_u, knots_ - 1, p_.v_end_W);
    for (int j = 0; j < legs_; ++j) {
      x_l[duration_index(j)] = 1e-3;
      x_u[duration_index(j)] = 1e3;
    }
    int row = 0;
    for (; row < (knots_ - 1) * NX; ++row) g_l[row] = g_u[row] = 0.0;
    for (int k = 0; k < knots_; ++k) {
      for (int c = 0; c < NP; ++c, ++row) {
        const Bounds b = model_.path_bounds(c);
        g_l[row] = b.lower;
        g_u[row] = b.upper;
      }
    }
    for (int i : sphere_points_) {
      const double r = p_.points[i].acceptance_radius_m;
      g_l[row] = 0.0;
      g_u[row++] = r * r;
    }
    if (p_.periodic) {
      for (int i = 0; i < NX; ++i, ++row) g_l[row] = g_u[row] = 0.0;
    }
    return n == variables() && m == row;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool init_lambda, Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda || n != static_cast<int>(start_.size())) return false;
    std::copy(start_.begin(), start_.end(), x);
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override {
    obj_value = 0.0;
    for (int j = 0; j < legs_; ++j) obj_value += x[duration_index(j)];
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Number* grad_f) override {
    std::fill(grad_f, grad_f + n, 0.0);
    for (int j = 0; j < legs_; ++j) grad_f[duration_index(j)] = 1.0;
    return true;
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    int row = 0;
    for (int k = 0; k + 1 < knots_; ++k) {
      std::array<double, NX> d;
      defects(&x[knot_index(k, 0)], &x[knot_index(k + 1, 0)], x[duration_index(leg_of_interval(k))], d.data());
      for (int i = 0; i < NX; ++i) g[row++] = d[static_cast<std::size_t>(i)];
    }
    for (int k = 0; k < knots_; ++k) {
      model_.path(&x[knot_index(k, 0)], &x[knot_index(k, NX)], &g[row]);
      row += NP;
    }
    for (int i : sphere_points_) {
      double s = 0.0;
      for (int d = 0; d < Model::kPosDims; ++d) {
        const double e = x[knot_index(i * n_, d)] - p_.points[i].p_W(d);
        s += e * e;
      }
      g[row++] = s;
    }
    if (p_.periodic) {
      for (int i = 0; i < NX; ++i) g[row++] = x[knot_index(knots_ - 1, i)] - x[knot_index(0, i)];
    }
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* iRow,
                  Ipopt::Index* jCol, Ipopt::Number* values) override {
    int e = 0;
    int row = 0;
    for (int k = 0; k + 1 < knots_; ++k) {
      std::array<Jet<NL>, NX> d;
      if (values) interval_jets(x, k, d.data());
      for (int i = 0; i < NX; ++i, ++row) {
        for (int c = 0; c < NL; ++c, ++e) {
          if (values) {
            values[e] = d[static_cast<std::size_t>(i)].g(c);
          } else {
            iRow[e] = row;
            jCol[e] = interval_global(k, c);
          }
        }
      }
    }
    for (int k = 0; k < knots_; ++k) {
      std::array<Jet<NK>, NP> c;
      if (values) knot_jets(x, k, c.data());
      for (int q = 0; q < NP; ++q, ++row) {
        for (int a = 0; a < NK; ++a, ++e) {
          if (values) {
            values[e] = c[static_cast<std::size_t>(q)].g(a);
          } else {
            iRow[e] = row;
            jCol[e] = knot_index(k, a);
          }
        }
      }
    }
    for (int i : sphere_points_) {
      for (int d = 0; d < Model::kPosDims; ++d, ++e) {
        const int col = knot_index(i * n_, d);
        if (values) {
          values[e] = 2.0 * (x[col] - p_.points[i].p_W(d));
        } else {
          iRow[e] = row;
          jCol[e] = col;
        }
      }
      ++row;
    }
    if (p_.periodic) {
      for (int i = 0; i < NX; ++i, ++row) {
        if (values) {
          values[e++] = 1.0;
          values[e++] = -1.0;
        } else {
          iRow[e] = row;
          jCol[e++] = knot_index(knots_ - 1, i);
          iRow[e] = row;
          jCol[e++] = knot_index(0, i);
        }
      }
    }
    return true;
  }

  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number, Ipopt::Index, const Ipopt::Number* lambda, bool,
              Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override {
    // The objective is linear: only the constraints have curvature.
    int e = 0;
    int row = 0;
    for (int k = 0; k + 1 < knots_; ++k) {
      Jet<NL> weighted;
      if (values) {
        std::array<Jet<NL>, NX> d;
        interval_jets(x, k, d.data());
        for (int i = 0; i < NX; ++i) weighted = weighted + lambda[row + i] * d[static_cast<std::size_t>(i)];
      }
      row += NX;
      for (int a = 0; a < NL; ++a) {
        for (int b = 0; b <= a; ++b, ++e) lower(e, interval_global(k, a), interval_global(k, b), weighted.h(a, b), iRow, jCol, values);
      }
    }
    for (int k = 0; k < knots_; ++k) {
      Jet<NK> weighted;
      if (values) {
        std::array<Jet<NK>, NP> c;
        knot_jets(x, k, c.data());
        for (int q = 0; q < NP; ++q) weighted = weighted + lambda[row + q] * c[static_cast<std::size_t>(q)];
      }
      row += NP;
      for (int a = 0; a < NK; ++a) {
        for (int b = 0; b <= a; ++b, ++e) lower(e, knot_index(k, a), knot_index(k, b), weighted.h(a, b), iRow, jCol, values);
      }
    }
    for (int i : sphere_points_) {
      for (int d = 0; d < Model::kPosDims; ++d, ++e) {
        const int col = knot_index(i * n_, d);
        lower(e, col, col, values ? 2.0 * lambda[row] : 0.0, iRow, jCol, values);
      }
      ++row;
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solver_return_ = status;
    result_.assign(x, x + n);
  }

 private:
  int constraints() const {
    return (knots_ - 1) * NX + knots_ * NP + static_cast<int>(sphere_points_.size()) + (p_.periodic ? NX : 0);
  }

  static void fix(Ipopt::Number* x_l, Ipopt::Number* x_u, int index, double value) { x_l[index] = x_u[index] = value; }

  void fix_velocity(Ipopt::Number* x_l, Ipopt::Number* x_u, int knot, const std::optional<Eigen::Vector3d>& v) const {
    if (!v) return;
    for (int d = 0; d < Model::kPosDims; ++d) fix(x_l, x_u, knot_index(knot, Model::kVelIndex + d), (*v)(d));
    // A rest is a hover: for a model with attitude states, level.
    if (v->norm() == 0.0) {
      for (int i = Model::kVelIndex + Model::kPosDims; i < NX; ++i) fix(x_l, x_u, knot_index(knot, i), 0.0);
    }
  }

  int interval_global(int k, int local) const {
    if (local < NK) return knot_index(k, local);
    if (local < 2 * NK) return knot_index(k + 1, local - NK);
    return duration_index(leg_of_interval(k));
  }

  // x_{k+1} - x_k - h/2 (f_k + f_{k+1}), h = T / n, for doubles or jets.
  template <class S>
  void defects(const S* zk, const S* zk1, const S& duration, S* d) const {
    std::array<S, NX> fa, fb;
    model_.dynamics(zk, zk + NX, fa.data());
    model_.dynamics(zk1, zk1 + NX, fb.data());
    const S half_h = duration * (0.5 / n_);
    for (int i = 0; i < NX; ++i) {
      const auto s = static_cast<std::size_t>(i);
      d[i] = zk1[i] - zk[i] - half_h * (fa[s] + fb[s]);
    }
  }

  void interval_jets(const Ipopt::Number* x, int k, Jet<NL>* d) const {
    std::array<Jet<NL>, NL> z;
    for (int c = 0; c < NL; ++c) z[static_cast<std::size_t>(c)] = Jet<NL>::variable(x[interval_global(k, c)], c);
    defects(&z[0], &z[NK], z[2 * NK], d);
  }

  void knot_jets(const Ipopt::Number* x, int k, Jet<NK>* c) const {
    std::array<Jet<NK>, NK> z;
    for (int a = 0; a < NK; ++a) z[static_cast<std::size_t>(a)] = Jet<NK>::variable(x[knot_index(k, a)], a);
    model_.path(&z[0], &z[NX], c);
  }

  // One lower-triangle Hessian entry, for a local pair that may map in either order.
  static void lower(int e, int ga, int gb, double value, Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
    if (values) {
      values[e] = value;
    } else {
      iRow[e] = std::max(ga, gb);
      jCol[e] = std::min(ga, gb);
    }
  }

  Model model_;
  Problem p_;
  int n_;
  double altitude_band_m_;
  int legs_ = 0;
  int knots_ = 0;
  std::vector<int> sphere_points_;
  std::vector<double> start_;
  std::vector<double> result_;
  Ipopt::SolverReturn solver_return_ = Ipopt::INTERNAL_ERROR;
};

}  // namespace swiftlet::optimal
