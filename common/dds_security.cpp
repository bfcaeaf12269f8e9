#include "common/dds_security.hpp"

#include "common/process.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace swiftlet {

namespace fs = std::filesystem;

namespace {

// The reason openssl verify gives ("error 10 at 0 depth lookup: certificate has expired"), else
// its whole output.
std::string verify_reason(const std::string& output) {
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("error ", 0) == 0 && line.find(" at ") != std::string::npos) {
      const auto colon = line.find(": ");
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  }
  return output;
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

CommandResult openssl(std::vector<std::string> args) {
  args.insert(args.begin(), "openssl");
  try {
    return run_command(args);
  } catch (const std::runtime_error& e) {
    throw KeystoreError(std::string(e.what()) + "; the keystore is checked with the openssl command line (Debian "
                        "package openssl, deploy/debian-packages.txt)");
  }
}

void check_signed(const std::string& document, const std::string& ca) {
  const auto r = openssl({"smime", "-verify", "-in", document, "-CAfile", ca, "-out", "/dev/null"});
  if (!r.ok()) {
    throw KeystoreError(document + ": its signature does not verify against " + ca +
                        " (openssl smime -verify: " + first_line(r.output) + ")");
  }
}

void check_key_matches(const EnclaveFiles& f) {
  const auto cert_key = openssl({"x509", "-in", f.cert, "-noout", "-pubkey"});
  const auto key = openssl({"pkey", "-in", f.key, "-pubout"});
  if (!key.ok()) throw KeystoreError(f.key + ": not a private key openssl can read (" + first_line(key.output) + ")");
  if (!cert_key.ok() || cert_key.output != key.output) {
    throw KeystoreError(f.key + ": not the private key of " + f.cert);
  }
}

}  // namespace

EnclaveFiles enclave_files(const Credentials& c) {
  const fs::path root = fs::absolute(c.keystore).lexically_normal();
  const fs::path enclave = root / "enclaves" / c.enclave;
  return {(root / "public" / "ca.cert.pem").string(), (root / "enclaves" / "governance.p7s").string(),
          (enclave / "cert.pem").string(), (enclave / "key.pem").string(), (enclave / "permissions.p7s").string()};
}

std::vector<std::string> keystore_enclaves(const std::string& keystore) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(keystore) / "enclaves", ec)) {
    if (e.is_directory()) names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

void check_credentials(const Credentials& c) {
  if (!fs::is_directory(c.keystore)) {
    throw KeystoreError("keystore " + c.keystore + ": no such directory (make one with: swiftlet keys create DIR)");
  }
  if (c.enclave.empty() || !fs::is_directory(fs::path(c.keystore) / "enclaves" / c.enclave)) {
    std::string have;
    for (const auto& e : keystore_enclaves(c.keystore)) have += (have.empty() ? "" : ", ") + e;
    throw KeystoreError("keystore " + c.keystore + " has no enclave '" + c.enclave + "' (no " +
                        (fs::path(c.keystore) / "enclaves" / c.enclave).string() + "); it has: " +
                        (have.empty() ? "none" : have));
  }
  const EnclaveFiles f = enclave_files(c);
  for (const std::string& file : {f.ca_cert, f.governance, f.cert, f.key, f.permissions}) {
    if (!fs::is_regular_file(file)) throw KeystoreError(file + ": missing from the keystore");
  }
  const auto v = openssl({"verify", "-CAfile", f.ca_cert, f.cert});
  if (!v.ok()) {
    throw KeystoreError(f.cert + ": certificate refused: " + verify_reason(v.output) + " (openssl verify against " +
                        f.ca_cert + ")");
  }
  check_key_matches(f);
  check_signed(f.governance, f.ca_cert);
  check_signed(f.permissions, f.ca_cert);
}

std::vector<std::pair<std::string, std::string>> security_properties(const Credentials& c) {
  const EnclaveFiles f = enclave_files(c);
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  return {{"dds.sec.auth.plugin", "builtin.PKI-DH"},
          {auth + "identity_ca", "file://" + f.ca_cert},
          {auth + "identity_certificate", "file://" + f.cert},
          {auth + "private_key", "file://" + f.key},
          {"dds.sec.access.plugin", "builtin.Access-Permissions"},
          {access + "permissions_ca", "file://" + f.ca_cert},
          {access + "governance", "file://" + f.governance},
          {access + "permissions", "file://" + f.permissions},
          {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"}};
}

std::string not_permitted_message(const Credentials& c, const std::string& what, const std::string& topic) {
  return "not permitted by the keystore's permissions: enclave '" + c.enclave + "' may not " + what + " '" + topic +
         "' (" + enclave_files(c).permissions + ")";
}

}  // namespace swiftlet
