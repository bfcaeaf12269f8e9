#pragma once
// The fields of every topic type: visit_fields(sample, v) calls v for each field in IDL order, by
// its IDL name. The functions are generated from idl/swiftlet/*.idl at build time
// (idl/msg_fields.cmake), so a field added to an IDL reaches `topic echo`, the CSV export and any
// other walker of a sample without an edit here. Reading only: no DDS calls, no formatting (each
// user formats its own way).
//
// A visitor v has `template <class X> void operator()(const Field&, const X& value)`. X is what
// the generated accessor returns: std::uint64_t, std::uint32_t, double, bool, char, an enum,
// std::array<double, N>, eprosima::fastrtps::fixed_string<N>, or std::vector<E> for a sequence,
// whose elements E (a struct, with its own visit_fields, or a fixed_string) the visitor walks.

#include "common/messages.hpp"

namespace swiftlet {

/// What a field is, besides its value.
struct Field {
  const char* name;                       // the IDL name
  /// Its IDL comment says "wall time": it differs between identical lockstep runs, so exports
  /// meant to be compared leave it out.
  bool wall_clock = false;
};

inline constexpr bool kWallClock = true;

}  // namespace swiftlet

#include "swiftlet/msg/msg_fields.hpp"
