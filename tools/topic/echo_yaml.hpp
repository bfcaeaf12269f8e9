#pragma once
// Readable YAML of every topic type, walked by common/msg_fields.hpp: each field by its IDL
// name, fixed arrays and sequences of strings as flow lists, enums by their IDL enumerator name,
// sequences of structs as block lists. No DDS; the echo verb (tools/topic_command.cpp) prints it.

#include "common/msg_fields.hpp"
#include "common/msg_names.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace swiftlet::tools {

/// A double as YAML: shortest text that reads back to the same value; .nan, .inf, -.inf.
std::string yaml_number(double v);
/// A string as a double-quoted YAML scalar, escaping quotes, backslashes and control bytes.
std::string yaml_string(const std::string& s);

namespace detail {

template <class E>
struct is_fixed_string : std::false_type {};
template <std::size_t N>
struct is_fixed_string<eprosima::fastrtps::fixed_string<N>> : std::true_type {};

// One block mapping at an indent; a visitor of common/msg_fields.hpp.
class YamlFields {
 public:
  YamlFields(std::string& out, int indent) : out_(out), indent_(indent) {}

  template <class X>
  void operator()(const Field& f, const X& value) {
    line(f.name, scalar(value));
  }
  template <std::size_t N>
  void operator()(const Field& f, const std::array<double, N>& a) {
    std::string list = "[";
    for (std::size_t i = 0; i < N; ++i) list += (i ? ", " : "") + yaml_number(a[i]);
    line(f.name, list + "]");
  }
  template <class E>
  void operator()(const Field& f, const std::vector<E>& items) {
    if (items.empty()) return line(f.name, "[]");
    if constexpr (is_fixed_string<E>::value) {
      std::string list = "[";
      for (std::size_t i = 0; i < items.size(); ++i) list += (i ? ", " : "") + scalar(items[i]);
      line(f.name, list + "]");
    } else {
      line(f.name, "");
      for (const auto& item : items) item_block(item);
    }
  }

 private:
  static std::string scalar(std::uint64_t v) { return std::to_string(v); }
  static std::string scalar(std::uint32_t v) { return std::to_string(v); }
  static std::string scalar(double v) { return yaml_number(v); }
  static std::string scalar(bool v) { return v ? "true" : "false"; }
  static std::string scalar(char v) { return yaml_string(std::string(1, v)); }
  template <std::size_t N>
  static std::string scalar(const eprosima::fastrtps::fixed_string<N>& s) {
    return yaml_string(s.to_string());
  }
  template <class Enum, std::enable_if_t<std::is_enum_v<Enum>, int> = 0>
  static std::string scalar(Enum e) {
    return enum_name(e);
  }
  // The fields of one element under a "- " marker, the first field on the marker's line.
  template <class S>
  void item_block(const S& item) {
    std::string block;
    YamlFields nested(block, indent_ + 4);
    visit_fields(item, nested);
    block.replace(0, static_cast<std::size_t>(indent_ + 4), std::string(static_cast<std::size_t>(indent_ + 2), ' ') + "- ");
    out_ += block;
  }

  void line(const char* key, const std::string& value) {
    out_.append(static_cast<std::size_t>(indent_), ' ');
    out_ += key;
    out_ += ':';
    if (!value.empty()) {
      out_ += ' ';
      out_ += value;
    }
    out_ += '\n';
  }

  std::string& out_;
  int indent_;
};

}  // namespace detail

/// The sample as a YAML mapping, one field a line, ending in a newline (no document marker).
template <class T>
std::string to_yaml(const T& sample) {
  std::string out;
  detail::YamlFields y(out, 0);
  visit_fields(sample, y);
  return out;
}

}  // namespace swiftlet::tools
