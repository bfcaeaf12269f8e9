#pragma once
// A run's recording as an MCAP file (`swiftlet export RUN --mcap FILE`, and `record.mcap: true`
// in a scenario for launch's recording.mcap), for Foxglove and any other MCAP reader.
// No DDS participant: it reads and writes files only.
//
// - One Schema per message type: encoding "omgidl", named by the type's fully scoped name
//   ("swiftlet::msg::GroundTruth"), holding the text of its IDL file with includes flattened.
// - One Channel per recorded topic: message encoding "cdr", metadata "qos_profile" (the topic's
//   QoS profile), "writers" (the writer names the samples carry, in order of appearance) and
//   "type".
// - Every recorded sample as a Message, its data the recorded CDR bytes (encapsulation header
//   included), log_time its stamp_ns, publish_time the writer's source time (real time) or the
//   log_time (lockstep, where the source time is the wall clock), sequence its seq. Messages are
//   in log_time order; samples of one topic keep their recording order among equal stamps.
// - The run's events (launcher faults, flightplan, end, and one per expectation of metrics.json)
//   on the channel "run/events", JSON with a JSON Schema, at the sim time they happened.
// - metrics.json as an attachment, the recording's meta table as the metadata record "run".
//
// In a lockstep recording the few wall-clock values are left out, as the CSV export leaves them
// out, so that two lockstep runs of one scenario and seed export byte-identical files:
// GuidanceStatus.solve_time_ns is 0 in its messages (the only wall-clock field of any payload:
// those samples are serialized again, every other message's bytes are the recorded ones), and
// the wall-clock keys of the meta table and of metrics.json are dropped. keep_wall_clock keeps
// all of them (every message's bytes exactly as recorded).

#include <cstdint>
#include <string>
#include <vector>

namespace swiftlet::mcap {

struct ExportOptions {
  bool keep_wall_clock = false;         // lockstep: keep the wall-clock values (see above)
  std::uint64_t chunk_size = 1u << 20;  // bytes of records per chunk
};

struct ExportResult {
  bool written = false;                 // the MCAP file was written (possibly without some samples)
  std::uint64_t messages = 0;           // Message records written (events included)
  std::uint64_t channels = 0;
  std::uint64_t bytes = 0;              // file size
  std::uint64_t left_out = 0;           // recorded samples not written (undecodable, unreadable, unknown type)
  std::vector<std::string> problems;    // one sentence each: what, where, how many
};

/// Exports run_dir/recording.sqlite (and run_dir/metrics.json when there is one) to out_file.
/// The file is written to out_file + ".partial" and renamed when complete, so that no reader ever
/// sees half a file. When the recording cannot be read at all nothing is written.
ExportResult export_run(const std::string& run_dir, const std::string& out_file, const ExportOptions& options = {});

/// The wall-clock keys dropped from the meta table and from metrics.json in a lockstep export.
const std::vector<std::string>& wall_clock_keys();

}  // namespace swiftlet::mcap
