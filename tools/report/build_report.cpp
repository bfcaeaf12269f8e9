// Plots (drawn by gnuplot from generated scripts and data files) and the HTML page of a run.
#include "tools/report/report.hpp"
#include "tools/report/metrics.hpp"

#include "common/eigen_msg.hpp"
#include "common/rotations.hpp"
#include "components/recorder/recording.hpp"
#include "tools/report/csv_export.hpp"
#include "tools/report/html.hpp"
#include "tools/report/run_data.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace swiftlet::report {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kRadToDeg = 180.0 / M_PI;

std::string num(double x) { return format_double(x); }

// gnuplot reads "NaN" as a missing point, which breaks a line there instead of drawing to 0.
std::string dat(double x) { return std::isfinite(x) ? format_double(x) : std::string("NaN"); }

double seconds(std::int64_t ns, std::int64_t t0) { return double(ns - t0) * 1e-9; }

// ZYX Euler angles (roll, pitch) of a body-to-world quaternion (w, x, y, z), rad.
std::pair<double, double> roll_pitch(const std::array<double, 4>& q) {
  const Eigen::Vector3d rpy = rpy_from_quaternion(to_quat(q));
  return {rpy.x(), rpy.y()};
}

// gnuplot string literal in single quotes (a quote is doubled).
std::string gp_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error(path + ": cannot write");
  f << text;
  if (!f) throw std::runtime_error(path + ": write failed");
}

struct Plot {
  std::string file;     // png name inside plots/
  std::string caption;
  std::string script;   // gnuplot commands after the terminal and output lines
};

// The ground truth, the estimate and the waypoints, as truth.dat, estimate.dat and waypoints.dat.
void write_flight_data(const RunData& run, const std::string& data_dir) {
  const std::int64_t t0 = run.t0_ns;
  std::ostringstream truth, est, wps;
  truth << "# t_s north_m east_m down_m speed_mps roll_deg pitch_deg\n";
  for (const auto& s : run.truth) {
    const auto& p = s.msg.p_WB();
    const auto [roll, pitch] = roll_pitch(s.msg.q_WB());
    truth << dat(seconds(s.stamp_ns, t0)) << ' ' << dat(p[0]) << ' ' << dat(p[1]) << ' ' << dat(p[2]) << ' '
          << dat(to_eigen(s.msg.v_WB_W()).norm()) << ' ' << dat(roll * kRadToDeg) << ' ' << dat(pitch * kRadToDeg)
          << '\n';
  }
  est << "# t_s north_m east_m down_m speed_mps\n";
  for (const auto& s : run.estimates) {
    const auto& p = s.msg.p_WB();
    est << dat(seconds(s.stamp_ns, t0)) << ' ' << dat(p[0]) << ' ' << dat(p[1]) << ' ' << dat(p[2]) << ' '
        << dat(to_eigen(s.msg.v_WB_W()).norm()) << '\n';
  }
  if (run.estimates.empty()) est << "NaN NaN NaN NaN NaN\n";
  wps << "# north_m east_m acceptance_radius_m label\n";
  if (!run.flightplans.empty()) {
    const auto& wp = run.flightplans.front().waypoints();
    for (std::size_t i = 0; i < wp.size(); ++i) {
      wps << dat(wp[i].p_W()[0]) << ' ' << dat(wp[i].p_W()[1]) << ' ' << dat(wp[i].acceptance_radius_m()) << " \"" << i
          << "\"\n";
    }
  }
  if (run.flightplans.empty() || run.flightplans.front().waypoints().empty()) wps << "NaN NaN NaN \"\"\n";
  write_file(data_dir + "/truth.dat", truth.str());
  write_file(data_dir + "/estimate.dat", est.str());
  write_file(data_dir + "/waypoints.dat", wps.str());
}

// The top view's gnuplot ranges: equal scales on both axes; the shorter span is widened so that a
// straight leg still fills the (landscape) canvas instead of becoming a sliver.
std::string top_view_ranges(const RunData& run) {
  double n_lo = 1e300, n_hi = -1e300, e_lo = 1e300, e_hi = -1e300;
  auto extend = [&](double n, double e, double r) {
    if (!std::isfinite(n) || !std::isfinite(e)) return;
    r = std::isfinite(r) ? r : 0.0;
    n_lo = std::min(n_lo, n - r);
    n_hi = std::max(n_hi, n + r);
    e_lo = std::min(e_lo, e - r);
    e_hi = std::max(e_hi, e + r);
  };
  for (const auto& s : run.truth) extend(s.msg.p_WB()[0], s.msg.p_WB()[1], 0.0);
  if (!run.flightplans.empty()) {
    for (const auto& w : run.flightplans.front().waypoints()) extend(w.p_W()[0], w.p_W()[1], w.acceptance_radius_m());
  }
  if (n_lo > n_hi) n_lo = -1, n_hi = 1, e_lo = -1, e_hi = 1;
  const double aspect = 1.5;  // east span / north span of the plot area
  double n_span = std::max(n_hi - n_lo, 0.5) * 1.1, e_span = std::max(e_hi - e_lo, 0.5) * 1.1;
  if (e_span < aspect * n_span) e_span = aspect * n_span;
  else n_span = e_span / aspect;
  const double n_mid = 0.5 * (n_lo + n_hi), e_mid = 0.5 * (e_lo + e_hi);
  return "set xrange [" + num(e_mid - e_span / 2) + ":" + num(e_mid + e_span / 2) + "]\nset yrange [" +
         num(n_mid - n_span / 2) + ":" + num(n_mid + n_span / 2) + "]\n";
}

// The top view and the position and speed plots, of the data write_flight_data wrote.
void add_flight_plots(const std::string& ranges, std::vector<Plot>& plots) {
  plots.push_back({"top_view.png", "Top view (north up, east right): truth and estimated path, waypoints with their acceptance circles.",
                   "set title 'Top view'\nset xlabel 'east [m]'\nset ylabel 'north [m]'\nset size ratio -1\nset grid\n"
                   "set key top left box opaque\n" + ranges +
                   "plot 'data/waypoints.dat' using 2:1:3 with circles lc rgb '#9fb7d9' fs transparent solid 0.25 title 'acceptance', \\\n"
                   "     'data/truth.dat' using 3:2 with lines lw 2 lc rgb '#1f4e9a' title 'truth', \\\n"
                   "     'data/estimate.dat' using 3:2 with lines dt 2 lc rgb '#d9661f' title 'estimate', \\\n"
                   "     'data/waypoints.dat' using 2:1 with points pt 7 ps 1.2 lc rgb 'black' title 'waypoint', \\\n"
                   "     'data/waypoints.dat' using 2:1:4 with labels offset 1.2,1.2 notitle\n"});
  plots.push_back({"position_speed.png", "Position components (NED, truth solid, estimate dashed) and speed against time.",
                   "set multiplot layout 2,1\nset grid\nset key outside right top\nset xlabel 't [s]'\n"
                   "set title 'Position'\nset ylabel 'position [m]'\n"
                   "plot 'data/truth.dat' using 1:2 with lines lw 2 lc rgb '#1f4e9a' title 'north', \\\n"
                   "     'data/truth.dat' using 1:3 with lines lw 2 lc rgb '#2a9a3a' title 'east', \\\n"
                   "     'data/truth.dat' using 1:4 with lines lw 2 lc rgb '#a31515' title 'down', \\\n"
                   "     'data/estimate.dat' using 1:2 with lines dt 2 lc rgb '#1f4e9a' title 'north est.', \\\n"
                   "     'data/estimate.dat' using 1:3 with lines dt 2 lc rgb '#2a9a3a' title 'east est.', \\\n"
                   "     'data/estimate.dat' using 1:4 with lines dt 2 lc rgb '#a31515' title 'down est.'\n"
                   "set title 'Speed'\nset ylabel 'speed [m/s]'\n"
                   "plot 'data/truth.dat' using 1:5 with lines lw 2 lc rgb '#1f4e9a' title 'truth', \\\n"
                   "     'data/estimate.dat' using 1:5 with lines dt 2 lc rgb '#d9661f' title 'estimate'\n"
                   "unset multiplot\n"});
}

// Commanded and measured attitude: setpoint.dat and its plot.
void add_attitude_plot(const RunData& run, const std::string& data_dir, std::vector<Plot>& plots) {
  const std::int64_t t0 = run.t0_ns;
  std::ostringstream sp;
  sp << "# t_s roll_cmd_deg pitch_cmd_deg\n";
  for (const auto& s : run.setpoints) {
    const auto [roll, pitch] = roll_pitch(s.msg.q_WB());
    sp << dat(seconds(s.stamp_ns, t0)) << ' ' << dat(roll * kRadToDeg) << ' ' << dat(pitch * kRadToDeg) << '\n';
  }
  if (run.setpoints.empty()) sp << "NaN NaN NaN\n";
  write_file(data_dir + "/setpoint.dat", sp.str());
  plots.push_back({"attitude.png", "Commanded (guidance/attitude_setpoint) and measured (sim/truth) pitch and roll.",
                   "set multiplot layout 2,1\nset grid\nset key outside right top\nset xlabel 't [s]'\n"
                   "set title 'Pitch'\nset ylabel 'pitch [deg]'\n"
                   "plot 'data/setpoint.dat' using 1:3 with lines lw 1.5 lc rgb '#d9661f' title 'commanded', \\\n"
                   "     'data/truth.dat' using 1:7 with lines lw 1.5 lc rgb '#1f4e9a' title 'measured'\n"
                   "set title 'Roll'\nset ylabel 'roll [deg]'\n"
                   "plot 'data/setpoint.dat' using 1:2 with lines lw 1.5 lc rgb '#d9661f' title 'commanded', \\\n"
                   "     'data/truth.dat' using 1:6 with lines lw 1.5 lc rgb '#1f4e9a' title 'measured'\n"
                   "unset multiplot\n"});
}

// Predicted arrival and switching times, referred to the start of their leg: flat while the
// prediction is stable (thesis Fig. 5 and 15). A blank line starts a new leg's line. No plot
// when guidance predicted nothing.
void add_arrival_plot(const RunData& run, const json& metrics, const std::string& data_dir, std::vector<Plot>& plots) {
  const std::int64_t t0 = run.t0_ns;
  bool any_prediction = false;
  std::ostringstream ar;
  ar << "# t_s arrival_since_leg_start_s switch_since_leg_start_s\n";
  std::int64_t leg_start = 0;
  std::uint32_t plan = 0, lap = 0, wp = 0;
  bool first = true;
  for (const auto& s : run.status) {
    const auto& m = s.msg;
    if (first || m.plan_id() != plan || m.lap() != lap || m.waypoint_index() != wp) {
      if (!first) ar << '\n';
      first = false;
      plan = m.plan_id();
      lap = m.lap();
      wp = m.waypoint_index();
      leg_start = s.stamp_ns;
    }
    const double since = double(s.stamp_ns - leg_start) * 1e-9;
    any_prediction = any_prediction || std::isfinite(m.arrival_time_s());
    ar << dat(seconds(s.stamp_ns, t0)) << ' ' << dat(since + m.arrival_time_s()) << ' '
       << dat(since + m.switch_time_s()) << '\n';
  }
  std::ostringstream measured;
  measured << "# t_s time_of_arrival_s (measured, metrics.json legs)\n";
  bool any_measured = false;
  if (metrics.contains("legs") && metrics["legs"].is_array()) {
    for (const auto& leg : metrics["legs"]) {
      if (!leg.value("time_of_arrival_s", json()).is_number() || !leg.value("start_s", json()).is_number()) continue;
      const double toa = leg["time_of_arrival_s"].get<double>();
      measured << dat(leg["start_s"].get<double>() + toa) << ' ' << dat(toa) << '\n';
      any_measured = true;
    }
  }
  if (!any_measured) measured << "NaN NaN\n";
  if (any_prediction) {
    write_file(data_dir + "/arrival.dat", ar.str());
    write_file(data_dir + "/arrival_measured.dat", measured.str());
    plots.push_back({"arrival.png",
                     "Predicted time of arrival and switching time from guidance/status, corrected for the time elapsed "
                     "in the leg ((t - t_leg_start) + predicted); flat while the prediction is stable. Crosses: the "
                     "measured time of arrival of each leg.",
                     "set title 'Predicted time of arrival (corrected for elapsed time)'\nset grid\n"
                     "set key outside right top\nset xlabel 't [s]'\nset ylabel 'time since leg start [s]'\n"
                     "plot 'data/arrival.dat' using 1:2 with lines lw 2 lc rgb '#1f4e9a' title 'arrival', \\\n"
                     "     'data/arrival.dat' using 1:3 with lines lw 1.5 dt 2 lc rgb '#d9661f' title 'switching', \\\n"
                     "     'data/arrival_measured.dat' using 1:2 with points pt 2 ps 2 lw 2 lc rgb 'black' title 'measured arrival'\n"});
  }
}

// The achieved rate of each topic of metrics.json: rates.dat and its plot.
void add_rates_plot(const json& metrics, const std::string& data_dir, std::vector<Plot>& plots) {
  if (!metrics.contains("topics") || !metrics["topics"].is_object() || metrics["topics"].empty()) return;
  std::ostringstream rt;
  rt << "# index topic rate_hz\n";
  int i = 0;
  for (const auto& [topic, t] : metrics["topics"].items()) {
    const double rate = t.value("rate_hz", json(0.0)).is_number() ? t["rate_hz"].get<double>() : 0.0;
    rt << i++ << " \"" << topic << "\" " << dat(rate) << '\n';
  }
  write_file(data_dir + "/rates.dat", rt.str());
  plots.push_back({"topic_rates.png", "Achieved rate per topic (samples over the recorded span, metrics.json topics).",
                   "set title 'Topic rates'\nset grid ytics\nset logscale y\nset yrange [0.5:*]\n"
                   "set ylabel 'rate [Hz]'\nset style fill solid 0.8\nset boxwidth 0.7\nset xtics rotate by -40 left\n"
                   "set bmargin 9\nunset key\n"
                   "plot 'data/rates.dat' using 1:3:xtic(2) with boxes lc rgb '#1f4e9a', \\\n"
                   "     'data/rates.dat' using 1:3:(sprintf('%.0f', $3)) with labels offset 0,0.7 font ',8'\n"});
}

// Data files and scripts of every plot the recording has data for.
std::vector<Plot> make_plots(const RunData& run, const json& metrics, const std::string& data_dir) {
  std::vector<Plot> plots;
  if (!run.truth.empty()) {
    write_flight_data(run, data_dir);
    add_flight_plots(top_view_ranges(run), plots);
    add_attitude_plot(run, data_dir, plots);
  }
  add_arrival_plot(run, metrics, data_dir, plots);
  add_rates_plot(metrics, data_dir, plots);
  return plots;
}

// Number for a table cell: null as a dash, numbers with 4 significant digits.
std::string cell(const json& v) {
  if (v.is_null()) return "&ndash;";
  if (v.is_number_float()) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.4g", v.get<double>());
    return buf;
  }
  if (v.is_string()) return html_escape(v.get<std::string>());
  return html_escape(v.dump());
}

json get(const json& m, const char* key) { return m.is_object() && m.contains(key) ? m[key] : json(); }

// The page head, the title and the outcome with the run's own keys.
void write_outcome(std::ostream& h, const json& m, const std::string& run_dir) {
  const std::string scenario = get(m, "scenario").is_string() ? m["scenario"].get<std::string>() : "";
  const std::string outcome = get(m, "outcome").is_string() ? m["outcome"].get<std::string>() : "unknown";
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>swiftlet run "
    << html_escape(scenario) << "</title>\n<style>" << kReportCss << "</style>\n</head>\n<body>\n";
  h << "<h1>Run " << html_escape(scenario) << " &middot; " << cell(get(m, "controller")) << "</h1>\n";

  h << "<h2>Outcome</h2>\n<p class=\"" << (outcome == "completed" ? "ok" : "bad") << "\">" << html_escape(outcome);
  if (get(m, "outcome_detail").is_string() && !m["outcome_detail"].get<std::string>().empty()) {
    h << ": " << html_escape(m["outcome_detail"].get<std::string>());
  }
  h << "</p>\n<table>\n";
  for (const char* k : {"scenario", "controller", "mode", "deployment", "transport", "seed", "sim_time_s", "wall_time_s",
                        "max_touchdown_speed_mps", "undecodable_samples"}) {
    h << "<tr><th class=\"l\">" << k << "</th><td class=\"l\">" << cell(get(m, k)) << "</td></tr>\n";
  }
  h << "<tr><th class=\"l\">run directory</th><td class=\"l\">" << html_escape(run_dir) << "</td></tr>\n</table>\n";
  if (get(m, "transport") == "inproc") {
    h << "<p>No DDS was involved: the components' libraries flew in one thread (<code>launch --inproc</code>), each "
         "sample used in the tick it was made, without the lockstep run's tick per hop.</p>\n";
  }
}

// The scenario file as the run directory holds it.
void write_scenario(std::ostream& h, const std::string& run_dir) {
  h << "<h2>Scenario</h2>\n";
  std::ifstream sf(run_dir + "/scenario.yaml");
  if (sf) {
    std::stringstream ss;
    ss << sf.rdbuf();
    h << "<pre>" << html_escape(ss.str()) << "</pre>\n";
  } else {
    h << "<p>No scenario.yaml in the run directory.</p>\n";
  }
}

// The expectations of the scenario and whether each held.
void write_expectations(std::ostream& h, const json& m) {
  h << "<h2>Expectations</h2>\n";
  const json ex = get(m, "expectations");
  if (ex.is_array() && !ex.empty()) {
    h << "<table>\n<tr><th class=\"l\">metric</th><th class=\"l\">wanted</th><th class=\"l\">got</th><th class=\"l\">result</th></tr>\n";
    for (const auto& e : ex) {
      const bool held = get(e, "held").is_boolean() && e["held"].get<bool>();
      h << "<tr><td class=\"l\">" << cell(get(e, "metric")) << "</td><td class=\"l\">" << cell(get(e, "wanted"))
        << "</td><td class=\"l\">" << cell(get(e, "got")) << "</td><td class=\"l " << (held ? "ok\">held" : "bad\">FAILED")
        << "</td></tr>\n";
    }
    h << "</table>\n";
  } else {
    h << "<p>The scenario states no expectations.</p>\n";
  }
}

// The legs table, with the definitions of its columns.
void write_legs(std::ostream& h, const json& m) {
  h << "<h2>Legs</h2>\n";
  const json legs = get(m, "legs");
  if (legs.is_array() && !legs.empty()) {
    const json tol = get(get(m, "metric_params"), "arrival_tolerance_m");
    h << "<p>Time of arrival, from the start of the leg: for a rest waypoint (speed 0) the first instant the "
         "vehicle is within " << (tol.is_number() ? cell(tol) : std::string("the tolerance")) << " m of the target "
         "(<i>tolerance</i>) or past the plane through it perpendicular to the leg (<i>plane</i>), whichever comes "
         "first; for a pass-through waypoint, and for a rest waypoint that guidance counted reached before either, the "
         "instant guidance counted it reached (<i>guidance</i>: guidance/status moved on or reported the plan done). "
         "Overshoot: the farthest past that plane from the arrival to the end of the leg, 0 for an approach that "
         "never crosses it. Velocity error: |speed - waypoint speed| at the arrival. A leg never reached has no "
         "arrival and says why. Definitions: docs/metrics.md. Time-optimal: the minimum time of the leg (a: the guidance's point-mass model, b: "
         "the plant's rigid-body model) and the flown time over it (docs/optimal.md).</p>\n";
    const char* cols[] = {"from", "to", "lap", "start_s", "length_m", "time_of_arrival_s", "arrival_by",
                          "overshoot_m", "velocity_error_mps", "min_distance_m"};
    h << "<table>\n<tr>";
    for (const char* c : cols) h << "<th>" << c << "</th>";
    h << "<th class=\"l\">time-optimal: a, b (flown / optimal)</th></tr>\n";
    for (const auto& l : legs) {
      h << "<tr>";
      for (const char* c : cols) {
        const json v = get(l, c);
        if (std::string(c) == "time_of_arrival_s" && v.is_null() && get(l, "no_arrival").is_string()) {
          h << "<td>&ndash; (" << html_escape(l["no_arrival"].get<std::string>()) << ")</td>";
        } else {
          h << "<td>" << cell(v) << "</td>";
        }
      }
      h << "<td class=\"l\">" << html_escape(optimum_summary(l)) << "</td></tr>\n";
    }
    h << "</table>\n";
  } else {
    const json why = get(m, "no_legs");
    h << "<p>No legs were flown" << (why.is_string() && !why.get<std::string>().empty() ? ": " + html_escape(why.get<std::string>()) : std::string())
      << ".</p>\n";
  }
}

// The laps table.
void write_laps(std::ostream& h, const json& m) {
  h << "<h2>Laps</h2>\n";
  const json laps = get(m, "laps");
  if (laps.is_array() && !laps.empty()) {
    h << "<table>\n<tr><th>lap</th><th>lap_time_s</th><th class=\"l\">min_distance_m per waypoint</th>"
         "<th class=\"l\">time-optimal: a, b (flown / optimal)</th></tr>\n";
    for (const auto& l : laps) {
      std::string mins;
      const json md = get(l, "min_distance_m");
      if (md.is_array()) {
        for (const auto& d : md) mins += (mins.empty() ? "" : ", ") + cell(d);
      }
      h << "<tr><td>" << cell(get(l, "lap")) << "</td><td>" << cell(get(l, "lap_time_s")) << "</td><td class=\"l\">" << mins
        << "</td><td class=\"l\">" << html_escape(optimum_summary(l)) << "</td></tr>\n";
    }
    h << "</table>\n";
  } else {
    h << "<p>No laps (not a circuit, or no lap was finished).</p>\n";
  }
}

// Count, rate, loss and latency per topic.
void write_topics(std::ostream& h, const json& m, const RunData& run) {
  h << "<h2>Topics</h2>\n";
  const json topics = get(m, "topics");
  if (topics.is_object() && !topics.empty()) {
    h << "<table>\n<tr><th class=\"l\">topic</th><th>count</th><th>rate_hz</th><th>lost</th><th>latency p50 [us]</th>"
         "<th>latency p99 [us]</th><th>latency max [us]</th></tr>\n";
    for (const auto& [name, t] : topics.items()) {
      const json lat = get(t, "latency_us");
      h << "<tr><td class=\"l\">" << html_escape(name) << "</td><td>" << cell(get(t, "count")) << "</td><td>"
        << cell(get(t, "rate_hz")) << "</td><td>" << cell(get(t, "lost")) << "</td><td>" << cell(get(lat, "p50"))
        << "</td><td>" << cell(get(lat, "p99")) << "</td><td>" << cell(get(lat, "max")) << "</td></tr>\n";
    }
    h << "</table>\n";
    if (run.lockstep()) {
      h << "<p>Lockstep: latencies are in sim time (the tick a sample was received in), not transport delays.</p>\n";
    }
  }
}

// The end-to-end latency, mocap to motor command.
void write_e2e_latency(std::ostream& h, const json& m, const RunData& run) {
  h << "<h2>End-to-end latency (mocap to motor command)</h2>\n";
  const json e2e = get(m, "e2e_latency_us");
  if (e2e.is_object()) {
    h << "<table>\n<tr><th>p50 [us]</th><th>p99 [us]</th><th>max [us]</th></tr>\n<tr><td>" << cell(get(e2e, "p50"))
      << "</td><td>" << cell(get(e2e, "p99")) << "</td><td>" << cell(get(e2e, "max")) << "</td></tr>\n</table>\n";
  } else {
    h << "<p>Not measured" << (run.lockstep() ? " in lockstep (sim time has no transport delay)" : "") << ".</p>\n";
  }
}

// The launcher's events.
void write_events(std::ostream& h, const RunData& run) {
  h << "<h2>Events</h2>\n";
  if (!run.events.empty()) {
    h << "<table>\n<tr><th>t [s]</th><th class=\"l\">kind</th><th class=\"l\">detail</th></tr>\n";
    for (const auto& e : run.events) {
      char t[32];
      std::snprintf(t, sizeof t, "%.3f", double(e.t_ns) * 1e-9);
      h << "<tr><td>" << t << "</td><td class=\"l\">" << html_escape(e.kind) << "</td><td class=\"l\">"
        << html_escape(e.detail) << "</td></tr>\n";
    }
    h << "</table>\n";
  } else {
    h << "<p>No events were recorded.</p>\n";
  }
}

// The plots gnuplot drew, or why some are missing.
void write_plots(std::ostream& h, const ReportResult& plots, const std::vector<Plot>& drawn) {
  h << "<h2>Plots</h2>\n";
  if (!plots.plots_missing.empty()) {
    h << "<p class=\"note\">Plots are missing: " << html_escape(plots.plots_missing) << "</p>\n";
  }
  for (const auto& p : drawn) {
    const std::string rel = "plots/" + p.file;
    if (std::find(plots.plots.begin(), plots.plots.end(), rel) == plots.plots.end()) continue;
    h << "<figure><img src=\"" << html_escape(rel) << "\" alt=\"" << html_escape(p.caption) << "\"><figcaption>"
      << html_escape(p.caption) << "</figcaption></figure>\n";
  }
}

std::string page(const std::string& run_dir, const json& m, const RunData& run, const ReportResult& plots,
                 const std::vector<Plot>& drawn) {
  std::ostringstream h;
  write_outcome(h, m, run_dir);
  write_scenario(h, run_dir);
  write_expectations(h, m);
  write_legs(h, m);
  write_laps(h, m);
  write_topics(h, m, run);
  write_e2e_latency(h, m, run);
  write_events(h, run);
  write_plots(h, plots, drawn);
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace

std::string run_gnuplot(const ReportOptions& o, const std::string& dir, const std::string& script, const std::string& log) {
  // posix_spawn rather than fork: the launcher calls this with DDS threads still around.
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addchdir_np(&fa, dir.c_str());
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv = {const_cast<char*>(o.gnuplot.c_str()), const_cast<char*>(script.c_str()), nullptr};
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, o.gnuplot.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc == ENOENT || rc == EACCES) {
    return "gnuplot ('" + o.gnuplot + "') is not installed; install the Debian package gnuplot-nox";
  }
  if (rc != 0) return "cannot start gnuplot: " + std::string(std::strerror(rc));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.gnuplot_timeout_s);
  int status = 0;
  while (true) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0) return "lost the gnuplot process";
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return "gnuplot took longer than " + num(o.gnuplot_timeout_s) + " s and was killed";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    return "gnuplot ('" + o.gnuplot + "') is not installed; install the Debian package gnuplot-nox";
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return "gnuplot failed on " + script + " (see " + display_path(log) + ")";
  return "";
}


ReportResult build_report(const std::string& run_dir, const json& metrics, const ReportOptions& options) {
  const std::string db = run_dir + "/recording.sqlite";
  if (!fs::exists(db)) throw std::runtime_error(db + ": no recording in the run directory");
  RunData run;
  {
    recorder::Recording rec(db, recorder::Recording::Mode::ReadOnly);
    run = load_run(rec);
  }
  const std::string plot_dir = run_dir + "/plots";
  const std::string data_dir = plot_dir + "/data";
  std::error_code ec;
  fs::create_directories(data_dir, ec);
  if (ec) throw std::runtime_error(data_dir + ": cannot create: " + ec.message());

  ReportResult result;
  const std::vector<Plot> plots = make_plots(run, metrics, data_dir);
  const std::string log = fs::absolute(data_dir + "/gnuplot.log").string();
  fs::remove(log, ec);
  std::vector<std::string> failures;
  for (const auto& p : plots) {
    // An old plot must not pass for a new one when gnuplot fails this time.
    fs::remove(plot_dir + "/" + p.file, ec);
    const std::string stem = p.file.substr(0, p.file.rfind('.'));
    const std::string script = "data/" + stem + ".gp";
    write_file(plot_dir + "/" + script, "set terminal pngcairo noenhanced size 1000,700 font 'sans,10'\nset output " +
                                            gp_quote(p.file) + "\n" + p.script);
    const std::string why = run_gnuplot(options, plot_dir, script, log);
    if (why.empty() && fs::exists(plot_dir + "/" + p.file) && fs::file_size(plot_dir + "/" + p.file) > 0) {
      result.plots.push_back("plots/" + p.file);
    } else {
      failures.push_back(why.empty() ? "gnuplot wrote no " + p.file : why);
      if (why.find("not installed") != std::string::npos) break;  // every other plot would fail the same way
    }
  }
  if (!failures.empty()) result.plots_missing = failures.front();
  if (plots.empty()) result.plots_missing = "the recording has no samples to plot";
  write_file(run_dir + "/report.html", page(run_dir, metrics, run, result, plots));
  return result;
}

void build_report(const std::string& run_dir, const json& metrics) { build_report(run_dir, metrics, ReportOptions{}); }

}  // namespace swiftlet::report
