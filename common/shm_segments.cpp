#include "common/shm_segments.hpp"

#include <sys/statvfs.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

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

std::string shm_space_error(std::uint64_t need_bytes, const std::string& dir) {
  struct statvfs st{};
  if (statvfs(dir.c_str(), &st) != 0) {
    return dir + " is missing: Fast DDS keeps its shared-memory transport and data-sharing pools there; mount a " +
           "tmpfs of at least " + std::to_string(need_bytes >> 20) + " MB on it (mount -t tmpfs -o size=2g tmpfs " +
           dir + "), or run with --compose, which needs none";
  }
  const std::uint64_t free_bytes = static_cast<std::uint64_t>(st.f_bavail) * st.f_frsize;
  if (free_bytes >= need_bytes) return {};
  std::ostringstream m;
  m << dir << " has " << (free_bytes >> 20) << " MB free and a launch of separate processes needs about "
    << (need_bytes >> 20) << " MB there (Fast DDS data-sharing pools; past the mount's size a process dies by "
    << "SIGBUS): grow it (mount -o remount,size=2g " << dir << "; in Docker, --shm-size=2g), end other "
    << "launches, or run with --compose, which needs none";
  return m.str();
}

}  // namespace swiftlet
