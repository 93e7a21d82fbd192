// See thread_id_cache.hpp for why this exists.
#include "skylink/tidcache/thread_id_cache.hpp"

#if defined(__x86_64__) || defined(__aarch64__)

#include <dlfcn.h>
#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstdarg>
#include <cstdlib>
#include <cstring>

namespace skylink::tidcache {
namespace {

using SyscallFn = long (*)(long, ...);

// Written once by start_thread_id_cache() before any other code of the program runs and
// before any second thread exists, only read afterwards. Plain zero-initialised globals on
// purpose: a function-local static would take the C++ initialisation guard, whose wait is
// itself a syscall(SYS_futex) and so re-enters this file.
SyscallFn next_syscall = nullptr;
bool cache_enabled = false;

// A trivial type with a constant initialiser: no guard and no initialisation on first use.
// 0 = not asked yet (the kernel never gives a thread the id 0).
thread_local long cached_tid = 0;

constexpr char kOffVariable[] = "SKYLINK_NO_TID_CACHE=";
constexpr char kNoNextSyscall[] =
    "skylink_tid_cache: dlsym(RTLD_NEXT, \"syscall\") found no C library syscall after this "
    "program's; it needs a dynamically linked C library\n";

// The child of a fork keeps the forking thread's variables but is a new thread.
void forget_thread_id_in_child() {
  cached_tid = 0;
}

// SKYLINK_NO_TID_CACHE set to anything but "" or "0". Read from `envp`: at .preinit_array
// time the C library has not set up getenv() yet (it returns null for every name).
bool disabled_by(char** envp) {
  if (envp == nullptr) return false;
  for (char** e = envp; *e != nullptr; ++e) {
    if (std::strncmp(*e, kOffVariable, sizeof kOffVariable - 1) != 0) continue;
    const char* value = *e + (sizeof kOffVariable - 1);
    return value[0] != '\0' && std::strcmp(value, "0") != 0;
  }
  return false;
}

void start_thread_id_cache(int /*argc*/, char** /*argv*/, char** envp) {
  // RTLD_NEXT: the first definition after this program's own, the C library's.
  next_syscall = reinterpret_cast<SyscallFn>(dlsym(RTLD_NEXT, "syscall"));
  if (next_syscall == nullptr) {
    // Only without a dynamic C library (a static link). Then no system call could be
    // forwarded, libstdc++'s futex waits included: stop at once, saying why, instead of
    // failing later where nobody would look here.
    [[maybe_unused]] const ssize_t written =
        write(STDERR_FILENO, kNoNextSyscall, sizeof kNoNextSyscall - 1);
    std::abort();
  }
  if (disabled_by(envp)) return;
  // Without the reset a forked child would report its parent thread's id: then no cache.
  if (pthread_atfork(nullptr, nullptr, forget_thread_id_in_child) != 0) return;
  cache_enabled = true;
}

// .preinit_array: the dynamic linker runs these before the initialisers of every shared
// library and of the program itself, so no start-up code (libstdc++'s, Fast DDS's, static
// constructors) can call syscall() before the forward is resolved. A constructor function
// would run after the libraries' initialisers. Executables only: shared libraries have no
// .preinit_array.
using StartFn = void (*)(int argc, char** argv, char** envp);
[[gnu::section(".preinit_array"), gnu::used]] StartFn run_at_start = start_thread_id_cache;

}  // namespace

bool thread_id_cache_enabled() noexcept {
  return cache_enabled;
}

}  // namespace skylink::tidcache

// Interposes the C library's syscall(2) for this program and every library it loads.
//
// SYS_gettid: the calling thread's id from the cache, filled on the thread's first call by
// glibc's gettid(), which makes the system call itself, not through syscall().
//
// Every other number goes to the C library's syscall with six `long` arguments. The callee
// cannot know how many arguments the caller passed, and does not need to: the kernel takes
// at most six, in registers, and glibc's own syscall() (sysdeps/unix/sysv/linux/x86_64/
// syscall.S and aarch64/syscall.S) always moves all six into the kernel's argument registers
// whatever the caller gave: on x86-64 rsi, rdx, rcx, r8, r9 and the stack slot above the
// return address, on aarch64 x1-x6. va_arg(args, long) six times reads exactly those
// registers and that slot, and every syscall argument (an integer or a pointer) travels in
// one full register on both ABIs. So a call with fewer arguments passes the same unused
// values the C library would pass (the kernel ignores them for that system call), and a call
// with more than six loses the extra ones, as with the C library: no system call has a
// seventh. The return value and errno are the C library's.
extern "C" long syscall(long number, ...) noexcept {
  using namespace skylink::tidcache;
  if (number == SYS_gettid && cache_enabled) {
    if (cached_tid == 0) cached_tid = gettid();
    return cached_tid;
  }
  if (next_syscall == nullptr) {
    // Unreachable in a started program (start_thread_id_cache aborts when dlsym fails); here
    // so that no path ever calls through a null pointer.
    errno = ENOSYS;
    return -1;
  }
  va_list args;
  va_start(args, number);
  long a[6];
  for (long& arg : a) arg = va_arg(args, long);
  va_end(args);
  return next_syscall(number, a[0], a[1], a[2], a[3], a[4], a[5]);
}

#else  // neither x86-64 nor aarch64

// syscall(2)'s argument convention is not checked here for this architecture (see the
// comment on syscall above): no interposition, SYS_gettid reaches the kernel every time.
bool skylink::tidcache::thread_id_cache_enabled() noexcept {
  return false;
}

#endif
