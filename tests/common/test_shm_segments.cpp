// A killed participant's data-sharing segments are found by its pid and participant id.
#include "common/shm_segments.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace swiftlet {
namespace {

namespace fs = std::filesystem;

TEST(ShmSegments, RemovesOnlyThoseOfTheDeadParticipant) {
  const fs::path dir = fs::path(::testing::TempDir()) / "swiftlet_shm_segments";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // pid 10980 = 0x2ae4 (bytes e4.2a), participant id 4.
  const std::vector<std::string> dead = {"fast_datasharing_01.0f.78.fd.e4.2a.1a.26.04.00.00.00_0.0.2.3",
                                         "fast_datasharing_01.0f.78.fd.e4.2a.1a.26.04.00.00.00_0.0.10.4"};
  const std::vector<std::string> kept = {
      "fast_datasharing_01.0f.78.fd.e4.2a.1a.26.05.00.00.00_0.0.2.3",  // another participant id
      "fast_datasharing_01.0f.78.fd.e5.2a.1a.26.04.00.00.00_0.0.2.3",  // another pid
      "fast_datasharing_02.0f.78.fd.e4.2a.1a.26.04.00.00.00_0.0.2.3",  // not eProsima's
      "fast_datasharing_01.0f.78.fd.e4.2a.1a",                         // not a segment name
      "fastrtps_port31410",                                            // a shared-memory port
      "sem.fastrtps_port31410_mutex"};
  for (const auto& n : dead) std::ofstream(dir / n) << "x";
  for (const auto& n : kept) std::ofstream(dir / n) << "x";

  EXPECT_EQ(remove_data_sharing_segments(10980, 4, dir.string()), dead.size());
  for (const auto& n : dead) EXPECT_FALSE(fs::exists(dir / n)) << n;
  for (const auto& n : kept) EXPECT_TRUE(fs::exists(dir / n)) << n;
  // The pid is compared by its low 16 bits, as the GUID prefix holds it.
  std::ofstream(dir / dead[0]) << "x";
  EXPECT_EQ(remove_data_sharing_segments(10980 + 65536, 4, dir.string()), 1u);
  EXPECT_EQ(remove_data_sharing_segments(10980, 4, (dir / "missing").string()), 0u);
}

TEST(ShmSpace, EnoughFreeSpaceSaysNothing) {
  EXPECT_EQ(shm_space_error(1, ::testing::TempDir()), "");
}

TEST(ShmSpace, TooLittleNamesTheDirectoryTheSizesAndTheFix) {
  const std::string dir = ::testing::TempDir();
  const std::string e = shm_space_error(std::uint64_t{1} << 60, dir);  // an exbibyte: no disk has it free
  EXPECT_NE(e.find(dir + " has "), std::string::npos) << e;
  EXPECT_NE(e.find("needs about " + std::to_string((std::uint64_t{1} << 60) >> 20) + " MB"), std::string::npos) << e;
  EXPECT_NE(e.find("--shm-size"), std::string::npos) << e;
  EXPECT_NE(e.find("--compose"), std::string::npos) << e;
}

TEST(ShmSpace, AMissingDirectoryIsNamed) {
  const std::string e = shm_space_error(1, "/nonexistent/swiftlet-shm");
  EXPECT_NE(e.find("/nonexistent/swiftlet-shm is missing"), std::string::npos) << e;
}

}  // namespace
}  // namespace swiftlet
