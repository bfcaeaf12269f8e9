#pragma once
// Fast DDS 2.9.1 as Debian builds it (without NDEBUG) asserts in every WriterProxy call that the
// reader's mutex is held by the calling thread, and asks the kernel for that thread's id with
// syscall(SYS_gettid): several times per sample on every reliable reader, and lockstep readers
// are all reliable. On this project's virtual machines a system call costs about a microsecond,
// and those calls were two thirds of the CPU time of a lockstep run in one process (perf). Every
// swiftlet executable therefore defines syscall() itself: SYS_gettid is answered from a
// per-thread cache (reset in the child after fork), every other call goes to the C library's.

namespace swiftlet {

/// True when this executable's syscall() is the caching one (it is in every executable that
/// links swiftlet_common); a process where it is not still works, only slower.
bool gettid_cache_active();

}  // namespace swiftlet
