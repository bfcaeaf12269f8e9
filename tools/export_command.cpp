#include "tools/export_command.hpp"

#include "components/recorder/recording.hpp"
#include "tools/mcap/mcap_export.hpp"
#include "tools/report/csv_export.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace swiftlet::tools {

namespace {

struct ExportOptions {
  std::string dir;
  std::string csv;
  std::string mcap;
  bool keep_wall_clock = false;
};

// `--mcap FILE`: 0 when every sample was written, 1 when the file lacks some (each problem is
// said), 2 when no file was written.
int run_mcap_export(const ExportOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const auto r = mcap::export_run(o.dir, o.mcap, mcap::ExportOptions{o.keep_wall_clock});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const auto& p : r.problems) std::cerr << "export: " << p << "\n";
  if (!r.written) return 2;
  char line[160];
  std::snprintf(line, sizeof line, "%llu messages on %llu channels, %.2f MB in %.2f s",
                static_cast<unsigned long long>(r.messages), static_cast<unsigned long long>(r.channels), r.bytes / 1e6, s);
  std::cout << "export: " << o.mcap << ": " << line << "\n";
  if (r.left_out) std::cerr << "export: " << r.left_out << " recorded samples are not in " << o.mcap << "\n";
  return r.problems.empty() ? 0 : 1;
}

int run_export(const ExportOptions& o) {
  if (o.csv.empty() && o.mcap.empty()) {
    std::cerr << "export: give --csv OUTDIR, --mcap FILE or both\n";
    return 2;
  }
  int mcap_rc = 0;
  if (!o.mcap.empty()) mcap_rc = run_mcap_export(o);
  if (o.csv.empty()) return mcap_rc;
  const std::string db = o.dir + "/recording.sqlite";
  if (!std::filesystem::exists(db)) {
    std::cerr << "export: " << db << ": no recording (give a run directory written by swiftlet launch)\n";
    return 2;
  }
  try {
    recorder::Recording rec(db, recorder::Recording::Mode::ReadOnly);
    const auto r = report::export_csv(rec, o.csv);
    for (const auto& s : r.skipped_topics) std::cerr << "export: skipped " << s << ": no flattener for this type\n";
    if (r.undecodable) std::cerr << "export: " << r.undecodable << " samples did not decode and were left out\n";
    std::cout << "export: " << r.files.size() << " files in " << o.csv << "\n";
    return mcap_rc;
  } catch (const std::exception& e) {
    std::cerr << "export: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  auto* cmd = app.add_subcommand("export", "export a run's recording: one CSV file per topic, or an MCAP file");
  cmd->add_option("dir", o->dir, "run directory (with recording.sqlite)")->required();
  cmd->add_option("--csv", o->csv, "output folder for the CSV files (created if needed)");
  cmd->add_option("--mcap", o->mcap, "MCAP file to write (docs/mcap.md), for Foxglove and other MCAP readers");
  cmd->add_flag("--keep-wall-clock", o->keep_wall_clock,
                "MCAP of a lockstep run: keep the wall-clock values (solve_time_ns, source times, wall_time_s)");
  cmd->callback([o] { throw CLI::RuntimeError(run_export(*o)); });
}

}  // namespace swiftlet::tools
