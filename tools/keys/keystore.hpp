#pragma once
// `swiftlet keys create`: a DDS-Security keystore in SROS2's layout, made with the openssl
// command line:
//   public/ca.cert.pem        the CA (identities, governance and permissions), ECDSA P-256
//   private/ca.key.pem        its key
//   enclaves/governance.xml, governance.p7s       the governance, signed by the CA (S/MIME)
//   enclaves/<name>/cert.pem, key.pem             the enclave's identity, CN=<name>
//   enclaves/<name>/permissions.xml, permissions.p7s
// The identities of a run come from its scenario (tools/launch/scenario.hpp).

#include "tools/keys/security_documents.hpp"
#include "tools/launch/scenario.hpp"

#include <string>
#include <vector>

namespace swiftlet::keys {

/// One identity of a keystore: the enclave (a process's instance name) and its kind
/// (kProcessKinds), which gives its permissions.
struct Identity {
  std::string enclave;
  std::string kind;
};

struct KeystoreSpec {
  std::vector<Identity> identities;
  int valid_days = 365;  // certificates and grants, from now
  PipelineProtection pipeline = PipelineProtection::Encrypt;
};

/// The identities a launch of s runs as: every component instance (its executable's kind), the
/// recorder when the scenario has none (the launch adds one), the launcher, and the operator.
std::vector<Identity> identities_of(const launch::Scenario& s);

/// Makes the keystore at dir. Throws params::ParamError when dir exists (it is never
/// overwritten) or an enclave name is unusable, std::runtime_error when openssl fails (with its
/// output). dir appears complete or not at all.
void create_keystore(const std::string& dir, const KeystoreSpec& spec);

}  // namespace swiftlet::keys
