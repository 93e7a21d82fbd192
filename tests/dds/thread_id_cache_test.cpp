// The gettid cache (dds/tidcache) interposes syscall(2): SYS_gettid must still give the
// kernel's id of the calling thread (on its very first call, from many threads at once, and
// in a forked child), every other call must reach the kernel with all six arguments and its
// errors unchanged, and SKYLINK_NO_TID_CACHE in the environment at start-up turns it off.
#include "skylink/tidcache/thread_id_cache.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <barrier>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace skylink::tidcache {
namespace {

constexpr char kSwitchedOffTest[] = "ThreadIdCache.IsOffWhenTheEnvironmentSaysSoAtStart";
constexpr int kSwitchedOffRan = 42;

// Through the interposed syscall(). The references below do not go through it: gettid(3)
// makes the system call itself, and /proc/thread-self names the calling thread.
long cached() {
  return syscall(SYS_gettid);
}

// The thread id in /proc/thread-self's target, "<pid>/task/<tid>"; -1 if unreadable.
long id_from_proc() {
  std::array<char, 64> target{};
  const ssize_t n = readlink("/proc/thread-self", target.data(), target.size() - 1);
  if (n <= 0) return -1;
  const char* slash = std::strrchr(target.data(), '/');
  return slash == nullptr ? -1 : std::strtol(slash + 1, nullptr, 10);
}

bool switched_off_in_environment() {
  const char* off = std::getenv("SKYLINK_NO_TID_CACHE");
  return off != nullptr && off[0] != '\0' && std::strcmp(off, "0") != 0;
}

TEST(ThreadIdCache, IsOnByDefault) {
  if (switched_off_in_environment()) GTEST_SKIP() << "SKYLINK_NO_TID_CACHE is set";
  EXPECT_TRUE(thread_id_cache_enabled());
}

TEST(ThreadIdCache, GivesTheKernelsIdOfEachThread) {
  EXPECT_EQ(cached(), gettid());
  EXPECT_EQ(cached(), gettid());  // second call: from the cache

  constexpr int kThreads = 4;
  std::array<long, kThreads> from_cache{};
  std::array<long, kThreads> from_kernel{};
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i) {
    threads.emplace_back([&, i] {
      const long first = cached();
      from_cache[static_cast<std::size_t>(i)] = cached();
      from_kernel[static_cast<std::size_t>(i)] = gettid();
      EXPECT_EQ(first, from_cache[static_cast<std::size_t>(i)]);
    });
  }
  for (std::thread& t : threads) t.join();
  const std::set<long> distinct(from_cache.begin(), from_cache.end());
  EXPECT_EQ(distinct.size(), static_cast<std::size_t>(kThreads));
  EXPECT_EQ(from_cache, from_kernel);
  EXPECT_EQ(distinct.count(gettid()), 0U);
}

// Each thread's first call into syscall() happens at the same moment as 63 others': nothing
// may be initialised lazily there (a C++ static-init guard waits with syscall(SYS_futex) and
// so would re-enter the interposer).
TEST(ThreadIdCache, ManyThreadsAskingForTheFirstTimeAtOnce) {
  constexpr int kThreads = 64;
  constexpr int kRounds = 8;
  for (int round = 0; round < kRounds; ++round) {
    std::barrier start(kThreads);
    std::array<long, kThreads> first{};
    std::array<long, kThreads> again{};
    std::array<long, kThreads> kernel{};
    std::array<long, kThreads> proc{};
    std::vector<std::thread> threads;
    for (int i = 0; i < kThreads; ++i) {
      threads.emplace_back([&, i] {
        const auto k = static_cast<std::size_t>(i);
        start.arrive_and_wait();
        first[k] = cached();  // this thread's first call
        again[k] = cached();
        kernel[k] = gettid();
        proc[k] = id_from_proc();
      });
    }
    for (std::thread& t : threads) t.join();
    EXPECT_EQ(first, kernel) << "round " << round;
    EXPECT_EQ(again, kernel) << "round " << round;
    EXPECT_EQ(proc, kernel) << "round " << round;
    const std::set<long> distinct(first.begin(), first.end());
    EXPECT_EQ(distinct.size(), static_cast<std::size_t>(kThreads)) << "round " << round;
  }
}

TEST(ThreadIdCache, ForkedChildSeesItsOwnId) {
  const long parent = cached();
  const pid_t child = fork();
  ASSERT_GE(child, 0) << std::strerror(errno);
  if (child == 0) {
    // Exit status 0 only if the child's cached id is its own.
    const long id = cached();
    _exit(id == gettid() && id != parent ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

TEST(ThreadIdCache, ForwardsOtherCallsWithTheirArguments) {
  EXPECT_EQ(syscall(SYS_getpid), getpid());

  std::array<int, 2> fds{};
  ASSERT_EQ(pipe2(fds.data(), O_NONBLOCK), 0);  // a lost write fails the read, not hangs it
  const char text[] = "segment";
  EXPECT_EQ(syscall(SYS_write, fds[1], text, sizeof text), static_cast<long>(sizeof text));
  std::array<char, sizeof text> back{};
  EXPECT_EQ(syscall(SYS_read, fds[0], back.data(), back.size()), static_cast<long>(back.size()));
  EXPECT_STREQ(back.data(), text);
  close(fds[0]);
  close(fds[1]);
}

// mmap takes six arguments; the sixth (the file offset) is the one x86-64 passes on the
// stack. Mapping the second page of a file must show that page, not the first.
TEST(ThreadIdCache, ForwardsTheSixthArgument) {
  const long page = sysconf(_SC_PAGESIZE);
  const int fd = memfd_create("thread_id_cache_test", 0);
  ASSERT_GE(fd, 0) << std::strerror(errno);
  std::vector<char> content(static_cast<std::size_t>(2 * page), 'a');
  std::fill(content.begin() + page, content.end(), 'b');
  ASSERT_EQ(write(fd, content.data(), content.size()), static_cast<ssize_t>(content.size()));
  const long mapped =
      syscall(SYS_mmap, nullptr, page, PROT_READ, MAP_PRIVATE, static_cast<long>(fd), page);
  ASSERT_NE(mapped, -1) << std::strerror(errno);
  auto* second = reinterpret_cast<const char*>(mapped);
  EXPECT_EQ(second[0], 'b');
  EXPECT_EQ(second[page - 1], 'b');
  munmap(const_cast<char*>(second), static_cast<std::size_t>(page));
  close(fd);
}

TEST(ThreadIdCache, ForwardsErrorsThroughErrno) {
  errno = 0;
  EXPECT_EQ(syscall(SYS_close, -1), -1);
  EXPECT_EQ(errno, EBADF);
}

// The variable is read once at start-up, before the C library's getenv() works: run this
// test program again with it set, this test only; there the cache must be off and gettid
// still right.
TEST(ThreadIdCache, IsOffWhenTheEnvironmentSaysSoAtStart) {
  if (switched_off_in_environment()) {
    EXPECT_FALSE(thread_id_cache_enabled());
    EXPECT_EQ(cached(), gettid());
    std::thread([] { EXPECT_EQ(cached(), gettid()); }).join();
    // A status of its own tells the parent that this branch ran (a filter matching nothing
    // would exit 0 too).
    std::_Exit(HasFailure() ? 1 : kSwitchedOffRan);
  }
  std::vector<std::string> env_text{"SKYLINK_NO_TID_CACHE=1"};
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::strncmp(*e, "SKYLINK_NO_TID_CACHE=", 21) != 0) env_text.emplace_back(*e);
  }
  std::vector<char*> env;
  for (std::string& s : env_text) env.push_back(s.data());
  env.push_back(nullptr);
  std::string program = "/proc/self/exe";
  std::string filter = std::string("--gtest_filter=") + kSwitchedOffTest;
  std::array<char*, 3> argv{program.data(), filter.data(), nullptr};
  pid_t child = 0;
  ASSERT_EQ(posix_spawn(&child, program.c_str(), nullptr, nullptr, argv.data(), env.data()), 0);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), kSwitchedOffRan)
      << "the run with SKYLINK_NO_TID_CACHE=1 failed (output above)";
}

}  // namespace
}  // namespace skylink::tidcache
