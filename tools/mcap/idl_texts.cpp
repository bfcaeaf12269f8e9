#include "tools/mcap/idl_texts.hpp"

#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace swiftlet::mcap {

namespace {

const IdlFile* find_file(const std::string& name) {
  // An include may name the file by a path ("swiftlet/Clock.idl"); the embedded files are one folder.
  const std::string base = name.substr(name.find_last_of('/') == std::string::npos ? 0 : name.find_last_of('/') + 1);
  for (const auto& f : idl_files()) {
    if (base == f.name) return &f;
  }
  return nullptr;
}

void flatten_into(const std::string& file, std::set<std::string>& seen, std::string& out) {
  const IdlFile* f = find_file(file);
  if (!f) throw std::runtime_error("IDL include \"" + file + "\" is not among the embedded files of idl/swiftlet/");
  if (!seen.insert(f->name).second) return;
  static const std::regex include(R"(^\s*#\s*include\s*[<"]([^>"]+)[>"].*$)");
  std::istringstream in(f->text);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_match(line, m, include)) {
      flatten_into(m[1].str(), seen, out);
    } else {
      out += line;
      out += '\n';
    }
  }
}

}  // namespace

std::string flattened_idl(const std::string& file) {
  std::set<std::string> seen;
  std::string out;
  flatten_into(file, seen, out);
  return out;
}

std::optional<std::string> schema_text_of(const std::string& scoped_type) {
  const auto sep = scoped_type.rfind("::");
  const std::string name = sep == std::string::npos ? scoped_type : scoped_type.substr(sep + 2);
  const std::regex defines("\\bstruct\\s+" + name + "\\s*\\{");
  for (const auto& f : idl_files()) {
    if (std::regex_search(f.text, defines)) return flattened_idl(f.name);
  }
  return std::nullopt;
}

}  // namespace swiftlet::mcap
