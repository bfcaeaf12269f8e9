#pragma once
// What a sweep runs: every launch's command line and run directory, from the options. It starts
// nothing and opens no DDS participant, so that tests can inspect it.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace swiftlet::sweep {

/// What a sweep runs: the command-line choices that every launch of it shares.
struct SweepOptions {
  std::string scenario;
  std::vector<std::string> params;       // component.key=v1,v2,...
  std::vector<std::string> controllers;  // empty: the scenario's
  std::vector<std::string> metrics = {"legs[-1].time_of_arrival_s", "legs[-1].overshoot_m", "mean_lap_time_s"};
  int repeat = 1;
  std::string out;
  bool realtime = false;
  bool compose = false;
  bool inproc = false;  // each launch --inproc: one thread, no DDS
  std::string vehicle;  // empty: the scenario's
};

/// One swept parameter and its values.
struct Axis {
  std::string key;  // component.key
  std::vector<std::string> values;
};

/// One launch of a sweep: the row of the table it counts in and the command line that flies it.
struct SweepRun {
  std::string dir;                  // run directory, relative to the sweep directory: run-<i>
  std::size_t row = 0;              // index into SweepPlan::rows
  std::uint64_t seed = 1;
  std::vector<std::string> argv;    // `swiftlet launch ...` without --domain, absolute paths
};

/// A row of the table: one combination of values and one controller.
struct SweepRow {
  std::vector<std::string> values;  // one per axis
  std::string controller;           // empty: the scenario's
};

/// Every launch of a sweep, in the order `sweep` numbers them; also its manifest (sweep.json),
/// which `sweep --collect` reads back.
struct SweepPlan {
  std::string scenario;
  std::vector<Axis> axes;
  std::vector<std::string> metrics;
  std::vector<SweepRow> rows;
  std::vector<SweepRun> runs;
};

/// Parses "component.key=v1,v2,..."; throws params::ParamError naming the text when malformed.
Axis parse_axis(const std::string& text);

/// The plan of a sweep (the first axis varies slowest, then controller, then seed 1..repeat),
/// with `swiftlet` as the program every launch runs and sweep_dir as the home of the runs.
/// Throws params::ParamError for a malformed --param or none at all.
SweepPlan make_sweep_plan(const SweepOptions& options, const std::string& swiftlet, const std::string& sweep_dir);

nlohmann::json plan_to_json(const SweepPlan& plan);
/// Throws std::runtime_error when a key is missing or of the wrong type.
SweepPlan plan_from_json(const nlohmann::json& manifest);

/// The manifest's file name inside a sweep directory.
inline constexpr const char* kManifestFile = "sweep.json";

}  // namespace swiftlet::sweep
