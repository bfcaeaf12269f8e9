#pragma once
// Who may publish and subscribe what under DDS-Security, per process: read from the registry's
// may_write and may_read (common/topics.hpp), the one home of that table; the keystore's
// permissions documents (tools/keys/) are written from it. No DDS here.

#include <string>
#include <vector>

namespace swiftlet {

/// The kinds of process the registry grants topics to: the component executables
/// (tools/launch/run_plan.cpp, kRoles), the launcher, and the operator (people and the tools).
inline constexpr const char* kProcessKinds[] = {"plant",    "mocap",    "natnet",   "estimator", "guidance",
                                                "attitude", "recorder", "launcher", "operator"};

/// True for a name of kProcessKinds.
bool is_process_kind(const std::string& kind);

/// The topics one process may publish and subscribe, in registry order. A publish entry is a
/// topic name; the Health topic is the instance's own (`<instance>/health`), and a subscribe
/// entry for Health is the pattern `*/health`.
struct TopicAccess {
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};

/// The access of a process of `kind` named `instance`. Throws std::invalid_argument for a kind
/// not in kProcessKinds.
TopicAccess topic_access(const std::string& kind, const std::string& instance);

}  // namespace swiftlet
