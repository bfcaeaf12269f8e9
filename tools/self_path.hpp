#pragma once
// Where the other swiftlet executables are: beside the running one (Linux, /proc/self/exe). No
// search of PATH, so a run never picks up another build's programs.
#include <filesystem>
#include <string>

namespace swiftlet::tools {

/// The path of a program installed beside the running one (build/bin/).
inline std::string sibling_executable(const std::string& name) {
  return (std::filesystem::read_symlink("/proc/self/exe").parent_path() / name).string();
}

}  // namespace swiftlet::tools
