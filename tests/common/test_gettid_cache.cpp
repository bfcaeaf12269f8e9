// The syscall() every swiftlet executable carries (common/gettid_cache.hpp) answers SYS_gettid
// from a cache that must be right in every thread and in a child after fork, and passes every
// other call through.
#include "common/gettid_cache.hpp"

#include <gtest/gtest.h>

#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <thread>
#include <vector>

namespace {

long cached_tid() { return syscall(SYS_gettid); }

TEST(GettidCache, IsTheSyscallThisExecutableUses) { EXPECT_TRUE(swiftlet::gettid_cache_active()); }

TEST(GettidCache, AnswersEachThreadWithItsOwnId) {
  EXPECT_EQ(cached_tid(), gettid());
  EXPECT_EQ(cached_tid(), gettid());  // from the cache now
  std::vector<long> seen(4), truth(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&, i] {
      seen[i] = cached_tid();
      truth[i] = gettid();
    });
  }
  for (auto& t : threads) t.join();
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(seen[i], truth[i]);
    EXPECT_NE(seen[i], cached_tid());
  }
}

TEST(GettidCache, ForgetsTheParentsIdAfterFork) {
  ASSERT_EQ(cached_tid(), gettid());  // cached in the parent
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(cached_tid() == getpid() && cached_tid() == gettid() ? 0 : 1);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the child saw its parent's thread id";
}

TEST(GettidCache, PassesOtherCallsThrough) {
  EXPECT_EQ(syscall(SYS_getpid), getpid());
  char buf[8] = {};
  EXPECT_EQ(syscall(SYS_write, -1, buf, sizeof buf), -1);  // an error comes back as from the C library
  EXPECT_EQ(errno, EBADF);
}

}  // namespace
