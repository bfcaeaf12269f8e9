// The fuzz loop of natnet_fuzz.hpp as a plain executable, built with AddressSanitizer and
// UndefinedBehaviorSanitizer (tests/natnet/CMakeLists.txt): exit 0 when every case parsed or was
// refused without a sanitizer report and every Ok frame wrote back identically.
#include "tests/natnet/natnet_fuzz.hpp"

#include <chrono>
#include <cstdio>

int main() {
  const std::uint64_t cases = swiftlet::natnet::fuzz::case_count(200000);
  const auto t0 = std::chrono::steady_clock::now();
  const auto t = swiftlet::natnet::fuzz::run(cases, 20261218);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("natnet fuzz (sanitized): %llu cases in %.2f s, %llu ok, %llu refused, %llu rewrite mismatches, "
              "%llu poses, %llu bad poses\n",
              static_cast<unsigned long long>(t.cases), s, static_cast<unsigned long long>(t.ok),
              static_cast<unsigned long long>(t.refused), static_cast<unsigned long long>(t.rewrite_mismatch),
              static_cast<unsigned long long>(t.poses), static_cast<unsigned long long>(t.bad_poses));
  return t.rewrite_mismatch == 0 && t.bad_poses == 0 && t.cases == cases ? 0 : 1;
}
