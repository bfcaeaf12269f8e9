#include "tools/keys/keystore.hpp"

#include "common/params.hpp"
#include "common/process.hpp"

#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>

namespace swiftlet::keys {

namespace fs = std::filesystem;
using params::ParamError;

namespace {

void openssl(std::vector<std::string> args) {
  args.insert(args.begin(), "openssl");
  const CommandResult r = run_command(args);
  if (!r.ok()) {
    std::string line;
    for (const auto& a : args) line += (line.empty() ? "" : " ") + a;
    throw std::runtime_error(line + " failed (" + r.status.describe() + "):\n" + r.output);
  }
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

std::string utc(std::time_t t) {
  char buf[32];
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

void new_key(const fs::path& key) {
  openssl({"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:P-256", "-out", key.string()});
  fs::permissions(key, fs::perms::owner_read | fs::perms::owner_write);
}

// S/MIME, clear-signed by the CA: what Fast DDS's Access-Permissions plugin verifies.
void sign(const fs::path& root, const fs::path& xml, const fs::path& p7s) {
  openssl({"smime", "-sign", "-text", "-in", xml.string(), "-out", p7s.string(), "-signer",
           (root / "public/ca.cert.pem").string(), "-inkey", (root / "private/ca.key.pem").string()});
}

// A name of its own per keystore, so that a certificate of another keystore's CA is told apart
// from one wrongly signed in the name of this one (openssl verify: "unable to get local issuer"
// against "certificate signature failure").
std::string ca_name() {
  char stamp[32];
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &tm);
  return "swiftlet keystore CA " + std::string(stamp) + "-" + std::to_string(getpid());
}

void make_ca(const fs::path& root, int days) {
  new_key(root / "private/ca.key.pem");
  openssl({"req", "-new", "-x509", "-sha256", "-key", (root / "private/ca.key.pem").string(), "-out",
           (root / "public/ca.cert.pem").string(), "-days", std::to_string(days), "-subj", "/CN=" + ca_name()});
}

void make_enclave(const fs::path& root, const Identity& id, const KeystoreSpec& spec, const Validity& validity) {
  const fs::path dir = root / "enclaves" / id.enclave;
  fs::create_directories(dir);
  new_key(dir / "key.pem");
  const fs::path csr = dir / "cert.csr";
  openssl({"req", "-new", "-sha256", "-key", (dir / "key.pem").string(), "-subj", "/CN=" + id.enclave, "-out",
           csr.string()});
  openssl({"x509", "-req", "-sha256", "-in", csr.string(), "-CA", (root / "public/ca.cert.pem").string(), "-CAkey",
           (root / "private/ca.key.pem").string(), "-days", std::to_string(spec.valid_days), "-out",
           (dir / "cert.pem").string()});
  fs::remove(csr);
  write_file(dir / "permissions.xml", permissions_xml(id.enclave, topic_access(id.kind, id.enclave), validity));
  sign(root, dir / "permissions.xml", dir / "permissions.p7s");
}

void check_spec(const KeystoreSpec& spec) {
  if (spec.valid_days < 1 || spec.valid_days > 36500) {
    throw ParamError("keys create: --days " + std::to_string(spec.valid_days) + " is out of range; allowed: [1, 36500]");
  }
  std::set<std::string> seen;
  for (const auto& id : spec.identities) {
    if (id.enclave.empty() || id.enclave.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") !=
                                  std::string::npos) {
      throw ParamError("keys create: '" + id.enclave +
                       "' cannot name an enclave; allowed: letters, digits, '_' and '-' (it becomes CN=<name>)");
    }
    if (!is_process_kind(id.kind)) {
      std::string allowed;
      for (const char* k : kProcessKinds) allowed += std::string(allowed.empty() ? "" : ", ") + k;
      throw ParamError("keys create: enclave '" + id.enclave + "' is of kind '" + id.kind + "'; allowed: " + allowed);
    }
    if (!seen.insert(id.enclave).second) throw ParamError("keys create: enclave '" + id.enclave + "' is named twice");
  }
}

}  // namespace

std::vector<Identity> identities_of(const launch::Scenario& s) {
  std::vector<Identity> ids;
  bool recorder = false;
  for (const auto& c : s.components) {
    ids.push_back({c.name, c.executable});
    recorder = recorder || c.executable == "recorder";
  }
  if (!recorder) ids.push_back({"recorder", "recorder"});
  ids.push_back({"launcher", "launcher"});
  ids.push_back({"operator", "operator"});
  return ids;
}

void create_keystore(const std::string& dir, const KeystoreSpec& spec) {
  if (fs::exists(dir)) {
    throw ParamError("keys create: " + dir + " exists; a keystore is never overwritten (remove it, or name a new DIR)");
  }
  check_spec(spec);
  const fs::path target = fs::absolute(dir).lexically_normal();
  // Made beside the target and renamed into place, so that a failure leaves no half keystore.
  const fs::path staging = target.parent_path() / (target.filename().string() + ".partial-" + std::to_string(getpid()));
  fs::create_directories(staging / "public");
  fs::create_directories(staging / "private");
  fs::create_directories(staging / "enclaves");
  fs::permissions(staging / "private", fs::perms::owner_all);
  try {
    make_ca(staging, spec.valid_days);
    write_file(staging / "enclaves/governance.xml", governance_xml(spec.pipeline));
    sign(staging, staging / "enclaves/governance.xml", staging / "enclaves/governance.p7s");
    const std::time_t now = std::time(nullptr);
    const Validity validity{utc(now), utc(now + static_cast<std::time_t>(spec.valid_days) * 86400)};
    for (const auto& id : spec.identities) make_enclave(staging, id, spec, validity);
    fs::rename(staging, target);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(staging, ec);
    throw;
  }
}

}  // namespace swiftlet::keys
