// Debian 12's Fast DDS 2.9 is built without NDEBUG, so its reader-side WriterProxy asserts
// on every received DATA and HEARTBEAT that the calling thread owns the reader's mutex, and
// each assert asks the kernel for the thread id: syscall(SYS_gettid), about 140 system calls
// per flown segment (docs/performance.md, "gettid cache").
//
// The object library skylink_tid_cache defines `syscall` in the programs that link it by
// name (skylink-netsvc, skylink-agent, skylink-stress) and answers SYS_gettid from a
// per-thread cache; every other call goes to the C library's syscall unchanged. The id it
// returns is the kernel's own, so the asserts keep their meaning. A child of fork() drops
// the cache; a child of vfork() or of a bare clone() would not, and must not ask before it
// calls exec (glibc's posix_spawn child does not ask).
//
// SKYLINK_NO_TID_CACHE set to anything but "" or "0" in the environment at start-up turns
// the cache off, to measure the difference. Only on x86-64 and aarch64, whose syscall(2)
// convention thread_id_cache.cpp relies on; elsewhere nothing is interposed.
#pragma once

namespace skylink::tidcache {

// Whether SYS_gettid is answered from the cache in this process: false with
// SKYLINK_NO_TID_CACHE set and on other architectures.
bool thread_id_cache_enabled() noexcept;

}  // namespace skylink::tidcache
