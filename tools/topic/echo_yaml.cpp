#include "tools/topic/echo_yaml.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

namespace swiftlet::tools {

std::string yaml_number(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string yaml_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}


namespace {

// Builds a block mapping; nested sequences of structs open a "- " item per element whose
// fields are indented under it, as YAML block style wants.
class Yaml {
 public:
  explicit Yaml(std::string& out, int indent = 0) : out_(out), indent_(indent) {}

  void u(const char* key, std::uint64_t v) { line(key, std::to_string(v)); }
  void f(const char* key, double v) { line(key, yaml_number(v)); }
  void b(const char* key, bool v) { line(key, v ? "true" : "false"); }
  void s(const char* key, const std::string& v) { line(key, yaml_string(v)); }
  void c(const char* key, char v) { line(key, yaml_string(std::string(1, v))); }
  void e(const char* key, const std::string& name) { line(key, name); }
  template <std::size_t N>
  void a(const char* key, const std::array<double, N>& v) {
    std::string list = "[";
    for (std::size_t i = 0; i < N; ++i) list += (i ? ", " : "") + yaml_number(v[i]);
    line(key, list + "]");
  }
  template <class T, class F>
  void seq(const char* key, const std::vector<T>& items, F&& item_fields) {
    if (items.empty()) {
      line(key, "[]");
      return;
    }
    line(key, "");
    for (const auto& item : items) {
      std::string block;
      Yaml nested(block, indent_ + 4);
      item_fields(nested, item);
      // The first field of the item shares the line with its "- " marker.
      block.replace(0, static_cast<std::size_t>(indent_ + 4), std::string(static_cast<std::size_t>(indent_ + 2), ' ') + "- ");
      out_ += block;
    }
  }

 private:
  void line(const char* key, const std::string& value) {
    out_.append(static_cast<std::size_t>(indent_), ' ');
    out_ += key;
    out_ += ':';
    if (!value.empty()) {
      out_ += ' ';
      out_ += value;
    }
    out_ += '\n';
  }

  std::string& out_;
  int indent_;
};

void topic_count(Yaml& y, const msg::TopicCount& c) {
  y.s("topic", c.topic().to_string());
  y.u("published", c.published());
}

}  // namespace

std::string to_yaml(const msg::GroundTruth& m) {
  std::string out;
  Yaml y(out);
  y.u("stamp_ns", m.stamp_ns());
  y.u("seq", m.seq());
  y.a("p_WB", m.p_WB());
  y.a("v_WB_W", m.v_WB_W());
  y.a("a_WB_W", m.a_WB_W());
  y.a("q_WB", m.q_WB());
  y.a("w_WB_B", m.w_WB_B());
  y.a("rotor_speed_radps", m.rotor_speed_radps());
  y.b("on_ground", m.on_ground());
  y.f("touchdown_speed_mps", m.touchdown_speed_mps());
  return out;
}

std::string to_yaml(const msg::ImuSample& m) {
  std::string out;
  Yaml y(out);
  y.u("stamp_ns", m.stamp_ns());
  y.u("seq", m.seq());
  y.a("w_WB_B", m.w_WB_B());
  y.a("f_B", m.f_B());
  return out;
}

std::string to_yaml(const msg::MocapPose& m) {
  std::string out;
  Yaml y(out);
  y.u("stamp_ns", m.stamp_ns());
  y.u("seq", m.seq());
  y.u("origin_ns", m.origin_ns());
  y.u("rigid_body_id", m.rigid_body_id());
  y.a("p_WB", m.p_WB());
  y.a("q_WB", m.q_WB());
  y.b("tracked", m.tracked());
  return out;
}

std::string to_yaml(const msg::StateEstimate& m) {
  std::string out;
  Yaml y(out);
  y.u("stamp_ns", m.stamp_ns());
  y.u("seq", m.seq());
  y.u("origin_ns", m.origin_ns());
  y.a("p_WB", m.p_WB());
  y.a("v_WB_W", m.v_WB_W());
  y.a("a_WB_W", m.a_WB_W());
  y.a("q_WB", m.q_WB());
  y.a("w_WB_B", m.w_WB_B());
  y.b("position_trusted", m.position_trusted());
  y.f("mocap_age_s", m.mocap_age_s());
  return out;
}

std::string to_yaml(const msg::AttitudeSetpoint& m) {
  std::string out;
  Yaml y(out);
  y.u("vehicle_id", m.vehicle_id());
  y.u("stamp_ns", m.stamp_ns());
  y.u("seq", m.seq());
  y.u("origin_ns", m.origin_ns());
  y.a("q_WB", m.q_WB());
  y.f("thrust_n", m.thrust_n());
  y.a("w_WB_B_ff", m.w_WB_B_ff());
  y.s("source", m.source().to_string());
  return out;
}

std::string to_yaml(const msg::GuidanceStatus& m) {
  std::string out;
  Yaml y(out);
  y.u("stamp_ns", m.stamp_ns());
  y.u("seq", m.seq());
  y.u("origin_ns", m.origin_ns());
  y.s("controller", m.controller().to_string());
  y.e("mode", enum_name(m.mode()));
  y.u("plan_id", m.plan_id());
  y.u("waypoint_index", m.waypoint_index());
  y.u("lap", m.lap());
  y.b("flightplan_done", m.flightplan_done());
  y.c("saturated_axis", m.saturated_axis());
  y.f("switch_time_s", m.switch_time_s());
  y.f("arrival_time_s", m.arrival_time_s());
  y.f("saturation_angle_rad", m.saturation_angle_rad());
  y.f("lateral_angle_rad", m.lateral_angle_rad());
  y.u("evaluations", m.evaluations());
  y.u("solve_time_ns", m.solve_time_ns());
  y.s("reason", m.reason().to_string());
  return out;
}

std::string to_yaml(const msg::MotorCommand& m) {
  std::string out;
  Yaml y(out);
  y.u("stamp_ns", m.stamp_ns());
  y.u("seq", m.seq());
  y.u("origin_ns", m.origin_ns());
  y.a("rotor_speed_radps", m.rotor_speed_radps());
  y.b("failsafe", m.failsafe());
  return out;
}

std::string to_yaml(const msg::Flightplan& m) {
  std::string out;
  Yaml y(out);
  y.u("stamp_ns", m.stamp_ns());
  y.u("seq", m.seq());
  y.u("plan_id", m.plan_id());
  y.u("laps", m.laps());
  y.u("loop_start", m.loop_start());
  y.seq("waypoints", m.waypoints(), [](Yaml& w, const msg::Waypoint& p) {
    w.a("p_W", p.p_W());
    w.f("speed_mps", p.speed_mps());
    w.f("acceptance_radius_m", p.acceptance_radius_m());
    w.f("heading_rad", p.heading_rad());
    w.s("controller", p.controller().to_string());
  });
  return out;
}

std::string to_yaml(const msg::Health& m) {
  std::string out;
  Yaml y(out);
  y.u("stamp_ns", m.stamp_ns());
  y.u("seq", m.seq());
  y.s("name", m.name().to_string());
  y.e("state", enum_name(m.state()));
  y.s("detail", m.detail().to_string());
  y.seq("loops", m.loops(), [](Yaml& l, const msg::LoopRate& r) {
    l.s("name", r.name().to_string());
    l.f("target_hz", r.target_hz());
    l.f("achieved_hz", r.achieved_hz());
    l.f("period_error_p99_us", r.period_error_p99_us());
  });
  y.seq("drops", m.drops(), [](Yaml& d, const msg::DropCount& c) {
    d.s("topic", c.topic().to_string());
    d.s("reason", c.reason().to_string());
    d.u("count", c.count());
  });
  return out;
}

std::string to_yaml(const msg::Clock& m) {
  std::string out;
  Yaml y(out);
  y.u("stamp_ns", m.stamp_ns());
  y.u("seq", m.seq());
  y.seq("counts", m.counts(), topic_count);
  return out;
}

std::string to_yaml(const msg::StepDone& m) {
  std::string out;
  Yaml y(out);
  y.u("stamp_ns", m.stamp_ns());
  y.u("seq", m.seq());
  y.s("participant", m.participant().to_string());
  y.seq("counts", m.counts(), topic_count);
  y.b("request_stop", m.request_stop());
  y.seq("matched", m.matched(), topic_count);
  y.seq("readers_matched", m.readers_matched(), topic_count);
  return out;
}

}  // namespace swiftlet::tools
