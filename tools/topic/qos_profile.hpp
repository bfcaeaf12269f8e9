#pragma once
// Names the swiftlet QoS profile an endpoint uses from the QoS that discovery reports, so
// `swiftlet topic list` can say "sensor" instead of dumping policies.
// It names a profile and never changes an endpoint's QoS.

#include <fastdds/dds/core/policy/QosPolicies.hpp>

#include <optional>
#include <string>
#include <vector>

namespace swiftlet::tools {

/// The policies discovery carries that tell swiftlet's profiles apart. History is not among
/// them (DDS does not announce it), so profiles that differ only in history look alike.
struct QosSignature {
  bool reliable = false;
  bool transient_local = false;  // transient-local, transient or persistent durability
  bool exclusive = false;        // exclusive ownership
  std::optional<double> deadline_s;  // empty: infinite

  bool operator==(const QosSignature&) const = default;
};

QosSignature signature_of(const eprosima::fastdds::dds::ReliabilityQosPolicy& reliability,
                          const eprosima::fastdds::dds::DurabilityQosPolicy& durability,
                          const eprosima::fastdds::dds::OwnershipQosPolicy& ownership,
                          const eprosima::fastdds::dds::DeadlineQosPolicy& deadline);

/// One named profile of the QoS file, writer and reader side.
struct NamedProfile {
  std::string name;
  QosSignature writer;
  QosSignature reader;
};

/// The profile names swiftlet's code uses, in order of preference when several match.
const std::vector<std::string>& swiftlet_profile_names();

/// Reads swiftlet_profile_names() from the Fast DDS XML file (loading it into the process-wide
/// profile manager); a name the file lacks is left out. Throws std::runtime_error when the file
/// cannot be loaded.
std::vector<NamedProfile> load_named_profiles(const std::string& qos_file);

/// The profile whose writer (or reader) side has signature q. Where several match, the topic's
/// own profile from the topics table (expected, may be empty) or its "_lockstep" variant wins,
/// else all matches joined by "|" ("sensor|health"). None: "custom(best-effort, volatile, ...)".
std::string infer_profile(const QosSignature& q, bool writer, const std::vector<NamedProfile>& profiles,
                          const std::string& expected);

/// "custom(reliable, transient-local)", with ", exclusive" and ", deadline 20 ms" where set.
std::string describe_custom(const QosSignature& q);

}  // namespace swiftlet::tools
