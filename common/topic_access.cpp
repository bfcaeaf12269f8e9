#include "common/topic_access.hpp"

#include "common/topics.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace swiftlet {

namespace {

// "*" names every process of a run, which the operator is not: it is granted by name.
bool grants(const char* list, const std::string& kind) {
  std::istringstream words(list);
  for (std::string w; words >> w;) {
    if (w == kind || (w == "*" && kind != "operator")) return true;
  }
  return false;
}

}  // namespace

bool is_process_kind(const std::string& kind) {
  return std::any_of(std::begin(kProcessKinds), std::end(kProcessKinds), [&](const char* k) { return kind == k; });
}

TopicAccess topic_access(const std::string& kind, const std::string& instance) {
  if (!is_process_kind(kind)) {
    std::string allowed;
    for (const char* k : kProcessKinds) allowed += std::string(allowed.empty() ? "" : ", ") + k;
    throw std::invalid_argument("'" + kind + "' is no kind of process; allowed: " + allowed);
  }
  TopicAccess a;
  topics::for_each([&](const auto& t) {
    const bool health = std::string_view(t.name) == topics::kHealth.name;
    if (grants(t.may_write, kind)) a.publish.push_back(health ? topics::health(instance) : t.name);
    if (grants(t.may_read, kind)) a.subscribe.push_back(health ? topics::health("*") : t.name);
  });
  return a;
}

}  // namespace swiftlet
