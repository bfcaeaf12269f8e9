#pragma once
// The `swiftlet keys` verb: DDS-Security keystores (tools/keys/keystore.hpp; docs/security.md).
#include <CLI/CLI.hpp>

namespace swiftlet::tools {

/// `swiftlet keys create DIR [--scenario FILE] [--days N]`. Exit codes: 0 made,
/// 2 refused (DIR exists, a bad scenario or option), 1 openssl failed.
void add_keys_command(CLI::App& app);

}  // namespace swiftlet::tools
