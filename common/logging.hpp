#pragma once
// The logger of a process (spdlog), to stderr and a file. No DDS; the only place sinks are made.
#include <spdlog/spdlog.h>

#include <memory>
#include <string>

namespace swiftlet {

/// A logger named after the component that writes to stderr (unless to_stderr is false) and,
/// when log_dir is not empty, to log_dir/<name>.log. level: trace, debug, info, warn, error,
/// critical, off.
std::shared_ptr<spdlog::logger> make_logger(const std::string& name, const std::string& level,
                                            const std::string& log_dir, bool to_stderr = true);

/// The log directory: SWIFTLET_LOG_DIR when set, else /tmp/swiftlet/logs.
std::string default_log_dir();

}  // namespace swiftlet
