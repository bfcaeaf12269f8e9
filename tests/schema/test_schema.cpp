// Every field of every topic type, as the IDL files themselves declare it (parsed here, not
// listed by hand), appears in `swiftlet topic echo`'s YAML and in the CSV export's header; every
// IDL type with a stamp is a topic of the registry (common/topics.hpp).
#include "common/topics.hpp"
#include "components/recorder/recording.hpp"
#include "tools/report/csv_export.hpp"
#include "tools/topic/echo_yaml.hpp"
#include "tools/topic/topic_types.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace swiftlet {
namespace {

namespace fs = std::filesystem;

// One field as the IDL declares it.
struct IdlField {
  std::string name;
  std::string type;          // as written: "double", "string<31>", "sequence<Waypoint, 64>", ...
  int array_size = 0;        // N of `name[N]`; 0 for none
  std::string element;       // a sequence's element type ("Waypoint", "string<32>"); empty for none
  bool wall_clock = false;   // its comment says "wall time"
};

using IdlStructs = std::map<std::string, std::vector<IdlField>>;

IdlStructs read_idl_structs() {
  static const std::regex struct_open(R"(^\s*struct\s+(\w+)\s*\{)");
  static const std::regex struct_close(R"(^\s*\}\s*;)");
  static const std::regex field(R"(^\s*([A-Za-z][^;/]*?)\s+(\w+)\s*(\[\s*(\d+)\s*\])?\s*;(.*)$)");
  static const std::regex sequence(R"(^sequence\s*<\s*(.+?)\s*,\s*\d+\s*>$)");
  IdlStructs out;
  const fs::path dir = fs::path(SWIFTLET_SOURCE_DIR) / "idl" / "swiftlet";
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".idl") continue;
    std::ifstream in(entry.path());
    std::string current;
    for (std::string line; std::getline(in, line);) {
      std::smatch m;
      if (std::regex_search(line, m, struct_open)) {
        current = m[1];
        out[current];
      } else if (!current.empty() && std::regex_search(line, struct_close)) {
        current.clear();
      } else if (!current.empty() && std::regex_match(line, m, field)) {
        IdlField f{m[2], m[1], m[4].matched ? std::stoi(m[4]) : 0, "", m[5].str().find("wall time") != std::string::npos};
        std::smatch s;
        if (std::regex_match(f.type, s, sequence)) f.element = s[1];
        out[current].push_back(f);
      }
    }
  }
  return out;
}

const IdlStructs& idl() {
  static const IdlStructs structs = read_idl_structs();
  return structs;
}

bool is_struct(const std::string& type) { return idl().count(type) > 0; }

// The columns a field gives in a CSV header (its own table).
std::vector<std::string> csv_columns(const IdlField& f) {
  if (!f.element.empty()) return {f.name + "_count"};
  if (f.array_size == 0) return {f.name};
  std::vector<std::string> cols;
  for (int i = 0; i < f.array_size; ++i) cols.push_back(f.name + "_" + std::to_string(i));
  return cols;
}

// Gives every sequence of a sample one element, so that the elements' fields are printed too.
struct GrowSequences {
  template <class X>
  void operator()(const Field&, const X&) {}
  template <class E>
  void operator()(const Field&, const std::vector<E>& items) {
    // The sample walked is the test's own non-const object.
    auto& grown = const_cast<std::vector<E>&>(items);
    if (grown.empty()) grown.resize(1);
  }
};

template <class T>
std::string type_name() {
  return tools::type_name_of<T>();
}

TEST(Schema, TheIdlFilesParse) {
  // A parser that found nothing would let every check below pass.
  ASSERT_GE(idl().size(), 15u);
  ASSERT_TRUE(idl().count("StateEstimate"));
  EXPECT_GE(idl().at("StateEstimate").size(), 12u);
  EXPECT_EQ(idl().at("Flightplan").back().element, "Waypoint");
}

TEST(Schema, EveryStampedIdlTypeIsARegistryTopic) {
  std::set<std::string> registered;
  topics::for_each([&](const auto& t) { registered.insert(type_name<typename std::decay_t<decltype(t)>::type>()); });
  for (const auto& [name, fields] : idl()) {
    const bool stamped = std::any_of(fields.begin(), fields.end(), [](const IdlField& f) { return f.name == "stamp_ns"; });
    if (stamped) {
      EXPECT_TRUE(registered.count(name)) << name << " has a stamp_ns but no entry in common/topics.hpp";
    }
  }
}

TEST(Schema, EveryIdlFieldIsInTopicEcho) {
  topics::for_each([](const auto& t) {
    using T = typename std::decay_t<decltype(t)>::type;
    const std::string type = type_name<T>();
    ASSERT_TRUE(idl().count(type)) << type;
    T sample{};
    GrowSequences grow;
    visit_fields(sample, grow);
    const std::string yaml = tools::to_yaml(sample);
    for (const auto& f : idl().at(type)) {
      EXPECT_TRUE(std::regex_search(yaml, std::regex("(^|\n)" + f.name + ":( |\n)"))) << type << "." << f.name << "\n"
                                                                                     << yaml;
      if (!is_struct(f.element)) continue;
      for (const auto& e : idl().at(f.element)) {
        EXPECT_TRUE(std::regex_search(yaml, std::regex("\n(  - |    )" + e.name + ": ")))
            << type << "." << f.name << "[]." << e.name << "\n"
            << yaml;
      }
    }
  });
}

// The CSV tables of a recording with every registry topic and no sample.
std::vector<report::CsvTable> empty_export(bool lockstep) {
  const fs::path dir = fs::path(SWIFTLET_TEST_TMP) / (lockstep ? "lockstep" : "realtime");
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    recorder::Recording rec((dir / "recording.sqlite").string(), recorder::Recording::Mode::ReadWrite);
    topics::for_each([&](const auto& t) {
      using T = typename std::decay_t<decltype(t)>::type;
      const std::string name = std::is_same_v<T, msg::Health> ? topics::health("plant") : std::string(t.name);
      rec.add_topic(name, TypeSupportOf<T>::name);
    });
  }
  recorder::Recording rec((dir / "recording.sqlite").string(), recorder::Recording::Mode::ReadOnly);
  report::ExportResult r;
  auto tables = report::export_tables(rec, lockstep, &r);
  EXPECT_TRUE(r.skipped_topics.empty()) << r.skipped_topics.front();
  return tables;
}

const std::vector<std::string>* header_of(const std::vector<report::CsvTable>& tables, const std::string& file) {
  for (const auto& t : tables) {
    if (t.file == file) return &t.header;
  }
  return nullptr;
}

bool has(const std::vector<std::string>& header, const std::string& column) {
  return std::find(header.begin(), header.end(), column) != header.end();
}

TEST(Schema, EveryIdlFieldIsInTheCsvHeader) {
  for (const bool lockstep : {false, true}) {
    const auto tables = empty_export(lockstep);
    topics::for_each([&](const auto& t) {
      using T = typename std::decay_t<decltype(t)>::type;
      const std::string type = type_name<T>();
      const std::string topic = std::is_same_v<T, msg::Health> ? topics::health("plant") : std::string(t.name);
      const std::string stem = report::topic_file_stem(topic);
      const auto* header = header_of(tables, stem + ".csv");
      ASSERT_NE(header, nullptr) << stem << ".csv";
      for (const auto& f : idl().at(type)) {
        // A wall-clock field is left out of a lockstep export, and only there (csv_export.hpp).
        const bool expected = !(lockstep && f.wall_clock);
        for (const auto& col : csv_columns(f)) {
          EXPECT_EQ(has(*header, col), expected) << stem << ".csv: " << col << (lockstep ? " (lockstep)" : "");
        }
        if (f.element.empty()) continue;
        const auto* child = header_of(tables, stem + "_" + f.name + ".csv");
        ASSERT_NE(child, nullptr) << stem << "_" << f.name << ".csv";
        for (const char* key : {"parent_seq", "parent_stamp_ns", "index"}) EXPECT_TRUE(has(*child, key)) << key;
        if (!is_struct(f.element)) {
          EXPECT_TRUE(has(*child, "value")) << stem << "_" << f.name << ".csv";
          continue;
        }
        for (const auto& e : idl().at(f.element)) {
          for (const auto& col : csv_columns(e)) EXPECT_TRUE(has(*child, col)) << stem << "_" << f.name << ".csv: " << col;
        }
      }
    });
  }
}

}  // namespace
}  // namespace swiftlet
