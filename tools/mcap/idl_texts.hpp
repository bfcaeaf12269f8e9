#pragma once
// The IDL files of idl/swiftlet/, embedded at build time (tools/mcap/embed_idl.cmake), and the
// self-contained schema text of a type: its file with every #include replaced by the included
// file's text, recursively, each file once.
// No DDS participant: it reads and writes files only.

#include <optional>
#include <string>
#include <vector>

namespace swiftlet::mcap {

struct IdlFile {
  const char* name;  // file name in idl/swiftlet/ ("GroundTruth.idl")
  const char* text;
};

/// Every IDL file of the build, in the order of the IDL_FILES list (idl/CMakeLists.txt).
const std::vector<IdlFile>& idl_files();

/// The text of file with its includes flattened; throws std::runtime_error naming an include
/// that is not among idl_files().
std::string flattened_idl(const std::string& file);

/// The flattened text of the file that defines the struct of a fully scoped type name
/// ("swiftlet::msg::GroundTruth"); empty when no embedded file defines it.
std::optional<std::string> schema_text_of(const std::string& scoped_type);

}  // namespace swiftlet::mcap
