#include "dds_ceiling_run.hpp"

#include <pthread.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace skylink::ceiling {

dds::ParticipantConfig child_participant(const CeilingOptions& o, std::string name) {
  dds::ParticipantConfig c;
  c.domain_id = o.domain;
  c.qos_file = "";  // the embedded skylink_qos.xml, as the service and the agents by default
  c.name = std::move(name);
  c.partition = o.partition;
  c.overrides.udp_only = o.udp_only;
  return c;
}

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

std::int64_t steady_ns(Clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
}

namespace {

sigset_t signal_set(std::initializer_list<int> signals) {
  sigset_t set;
  sigemptyset(&set);
  for (const int s : signals) sigaddset(&set, s);
  return set;
}

}  // namespace

void block_signals(std::initializer_list<int> signals) {
  const sigset_t set = signal_set(signals);
  const int rc = pthread_sigmask(SIG_BLOCK, &set, nullptr);
  if (rc != 0) throw std::system_error(rc, std::generic_category(), "pthread_sigmask");
}

int wait_signal(std::initializer_list<int> signals, std::chrono::duration<double> limit) {
  const sigset_t set = signal_set(signals);
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(limit);
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - Clock::now());
    if (left.count() <= 0) return 0;
    timespec wait{};
    wait.tv_sec = static_cast<time_t>(left.count() / 1'000'000'000);
    wait.tv_nsec = static_cast<long>(left.count() % 1'000'000'000);
    const int sig = sigtimedwait(&set, nullptr, &wait);
    if (sig > 0) return sig;
    if (errno != EINTR && errno != EAGAIN) {
      throw std::system_error(errno, std::generic_category(), "sigtimedwait");
    }
  }
}

std::string ready_path(const std::string& run_dir, const std::string& name) {
  return run_dir + "/" + name + ".ready";
}

std::string result_path(const std::string& run_dir, const std::string& name) {
  return run_dir + "/" + name + ".json";
}

std::string child_name(Role role, int index) {
  return role == Role::service ? "service" : "agents-" + std::to_string(index);
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    throw std::system_error(errno, std::generic_category(), "rename " + tmp + " -> " + path);
  }
}

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": no such result file");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not JSON (" + e.what() + ")");
  }
}

void Gate::add(std::int64_t n) {
  {
    const std::lock_guard lock(mutex_);
    count_ += n;
  }
  cv_.notify_all();
}

std::int64_t Gate::count() const {
  const std::lock_guard lock(mutex_);
  return count_;
}

bool Gate::wait_at_least(std::int64_t n, std::chrono::duration<double> limit) {
  std::unique_lock lock(mutex_);
  return cv_.wait_for(lock, limit, [&] { return count_ >= n; });
}

}  // namespace skylink::ceiling
