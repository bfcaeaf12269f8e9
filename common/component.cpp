#include "common/component.hpp"

namespace swiftlet {

void add_common_options(CLI::App& app, CommonOptions& o) {
  app.add_option("--name", o.name, "instance name (participant, log file, <name>/health topic)");
  app.add_option("--params", o.params_file, "YAML parameter file")->check(CLI::ExistingFile);
  app.add_option("--set", o.overrides, "override one parameter, key=value (repeatable, after --params)");
  app.add_option("--domain", o.domain, "DDS domain id (default: SWIFTLET_DOMAIN or 0)")->check(CLI::Range(0, 232));
  app.add_option("--qos", o.qos_file, "Fast DDS XML QoS profiles (default: SWIFTLET_QOS_FILE or deploy/dds)");
  app.add_option("--log-level", o.log_level, "trace, debug, info, warn, error, critical, off");
  app.add_option("--log-dir", o.log_dir, "directory for <name>.log (default: SWIFTLET_LOG_DIR or /tmp/swiftlet/logs)");
  app.add_option("--health-rate", o.health_rate_hz, "Health publication rate, Hz")->check(CLI::Range(0.1, 50.0));
  app.add_flag("--print-params", o.print_params, "print the effective parameters as YAML and exit");
}

}  // namespace swiftlet
