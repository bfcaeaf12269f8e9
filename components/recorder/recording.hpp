#pragma once
// The recording of a run: one SQLite file with every sample as its serialized CDR bytes (so a
// later replay can publish them again), plus run metadata and launcher events.
// No DDS participant: it reads and writes files only.
//
//   topics(name TEXT PRIMARY KEY, type TEXT)
//   samples(id INTEGER PRIMARY KEY, topic TEXT, seq INTEGER, stamp_ns INTEGER, recv_ns INTEGER, data BLOB,
//           source_ns INTEGER)
//   meta(key TEXT PRIMARY KEY, value TEXT)
//   events(id INTEGER PRIMARY KEY, t_ns INTEGER, kind TEXT, detail TEXT)
//
// recv_ns is the time the recorder saw the sample: sim time in lockstep, the system clock in
// real time (so recv_ns - stamp_ns is the transport latency). source_ns is the writer's system
// clock at write() (the DDS source timestamp), in both modes: the difference of two samples'
// source_ns is the time between their publications, which is how the benchmark measures the
// software latency from a mocap sample to the motor command that used it without counting the
// recorder's own hops. It is wall time, so it differs between otherwise identical lockstep runs,
// and the CSV export leaves it out.

#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace swiftlet::recorder {

class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RawSample {
  std::string topic;
  std::uint64_t seq = 0;
  std::int64_t stamp_ns = 0;
  std::int64_t recv_ns = 0;
  std::vector<unsigned char> data;  // CDR, as Fast DDS serializes it (encapsulation header included)
  std::int64_t source_ns = 0;       // writer's CLOCK_REALTIME ns at write(); 0 if unknown
};

/// Opens (creating if needed) a recording. Not thread-safe: one owner thread.
class Recording {
 public:
  enum class Mode { ReadOnly, ReadWrite };
  Recording(const std::string& path, Mode mode);
  ~Recording();
  Recording(const Recording&) = delete;
  Recording& operator=(const Recording&) = delete;

  void add_topic(const std::string& name, const std::string& type);
  /// Appends samples in one transaction.
  void append(const std::vector<RawSample>& samples);
  void set_meta(const std::string& key, const std::string& value);
  void add_event(std::int64_t t_ns, const std::string& kind, const std::string& detail);

  std::map<std::string, std::string> topics() const;  // name -> type
  std::map<std::string, std::string> meta() const;
  struct Event {
    std::int64_t t_ns;
    std::string kind;
    std::string detail;
  };
  std::vector<Event> events() const;
  /// Calls f for every sample of topic, in recording order.
  void for_each(const std::string& topic, const std::function<void(const RawSample&)>& f) const;
  std::uint64_t count(const std::string& topic) const;
  const std::string& path() const { return path_; }

 private:
  void exec(const char* sql) const;
  std::string path_;
  sqlite3* db_ = nullptr;
  bool has_source_ = true;  // samples.source_ns exists (false in a read-only recording older than it)
};

}  // namespace swiftlet::recorder
