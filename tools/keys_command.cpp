#include "tools/keys_command.hpp"

#include "common/params.hpp"
#include "common/paths.hpp"
#include "tools/keys/keystore.hpp"

#include <iostream>
#include <memory>

namespace swiftlet::tools {

namespace {

struct KeysOptions {
  std::string dir;
  std::string scenario = "scenarios/rectangle.yaml";
  int days = 365;
};

int run_create(const KeysOptions& o) {
  try {
    keys::KeystoreSpec spec;
    spec.identities = keys::identities_of(launch::load_scenario(resolve_deploy_path(o.scenario)));
    spec.valid_days = o.days;
    keys::create_keystore(o.dir, spec);
    std::cout << "keys create: " << o.dir << ": CA and " << spec.identities.size() << " enclaves (";
    for (std::size_t i = 0; i < spec.identities.size(); ++i) std::cout << (i ? ", " : "") << spec.identities[i].enclave;
    std::cout << "), valid " << o.days << " days\n";
    return 0;
  } catch (const params::ParamError& e) {
    const std::string what = e.what();
    std::cerr << (what.rfind("keys create:", 0) == 0 ? "" : "keys create: ") << what << "\n";
    return params::kParamErrorExitCode;
  } catch (const std::exception& e) {
    std::cerr << "keys create: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void add_keys_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("keys", "DDS-Security keystores for secured runs (docs/security.md)");
  cmd->require_subcommand(1);
  auto o = std::make_shared<KeysOptions>();
  auto* create = cmd->add_subcommand("create", "a new keystore: a CA and one identity per process of a scenario, "
                                               "plus the launcher and the operator");
  create->add_option("dir", o->dir, "the keystore directory; must not exist")->required();
  create->add_option("--scenario", o->scenario, "the scenario whose processes get identities (default: rectangle)");
  create->add_option("--days", o->days, "validity of the certificates and permissions, days from now")
      ->check(CLI::Range(1, 36500));
  create->callback([o] { throw CLI::RuntimeError(run_create(*o)); });
}

}  // namespace swiftlet::tools
