#pragma once
// The windowed statistics behind `swiftlet topic hz` and `swiftlet topic delay`, free of DDS so
// they can be tested on made-up arrivals.

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>

namespace swiftlet::tools {

/// Identifies one writer (its DDS instance handle bytes): seq counts per writer.
using WriterKey = std::array<std::uint8_t, 16>;

struct HzReport {
  std::size_t samples = 0;     // samples received in the window
  double rate_hz = 0;          // 1 / mean interval between them; 0 with fewer than two
  double min_interval_s = 0;
  double max_interval_s = 0;
  double std_interval_s = 0;
  std::uint64_t lost = 0;        // seq gaps in the window, summed over writers
  std::uint64_t lost_total = 0;  // seq gaps since the tool started
  std::size_t writers = 0;       // writers heard from in the window
};

/// Receive-time intervals and seq gaps over a sliding window.
class HzStats {
 public:
  explicit HzStats(double window_s) : window_ns_(static_cast<std::int64_t>(window_s * 1e9)) {}
  /// One sample received at t_ns (a monotonic clock) from writer with its seq.
  void add(std::int64_t t_ns, const WriterKey& writer, std::uint64_t seq);
  /// Statistics of the samples received in (now_ns - window, now_ns].
  HzReport report(std::int64_t now_ns);

 private:
  struct Arrival {
    std::int64_t t_ns;
    WriterKey writer;
    std::uint64_t lost_before;  // seq gap this sample revealed
  };
  std::int64_t window_ns_;
  std::deque<Arrival> arrivals_;
  std::map<WriterKey, std::uint64_t> last_seq_;
  std::uint64_t lost_total_ = 0;
};

struct Percentiles {
  double p50_s = 0;
  double p99_s = 0;
  double max_s = 0;
};

struct DelayReport {
  std::size_t samples = 0;
  std::optional<Percentiles> stamp;   // now - stamp_ns
  std::optional<Percentiles> origin;  // now - origin_ns, over samples with origin_ns set
  bool has_origin_field = false;      // the type carries origin_ns
};

/// Latencies (receive time on CLOCK_REALTIME minus a stamp) over a sliding window.
class DelayStats {
 public:
  DelayStats(double window_s, bool has_origin_field)
      : window_ns_(static_cast<std::int64_t>(window_s * 1e9)), has_origin_(has_origin_field) {}
  /// origin_delay_ns empty when the sample has no origin (origin_ns 0 or no such field).
  void add(std::int64_t t_ns, std::int64_t stamp_delay_ns, std::optional<std::int64_t> origin_delay_ns);
  DelayReport report(std::int64_t now_ns);

 private:
  struct Entry {
    std::int64_t t_ns;
    std::int64_t stamp_delay_ns;
    std::optional<std::int64_t> origin_delay_ns;
  };
  std::int64_t window_ns_;
  bool has_origin_;
  std::deque<Entry> entries_;
};

/// "sim/truth: rate 512.0 Hz  interval min 1.90 max 2.10 std 0.05 ms  samples 512  lost 0 (total 0)  writers 1",
/// or a line that says nothing arrived.
std::string format_hz(const std::string& topic, const HzReport& r, double window_s, int matched_writers);
/// "estimator/state: now-stamp p50 0.10 p99 0.40 max 0.90 ms  now-origin (mocap to here) p50 ... ms  samples 512".
std::string format_delay(const std::string& topic, const DelayReport& r, double window_s, int matched_writers);

}  // namespace swiftlet::tools
