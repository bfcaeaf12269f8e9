#include "tools/ctl_command.hpp"

#include "common/dds_node.hpp"
#include "common/params.hpp"
#include "tools/keystore_option.hpp"
#include "tools/param_command.hpp"

#include <iostream>
#include <memory>

namespace swiftlet::tools {

namespace {

struct CtlOptions {
  std::string command;
  std::vector<std::string> components;
  int domain = -1;
  double timeout_s = 15.0;
  ToolIdentity identity;
};

int run_ctl(const CtlOptions& o) {
  const std::size_t want = o.command == "swap" ? 2 : 1;
  if (o.components.size() != want) {
    std::cerr << "ctl " << o.command << ": needs " << (want == 2 ? "two components (the running one, then its replacement)"
                                                                 : "one component")
              << ", got " << o.components.size() << "\n";
    return params::kParamErrorExitCode;
  }
  std::string args = o.components.front();
  if (want == 2) args += " " + o.components.back();
  const int domain = o.domain >= 0 ? o.domain : domain_from_env(0);
  const auto answer = ask(domain, "launcher", msg::PARAM_SET, o.command, args, o.timeout_s, o.identity.credentials());
  if (!answer) {
    std::cerr << "ctl: no launcher answered on DDS domain " << domain << " within " << o.timeout_s
              << " s (is a real-time launch running there? see --domain)\n";
    return 1;
  }
  if (!answer->ok()) {
    std::cerr << "ctl: " << answer->message().to_string() << "\n";
    return params::kParamErrorExitCode;
  }
  std::cout << "ctl: " << answer->value().to_string() << "\n";
  return 0;
}

}  // namespace

void add_ctl_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("ctl", "swap, kill, stop, start or restart a component of a running real-time launch");
  auto o = std::make_shared<CtlOptions>();
  cmd->add_option("command", o->command, "swap | kill | stop | start | restart")
      ->required()
      ->check(CLI::IsMember({"swap", "kill", "stop", "start", "restart"}));
  cmd->add_option("components", o->components, "the component (swap: the running one, then its replacement)")
      ->required();
  cmd->add_option("--domain", o->domain, "DDS domain id of the launch (default: SWIFTLET_DOMAIN or 0)")
      ->check(CLI::Range(0, 232));
  cmd->add_option("--timeout", o->timeout_s, "s to wait for the launcher's answer")->check(CLI::Range(0.1, 600.0));
  add_keystore_option(cmd, o->identity);
  cmd->callback([o] { throw CLI::RuntimeError(run_as_identity("ctl", [&] { return run_ctl(*o); })); });
}

}  // namespace swiftlet::tools
