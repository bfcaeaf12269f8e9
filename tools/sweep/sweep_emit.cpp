#include "tools/sweep/sweep_emit.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace swiftlet::sweep {

namespace {

namespace fs = std::filesystem;

std::string command_line(const std::vector<std::string>& argv) {
  std::string line;
  for (const auto& a : argv) line += (line.empty() ? "" : " ") + shell_quote(a);
  return line;
}

// A job array of one task per run. Each task's command is spelled out, so the script is all a
// compute node needs besides the install; tasks that share a node fly on different DDS domains,
// all below the ephemeral port range (common/domain_ports.hpp).
std::string slurm_script(const SweepPlan& plan, const std::string& dir) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# The sweep of " << plan.scenario << ", one Slurm array task per run: sbatch " << dir << "/slurm.sh\n"
    << "#SBATCH --job-name=swiftlet-sweep\n"
    << "#SBATCH --array=0-" << plan.runs.size() - 1 << "\n"
    << "#SBATCH --cpus-per-task=2\n"
    << "#SBATCH --output=" << dir << "/logs/run-%a.log\n"
    << "set -euo pipefail\n"
    << "task=\"${SLURM_ARRAY_TASK_ID:?not a Slurm array task}\"\n"
    << "export SWIFTLET_DOMAIN=\"$(( ${SWIFTLET_DOMAIN_BASE:-1} + task % 100 ))\"\n"
    << "case \"$task\" in\n";
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    s << "  " << i << ") job=(" << command_line(plan.runs[i].argv) << ") ;;\n";
  }
  s << "  *) echo \"slurm.sh: no run for array task $task\" >&2; exit 2 ;;\n"
    << "esac\n"
    << "# SWIFTLET_DRY_RUN=1: print the task's command instead of running it.\n"
    << "if [ -n \"${SWIFTLET_DRY_RUN:-}\" ]; then printf '%q ' \"${job[@]}\"; echo; exit 0; fi\n"
    << "exec \"${job[@]}\"\n";
  return s.str();
}

}  // namespace

std::string shell_quote(const std::string& word) {
  static const std::string plain =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-+=/.,:@%";
  if (!word.empty() && word.find_first_not_of(plain) == std::string::npos) return word;
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void emit_jobs(const SweepPlan& plan, const std::string& dir) {
  fs::create_directories(dir + "/logs");
  std::ofstream jobs(dir + "/jobs.txt");
  for (const auto& run : plan.runs) jobs << command_line(run.argv) << "\n";
  std::ofstream(dir + "/slurm.sh") << slurm_script(plan, dir);
  fs::permissions(dir + "/slurm.sh", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
  std::ofstream(dir + "/" + kManifestFile) << plan_to_json(plan).dump(2) << "\n";
}

}  // namespace swiftlet::sweep
