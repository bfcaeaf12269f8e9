#pragma once
// The DDS-Security governance and permissions documents (OMG DDS-Security 1.1, the XML Fast
// DDS's Access-Permissions plugin reads) of a swiftlet keystore, written from the registry's
// access table (common/topic_access.hpp). Text only: signing is tools/keys/keystore.cpp's.

#include "common/topic_access.hpp"

#include <string>

namespace swiftlet::keys {

/// A grant's validity, UTC, as the documents write it ("2026-12-19T10:00:00").
struct Validity {
  std::string not_before;
  std::string not_after;
};

/// Domains every document covers: all ids a swiftlet process may use.
inline constexpr int kMinDomain = 0;
inline constexpr int kMaxDomain = 232;

/// How the governance protects the 512 Hz pipeline topics (the others are always encrypted).
enum class PipelineProtection { Encrypt, Sign };

/// The governance: unauthenticated participants refused, join access control, discovery and
/// liveliness encrypted, read and write access control on every topic, payloads encrypted (or
/// for the pipeline topics signed only), submessages signed.
std::string governance_xml(PipelineProtection pipeline = PipelineProtection::Encrypt);

/// The permissions of one enclave: its subject (CN=<enclave>), the validity, and an allow rule
/// publishing and subscribing exactly `access`; everything else denied.
std::string permissions_xml(const std::string& enclave, const TopicAccess& access, const Validity& validity);

}  // namespace swiftlet::keys
