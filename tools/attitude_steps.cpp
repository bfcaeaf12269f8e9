#include "tools/attitude_steps.hpp"

#include "common/eigen_msg.hpp"
#include "common/params.hpp"
#include "common/rotations.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace swiftlet::tools {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double read_number(const YAML::Node& n, const std::string& key, double min, double max, double fallback,
                   const std::string& where) {
  const YAML::Node v = n[key];
  if (!v.IsDefined()) return fallback;
  double x = 0.0;
  try {
    x = v.as<double>();
  } catch (const YAML::Exception&) {
    throw params::ParamError(where + ": key '" + key + "' is not a number; allowed: [" + std::to_string(min) + ", " +
                             std::to_string(max) + "]");
  }
  if (!(x >= min && x <= max)) {
    throw params::ParamError(where + ": key '" + key + "': value " + std::to_string(x) + " is out of range; allowed: [" +
                             std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return x;
}

void reject_unknown(const YAML::Node& n, const std::vector<std::string>& known, const std::string& where) {
  for (const auto& kv : n) {
    const auto k = kv.first.as<std::string>();
    if (std::find(known.begin(), known.end(), k) == known.end()) {
      std::string list;
      for (const auto& s : known) list += (list.empty() ? "" : ", ") + s;
      throw params::ParamError(where + ": unknown key '" + k + "'; known keys: " + list);
    }
  }
}

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) { return a.angularDistance(b); }

}  // namespace

double StepSequence::total_s() const {
  double t = takeoff_s;
  for (const auto& s : steps) t += s.duration_s;
  return t;
}

int StepSequence::step_at(double t_s) const {
  if (t_s < takeoff_s) return -1;
  double t = takeoff_s;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    t += steps[i].duration_s;
    if (t_s < t) return static_cast<int>(i);
  }
  return static_cast<int>(steps.size());
}

Eigen::Quaterniond StepSequence::q_WB_desired(double t_s) const {
  const int i = step_at(t_s);
  if (i < 0 || i >= static_cast<int>(steps.size())) return Eigen::Quaterniond::Identity();
  const auto& s = steps[static_cast<std::size_t>(i)];
  return quaternion_from_rpy(s.roll_rad, s.pitch_rad, s.yaw_rad);
}

double StepSequence::z_ref(double t_s) const {
  const double ramp = takeoff_s > 0.0 ? std::clamp(t_s / takeoff_s, 0.0, 1.0) : 1.0;
  return -altitude_m * ramp;
}

StepSequence load_sequence(const std::string& path) {
  const YAML::Node root = params::load_yaml_file(path, "sequence");
  if (!root.IsMap()) throw params::ParamError(path + ": the document must be a map with keys altitude_m, takeoff_s, steps");
  reject_unknown(root, {"altitude_m", "takeoff_s", "hold_position", "steps"}, path);
  StepSequence seq;
  seq.altitude_m = read_number(root, "altitude_m", 0.2, 20.0, seq.altitude_m, path);
  seq.takeoff_s = read_number(root, "takeoff_s", 0.5, 30.0, seq.takeoff_s, path);
  if (root["hold_position"]) {
    try {
      seq.hold_position = root["hold_position"].as<bool>();
    } catch (const YAML::Exception&) {
      throw params::ParamError(path + ": key 'hold_position' must be true or false");
    }
  }
  const YAML::Node steps = root["steps"];
  if (!steps.IsSequence() || steps.size() == 0) {
    throw params::ParamError(path + ": key 'steps' must be a non-empty list of steps");
  }
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string where = path + ": steps[" + std::to_string(i) + "]";
    const YAML::Node n = steps[i];
    if (!n.IsMap()) throw params::ParamError(where + " must be a map");
    reject_unknown(n, {"name", "duration_s", "settle_s", "roll_deg", "pitch_deg", "yaw_deg", "max_error_deg",
                       "max_position_error_m"},
                   where);
    AttitudeStep s;
    s.name = n["name"] ? n["name"].as<std::string>() : "step " + std::to_string(i);
    s.duration_s = read_number(n, "duration_s", 0.05, 600.0, s.duration_s, where);
    s.settle_s = read_number(n, "settle_s", 0.0, s.duration_s, std::min(s.settle_s, s.duration_s), where);
    s.roll_rad = read_number(n, "roll_deg", -60.0, 60.0, 0.0, where) * kDeg;
    s.pitch_rad = read_number(n, "pitch_deg", -60.0, 60.0, 0.0, where) * kDeg;
    s.yaw_rad = read_number(n, "yaw_deg", -180.0, 180.0, 0.0, where) * kDeg;
    if (n["max_error_deg"]) s.max_error_rad = read_number(n, "max_error_deg", 0.01, 90.0, 0.0, where) * kDeg;
    if (n["max_position_error_m"]) s.max_position_error_m = read_number(n, "max_position_error_m", 0.001, 100.0, 0.0, where);
    seq.steps.push_back(s);
  }
  return seq;
}

double altitude_hold_thrust_n(double mass_kg, double gravity_mps2, double max_thrust_n, double z_m, double vz_mps,
                              double z_ref_m, const Eigen::Quaterniond& q_WB) {
  constexpr double kP = 6.0;   // 1/s^2
  constexpr double kD = 4.0;   // 1/s
  const double a_up = gravity_mps2 + kP * (z_m - z_ref_m) + kD * vz_mps;
  // Thrust along -z_B; only its world-vertical part holds altitude.
  const double cos_tilt = std::max(0.3, (q_WB * Eigen::Vector3d::UnitZ()).z());
  return std::clamp(mass_kg * a_up / cos_tilt, 0.1 * mass_kg * gravity_mps2, 0.9 * max_thrust_n);
}

Eigen::Quaterniond position_hold_attitude(const Eigen::Quaterniond& q_sequence, const Eigen::Vector3d& p_WB,
                                          const Eigen::Vector3d& v_WB_W, const Eigen::Vector3d& p_hold_W,
                                          double gravity_mps2) {
  constexpr double kP = 1.5;  // 1/s^2
  constexpr double kD = 2.0;  // 1/s
  constexpr double kMaxTilt = 10.0 * kDeg;
  const Eigen::Vector2d a = kP * (p_hold_W - p_WB).head<2>() - kD * v_WB_W.head<2>();
  const Eigen::Vector3d rpy = rpy_from_quaternion(q_sequence);
  // Small-angle inversion in the heading frame: pitch down (negative) accelerates forward.
  const double c = std::cos(rpy.z()), s = std::sin(rpy.z());
  const double a_fwd = c * a.x() + s * a.y();
  const double a_right = -s * a.x() + c * a.y();
  const double pitch = rpy.y() + std::clamp(-std::atan2(a_fwd, gravity_mps2), -kMaxTilt, kMaxTilt);
  const double roll = rpy.x() + std::clamp(std::atan2(a_right, gravity_mps2), -kMaxTilt, kMaxTilt);
  return quaternion_from_rpy(roll, pitch, rpy.z());
}

StepTracker::StepTracker(const StepSequence& seq) : seq_(seq), per_step_(seq.steps.size()) {}

void StepTracker::add(double t_s, const Eigen::Quaterniond& q_WB, double p_error_m) {
  const int i = seq_.step_at(t_s);
  if (i < 0 || i >= static_cast<int>(per_step_.size())) return;
  per_step_[static_cast<std::size_t>(i)].push_back({t_s, q_WB, p_error_m});
}

std::vector<StepResult> StepTracker::results() const {
  std::vector<StepResult> out;
  double start = seq_.takeoff_s;
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < seq_.steps.size(); ++i) {
    const AttitudeStep& s = seq_.steps[i];
    const Eigen::Vector3d target(s.roll_rad, s.pitch_rad, s.yaw_rad);
    const Eigen::Quaterniond q_d = quaternion_from_rpy(s.roll_rad, s.pitch_rad, s.yaw_rad);
    StepResult r;
    r.name = s.name;
    r.limit_deg = s.max_error_rad ? std::optional<double>(*s.max_error_rad / kDeg) : std::nullopt;
    r.position_limit_m = s.max_position_error_m;
    double sum2 = 0.0;
    for (const auto& m : per_step_[i]) {
      if (m.t_s < start + s.settle_s) continue;
      const double e = angle_between(m.q_WB, q_d);
      sum2 += e * e;
      r.max_error_deg = std::max(r.max_error_deg, e / kDeg);
      r.max_position_error_m = std::max(r.max_position_error_m, m.p_error_m);
      ++r.samples;
    }
    r.rms_error_deg = r.samples ? std::sqrt(sum2 / double(r.samples)) / kDeg : kNaN;

    // Rise time and overshoot on the axis that stepped the most (when it stepped at all).
    Eigen::Index axis = 0;
    const double change = (target - previous).cwiseAbs().maxCoeff(&axis);
    r.rise_time_s = kNaN;
    r.overshoot_pct = kNaN;
    if (change > 5.0 * kDeg) {
      const double dir = target[axis] > previous[axis] ? 1.0 : -1.0;
      double peak = 0.0;
      for (const auto& m : per_step_[i]) {
        const double progress = dir * (rpy_from_quaternion(m.q_WB)[axis] - previous[axis]) / change;
        if (std::isnan(r.rise_time_s) && progress >= 0.9) r.rise_time_s = m.t_s - start;
        peak = std::max(peak, progress);
      }
      r.overshoot_pct = std::max(0.0, peak - 1.0) * 100.0;
    }
    r.passed = (!r.limit_deg || (r.samples > 0 && r.max_error_deg <= *r.limit_deg)) &&
               (!r.position_limit_m || (r.samples > 0 && r.max_position_error_m <= *r.position_limit_m));
    out.push_back(r);
    previous = target;
    start += s.duration_s;
  }
  return out;
}

std::string format_results(const std::vector<StepResult>& results) {
  std::string out =
      "| step | samples | rms error (deg) | max error (deg) | limit (deg) | rise time (s) | overshoot (%) | "
      "max position error (m) | result |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  char line[256];
  for (const auto& r : results) {
    const std::string limit = r.limit_deg ? std::to_string(*r.limit_deg).substr(0, 4) : "-";
    const std::string pos = r.position_limit_m || r.max_position_error_m > 0.0
                                ? std::to_string(r.max_position_error_m).substr(0, 5)
                                : "-";
    std::snprintf(line, sizeof line, "| %s | %zu | %.2f | %.2f | %s | %s | %s | %s | %s |\n", r.name.c_str(), r.samples,
                  r.rms_error_deg, r.max_error_deg, limit.c_str(),
                  std::isnan(r.rise_time_s) ? "-" : std::to_string(r.rise_time_s).substr(0, 5).c_str(),
                  std::isnan(r.overshoot_pct) ? "-" : std::to_string(r.overshoot_pct).substr(0, 5).c_str(), pos.c_str(),
                  r.passed ? "pass" : "FAIL");
    out += line;
  }
  return out;
}

}  // namespace swiftlet::tools
