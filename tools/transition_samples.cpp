#include "tools/transition_samples.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <sstream>

#include "components/guidance/altitude.hpp"
#include "components/guidance/bangbang.hpp"

namespace swiftlet::tools {
namespace {

namespace g = swiftlet::guidance;

constexpr double kFullBrakeFraction = 0.95;
constexpr double kFirstBrakeFraction = 0.8;

bool braking(g::Mode m) { return m == g::Mode::Brake || m == g::Mode::Transition; }

std::string fmt(const char* f, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

}  // namespace

std::string_view to_string(TransitionModel m) {
  switch (m) {
    case TransitionModel::PitchForward: return "pitch_forward";
    case TransitionModel::PitchBackward: return "pitch_backward";
    case TransitionModel::Roll: return "roll";
  }
  return "pitch_forward";
}

std::optional<TransitionModel> transition_model_from(std::string_view name) {
  for (TransitionModel m : kTransitionModels) {
    if (to_string(m) == name) return m;
  }
  return std::nullopt;
}

namespace {

// The index of the first tick that brakes after one that accelerated; 0 when there is none.
std::size_t first_switch(const std::vector<FlightSample>& trace) {
  for (std::size_t i = 1; i < trace.size(); ++i) {
    if (braking(trace[i].command.status.mode) && trace[i - 1].command.status.mode == g::Mode::Accelerate) return i;
  }
  return 0;
}

}  // namespace

std::optional<TransitionSample> measure_transition(const std::vector<FlightSample>& trace,
                                                   const g::VehicleParams& vehicle, std::string* why) {
  auto reject = [&](std::string reason) -> std::optional<TransitionSample> {
    if (why) *why = std::move(reason);
    return std::nullopt;
  };
  const std::size_t is = first_switch(trace);
  if (is == 0) return reject("no accelerate -> brake switch");

  const g::GuidanceOutput& accel_cmd = trace[is - 1].command;
  const g::Axis axis = trace[is].command.status.axis;
  const double heading = trace[is].command.yaw_rad;
  // +1 when the target lies along +axis: forward tilt is -pitch, rightward tilt is +roll.
  const double critical_cmd = axis == g::Axis::X ? -accel_cmd.pitch_rad : accel_cmd.roll_rad;
  const double d = critical_cmd >= 0.0 ? 1.0 : -1.0;
  const Eigen::Vector2d u_W = g::leg_to_world(axis == g::Axis::X ? Eigen::Vector2d::UnitX() : Eigen::Vector2d::UnitY(),
                                              heading) * d;
  auto along = [&](const Eigen::Vector3d& x) { return u_W.dot(x.head<2>()); };
  // Tilt toward the target on the critical axis (rad): +sat accelerating, -sat braking.
  auto tilt = [&](const FlightSample& s) { return d * (axis == g::Axis::X ? -s.pitch_rad : s.roll_rad); };

  const double sat = g::tilt_limit_rad(vehicle, 0.0);
  const double rotation = 2.0 * sat;
  if (tilt(trace[is]) < 0.9 * sat) {
    return reject(fmt("the first bang did not saturate (%.1f of %.1f deg)", tilt(trace[is]) / g::kDegToRad,
                      sat / g::kDegToRad));
  }
  const double done_tilt = sat - kRotationDoneFraction * rotation;
  std::size_t ie = 0;
  for (std::size_t i = is + 1; i < trace.size(); ++i) {
    if (tilt(trace[i]) <= done_tilt) {
      ie = i;
      break;
    }
  }
  if (ie == 0) return reject("the rotation did not complete");
  const double a0 = tilt(trace[ie - 1]), a1 = tilt(trace[ie]);
  const double f = a0 > a1 ? (a0 - done_tilt) / (a0 - a1) : 1.0;
  const double t_e = trace[ie - 1].t_s + f * (trace[ie].t_s - trace[ie - 1].t_s);

  // The settled state: kSettleWindowS after t_e, or the last tick of the full brake before that.
  std::size_t il = is - 1;
  for (std::size_t i = is; i < trace.size(); ++i) {
    const g::GuidanceStatus& st = trace[i].command.status;
    // The measurement assumes a full brake from the switch on; the switch itself may come up to
    // switch_threshold_s early, with a slightly softer brake on its first tick.
    const double fraction = i == is ? kFirstBrakeFraction : kFullBrakeFraction;
    const bool full = braking(st.mode) && st.axis == axis && std::abs(st.saturation_angle_rad) >= fraction * sat;
    if (!full) break;
    il = i;
    if (trace[i].t_s >= t_e + kSettleWindowS) break;
  }
  if (il < is) return reject("the brake at the switch was not full");
  if (il < ie) {
    return reject(fmt("the full brake ended %.3f s after the switch, before the rotation completed",
                      trace[il].t_s - trace[is].t_s));
  }

  // Back along the full-brake model segment from the settled state to t_e.
  const double k = vehicle.decay_rate_per_s();
  const double vt = g::critical_accel(vehicle, axis, sat, trace[il].pitch_rad) / k;
  const double tau = trace[il].t_s - t_e;
  const double v_late = along(trace[il].v_WB_W);
  const double v_e = -vt + (v_late + vt) * std::exp(k * tau);
  const double y_e = along(trace[il].p_WB) + vt * tau - (v_e + vt) * g::drag_horizon_s(k, tau);

  TransitionSample s;
  s.model = axis == g::Axis::Y ? TransitionModel::Roll
                               : (d > 0.0 ? TransitionModel::PitchForward : TransitionModel::PitchBackward);
  s.switch_speed_mps = along(trace[is].v_WB_W);
  s.rotation_rad = rotation;
  s.dt_s = t_e - trace[is].t_s;
  s.dp_m = y_e - along(trace[is].p_WB);
  s.dv_mps = v_e - s.switch_speed_mps;
  return s;
}

std::vector<TransitionFlight> fly_transition_flights(const sim::VehicleParams& vehicle,
                                                     const TransitionFlightPlan& plan) {
  std::vector<TransitionFlight> flights;
  for (int i = 0; i < plan.count; ++i) {
    // One generator per flight, so that a larger count extends a smaller one.
    std::seed_seq seq{static_cast<std::uint32_t>(plan.seed), static_cast<std::uint32_t>(plan.seed >> 32),
                      static_cast<std::uint32_t>(i)};
    std::mt19937_64 rng(seq);
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    TransitionFlight fl;
    fl.index = i;
    fl.model = kTransitionModels[std::uniform_int_distribution<int>(0, 2)(rng)];
    fl.length_m = uniform(plan.min_length_m, plan.max_length_m);
    const double offset = uniform(-plan.max_offset_m, plan.max_offset_m);
    const double side = uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0;
    fl.max_tilt_deg = uniform(plan.min_tilt_deg, plan.max_tilt_deg);
    const bool rest = uniform(0.0, 1.0) < 0.5;
    const double passing = uniform(0.5, std::max(plan.max_desired_speed_mps, 0.5));
    fl.desired_speed_mps = rest ? 0.0 : passing;
    const std::uint64_t imu_seed = rng();

    SimFlightConfig c = make_sim_flight_config(vehicle, fl.max_tilt_deg, "bangbang");
    c.guidance.bangbang.pid_handover_radius_m = 0.0;
    c.imu.seed = imu_seed;
    g::Target t;
    t.heading_rad = 0.0;
    t.desired_speed_mps = fl.desired_speed_mps;
    const Eigen::Vector3d p0 = c.p_start_WB;
    switch (fl.model) {
      case TransitionModel::PitchForward: t.p_WT = p0 + Eigen::Vector3d(fl.length_m, offset, 0.0); break;
      case TransitionModel::PitchBackward: t.p_WT = p0 + Eigen::Vector3d(-fl.length_m, offset, 0.0); break;
      case TransitionModel::Roll: t.p_WT = p0 + Eigen::Vector3d(offset, side * fl.length_m, 0.0); break;
    }

    SimFlight sim(c);
    std::vector<FlightSample> trace;
    double switched_at = -1.0;
    constexpr double kMaxFlightS = 20.0, kAfterSwitchS = 1.5;
    while (sim.time_s() < kMaxFlightS && (switched_at < 0.0 || sim.time_s() < switched_at + kAfterSwitchS)) {
      trace.push_back(sim.step(t));
      if (switched_at < 0.0 && trace.size() > 1 && braking(trace.back().command.status.mode)) {
        switched_at = trace.back().t_s;
      }
    }
    fl.sample = measure_transition(trace, c.guidance.vehicle, &fl.rejected);
    if (fl.sample && fl.sample->model != fl.model) {
      fl.rejected = "the switch was on another axis than the leg's";
      fl.sample.reset();
    }
    flights.push_back(std::move(fl));
  }
  return flights;
}

std::string write_transition_csv(const std::vector<TransitionFlight>& flights, const std::string& comment) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  for (const char* c : kTransitionColumns) out << c << ",";
  out << "flight,leg_length_m,max_tilt_deg,desired_speed_mps\n";
  char buf[256];
  for (const TransitionFlight& f : flights) {
    if (!f.sample) {
      out << "# flight " << f.index << " (" << to_string(f.model) << ") rejected: " << f.rejected << "\n";
      continue;
    }
    const TransitionSample& s = *f.sample;
    std::snprintf(buf, sizeof buf, "%s,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%.6g,%.6g,%.6g\n",
                  std::string(to_string(s.model)).c_str(), s.switch_speed_mps, s.rotation_rad, s.dt_s, s.dp_m,
                  s.dv_mps, f.index, f.length_m, f.max_tilt_deg, f.desired_speed_mps);
    out << buf;
  }
  return out.str();
}

namespace {

struct Field {
  std::string text;
  int column = 1;  // 1-based
};

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

std::vector<Field> split_fields(const std::string& line) {
  std::vector<Field> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string::npos ? line.size() : comma;
    out.push_back({trim(std::string_view(line).substr(start, end - start)), static_cast<int>(start) + 1});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

bool parse_number(const std::string& s, double& x) {
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  const auto r = std::from_chars(b, e, x);
  return r.ec == std::errc() && r.ptr == e && std::isfinite(x);
}

constexpr std::size_t kColumns = std::size(kTransitionColumns);

// Where each column of kTransitionColumns is among the header's fields; false, with a problem
// for each column the header lacks or repeats, when not every one is there once.
bool read_header(const std::vector<Field>& fields, int line_no, std::size_t (&index)[kColumns], TransitionCsv& out) {
  bool ok = true;
  for (std::size_t c = 0; c < kColumns; ++c) {
    int found = 0;
    for (std::size_t f = 0; f < fields.size(); ++f) {
      if (fields[f].text == kTransitionColumns[c]) {
        index[c] = f;
        ++found;
      }
    }
    if (found != 1) {
      std::string need;
      for (const char* n : kTransitionColumns) need += std::string(need.empty() ? "" : ",") + n;
      out.problems.push_back({line_no, 0,
                              std::string("header ") + (found == 0 ? "lacks" : "repeats") + " column '" +
                                  kTransitionColumns[c] + "' (the header must name " + need + ")"});
      ok = false;
    }
  }
  return ok;
}

}  // namespace

TransitionCsv parse_transition_csv(const std::string& text) {
  TransitionCsv out;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  std::size_t index[kColumns] = {};
  std::size_t header_fields = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    const std::vector<Field> fields = split_fields(line);
    if (!out.header_ok) {
      // The first other line is the header; without it nothing can be read.
      header_fields = fields.size();
      if (!read_header(fields, line_no, index, out)) return out;
      out.header_ok = true;
      continue;
    }
    ++out.rows;
    if (fields.size() != header_fields) {
      out.problems.push_back({line_no, 0,
                              std::to_string(fields.size()) + " fields, the header has " +
                                  std::to_string(header_fields)});
      continue;
    }
    TransitionSample s;
    double* value_of[] = {nullptr, &s.switch_speed_mps, &s.rotation_rad, &s.dt_s, &s.dp_m, &s.dv_mps};
    bool ok = true;
    for (std::size_t c = 0; c < kColumns && ok; ++c) {
      const Field& f = fields[index[c]];
      if (c == 0) {
        const auto m = transition_model_from(f.text);
        if (!m) {
          out.problems.push_back({line_no, f.column,
                                  "column 'model': '" + f.text + "' is not one of pitch_forward|pitch_backward|roll"});
          ok = false;
        } else {
          s.model = *m;
        }
      } else if (!parse_number(f.text, *value_of[c])) {
        out.problems.push_back({line_no, f.column,
                                std::string("column '") + kTransitionColumns[c] + "': '" + f.text +
                                    "' is not a finite number"});
        ok = false;
      }
    }
    if (ok && !(s.rotation_rad > 0.0 && s.rotation_rad < 2.0 * std::numbers::pi)) {
      out.problems.push_back({line_no, fields[index[2]].column,
                              "column 'rotation_rad': " + fields[index[2]].text + " is outside (0, 2 pi) rad"});
      ok = false;
    }
    if (ok && s.dt_s < 0.0) {
      out.problems.push_back(
          {line_no, fields[index[3]].column, "column 'dt_s': " + fields[index[3]].text + " is negative"});
      ok = false;
    }
    if (ok) out.samples.push_back(s);
  }
  if (!out.header_ok && out.problems.empty()) out.problems.push_back({line_no, 0, "no header line (empty file)"});
  return out;
}

}  // namespace swiftlet::tools
