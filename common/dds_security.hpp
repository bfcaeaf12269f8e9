#pragma once
// A process's DDS-Security identity: a keystore in SROS2's layout (made by `swiftlet keys
// create`, tools/keys/) and the enclave it runs as. Checks the enclave's files with the openssl
// command line before a participant is made from them, so that a missing, expired or foreign
// certificate is refused with the file named (Fast DDS's own log does not say which file), and
// gives the DomainParticipantQos properties of Fast DDS's builtin plugins. The security itself is
// Fast DDS's; nothing here encrypts or signs.

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace swiftlet {

/// A keystore that cannot be used: a file missing, a certificate expired, signed by another CA
/// or by a key that is not the CA's, a document whose signature does not verify. The message
/// names the file.
class KeystoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A reader or writer the keystore's permissions do not grant (Fast DDS refused to create it).
class NotPermitted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Exit code of a tool or component refused by its keystore (as for a bad parameter).
inline constexpr int kNotPermittedExitCode = 2;

/// Who a participant is: empty keystore for an unsecured participant.
struct Credentials {
  std::string keystore;  // directory (public/, private/, enclaves/)
  std::string enclave;   // enclaves/<enclave>/
  bool secured() const { return !keystore.empty(); }
};

/// The files of one enclave of a keystore, absolute.
struct EnclaveFiles {
  std::string ca_cert;      // public/ca.cert.pem: the identity and the permissions CA
  std::string governance;   // enclaves/governance.p7s
  std::string cert;         // enclaves/<name>/cert.pem
  std::string key;          // enclaves/<name>/key.pem
  std::string permissions;  // enclaves/<name>/permissions.p7s
};
EnclaveFiles enclave_files(const Credentials& c);

/// The enclaves of a keystore (the directories under enclaves/), sorted.
std::vector<std::string> keystore_enclaves(const std::string& keystore);

/// Throws KeystoreError unless every file of c's enclave exists, its certificate verifies
/// against the keystore's CA now (openssl verify), its key is the certificate's, and the
/// governance and permissions documents carry the CA's signature (openssl smime -verify).
void check_credentials(const Credentials& c);

/// The DomainParticipantQos properties that turn on PKI-DH authentication, Access-Permissions
/// access control and AES-GCM-GMAC cryptography with c's files.
std::vector<std::pair<std::string, std::string>> security_properties(const Credentials& c);

/// The message for an endpoint the permissions refused.
std::string not_permitted_message(const Credentials& c, const std::string& what, const std::string& topic);

}  // namespace swiftlet
