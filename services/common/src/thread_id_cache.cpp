// See thread_id_cache.hpp for why this exists.
#include "skylink/dds/thread_id_cache.hpp"

#include <dlfcn.h>
#include <pthread.h>
#include <sys/syscall.h>

#include <cstdarg>
#include <cstdlib>
#include <cstring>

namespace skylink::dds {
namespace {

using SyscallFn = long (*)(long, ...);

SyscallFn libc_syscall() {
  // The next definition after this program's own: the C library's.
  static const auto next = reinterpret_cast<SyscallFn>(dlsym(RTLD_NEXT, "syscall"));
  return next;
}

thread_local long cached_tid = 0;

}  // namespace

bool thread_id_cache_enabled() {
  static const bool enabled = [] {
    const char* off = std::getenv("SKYLINK_NO_TID_CACHE");
    if (off != nullptr && std::strcmp(off, "0") != 0 && off[0] != '\0') return false;
    // The child of a fork keeps the forking thread's variables but has a new id.
    pthread_atfork(nullptr, nullptr, [] { cached_tid = 0; });
    return true;
  }();
  return enabled;
}

}  // namespace skylink::dds

// Interposes the C library's syscall(2) for this program and the libraries it loads. glibc's
// syscall passes six argument registers on whatever the caller gave, so forwarding six longs
// is what it does itself.
extern "C" long syscall(long number, ...) noexcept {
  using namespace skylink::dds;
  if (number == SYS_gettid && thread_id_cache_enabled()) {
    if (cached_tid == 0) cached_tid = libc_syscall()(SYS_gettid);
    return cached_tid;
  }
  va_list args;
  va_start(args, number);
  long a[6];
  for (long& arg : a) arg = va_arg(args, long);
  va_end(args);
  return libc_syscall()(number, a[0], a[1], a[2], a[3], a[4], a[5]);
}
