#include "tools/sweep_command.hpp"

#include "common/params.hpp"
#include "common/paths.hpp"
#include "tools/report/metrics.hpp"
#include "tools/sweep/sweep_emit.hpp"
#include "tools/sweep/sweep_plan.hpp"
#include "tools/sweep/sweep_pool.hpp"
#include "tools/sweep/sweep_table.hpp"

#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

namespace swiftlet::tools {

namespace {

namespace fs = std::filesystem;

struct SweepCommand {
  sweep::SweepOptions sweep;
  int jobs = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  int domain = -1;
  std::string emit;     // write jobs for another engine here instead of running
  std::string collect;  // tabulate the finished runs of an emitted sweep here
};

std::string default_out(const std::string& scenario) {
  char stamp[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
  return deploy_dir() + "/../runs/sweep-" + fs::path(scenario).stem().string() + "-" + stamp;
}

// Prints the runs that did not complete; 0 when every run completed, else 1.
int summarise(const sweep::SweepTally& tally, std::size_t total) {
  for (const auto& f : tally.failed) std::cerr << "sweep: failed: " << f << "\n";
  for (const auto& m : tally.missing) std::cerr << "sweep: missing: " << m << "\n";
  std::cerr << "sweep: " << tally.completed.size() << " of " << total << " runs completed, " << tally.failed.size()
            << " failed, " << tally.missing.size() << " missing\n";
  return tally.all_completed() ? 0 : 1;
}

int collect(const std::string& given) {
  // Absolute, because gnuplot runs inside the directory.
  const std::string dir = fs::absolute(given).lexically_normal().string();
  std::ifstream in(dir + "/" + sweep::kManifestFile);
  if (!in) {
    std::cerr << "sweep: --collect " << dir << ": no " << sweep::kManifestFile << " (write one with sweep --emit)\n";
    return params::kParamErrorExitCode;
  }
  sweep::SweepPlan plan;
  try {
    plan = sweep::plan_from_json(nlohmann::json::parse(in));
  } catch (const std::exception& e) {
    std::cerr << "sweep: --collect " << dir << "/" << sweep::kManifestFile << ": " << e.what() << "\n";
    return params::kParamErrorExitCode;
  }
  return summarise(sweep::tabulate_sweep(plan, dir), plan.runs.size());
}

void print_emitted(const std::string& dir, std::size_t runs) {
  const std::string d = report::display_path(dir);
  std::cerr << "sweep: " << runs << " jobs in " << d << "/jobs.txt and " << d << "/slurm.sh\n"
            << "sweep: GNU parallel: parallel --jobs N 'SWIFTLET_DOMAIN=$((BASE + {%})) sh -c {}' :::: " << d
            << "/jobs.txt\n"
            << "sweep: Slurm: sbatch " << d << "/slurm.sh\n"
            << "sweep: then: swiftlet sweep --collect " << d << "\n";
}

int run_sweep(const SweepCommand& c) {
  if (!c.collect.empty()) return collect(c.collect);
  if (c.sweep.scenario.empty() || !fs::is_regular_file(c.sweep.scenario)) {
    std::cerr << "sweep: give a scenario file (got '" << c.sweep.scenario << "'), or --collect DIR\n";
    return params::kParamErrorExitCode;
  }
  const std::string out = fs::absolute(!c.emit.empty() ? c.emit : c.sweep.out.empty() ? default_out(c.sweep.scenario) : c.sweep.out)
                              .lexically_normal()
                              .string();
  sweep::SweepPlan plan;
  sweep::PoolOptions pool{c.jobs, 0};
  try {
    plan = sweep::make_sweep_plan(c.sweep, fs::read_symlink("/proc/self/exe").string(), out);
    if (c.emit.empty()) pool.base_domain = sweep::choose_base_domain(c.domain, c.jobs);
  } catch (const params::ParamError& e) {
    std::cerr << "sweep: " << e.what() << "\n";
    return params::kParamErrorExitCode;
  }
  fs::create_directories(out);
  if (!c.emit.empty()) {
    sweep::emit_jobs(plan, out);
    print_emitted(out, plan.runs.size());
    return 0;
  }
  std::ofstream(out + "/" + sweep::kManifestFile) << sweep::plan_to_json(plan).dump(2) << "\n";
  std::cerr << "sweep: " << plan.runs.size() << " runs, " << c.jobs << " at a time";
  if (c.sweep.inproc) {
    std::cerr << " in process, without DDS";
  } else {
    std::cerr << " on DDS domains " << pool.base_domain << "-" << pool.base_domain + c.jobs - 1;
  }
  std::cerr << " -> " << report::display_path(out) << "\n";
  try {
    if (const int rc = sweep::run_pool(plan, out, pool); rc != 0) return rc;
  } catch (const std::exception& e) {
    std::cerr << "sweep: " << e.what() << "\n";
    return 1;
  }
  return summarise(sweep::tabulate_sweep(plan, out), plan.runs.size());
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto c = std::make_shared<SweepCommand>();
  sweep::SweepOptions& o = c->sweep;
  auto* cmd = app.add_subcommand("sweep", "run a scenario over parameter values and tabulate and plot metrics");
  cmd->add_option("scenario", o.scenario, "scenario file");
  cmd->add_option("--param", o.params, "component.key=v1,v2,... (repeatable; every combination is run)");
  cmd->add_option("--controller", o.controllers, "controllers to run (repeatable; default: the scenario's)")
      ->check(CLI::IsMember({"bangbang", "bangbang-comp", "pid"}));
  cmd->add_option("--metric", o.metrics,
                  "metrics.json paths to tabulate (default: legs[-1].time_of_arrival_s, legs[-1].overshoot_m, "
                  "mean_lap_time_s)");
  cmd->add_option("--vehicle", o.vehicle, "vehicle file every run flies; overrides the scenario's vehicle:");
  cmd->add_option("--repeat", o.repeat, "runs per combination, seeds 1..N")->check(CLI::Range(1, 100));
  cmd->add_option("--out", o.out, "sweep directory (default: runs/sweep-<scenario>-<time>)");
  cmd->add_flag("--realtime", o.realtime, "run in real time instead of lockstep");
  auto* compose = cmd->add_flag("--compose", o.compose, "run each launch composed in one process (launch --compose)");
  cmd->add_flag("--inproc", o.inproc, "run each launch in one thread without DDS (launch --inproc)")->excludes(compose);
  cmd->add_option("--jobs", c->jobs, "launches at once, each on its own DDS domain (default: the number of CPUs)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--domain", c->domain, "DDS domain of the first concurrent launch; the others take the next ones")
      ->check(CLI::Range(0, 232));
  auto* emit = cmd->add_option("--emit", c->emit,
                               "write the launches as a GNU parallel job list and a Slurm job array into DIR, and "
                               "run none");
  cmd->add_option("--collect", c->collect, "tabulate and plot the finished runs of an emitted sweep in DIR")
      ->excludes(emit);
  cmd->callback([c] { throw CLI::RuntimeError(run_sweep(*c)); });
}

}  // namespace swiftlet::tools
