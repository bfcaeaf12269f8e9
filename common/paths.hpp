#pragma once
// Where the deploy/ files are and how a parameter's relative file name is resolved. Paths only:
// it reads no file.
#include <string>

namespace swiftlet {

/// The deploy/ directory: SWIFTLET_DEPLOY_DIR when set, else the source tree's.
std::string deploy_dir();

/// A file named in a parameter: absolute paths as they are; relative ones from the working
/// directory when the file exists there, else from deploy_dir().
std::string resolve_deploy_path(const std::string& path);

}  // namespace swiftlet
