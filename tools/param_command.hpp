#pragma once
// The `swiftlet param` verb: parameters of a running component over param/request and
// param/reply. It validates nothing itself: the component does (common/param_service.hpp).
#include "common/dds_security.hpp"
#include "common/messages.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace swiftlet::tools {

/// `swiftlet param get COMPONENT[.KEY]` and `swiftlet param set COMPONENT.KEY VALUE` on a running
/// launch: the component validates a set exactly as at start-up and refuses a bad value with the
/// same message, changing nothing. Exit codes: 0 done, 2 refused or bad argument, 1 no answer.
void add_param_command(CLI::App& app);

/// Sends one request on param/request to `target` (repeated until answered) and returns its
/// reply, or nothing after timeout_s. With credentials it asks as their enclave (NotPermitted
/// when its permissions do not grant param/request or param/reply).
std::optional<msg::ParamReply> ask(int domain, const std::string& target, msg::ParamOp op, const std::string& key,
                                   const std::string& value, double timeout_s, const Credentials& credentials = {});

}  // namespace swiftlet::tools
