#pragma once
// `sweep --jobs N`: a plan's launches as child processes, each slot on a DDS domain of its own.
// It opens no DDS participant itself.
#include "tools/sweep/sweep_plan.hpp"

#include <string>

namespace swiftlet::sweep {

/// How many launches run at once and on which DDS domains.
struct PoolOptions {
  int jobs = 1;
  int base_domain = 0;  // slot k (0..jobs-1) flies on base_domain + k
};

/// The domain of slot 0 for `jobs` slots: `requested` when given (>= 0), else SWIFTLET_DOMAIN,
/// else one derived from this process's id, all slots clear of the ephemeral ports. Throws
/// params::ParamError when the slots would pass domain 232.
int choose_base_domain(int requested, int jobs);

/// Runs every launch of the plan, `jobs` at a time, each slot on its own domain, with each
/// launch's output in sweep_dir/logs/<run>.log and one progress line on stderr. Returns 2 when a
/// launch reported a bad scenario or option (no further launch is started), else 0.
int run_pool(const SweepPlan& plan, const std::string& sweep_dir, const PoolOptions& options);

}  // namespace swiftlet::sweep
