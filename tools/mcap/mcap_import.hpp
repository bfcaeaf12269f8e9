#pragma once
// The other way: an MCAP file as a run directory's recording.sqlite (`swiftlet import FILE
// --out DIR`), so that report, compare and export work on data recorded elsewhere, or on a file
// exported earlier (import after export gives back an export byte for byte).
// No DDS participant: it reads and writes files only.
//
// Every channel with message encoding "cdr" whose schema is named after a swiftlet type
// ("swiftlet::msg::GroundTruth") becomes a topic; each message a sample: its data the message's
// bytes, seq and stamp_ns decoded from them, recv_ns the log_time, source_ns the publish_time where
// it differs from the log_time. A foxglove.Log channel (run/events) gives the events, the
// metadata record "run" the meta table, the attachment metrics.json the run's metrics.json.
// Channels of other encodings or types are left out, each named with its message count.

#include <cstdint>
#include <string>
#include <vector>

namespace swiftlet::mcap {

struct ImportResult {
  bool written = false;              // recording.sqlite was written
  std::uint64_t samples = 0;
  std::vector<std::string> problems; // one sentence each
};

/// Writes run_dir/recording.sqlite (and metrics.json) from mcap_file; refuses an existing
/// recording. The recording is written as recording.sqlite.partial and renamed when complete.
ImportResult import_run(const std::string& mcap_file, const std::string& run_dir);

}  // namespace swiftlet::mcap
