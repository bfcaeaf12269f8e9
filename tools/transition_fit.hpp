#pragma once
// Least-squares fit of the transition-loss models (thesis Part I section VI-B, Table II): for each
// of pitch forward, pitch backward and roll, dt, dy (dp) and dv as linear functions of the
// speed at the switch and the total rotation angle, written as YAML in the key layout of
// guidance.compensation (swiftlet::guidance::TransitionCompensationParams).
// No DDS: everything flies in process, on simulated time.

#include <string>
#include <vector>

#include "components/guidance/params.hpp"
#include "tools/transition_samples.hpp"

namespace swiftlet::tools {

/// One fitted estimator, value = intercept + per_speed * speed + per_angle * rotation.
struct LinearFit {
  guidance::LinearLossParams coefficients;
  double rmse = 0.0;        // root-mean-square residual, in the unit of the estimate
  int rows = 0;             // -, samples used
  bool per_speed_fitted = true;   // false: the speeds did not vary (or were collinear): slope 0
  bool per_angle_fitted = true;   // false: the rotations did not vary (or were collinear): slope 0
};

/// Ordinary least squares through column-pivoted QR. A regressor without independent spread
/// (every flight at one max tilt, as on a real vehicle) cannot be told from the intercept; it
/// is dropped (slope 0) rather than fitted to noise. rows must not be empty.
LinearFit fit_linear(const std::vector<double>& speed_mps, const std::vector<double>& rotation_rad,
                     const std::vector<double>& value);

struct ModelFit {
  TransitionModel model = TransitionModel::PitchForward;
  LinearFit dt_s, dp_m, dv_mps;
};

struct TransitionFit {
  std::vector<ModelFit> models;                       // pitch_forward, pitch_backward, roll
  guidance::TransitionCompensationParams params;      // the same coefficients
};

/// Fits all three models. Throws std::runtime_error naming the model when one has no sample,
/// and when a coefficient falls outside what guidance.compensation accepts.
TransitionFit fit_transitions(const std::vector<TransitionSample>& samples);

/// The thesis's Table II: RMSE of each estimator (and the coefficients), as text.
std::string rmse_table(const TransitionFit& fit);

/// YAML with top-level keys pitch_forward, pitch_backward, roll (the content of
/// guidance.compensation), each line of `comment` as a leading '#' line.
std::string transition_yaml(const TransitionFit& fit, const std::string& comment);

}  // namespace swiftlet::tools
