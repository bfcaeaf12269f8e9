#include "common/paths.hpp"

#include <cstdlib>
#include <filesystem>

namespace swiftlet {

std::string deploy_dir() {
  const char* env = std::getenv("SWIFTLET_DEPLOY_DIR");
  return env && *env ? env : SWIFTLET_DEPLOY_DIR;
}

std::string resolve_deploy_path(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute() || fs::exists(path)) return path;
  return (fs::path(deploy_dir()) / path).string();
}

}  // namespace swiftlet
