#pragma once
// Synthetic recordings with a known trajectory, written like the recorder writes them.
// Files only: no DDS participant and no recorder process.

#include "common/cdr.hpp"
#include "common/topics.hpp"
#include "common/messages.hpp"
#include "components/recorder/recording.hpp"

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace swiftlet::report::test {

inline std::string fresh_dir(const std::string& name) {
  const std::string dir = std::string(SWIFTLET_TEST_TMP) + "/" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

class Writer {
 public:
  explicit Writer(const std::string& path) : rec_(path, recorder::Recording::Mode::ReadWrite) {}

  template <class T>
  void add(const std::string& topic, const T& m, std::int64_t stamp_ns, std::int64_t recv_ns) {
    if (!topics_.count(topic)) {
      rec_.add_topic(topic, TypeSupportOf<T>::name);
      topics_[topic] = 0;
    }
    rec_.append({recorder::RawSample{topic, topics_[topic]++, stamp_ns, recv_ns, serialize(m)}});
  }
  recorder::Recording& rec() { return rec_; }

 private:
  recorder::Recording rec_;
  std::map<std::string, std::uint64_t> topics_;
};

inline std::int64_t ms_to_ns(int ms) { return std::int64_t{ms} * 1000000; }

/// Forward rest-to-rest in lockstep, sampled every 10 ms from t = 0 to 4 s:
///  - leg 0 (take-off, waypoint 0 at (0, 0, -1)) from t = 0: climbs from z = 0 at 2 m/s, crosses
///    z = -1 at t = 0.5 s, then hovers (within 0.05 m of it, so arrived, at the 0.48 s sample);
///  - leg 1 (waypoint 1 at (2, 0, -1), speed 0) from t = 1 s: x = 2 (t-1)^2 reaches 2 m at t = 2 s
///    at 4 m/s, x = 2 + 4 (t-2) - 8 (t-2)^2 peaks at 2.5 m (t = 2.25 s), back at 2 m at t = 2.5 s,
///    then hovers; within 0.05 m at the 1.99 s sample (x = 1.9602 m at 3.96 m/s): time of arrival
///    0.99 s, overshoot 0.5 m, velocity error 3.96 m/s, min distance 0.
///  - flightplan done from t = 3.5 s.
/// Guidance predicts arrival at t = 2 s throughout leg 1 and commands 10 deg pitch-down.
inline void write_forward(const std::string& path, const std::string& controller = "bangbang",
                          const std::string& mode = "lockstep") {
  Writer w(path);
  auto& rec = w.rec();
  rec.set_meta("scenario", "forward");
  rec.set_meta("mode", mode);
  rec.set_meta("controller", controller);
  rec.set_meta("seed", "1");
  rec.set_meta("outcome", "completed");
  rec.set_meta("outcome_detail", "");
  rec.set_meta("wall_time_s", "1.5");
  rec.add_event(0, "flightplan", "forward (2 waypoints, 1 laps)");
  rec.add_event(ms_to_ns(3500), "flightplan-done", "after 3.5 s");

  msg::Flightplan plan;
  plan.plan_id(1);
  plan.laps(1);
  plan.loop_start(0);
  msg::Waypoint a, b;
  a.p_W({0, 0, -1});
  a.acceptance_radius_m(0.15);
  a.controller("pid");
  b.p_W({2, 0, -1});
  b.acceptance_radius_m(0.15);
  b.heading_rad(NAN);
  plan.waypoints({a, b});
  w.add(topics::kFlightplan, plan, 0, 0);

  const double pitch = -10.0 * M_PI / 180.0;
  for (int ms = 0; ms <= 4000; ms += 10) {
    const double t = double(ms) / 1000.0;
    const std::int64_t ns = ms_to_ns(ms);
    msg::GroundTruth g;
    g.stamp_ns(static_cast<std::uint64_t>(ns));
    double x = 0, vx = 0, z = -1, vz = 0;
    if (t < 0.5) {
      z = -2.0 * t;
      vz = -2.0;
    }
    if (t >= 1.0 && t < 2.0) {
      x = 2.0 * (t - 1) * (t - 1);
      vx = 4.0 * (t - 1);
    } else if (t >= 2.0 && t < 2.5) {
      x = 2.0 + 4.0 * (t - 2) - 8.0 * (t - 2) * (t - 2);
      vx = 4.0 - 16.0 * (t - 2);
    } else if (t >= 2.5) {
      x = 2.0;
    }
    g.p_WB({x, 0, z});
    g.v_WB_W({vx, 0, vz});
    g.q_WB({std::cos(pitch / 2), 0, std::sin(pitch / 2), 0});
    g.touchdown_speed_mps(NAN);
    w.add(topics::kTruth, g, ns, ns);

    msg::StateEstimate e;
    e.stamp_ns(g.stamp_ns());
    e.p_WB({x + 0.01, 0, z});
    e.v_WB_W(g.v_WB_W());
    e.q_WB(g.q_WB());
    e.mocap_age_s(0.004);
    w.add(topics::kState, e, ns, ns + ms_to_ns(2));

    msg::GuidanceStatus s;
    s.stamp_ns(g.stamp_ns());
    s.controller(controller);
    s.plan_id(1);
    s.waypoint_index(t < 1.0 ? 0 : 1);
    s.flightplan_done(t >= 3.5);
    s.mode(t < 1.0 ? msg::GUIDANCE_PID : msg::GUIDANCE_ACCELERATE);
    s.saturated_axis(t < 1.0 ? ' ' : 'x');
    s.arrival_time_s(t >= 1.0 && t < 2.0 ? 2.0 - t : NAN);
    s.switch_time_s(t >= 1.0 && t < 1.5 ? 1.5 - t : NAN);
    s.saturation_angle_rad(NAN);
    s.lateral_angle_rad(NAN);
    s.solve_time_ns(12345);  // a wall-clock measurement: never exported in lockstep
    s.reason("ok");
    w.add(topics::kGuidanceStatus, s, ns, ns);

    msg::AttitudeSetpoint sp;
    sp.stamp_ns(g.stamp_ns());
    sp.q_WB(g.q_WB());
    sp.thrust_n(0.5);
    sp.w_WB_B_ff({NAN, NAN, NAN});
    sp.source(controller);
    w.add(topics::kAttitudeSetpoint, sp, ns, ns);

    msg::MotorCommand mc;
    mc.stamp_ns(g.stamp_ns());
    mc.origin_ns(g.stamp_ns());
    mc.rotor_speed_radps({1000, 1000.5, 999.25, 1e-300});
    w.add(topics::kMotorCommand, mc, ns, ns + ms_to_ns(1));

    if (ms % 500 == 0) {
      msg::Health h;
      h.stamp_ns(g.stamp_ns());
      h.name("guidance");
      h.state(msg::HEALTH_OK);
      h.detail("running, \"fine\"");
      msg::LoopRate l;
      l.name("control");
      l.target_hz(100);
      l.achieved_hz(99.5);
      h.loops({l});
      w.add(topics::health("guidance"), h, ns, ns);
    }
  }
}

/// A circuit (laps 2, loop_start 1) while hovering at the origin: guidance heads for waypoint 1
/// at t = 1 s (lap 0) and t = 3.5 s (lap 1), waypoint 2 at t = 2 s and 4 s, done at t = 5 s: lap
/// times 2.5 s and 1.5 s.
inline void write_circuit(const std::string& path, const std::string& controller = "bangbang") {
  Writer w(path);
  w.rec().set_meta("scenario", "rectangle");
  w.rec().set_meta("mode", "lockstep");
  w.rec().set_meta("controller", controller);
  w.rec().set_meta("outcome", "completed");
  msg::Flightplan plan;
  plan.plan_id(7);
  plan.laps(2);
  plan.loop_start(1);
  msg::Waypoint a, b, c;
  a.p_W({0, 0, -1});
  b.p_W({3, 0, -1});
  c.p_W({0, 4, -1});
  plan.waypoints({a, b, c});
  w.add(topics::kFlightplan, plan, 0, 0);
  for (int ms = 0; ms <= 6000; ms += 10) {
    const std::int64_t ns = ms_to_ns(ms);
    msg::GroundTruth g;
    g.stamp_ns(static_cast<std::uint64_t>(ns));
    g.p_WB({0, 0, -1});
    g.q_WB({1, 0, 0, 0});
    w.add(topics::kTruth, g, ns, ns);
    msg::GuidanceStatus s;
    s.stamp_ns(g.stamp_ns());
    s.plan_id(7);
    const std::uint32_t wp = ms < 1000 ? 0 : ms < 2000 ? 1 : ms < 3500 ? 2 : ms < 4000 ? 1 : 2;
    s.waypoint_index(wp);
    s.lap(ms < 3500 ? 0 : 1);
    s.flightplan_done(ms >= 5000);
    s.arrival_time_s(NAN);
    s.switch_time_s(NAN);
    w.add(topics::kGuidanceStatus, s, ns, ns);
  }
}

}  // namespace swiftlet::report::test
