// The gettid cache (services/common thread_id_cache.cpp) interposes syscall(2): SYS_gettid
// must still give the kernel's id of the calling thread (also in a forked child), and every
// other call must reach the kernel with its arguments and its errors unchanged.
#include "skylink/dds/thread_id_cache.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <set>
#include <thread>
#include <vector>

namespace skylink::dds {
namespace {

// gettid(3) issues the system call itself, not through syscall(): the reference.
long cached() {
  return syscall(SYS_gettid);
}

TEST(ThreadIdCache, IsOnByDefault) {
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

TEST(ThreadIdCache, ForwardsErrorsThroughErrno) {
  errno = 0;
  EXPECT_EQ(syscall(SYS_close, -1), -1);
  EXPECT_EQ(errno, EBADF);
}

}  // namespace
}  // namespace skylink::dds
