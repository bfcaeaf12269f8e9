#include "common/shm_segments.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <optional>

namespace swiftlet {

namespace {

constexpr const char* kPrefix = "fast_datasharing_";

// The 12 bytes of "01.0f.78.fd.e4.2a.1a.26.04.00.00.00_..."; nullopt for any other name.
std::optional<std::array<unsigned, 12>> guid_prefix_of(const std::string& name) {
  const std::string p(kPrefix);
  if (name.compare(0, p.size(), p) != 0) return std::nullopt;
  std::array<unsigned, 12> b{};
  int used = 0;
  const int n = std::sscanf(name.c_str() + p.size(), "%2x.%2x.%2x.%2x.%2x.%2x.%2x.%2x.%2x.%2x.%2x.%2x_%n", &b[0], &b[1],
                            &b[2], &b[3], &b[4], &b[5], &b[6], &b[7], &b[8], &b[9], &b[10], &b[11], &used);
  if (n != 12 || used == 0) return std::nullopt;
  return b;
}

}  // namespace

std::size_t remove_data_sharing_segments(pid_t pid, int participant_id, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::size_t removed = 0;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const auto b = guid_prefix_of(entry.path().filename().string());
    if (!b) continue;
    const bool eprosima = (*b)[0] == 0x01 && (*b)[1] == 0x0f;
    const unsigned pid16 = (*b)[4] | ((*b)[5] << 8);
    const unsigned id = (*b)[8] | ((*b)[9] << 8) | ((*b)[10] << 16) | ((*b)[11] << 24);
    if (!eprosima || pid16 != (static_cast<unsigned>(pid) & 0xffffu) || id != static_cast<unsigned>(participant_id)) {
      continue;
    }
    if (fs::remove(entry.path(), ec)) ++removed;
  }
  return removed;
}

}  // namespace swiftlet
