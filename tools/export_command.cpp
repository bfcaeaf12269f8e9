#include "tools/export_command.hpp"

#include "components/recorder/recording.hpp"
#include "tools/report/csv_export.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

namespace swiftlet::tools {

namespace {

struct ExportOptions {
  std::string dir;
  std::string csv;
};

int run_export(const ExportOptions& o) {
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
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "export: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  auto* cmd = app.add_subcommand("export", "export a run's recording: one CSV file per topic");
  cmd->add_option("dir", o->dir, "run directory (with recording.sqlite)")->required();
  cmd->add_option("--csv", o->csv, "output folder for the CSV files (created if needed)")->required();
  cmd->callback([o] { throw CLI::RuntimeError(run_export(*o)); });
}

}  // namespace swiftlet::tools
