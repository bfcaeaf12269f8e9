#pragma once
// The identity the operator's tools (param, ctl, topic, and any verb that talks to a running
// launch) use on a secured domain: --keystore DIR (default SWIFTLET_KEYSTORE) and --enclave NAME
// (default operator). A verb adds both with one call and runs its body under run_as_identity,
// which turns a refused keystore or permission into a message and exit code 2.

#include "common/dds_security.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

namespace swiftlet::tools {

struct ToolIdentity {
  std::string keystore;             // empty: unsecured
  std::string enclave = "operator";
  Credentials credentials() const { return {keystore, enclave}; }
};

/// Adds --keystore and --enclave to cmd, bound to id (whose keystore starts as SWIFTLET_KEYSTORE).
void add_keystore_option(CLI::App* cmd, ToolIdentity& id);

/// f()'s exit code, or kNotPermittedExitCode with "<verb>: <why>" on stderr when the keystore is
/// refused or its permissions do not grant what f() creates.
template <class F>
int run_as_identity(const char* verb, F&& f) {
  try {
    return f();
  } catch (const KeystoreError& e) {
    std::cerr << verb << ": " << e.what() << "\n";
  } catch (const NotPermitted& e) {
    std::cerr << verb << ": " << e.what() << "\n";
  }
  return kNotPermittedExitCode;
}

}  // namespace swiftlet::tools
