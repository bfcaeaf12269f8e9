#include "tools/transition_fit.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "common/params.hpp"

namespace swiftlet::tools {
namespace {

guidance::TransitionModelParams& model_params(guidance::TransitionCompensationParams& p, TransitionModel m) {
  switch (m) {
    case TransitionModel::PitchForward: return p.pitch_forward;
    case TransitionModel::PitchBackward: return p.pitch_backward;
    case TransitionModel::Roll: return p.roll;
  }
  return p.pitch_forward;
}

// Rank of the centred, unit-scaled regressors: scaling keeps the test independent of units.
int rank_of(const Eigen::MatrixXd& x) {
  if (x.cols() == 0) return 0;
  Eigen::MatrixXd c = x.rowwise() - x.colwise().mean();
  for (Eigen::Index j = 0; j < c.cols(); ++j) {
    const double n = c.col(j).norm();
    if (n <= 1e-12 * (1.0 + x.col(j).cwiseAbs().maxCoeff()) * std::sqrt(static_cast<double>(x.rows()))) return 0;
    c.col(j) /= n;
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(c);
  qr.setThreshold(1e-9);
  return static_cast<int>(qr.rank());
}

std::string g6(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

std::string e3(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

}  // namespace

LinearFit fit_linear(const std::vector<double>& speed_mps, const std::vector<double>& rotation_rad,
                     const std::vector<double>& value) {
  LinearFit fit;
  const auto n = static_cast<Eigen::Index>(value.size());
  fit.rows = static_cast<int>(n);
  if (n == 0 || speed_mps.size() != value.size() || rotation_rad.size() != value.size()) {
    throw std::invalid_argument("fit_linear: needs equally many, and at least one, speeds, rotations and values");
  }
  Eigen::MatrixXd regressors(n, 2);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    regressors(i, 0) = speed_mps[static_cast<std::size_t>(i)];
    regressors(i, 1) = rotation_rad[static_cast<std::size_t>(i)];
    y(i) = value[static_cast<std::size_t>(i)];
  }
  // Keep the speed before the angle: the thesis's flights varied the speed, not the max tilt.
  std::vector<int> used;
  for (int j : {0, 1}) {
    std::vector<int> trial = used;
    trial.push_back(j);
    Eigen::MatrixXd x(n, static_cast<Eigen::Index>(trial.size()));
    for (std::size_t k = 0; k < trial.size(); ++k) x.col(static_cast<Eigen::Index>(k)) = regressors.col(trial[k]);
    if (static_cast<Eigen::Index>(trial.size()) + 1 <= n && rank_of(x) == static_cast<int>(trial.size())) used = trial;
  }
  Eigen::MatrixXd a(n, 1 + static_cast<Eigen::Index>(used.size()));
  a.col(0).setOnes();
  for (std::size_t k = 0; k < used.size(); ++k) a.col(1 + static_cast<Eigen::Index>(k)) = regressors.col(used[k]);
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(y);
  fit.coefficients.intercept = c(0);
  fit.per_speed_fitted = fit.per_angle_fitted = false;
  for (std::size_t k = 0; k < used.size(); ++k) {
    const double ck = c(1 + static_cast<Eigen::Index>(k));
    if (used[k] == 0) {
      fit.coefficients.per_speed = ck;
      fit.per_speed_fitted = true;
    } else {
      fit.coefficients.per_angle = ck;
      fit.per_angle_fitted = true;
    }
  }
  fit.rmse = std::sqrt((a * c - y).squaredNorm() / static_cast<double>(n));
  return fit;
}

TransitionFit fit_transitions(const std::vector<TransitionSample>& samples) {
  TransitionFit out;
  for (TransitionModel m : kTransitionModels) {
    std::vector<double> v, r, dt, dp, dv;
    for (const TransitionSample& s : samples) {
      if (s.model != m) continue;
      v.push_back(s.switch_speed_mps);
      r.push_back(s.rotation_rad);
      dt.push_back(s.dt_s);
      dp.push_back(s.dp_m);
      dv.push_back(s.dv_mps);
    }
    if (v.empty()) {
      throw std::runtime_error("model " + std::string(to_string(m)) +
                               ": no samples; fly (or generate) legs of that direction");
    }
    ModelFit f;
    f.model = m;
    f.dt_s = fit_linear(v, r, dt);
    f.dp_m = fit_linear(v, r, dp);
    f.dv_mps = fit_linear(v, r, dv);
    guidance::TransitionModelParams& p = model_params(out.params, m);
    p.dt_s = f.dt_s.coefficients;
    p.dp_m = f.dp_m.coefficients;
    p.dv_mps = f.dv_mps.coefficients;
    out.models.push_back(f);
  }
  const std::string err = swiftlet::params::check(out.params);
  if (!err.empty()) {
    throw std::runtime_error("the fitted models are outside what guidance.compensation accepts: " + err);
  }
  return out;
}

std::string rmse_table(const TransitionFit& fit) {
  std::ostringstream out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-12s", "RMSE");
  out << buf;
  for (const ModelFit& m : fit.models) {
    const std::string title = std::string(to_string(m.model)) + " (n=" + std::to_string(m.dt_s.rows) + ")";
    std::snprintf(buf, sizeof buf, "%22s", title.c_str());
    out << buf;
  }
  out << "\n";
  const char* names[] = {"dt [s]", "dy [m]", "dv [m/s]"};
  for (int q = 0; q < 3; ++q) {
    std::snprintf(buf, sizeof buf, "%-12s", names[q]);
    out << buf;
    for (const ModelFit& m : fit.models) {
      const LinearFit& f = q == 0 ? m.dt_s : q == 1 ? m.dp_m : m.dv_mps;
      std::snprintf(buf, sizeof buf, "%22.3g", f.rmse);
      out << buf;
    }
    out << "\n";
  }
  out << "coefficients: value = intercept + per_speed * v_switch [m/s] + per_angle * rotation [rad]\n";
  for (const ModelFit& m : fit.models) {
    for (int q = 0; q < 3; ++q) {
      const LinearFit& f = q == 0 ? m.dt_s : q == 1 ? m.dp_m : m.dv_mps;
      std::snprintf(buf, sizeof buf, "  %-15s %-9s intercept %10.4g  per_speed %10.4g%s  per_angle %10.4g%s\n",
                    std::string(to_string(m.model)).c_str(), names[q], f.coefficients.intercept,
                    f.coefficients.per_speed, f.per_speed_fitted ? "" : " (not fitted)", f.coefficients.per_angle,
                    f.per_angle_fitted ? "" : " (not fitted)");
      out << buf;
    }
  }
  return out.str();
}

std::string transition_yaml(const TransitionFit& fit, const std::string& comment) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << (line.empty() ? "#" : "# " + line) << "\n";
  const char* keys[] = {"dt_s", "dp_m", "dv_mps"};
  const char* units[] = {"s", "m", "m/s"};
  for (const ModelFit& m : fit.models) {
    out << to_string(m.model) << ":\n";
    for (int q = 0; q < 3; ++q) {
      const LinearFit& f = q == 0 ? m.dt_s : q == 1 ? m.dp_m : m.dv_mps;
      out << "  " << keys[q] << ": {intercept: " << g6(f.coefficients.intercept)
          << ", per_speed: " << g6(f.coefficients.per_speed) << ", per_angle: " << g6(f.coefficients.per_angle)
          << "}  # " << units[q] << "; RMSE " << e3(f.rmse) << " " << units[q] << ", n = " << f.rows << "\n";
    }
  }
  return out.str();
}

}  // namespace swiftlet::tools
