#pragma once
// `sweep --emit`: a sweep's launches as job files for GNU parallel and Slurm. It writes them and
// runs nothing.
#include "tools/sweep/sweep_plan.hpp"

#include <string>

namespace swiftlet::sweep {

/// One word for a POSIX shell: as it is when it has no special character, else single-quoted.
std::string shell_quote(const std::string& word);

/// Writes into dir, for an engine that is not ours to run the sweep's launches: jobs.txt (one
/// launch command line a line, for GNU parallel), slurm.sh (a Slurm job array of one task per
/// run) and the manifest that `sweep --collect dir` reads.
void emit_jobs(const SweepPlan& plan, const std::string& dir);

}  // namespace swiftlet::sweep
