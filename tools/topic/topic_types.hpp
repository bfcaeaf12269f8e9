#pragma once
// The topics swiftlet knows, as rows for the topic tools (from the registry, common/topics.hpp),
// and a dispatch from a type name to the generated C++ type, so one template serves every topic
// tool.
// No participant here: tools/topic/monitor.hpp makes the readers.

#include "common/topics.hpp"

#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

namespace swiftlet::tools {

template <class... Ts>
struct TypeList {};

namespace detail {
template <class Tuple>
struct TypesOf;
template <class... Ts>
struct TypesOf<std::tuple<Topic<Ts>...>> {
  using type = TypeList<Ts...>;
};
}  // namespace detail

/// The type of every topic of the registry.
using TopicTypes = detail::TypesOf<std::remove_const_t<decltype(topics::kAll)>>::type;

/// One row of the registry with the type by its short name.
struct KnownTopic {
  std::string name;
  std::string type;              // without its module prefix ("GroundTruth")
  std::string profile;           // QoS profile of its readers: the one a tool's or recorder's reader takes
  std::string writer_profile;    // of its writers
  std::string writers;
  std::string readers;
};

/// The fixed topics of the registry; `NAME/health` (any NAME) is a Health topic besides these.
const std::vector<KnownTopic>& known_topics();

/// The row of topic, `NAME/health` included; nullptr when swiftlet does not know the topic.
const KnownTopic* find_topic(const std::string& topic);

/// "sim/truth, sensors/imu, ..., NAME/health": the allowed values for an error message.
std::string known_topic_names();

/// "swiftlet::msg::GroundTruth" -> "GroundTruth"; other names unchanged.
std::string short_type_name(const std::string& type_name);

/// Short name of T, as in the topics table ("GroundTruth").
template <class T>
std::string type_name_of() {
  return short_type_name(TypeSupportOf<T>::name);
}

namespace detail {
template <class F, class T, class... Rest>
bool dispatch(const std::string& type, F& f, TypeList<T, Rest...>) {
  if (type == type_name_of<T>()) {
    f(std::type_identity<T>{});
    return true;
  }
  if constexpr (sizeof...(Rest) > 0) {
    return dispatch(type, f, TypeList<Rest...>{});
  } else {
    return false;
  }
}
}  // namespace detail

/// Calls f(std::type_identity<T>{}) for the type of TopicTypes whose short name is type; false
/// when none is.
template <class F>
bool dispatch_type(const std::string& type, F&& f) {
  return detail::dispatch(type, f, TopicTypes{});
}

}  // namespace swiftlet::tools
