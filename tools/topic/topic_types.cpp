#include "tools/topic/topic_types.hpp"

namespace swiftlet::tools {

namespace {

template <class T>
KnownTopic row(const Topic<T>& t) {
  return {t.name, type_name_of<T>(), t.reader_profile, t.profile, t.writers, t.readers};
}

}  // namespace

const std::vector<KnownTopic>& known_topics() {
  static const std::vector<KnownTopic> table = [] {
    std::vector<KnownTopic> rows;
    topics::for_each([&](const auto& t) {
      if (std::string(t.name) != topics::kHealth.name) rows.push_back(row(t));
    });
    return rows;
  }();
  return table;
}

const KnownTopic* find_topic(const std::string& topic) {
  for (const auto& t : known_topics()) {
    if (t.name == topic) return &t;
  }
  static const std::string suffix = "/health";
  if (topic.size() > suffix.size() && topic.compare(topic.size() - suffix.size(), suffix.size(), suffix) == 0) {
    // One row per component would need the component list; every NAME/health shares this one.
    static const KnownTopic health = row(topics::kHealth);
    return &health;
  }
  return nullptr;
}

std::string known_topic_names() {
  std::string s;
  for (const auto& t : known_topics()) s += t.name + ", ";
  return s + topics::kHealth.name;
}

std::string short_type_name(const std::string& type_name) {
  static const std::string prefix = "swiftlet::msg::";
  if (type_name.rfind(prefix, 0) == 0) return type_name.substr(prefix.size());
  return type_name;
}

}  // namespace swiftlet::tools
