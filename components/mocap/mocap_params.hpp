#pragma once
// Parameters of the Optitrack-like mocap source: rate, noise, the WiFi link's latency, jitter and
// loss, and scheduled tracking outages.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace swiftlet::mocap {

/// One tracking outage: no pose for length_s seconds from start_s (s after the first truth sample).
struct Outage {
  double start_s = 0.0;   // s, from the first truth sample
  double length_s = 0.0;  // s
};

/// Parses "start:length, start:length" (seconds); "" is no outage. nullopt on a malformed list,
/// a negative start or a non-positive length.
std::optional<std::vector<Outage>> parse_outages(const std::string& text);

struct MocapParams {
  double rate_hz = 120.0;                  // Hz, camera sample rate (Optitrack 120 Hz; 10 Hz for degraded runs)
  std::uint32_t rigid_body_id = 1;         // -, id of the tracked rigid body
  double position_noise_m = 0.001;         // m, white noise std per axis
  double heading_noise_rad = 0.002;        // rad, white noise std about the vertical
  double latency_s = 0.010;                // s, fixed delay camera -> vehicle (processing + WiFi)
  double jitter_s = 0.002;                 // s, extra delay, uniform in [0, jitter_s]
  double dropout_probability = 0.0;        // -, each sample independently lost on the link
  std::string outages;                     // "start_s:length_s, ..." scheduled tracking outages
  std::string outage_mode = "untracked";   // during an outage: "untracked" samples (NaN pose) or "silent"
  std::uint64_t seed = 1;                  // -, seed of noise, jitter and dropout

  template <class V>
  void visit(V& v) {
    v.number("rate_hz", rate_hz, 1.0, 1000.0, "Hz, mocap sample rate");
    v.number("rigid_body_id", rigid_body_id, std::uint32_t{0}, std::uint32_t{1} << 30, "-, rigid-body id published");
    v.number("position_noise_m", position_noise_m, 0.0, 1.0, "m, position white-noise std per axis");
    v.number("heading_noise_rad", heading_noise_rad, 0.0, 1.0, "rad, heading white-noise std");
    v.number("latency_s", latency_s, 0.0, 2.0, "s, fixed delay from sample time to delivery");
    v.number("jitter_s", jitter_s, 0.0, 1.0, "s, extra delivery delay, uniform in [0, jitter_s]");
    v.number("dropout_probability", dropout_probability, 0.0, 1.0, "-, probability that a sample is lost");
    v.text("outages", outages, "tracking outages as \"start_s:length_s, ...\" from the first truth sample");
    v.choice("outage_mode", outage_mode, {"untracked", "silent"},
             "during an outage publish untracked samples (tracked=false, NaN pose) or nothing");
    v.number("seed", seed, std::uint64_t{0}, std::uint64_t{1} << 62, "-, seed of noise, jitter and dropout");
  }

  /// Cross-field checks: "" when valid.
  std::string validate() const;
};

}  // namespace swiftlet::mocap
