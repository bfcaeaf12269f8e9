#include "tools/report/csv_export.hpp"

#include "common/cdr.hpp"
#include "common/msg_fields.hpp"
#include "common/msg_names.hpp"
#include "common/topics.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <type_traits>

namespace swiftlet::report {

namespace {

// A flattened sample: column names and values side by side, so the header of a type is the names
// of any one of its rows.
struct Row {
  std::vector<std::string> names;
  std::vector<std::string> values;
  void add(const std::string& name, std::string value) {
    names.push_back(name);
    values.push_back(std::move(value));
  }
};

std::string u64(std::uint64_t x) { return std::to_string(x); }

void put(Row& r, const std::string& n, double x) { r.add(n, format_double(x)); }
void put(Row& r, const std::string& n, std::uint64_t x) { r.add(n, u64(x)); }
void put(Row& r, const std::string& n, std::uint32_t x) { r.add(n, u64(x)); }
void put(Row& r, const std::string& n, bool x) { r.add(n, x ? "1" : "0"); }
template <std::size_t N>
void put(Row& r, const std::string& n, const std::array<double, N>& a) {
  for (std::size_t i = 0; i < N; ++i) put(r, n + "_" + std::to_string(i), a[i]);
}
template <std::size_t N>
void put(Row& r, const std::string& n, const eprosima::fastrtps::fixed_string<N>& s) {
  r.add(n, s.to_string());
}

template <class E>
struct is_fixed_string : std::false_type {};
template <std::size_t N>
struct is_fixed_string<eprosima::fastrtps::fixed_string<N>> : std::true_type {};

struct Context {
  bool lockstep = true;
  // Child tables by field name; null inside an element (no child tables of child tables).
  std::map<std::string, std::vector<Row>>* children = nullptr;
  // Only the header is wanted: an empty sequence still gives its child table a header row.
  bool header = false;
};

void child(const Context& c, const std::string& field, std::uint64_t seq, std::uint64_t stamp_ns, std::size_t index,
           Row element) {
  if (!c.children) return;
  Row r;
  put(r, "parent_seq", seq);
  put(r, "parent_stamp_ns", stamp_ns);
  put(r, "index", std::uint64_t{index});
  r.names.insert(r.names.end(), element.names.begin(), element.names.end());
  r.values.insert(r.values.end(), element.values.begin(), element.values.end());
  (*c.children)[field].push_back(std::move(r));
}

// Flattens a sample into a row, as a visitor of common/msg_fields.hpp; a sequence becomes a
// count column here and one row per element in its child table.
class Flatten {
 public:
  Flatten(Row& row, const Context& c, std::uint64_t seq, std::uint64_t stamp_ns)
      : row_(row), c_(c), seq_(seq), stamp_ns_(stamp_ns) {}

  template <class X>
  void operator()(const Field& f, const X& value) {
    if (f.wall_clock && c_.lockstep) return;
    if constexpr (std::is_enum_v<X>) {
      row_.add(f.name, enum_name(value));
    } else {
      put(row_, f.name, value);
    }
  }
  void operator()(const Field& f, char value) {
    // ' ' (GuidanceStatus: no critical axis) is kept as is; a NUL would end the CSV cell early,
    // so it becomes empty.
    row_.add(f.name, value == '\0' ? std::string() : std::string(1, value));
  }
  template <class E>
  void operator()(const Field& f, const std::vector<E>& items) {
    put(row_, std::string(f.name) + "_count", std::uint64_t{items.size()});
    if (c_.header && items.empty()) return element(f.name, 0, E{});
    for (std::size_t i = 0; i < items.size(); ++i) element(f.name, i, items[i]);
  }

 private:
  template <class E>
  void element(const char* field, std::size_t index, const E& item) {
    Row e;
    if constexpr (std::is_class_v<E> && !is_fixed_string<E>::value) {
      const Context inner{c_.lockstep, nullptr, c_.header};
      Flatten nested(e, inner, seq_, stamp_ns_);
      visit_fields(item, nested);
    } else {
      put(e, "value", item);
    }
    child(c_, field, seq_, stamp_ns_, index, std::move(e));
  }

  Row& row_;
  const Context& c_;
  std::uint64_t seq_;
  std::uint64_t stamp_ns_;
};

template <class T>
void flatten(const T& m, Row& r, const Context& c) {
  Flatten f(r, c, m.seq(), m.stamp_ns());
  visit_fields(m, f);
}

template <class T>
void export_topic(const recorder::Recording& rec, const std::string& topic, bool lockstep, std::vector<CsvTable>& out,
                  std::uint64_t& bad) {
  const std::string stem = topic_file_stem(topic);
  std::map<std::string, std::vector<Row>> header_children;
  Row header;
  if (lockstep) header.add("recv_ns", "");
  flatten(T{}, header, Context{lockstep, &header_children, true});

  CsvTable main{stem + ".csv", header.names, {}};
  std::map<std::string, std::vector<Row>> children;
  const Context c{lockstep, &children, false};
  rec.for_each(topic, [&](const recorder::RawSample& raw) {
    T m;
    if (!deserialize(raw.data, m)) {
      ++bad;
      return;
    }
    Row r;
    if (lockstep) put(r, "recv_ns", static_cast<std::uint64_t>(raw.recv_ns));
    flatten(m, r, c);
    main.rows.push_back(std::move(r.values));
  });
  out.push_back(std::move(main));
  for (const auto& [field, rows] : header_children) {
    CsvTable t{stem + "_" + field + ".csv", rows.front().names, {}};
    for (const auto& r : children[field]) t.rows.push_back(r.values);
    out.push_back(std::move(t));
  }
}

bool needs_quotes(const std::string& s) {
  return s.find_first_of(",\"\n\r") != std::string::npos || (!s.empty() && (s.front() == ' ' || s.back() == ' '));
}

void write_cell(std::string& out, const std::string& s) {
  if (!needs_quotes(s)) {
    out += s;
    return;
  }
  out += '"';
  for (char ch : s) {
    if (ch == '"') out += '"';
    out += ch;
  }
  out += '"';
}

}  // namespace

std::string topic_file_stem(const std::string& topic) {
  std::string s = topic;
  for (char& ch : s) {
    if (ch == '/') ch = '_';
  }
  return s;
}

std::string format_double(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string to_csv(const CsvTable& table) {
  std::string out;
  auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i) out += ',';
      write_cell(out, cells[i]);
    }
    out += '\n';
  };
  line(table.header);
  for (const auto& r : table.rows) line(r);
  return out;
}

std::vector<CsvTable> export_tables(const recorder::Recording& rec, bool lockstep, ExportResult* result) {
  std::vector<CsvTable> out;
  std::uint64_t bad = 0;
  std::vector<std::string> skipped;
  using Exporter = void (*)(const recorder::Recording&, const std::string&, bool, std::vector<CsvTable>&, std::uint64_t&);
  std::map<std::string, Exporter> exporters;
  topics::for_each([&](const auto& t) {
    using T = typename std::decay_t<decltype(t)>::type;
    exporters[TypeSupportOf<T>::name] = &export_topic<T>;
  });
  for (const auto& [topic, type] : rec.topics()) {
    const auto it = exporters.find(type);
    if (it == exporters.end()) {
      skipped.push_back(topic + " (" + type + ")");
      continue;
    }
    it->second(rec, topic, lockstep, out, bad);
  }
  if (result) {
    result->undecodable = bad;
    result->skipped_topics = skipped;
    result->files.clear();
    for (const auto& t : out) result->files.push_back(t.file);
  }
  return out;
}

ExportResult export_csv(const recorder::Recording& rec, const std::string& out_dir) {
  const auto meta = rec.meta();
  const auto mode = meta.find("mode");
  const bool lockstep = mode != meta.end() && mode->second == "lockstep";
  ExportResult result;
  const auto tables = export_tables(rec, lockstep, &result);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create the output folder: " + ec.message());
  for (const auto& t : tables) {
    const std::string path = out_dir + "/" + t.file;
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error(path + ": cannot write");
    f << to_csv(t);
    if (!f) throw std::runtime_error(path + ": write failed");
  }
  return result;
}

}  // namespace swiftlet::report
