#pragma once
// The handles a component's node is built from (common/component.hpp makes them). A plain
// bundle of references: it owns nothing and starts nothing.
#include "common/dds_node.hpp"
#include "common/executor.hpp"
#include "common/health.hpp"

#include <spdlog/logger.h>

#include <memory>

namespace swiftlet {

/// What a component's node gets from the process: its DDS node, its loops, its Health, its log.
struct ComponentContext {
  Node& node;
  Executor& executor;
  HealthReporter& health;
  std::shared_ptr<spdlog::logger> log;
};

}  // namespace swiftlet
