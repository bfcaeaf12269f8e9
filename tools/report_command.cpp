#include "tools/report_command.hpp"

#include "common/params.hpp"
#include "components/recorder/recording.hpp"
#include "tools/launch/scenario.hpp"
#include "tools/report/report.hpp"
#include "tools/report/run_data.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

namespace swiftlet::tools {

namespace {

int run_report(const std::string& dir) {
  namespace fs = std::filesystem;
  const std::string db = dir + "/recording.sqlite";
  if (!fs::is_directory(dir)) {
    std::cerr << "report: " << dir << ": not a directory (give a run directory written by swiftlet launch)\n";
    return 2;
  }
  if (!fs::exists(db)) {
    std::cerr << "report: " << db << ": no recording in the run directory\n";
    return 2;
  }
  try {
    std::optional<launch::Scenario> scenario;
    if (fs::exists(dir + "/scenario.yaml")) {
      try {
        scenario = launch::load_scenario(dir + "/scenario.yaml");
      } catch (const params::ParamError& e) {
        std::cerr << "report: " << e.what() << "\n";
        return 2;
      }
    }
    nlohmann::json metrics;
    {
      recorder::Recording rec(db, recorder::Recording::Mode::ReadOnly);
      std::uint64_t undecodable = 0;
      const report::RunData run = report::load_run(rec, &undecodable);
      metrics = report::metrics_for_run(run, undecodable, scenario ? &*scenario : nullptr);
    }
    {
      std::ofstream f(dir + "/metrics.json");
      if (!(f << metrics.dump(2) << "\n")) {
        std::cerr << "report: " << dir << "/metrics.json: cannot write\n";
        return 2;
      }
    }
    const auto r = report::build_report(dir, metrics, report::ReportOptions{});
    std::cout << "report: " << dir << "/report.html (" << r.plots.size() << " plots";
    if (!r.plots_missing.empty()) std::cout << "; plots missing: " << r.plots_missing;
    std::cout << "), outcome " << metrics["outcome"].get<std::string>() << "\n";
    return 0;
  } catch (const recorder::RecordingError& e) {
    std::cerr << "report: " << db << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "report: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("report", "rebuild metrics.json, plots and report.html of a run directory");
  cmd->add_option("dir", *dir, "run directory (with recording.sqlite)")->required();
  cmd->callback([dir] { throw CLI::RuntimeError(run_report(*dir)); });
}

}  // namespace swiftlet::tools
