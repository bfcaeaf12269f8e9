#pragma once
// CSV export of a recording (`swiftlet export DIR --csv OUTDIR`).
// No DDS participant: it reads and writes files only.
//
// One file per recorded topic, named after the topic with '/' replaced by '_' (sim/truth ->
// sim_truth.csv), a header row, one row per sample in recording order, every field of the IDL
// (walked by common/msg_fields.hpp) flattened: arrays as p_WB_0, p_WB_1, ..., strings CSV-quoted
// when needed, enums by their IDL name, booleans 0/1, doubles with "%.17g" (nan, inf, -inf
// spelled so). A nested sequence goes to a file of its own named <topic file>_<field>.csv
// (mission_flightplan_waypoints.csv, plant_health_loops.csv, plant_health_drops.csv): one row per
// element, keyed by the parent's seq and stamp_ns plus the element index (a sequence of strings
// has one column, value); the parent row carries the element count (waypoints_count).
//
// Only sim-time stamps are meant to be compared between runs, so in a lockstep recording the
// recorder's recv_ns is a column and wall-clock measurements (a field whose IDL comment says
// "wall time": GuidanceStatus.solve_time_ns) are left out; two lockstep runs of the same scenario
// and seed then export byte-identical files. In a real-time recording recv_ns (a system-clock
// receive time) is left out and solve_time_ns kept.

#include "components/recorder/recording.hpp"

#include <string>
#include <vector>

namespace swiftlet::report {

/// One CSV file's content.
struct CsvTable {
  std::string file;                             // file name inside the output folder
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

struct ExportResult {
  std::vector<std::string> files;               // written, in topic order
  std::vector<std::string> skipped_topics;      // topics of a type outside the registry ("topic (type)")
  std::uint64_t undecodable = 0;                // samples whose bytes did not decode as their topic's type
};

/// The CSV tables of one recording. `lockstep` selects the columns (see above).
std::vector<CsvTable> export_tables(const recorder::Recording& rec, bool lockstep, ExportResult* result = nullptr);

/// Writes every table of the recording into out_dir (created if needed); throws
/// std::runtime_error naming the file that cannot be written.
ExportResult export_csv(const recorder::Recording& rec, const std::string& out_dir);

/// "sim/truth" -> "sim_truth".
std::string topic_file_stem(const std::string& topic);

/// The CSV text of a table: header and rows joined by ',' and '\n'.
std::string to_csv(const CsvTable& table);

/// A double as the export writes it ("%.17g"; nan, inf, -inf).
std::string format_double(double x);

}  // namespace swiftlet::report
