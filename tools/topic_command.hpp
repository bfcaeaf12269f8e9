#pragma once
// The `swiftlet topic` verb: watches topics with readers that never disturb their writers
// (tools/topic/monitor.hpp); it publishes nothing.
#include <CLI/CLI.hpp>

namespace swiftlet::tools {

/// `swiftlet topic list|hz|delay|echo ...`: look at the topics of a running launch
/// (docs/operating.md, "swiftlet topic").
void add_topic_command(CLI::App& app);

}  // namespace swiftlet::tools
