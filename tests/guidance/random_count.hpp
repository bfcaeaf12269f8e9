#pragma once
// Case count of the seeded randomized suites: SWIFTLET_RANDOM_COUNT, else the default.
// How many cases, never their seeds: the suites stay deterministic.

#include <cstdlib>
#include <string>

namespace swiftlet::guidance::test {

inline int random_count(int fallback = 3000) {
  const char* env = std::getenv("SWIFTLET_RANDOM_COUNT");
  if (!env || !*env) return fallback;
  const int n = std::atoi(env);
  return n > 0 ? n : fallback;
}

}  // namespace swiftlet::guidance::test
