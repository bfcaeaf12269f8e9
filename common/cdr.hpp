#pragma once
// Topic samples to and from the CDR bytes Fast DDS puts on the wire (recording and replay).
// Bytes only: it creates no participant and touches no topic.

#include "common/messages.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>
#include <stdexcept>
#include <vector>

namespace swiftlet {

template <class T>
std::vector<unsigned char> serialize(const T& sample) {
  typename TypeSupportOf<T>::type support;
  T& s = const_cast<T&>(sample);  // the Fast DDS 2.9 API takes void*
  eprosima::fastrtps::rtps::SerializedPayload_t payload(support.getSerializedSizeProvider(&s)());
  if (!support.serialize(&s, &payload)) throw std::runtime_error(std::string("cannot serialize ") + TypeSupportOf<T>::name);
  return {payload.data, payload.data + payload.length};
}

/// False when the bytes are not a sample of T.
template <class T>
bool deserialize(const std::vector<unsigned char>& bytes, T& out) {
  typename TypeSupportOf<T>::type support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  if (!bytes.empty()) std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  try {
    return support.deserialize(&payload, &out);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace swiftlet
