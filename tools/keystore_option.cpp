#include "tools/keystore_option.hpp"

#include <cstdlib>

namespace swiftlet::tools {

void add_keystore_option(CLI::App* cmd, ToolIdentity& id) {
  if (const char* env = std::getenv("SWIFTLET_KEYSTORE"); env && id.keystore.empty()) id.keystore = env;
  cmd->add_option("--keystore", id.keystore,
                  "DDS-Security keystore of a secured launch (default: SWIFTLET_KEYSTORE; empty: unsecured)");
  cmd->add_option("--enclave", id.enclave, "the keystore's enclave to act as (default: operator)");
}

}  // namespace swiftlet::tools
