// The swiftlet command line: one executable, one subcommand per verb.
#include "tools/compare_command.hpp"
#include "tools/ctl_command.hpp"
#include "tools/demo_command.hpp"
#include "tools/export_command.hpp"
#include "tools/import_command.hpp"
#include "tools/keys_command.hpp"
#include "tools/launch/launch_command.hpp"
#include "tools/fit_transition_command.hpp"
#include "tools/tune_pid_command.hpp"
#include "tools/mission_command.hpp"
#include "tools/optimal_command.hpp"
#include "tools/param_command.hpp"
#include "tools/plan_command.hpp"
#include "tools/sweep_command.hpp"
#include "tools/report_command.hpp"
#include "tools/topic_command.hpp"

#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"swiftlet: time-optimal flight for tiny quadcopters, as processes over Fast DDS", "swiftlet"};
  app.require_subcommand(1);
  swiftlet::tools::add_demo_command(app);
  swiftlet::tools::add_plan_command(app);
  swiftlet::launch::add_launch_command(app);
  swiftlet::tools::add_fit_transition_command(app);
  swiftlet::tools::add_tune_pid_command(app);
  swiftlet::tools::add_report_command(app);
  swiftlet::tools::add_export_command(app);
  swiftlet::tools::add_import_command(app);
  swiftlet::tools::add_compare_command(app);
  swiftlet::tools::add_sweep_command(app);
  swiftlet::tools::add_param_command(app);
  swiftlet::tools::add_ctl_command(app);
  swiftlet::tools::add_mission_command(app);
  swiftlet::tools::add_topic_command(app);
  swiftlet::tools::add_optimal_command(app);
  swiftlet::tools::add_keys_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Subcommands report their exit code through CLI::RuntimeError; usage errors are code 2.
    if (dynamic_cast<const CLI::RuntimeError*>(&e)) return e.get_exit_code();
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  return 0;
}
