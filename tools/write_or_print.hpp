#pragma once
// Where a verb that makes one text (a fit, a gain file) puts it: stdout, or a file named on
// stderr. It writes the text as it is given and formats nothing.

#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

namespace swiftlet::tools {

/// text on stdout when path is empty; else into path, and "<verb>: wrote <path>" on stderr.
/// Throws std::runtime_error when the file cannot be written.
inline void write_or_print(const std::string& text, const std::string& path, const std::string& verb) {
  if (path.empty()) {
    std::cout << text;
    return;
  }
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error(path + ": cannot write");
  std::cerr << verb << ": wrote " << path << "\n";
}

}  // namespace swiftlet::tools
