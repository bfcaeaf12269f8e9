#pragma once
// Parameters: one struct per component with defaults in code, loaded from YAML, overridden by
// `key=value` strings, validated at start-up with messages that name the source, key, value and
// what is allowed.
// No DDS: common/param_service.hpp puts these same checks on the wire.
//
// A params struct declares its keys once, in a member template:
//
//   struct PlantParams {
//     double mass_kg = 0.452;
//     template <class V> void visit(V& v) {
//       v.number("mass_kg", mass_kg, 0.01, 50.0, "kg, total mass");
//     }
//     std::string validate() const { return {}; }  // optional cross-field checks, "" when valid
//   };
//
// Visitor calls (all keys may be dotted, "rotor.k_thrust", which maps to nested YAML maps):
//   v.number(key, T& value, T min, T max, doc)          arithmetic T, inclusive range
//   v.vector(key, Vec& value, double min, double max, doc)  fixed-size vector, element-wise range
//   v.flag(key, bool& value, doc)
//   v.choice(key, std::string& value, {"a", "b"}, doc)
//   v.text(key, std::string& value, doc)                 free text (file paths, names)
//   v.group(prefix, Sub& sub)                            nested struct with its own visit()
// The algorithm headers therefore need neither yaml-cpp nor this header.

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace swiftlet::params {

/// An invalid parameter file, key, type or value. Components exit with code 2 on it.
class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kParamErrorExitCode = 2;

namespace detail {

inline std::string join(const std::vector<std::string>& parts, const char* sep) {
  std::string out;
  for (const auto& p : parts) {
    if (!out.empty()) out += sep;
    out += p;
  }
  return out;
}

template <class T>
std::string fmt(const T& v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

inline std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : key) {
    if (c == '.') {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  parts.push_back(cur);
  return parts;
}

// Returns the node at a dotted key, or an undefined node when absent.
inline YAML::Node find(const YAML::Node& root, const std::string& key) {
  // Node::operator= assigns content in yaml-cpp; reset() rebinds the handle.
  YAML::Node n;
  n.reset(root);
  for (const auto& part : split_key(key)) {
    if (!n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node child = static_cast<const YAML::Node&>(n)[part];
    if (!child.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    n.reset(child);
  }
  return n;
}

// Collects every leaf key of a YAML map as a dotted path.
inline void leaf_keys(const YAML::Node& n, const std::string& prefix, std::vector<std::string>& out) {
  if (!n.IsMap()) {
    out.push_back(prefix);
    return;
  }
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    leaf_keys(kv.second, prefix.empty() ? k : prefix + "." + k, out);
  }
}

inline std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

class Prefixed {
 protected:
  std::string full(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  template <class Self, class Sub>
  void descend(Self& self, const std::string& prefix, Sub& sub) {
    const std::string saved = prefix_;
    prefix_ = full(prefix);
    sub.visit(self);
    prefix_ = saved;
  }
  std::string prefix_;
};

template <class T>
const char* type_name() {
  if constexpr (std::is_same_v<T, bool>) return "a boolean (true/false)";
  else if constexpr (std::is_integral_v<T>) return "an integer";
  else return "a number";
}

// Assigns the keys present in a YAML document and remembers which keys exist.
class Applier : public Prefixed {
 public:
  Applier(const YAML::Node& root, std::string source) : root_(root), source_(std::move(source)) {}

  template <class T>
  void number(const std::string& key, T& value, T min, T max, const char* doc) {
    static_assert(std::is_arithmetic_v<T>);
    const std::string k = full(key);
    const YAML::Node n = declare(k);
    if (!n.IsDefined()) return;
    if (!scalar_as(n, value)) {
      throw ParamError(source_ + ": key '" + k + "': value " + describe(n) + " is not " + type_name<T>() +
                       "; allowed: [" + fmt(min) + ", " + fmt(max) + "] (" + doc + ")");
    }
  }

  template <class Vec>
  void vector(const std::string& key, Vec& value, double min, double max, const char* doc) {
    const std::string k = full(key);
    const YAML::Node n = declare(k);
    if (!n.IsDefined()) return;
    const auto size = static_cast<std::size_t>(value.size());
    const std::string allowed = "allowed: a list of " + std::to_string(size) + " numbers in [" + fmt(min) + ", " +
                                fmt(max) + "] (" + doc + ")";
    if (!n.IsSequence() || n.size() != size) {
      throw ParamError(source_ + ": key '" + k + "': value " + describe(n) + " is not a list of " +
                       std::to_string(size) + " numbers; " + allowed);
    }
    Vec parsed = value;
    for (std::size_t i = 0; i < size; ++i) {
      try {
        parsed[static_cast<std::ptrdiff_t>(i)] = n[i].as<double>();
      } catch (const YAML::Exception&) {
        throw ParamError(source_ + ": key '" + k + "': element " + std::to_string(i) + " " + describe(n[i]) +
                         " is not a number; " + allowed);
      }
    }
    value = parsed;
  }

  void flag(const std::string& key, bool& value, const char* doc) {
    const std::string k = full(key);
    const YAML::Node n = declare(k);
    if (!n.IsDefined()) return;
    if (!scalar_as(n, value)) {
      throw ParamError(source_ + ": key '" + k + "': value " + describe(n) + " is not a boolean; allowed: true or false (" +
                       doc + ")");
    }
  }

  void choice(const std::string& key, std::string& value, std::initializer_list<const char*> allowed,
              const char* doc) {
    const std::string k = full(key);
    const YAML::Node n = declare(k);
    if (!n.IsDefined()) return;
    std::vector<std::string> names(allowed.begin(), allowed.end());
    const std::string v = n.IsScalar() ? n.Scalar() : describe(n);
    for (const auto& a : names) {
      if (a == v) {
        value = v;
        return;
      }
    }
    throw ParamError(source_ + ": key '" + k + "': value '" + v + "' is not allowed; allowed: " + join(names, ", ") +
                     " (" + doc + ")");
  }

  void text(const std::string& key, std::string& value, const char* doc) {
    const std::string k = full(key);
    const YAML::Node n = declare(k);
    if (!n.IsDefined()) return;
    if (!n.IsScalar()) {
      throw ParamError(source_ + ": key '" + k + "': value " + describe(n) + " is not a string (" + doc + ")");
    }
    value = n.Scalar();
  }

  template <class Sub>
  void group(const std::string& prefix, Sub& sub) {
    descend(*this, prefix, sub);
  }

  // Every leaf of the document must be a declared key.
  void reject_unknown() const {
    std::vector<std::string> leaves;
    if (root_.IsNull() || !root_.IsDefined()) return;
    if (!root_.IsMap()) throw ParamError(source_ + ": the document must be a map of keys to values");
    leaf_keys(root_, "", leaves);
    const std::set<std::string> known(known_.begin(), known_.end());
    for (const auto& leaf : leaves) {
      if (!known.count(leaf)) {
        throw ParamError(source_ + ": unknown key '" + leaf + "'; known keys: " + join(known_, ", "));
      }
    }
  }

  const std::vector<std::string>& known() const { return known_; }

 private:
  // The document's node for the full key k, which counts as declared from now on; undefined when
  // the document does not set it.
  YAML::Node declare(const std::string& k) {
    known_.push_back(k);
    return find(root_, k);
  }

  // n as a T; false, leaving value as it was, when n is no scalar or does not convert.
  template <class T>
  static bool scalar_as(const YAML::Node& n, T& value) {
    if (!n.IsScalar()) return false;
    try {
      value = n.as<T>();
    } catch (const YAML::Exception&) {
      return false;
    }
    return true;
  }

  YAML::Node root_;
  std::string source_;
  std::vector<std::string> known_;
};

// Checks every declared range; the first violation wins.
class RangeChecker : public Prefixed {
 public:
  template <class T>
  void number(const std::string& key, T& value, T min, T max, const char* doc) {
    bool ok = value >= min && value <= max;
    if constexpr (std::is_floating_point_v<T>) ok = ok && std::isfinite(value);
    if (!ok && error.empty()) {
      error = "key '" + full(key) + "': value " + fmt(value) + " is out of range; allowed: [" + fmt(min) + ", " +
              fmt(max) + "] (" + doc + ")";
    }
  }
  template <class Vec>
  void vector(const std::string& key, Vec& value, double min, double max, const char* doc) {
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(value.size()); ++i) {
      const double x = value[i];
      if (!(x >= min && x <= max) && error.empty()) {
        error = "key '" + full(key) + "': element " + std::to_string(i) + " = " + fmt(x) +
                " is out of range; allowed: [" + fmt(min) + ", " + fmt(max) + "] (" + doc + ")";
      }
    }
  }
  void flag(const std::string&, bool&, const char*) {}
  void choice(const std::string&, std::string&, std::initializer_list<const char*>, const char*) {}
  void text(const std::string&, std::string&, const char*) {}
  template <class Sub>
  void group(const std::string& prefix, Sub& sub) {
    descend(*this, prefix, sub);
  }
  std::string error;
};

// Writes every key and its current value into a YAML map (for logs and `param get`).
class Dumper : public Prefixed {
 public:
  template <class T>
  void number(const std::string& key, T& value, T, T, const char*) {
    put(key, YAML::Node(value));
  }
  template <class Vec>
  void vector(const std::string& key, Vec& value, double, double, const char*) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(value.size()); ++i) seq.push_back(double(value[i]));
    put(key, seq);
  }
  void flag(const std::string& key, bool& value, const char*) { put(key, YAML::Node(value)); }
  void choice(const std::string& key, std::string& value, std::initializer_list<const char*>, const char*) {
    put(key, YAML::Node(value));
  }
  void text(const std::string& key, std::string& value, const char*) { put(key, YAML::Node(value)); }
  template <class Sub>
  void group(const std::string& prefix, Sub& sub) {
    descend(*this, prefix, sub);
  }
  YAML::Node root{YAML::NodeType::Map};

 private:
  void put(const std::string& key, const YAML::Node& value) {
    YAML::Node n;
    n.reset(root);
    const auto parts = split_key(full(key));
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      if (!n[parts[i]]) n[parts[i]] = YAML::Node(YAML::NodeType::Map);
      n.reset(n[parts[i]]);
    }
    n[parts.back()] = value;
  }
};

template <class P>
concept HasValidate = requires(const P& p) {
  { p.validate() } -> std::convertible_to<std::string>;
};

}  // namespace detail

/// Returns "" when every key is within its declared range and the struct's own validate()
/// (if it has one) passes; otherwise a message naming the key, the value and what is allowed.
template <class P>
std::string check(const P& p) {
  P copy = p;
  detail::RangeChecker checker;
  copy.visit(checker);
  if (!checker.error.empty()) return checker.error;
  if constexpr (detail::HasValidate<P>) return p.validate();
  return {};
}

/// True when check(p) finds nothing.
template <class P>
bool valid(const P& p) {
  return check(p).empty();
}

/// Applies a YAML map to p. Unknown keys, wrong types and out-of-range values throw ParamError
/// naming `source`. p is left unchanged on error.
template <class P>
void apply_yaml(P& p, const YAML::Node& root, const std::string& source) {
  P candidate = p;
  detail::Applier applier(root, source);
  candidate.visit(applier);
  applier.reject_unknown();
  const std::string err = check(candidate);
  if (!err.empty()) throw ParamError(source + ": " + err);
  p = candidate;
}

/// Parses a YAML file; what names the kind of file in the error ("parameter" -> "cannot open the
/// parameter file"). Throws ParamError naming the path.
inline YAML::Node load_yaml_file(const std::string& path, const std::string& what) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ParamError(path + ": cannot open the " + what + " file");
  } catch (const YAML::Exception& e) {
    throw ParamError(path + ": not valid YAML: " + e.what());
  }
}

/// Loads a YAML file into p (see apply_yaml).
template <class P>
void load_file(P& p, const std::string& path) {
  apply_yaml(p, load_yaml_file(path, "parameter"), path);
}

/// Builds the YAML map for one dotted key and a value written in YAML ("0.5", "[1, 2, 3]", "pid").
inline YAML::Node override_node(const std::string& key, const std::string& value, const std::string& source) {
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw ParamError(source + ": key '" + key + "': value '" + value + "' is not valid YAML: " + e.what());
  }
  YAML::Node root(YAML::NodeType::Map);
  YAML::Node n;
  n.reset(root);
  const auto parts = detail::split_key(key);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    n[parts[i]] = YAML::Node(YAML::NodeType::Map);
    n.reset(n[parts[i]]);
  }
  n[parts.back()] = parsed;
  return root;
}

/// Applies one `key=value` override (as given to --set). Throws ParamError on a malformed
/// assignment, an unknown key or a bad value; p is unchanged then.
template <class P>
void apply_assignment(P& p, const std::string& assignment, const std::string& source = "--set") {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ParamError(source + ": '" + assignment + "' is not of the form key=value");
  }
  const std::string key = assignment.substr(0, eq);
  apply_yaml(p, override_node(key, assignment.substr(eq + 1), source), source);
}

/// Loads the optional file, then applies each override in order.
template <class P>
void load(P& p, const std::string& file, const std::vector<std::string>& overrides) {
  if (!file.empty()) load_file(p, file);
  for (const auto& o : overrides) apply_assignment(p, o);
  const std::string err = check(p);
  if (!err.empty()) throw ParamError((file.empty() ? std::string("defaults") : file) + ": " + err);
}

/// Every key with its current value, as a YAML map.
template <class P>
YAML::Node dump(const P& p) {
  P copy = p;
  detail::Dumper d;
  copy.visit(d);
  return d.root;
}

}  // namespace swiftlet::params
