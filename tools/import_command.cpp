#include "tools/import_command.hpp"

#include "tools/mcap/mcap_import.hpp"

#include <iostream>
#include <memory>

namespace swiftlet::tools {

namespace {

struct ImportOptions {
  std::string file;
  std::string out;
};

// 0: every message imported; 1: some left out (each said); 2: nothing written.
int run_import(const ImportOptions& o) {
  const auto r = mcap::import_run(o.file, o.out);
  for (const auto& p : r.problems) std::cerr << "import: " << p << "\n";
  if (!r.written) return 2;
  std::cout << "import: " << r.samples << " samples into " << o.out << "/recording.sqlite\n";
  return r.problems.empty() ? 0 : 1;
}

}  // namespace

void add_import_command(CLI::App& app) {
  auto o = std::make_shared<ImportOptions>();
  auto* cmd = app.add_subcommand("import", "an MCAP file (swiftlet's export, or CDR of swiftlet types) as a run's recording");
  cmd->add_option("file", o->file, "MCAP file")->required();
  cmd->add_option("--out", o->out, "run directory to create (recording.sqlite, metrics.json)")->required();
  cmd->callback([o] { throw CLI::RuntimeError(run_import(*o)); });
}

}  // namespace swiftlet::tools
