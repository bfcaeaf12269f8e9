#include "common/gettid_cache.hpp"

#include <dlfcn.h>
#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstdarg>

namespace {

using SyscallFn = long (*)(long, ...);

SyscallFn libc_syscall() {
  static const SyscallFn fn = reinterpret_cast<SyscallFn>(dlsym(RTLD_NEXT, "syscall"));
  return fn;
}

thread_local long cached_tid = 0;

void forget_tid_in_child() { cached_tid = 0; }

// Registered before main(): a fork afterwards gives its child's thread a new id.
const int registered = pthread_atfork(nullptr, nullptr, forget_tid_in_child);

}  // namespace

extern "C" long syscall(long number, ...) {
  if (number == SYS_gettid) {
    if (cached_tid == 0) cached_tid = libc_syscall()(SYS_gettid);
    return cached_tid;
  }
  // Every Linux system call takes at most six word-sized arguments; reading all six is what the
  // C library's own syscall() does with its registers.
  va_list ap;
  va_start(ap, number);
  long a[6];
  for (long& x : a) x = va_arg(ap, long);
  va_end(ap);
  return libc_syscall()(number, a[0], a[1], a[2], a[3], a[4], a[5]);
}

namespace swiftlet {

bool gettid_cache_active() {
  (void)registered;
  return dlsym(RTLD_DEFAULT, "syscall") == reinterpret_cast<void*>(&::syscall);
}

}  // namespace swiftlet
