#include "tools/compare_command.hpp"

#include "tools/report/compare.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace swiftlet::tools {

namespace {

struct CompareOptions {
  std::vector<std::string> dirs;
  std::string html;
  std::vector<std::string> expect;
};

int run_compare(const CompareOptions& o) {
  std::vector<report::OrderExpectation> expectations;
  try {
    for (const auto& e : o.expect) expectations.push_back(report::parse_order_expectation(e));
  } catch (const std::invalid_argument& e) {
    std::cerr << "compare: " << e.what() << "\n";
    return 2;
  }
  std::vector<report::RunMetrics> runs;
  try {
    for (const auto& d : o.dirs) runs.push_back(report::read_run_metrics(d));
  } catch (const std::exception& e) {
    std::cerr << "compare: " << e.what() << "\n";
    return 2;
  }
  const auto table = report::compare_runs(runs);
  std::cout << report::compare_markdown(table);
  std::vector<report::OrderResult> results;
  bool all_held = true;
  for (const auto& e : expectations) {
    results.push_back(report::evaluate(e, table));
    std::cout << report::describe(results.back());
    all_held = all_held && results.back().held;
  }
  namespace fs = std::filesystem;
  fs::path first = fs::absolute(o.dirs.front()).lexically_normal();
  if (!first.has_filename()) first = first.parent_path();  // "runs/a/" names runs/a too
  const std::string html = o.html.empty() ? (first.parent_path() / "compare.html").string() : o.html;
  std::ofstream f(html);
  if (!(f << report::compare_html(table, results, o.dirs))) {
    std::cerr << "compare: " << html << ": cannot write\n";
    return 2;
  }
  std::cout << "compare: " << html << "\n";
  return all_held ? 0 : 1;
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  auto* cmd = app.add_subcommand("compare", "compare runs like the thesis's Table III (rows: metric and controller, "
                                            "columns: manoeuvre)");
  cmd->add_option("dirs", o->dirs, "run directories (each with metrics.json)")->required();
  cmd->add_option("--html", o->html, "HTML output (default: compare.html next to the first run directory)");
  cmd->add_option("--expect", o->expect,
                  "ordering of means to check on every manoeuvre with both controllers, "
                  "e.g. \"bangbang.time_of_arrival_s < pid.time_of_arrival_s\" (repeatable)");
  cmd->callback([o] { throw CLI::RuntimeError(run_compare(*o)); });
}

}  // namespace swiftlet::tools
