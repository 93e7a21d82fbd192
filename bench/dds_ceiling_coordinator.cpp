#include "dds_ceiling_coordinator.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <thread>

#include "dds_ceiling_report.hpp"
#include "dds_ceiling_run.hpp"
#include "skylink/client/spawn.hpp"
#include "skylink/dds/domain_id.hpp"

namespace skylink::ceiling {

namespace {

namespace fs = std::filesystem;

constexpr auto kPoll = std::chrono::milliseconds(5);
// Past the children's own --timeout-s, for them to report before they are killed.
constexpr auto kChildSlack = std::chrono::seconds(15);
constexpr auto kStopGrace = std::chrono::seconds(30);
constexpr std::size_t kLogTailLines = 20;

// A child process, killed and reaped if it still runs when this goes.
class Child {
 public:
  Child(std::string name, const std::vector<std::string>& argv, std::string log)
      : name_(std::move(name)), log_(std::move(log)) {
    client::SpawnOptions options;
    options.output_path = log_;
    pid_ = client::spawn_process(argv, options);
  }
  ~Child() {
    if (status_) return;
    ::kill(pid_, SIGKILL);
    int raw = 0;
    ::waitpid(pid_, &raw, 0);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  const std::string& name() const { return name_; }
  const std::string& log() const { return log_; }
  void signal(int sig) const {
    if (!status_) ::kill(pid_, sig);
  }
  // The exit status (exit code, or 128 + signal) once it ended.
  std::optional<int> poll() {
    int raw = 0;
    if (!status_ && ::waitpid(pid_, &raw, WNOHANG) == pid_) {
      status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    }
    return status_;
  }
  std::optional<int> wait_for(Clock::duration limit) {
    const auto deadline = Clock::now() + limit;
    while (!poll() && Clock::now() < deadline) std::this_thread::sleep_for(kPoll);
    return status_;
  }

 private:
  std::string name_, log_;
  pid_t pid_ = -1;
  std::optional<int> status_;
};

std::string self_executable() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("cannot read /proc/self/exe: " + error.message());
  return self.string();
}

std::string make_run_dir() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern =
      std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/skylink-dds-ceiling.XXXXXX";
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error("cannot create a run folder " + pattern);
  }
  return pattern;
}

void print_log_tail(const Child& child) {
  std::ifstream in(child.log());
  std::deque<std::string> tail;
  for (std::string line; std::getline(in, line);) {
    tail.push_back(line);
    if (tail.size() > kLogTailLines) tail.pop_front();
  }
  std::fprintf(stderr, "--- %s (%s), last lines:\n", child.name().c_str(), child.log().c_str());
  for (const std::string& line : tail) std::fprintf(stderr, "  %s\n", line.c_str());
}

// Every child's ready mark, or the first child that ended without one.
bool wait_ready(std::vector<std::unique_ptr<Child>>& children, const CeilingOptions& o) {
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(o.timeout_s) + kChildSlack);
  for (auto& child : children) {
    const std::string mark = ready_path(o.run_dir, child->name());
    while (!fs::exists(mark)) {
      if (const auto code = child->poll()) {
        std::fprintf(stderr, "dds_ceiling: %s ended with %d before it matched its peers\n",
                     child->name().c_str(), *code);
        print_log_tail(*child);
        return false;
      }
      if (Clock::now() >= deadline) {
        std::fprintf(stderr, "dds_ceiling: %s did not match its peers within --timeout-s %g s\n",
                     child->name().c_str(), o.timeout_s);
        print_log_tail(*child);
        return false;
      }
      std::this_thread::sleep_for(kPoll);
    }
  }
  return true;
}

}  // namespace

int run_coordinator(CeilingOptions o) {
  if (o.domain == 0) o.domain = dds::domain_id_for_this_process();
  // Its own partition: a run never matches another one that shares the domain.
  o.partition = "skylink_dds_ceiling_" + std::to_string(::getpid());
  o.run_dir = make_run_dir();
  const std::string self = self_executable();
  const auto child_limit = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(o.timeout_s) + kChildSlack);

  // children[0] is the service, then the agents in index order.
  std::vector<std::unique_ptr<Child>> children;
  children.push_back(std::make_unique<Child>("service", child_argv(o, self, Role::service, -1),
                                             o.run_dir + "/service.log"));
  for (int i = 0; i < static_cast<int>(o.procs); ++i) {
    const std::string name = child_name(Role::agent, i);
    children.push_back(std::make_unique<Child>(name, child_argv(o, self, Role::agent, i),
                                               o.run_dir + "/" + name + ".log"));
  }
  if (!wait_ready(children, o)) {
    std::fprintf(stderr, "dds_ceiling: could not run; logs in %s\n", o.run_dir.c_str());
    return kExitCannotRun;
  }
  for (std::size_t i = 1; i < children.size(); ++i) children[i]->signal(kStartSignal);

  bool ended = true;
  for (std::size_t i = 1; i < children.size(); ++i) {
    const std::optional<int> code = children[i]->wait_for(child_limit);
    if (!code || (*code != kExitPass && *code != kExitLost)) {
      std::fprintf(stderr, "dds_ceiling: %s %s\n", children[i]->name().c_str(),
                   code ? ("ended with " + std::to_string(*code)).c_str() : "did not end");
      print_log_tail(*children[i]);
      ended = false;
    }
  }
  children[0]->signal(kStopSignal);
  const std::optional<int> service_code = children[0]->wait_for(kStopGrace);
  if (!ended || service_code != kExitPass) {
    if (ended) {
      std::fprintf(
          stderr, "dds_ceiling: the service %s\n",
          service_code ? ("ended with " + std::to_string(*service_code)).c_str() : "did not stop");
      print_log_tail(*children[0]);
    }
    std::fprintf(stderr, "dds_ceiling: could not run; logs in %s\n", o.run_dir.c_str());
    return kExitCannotRun;
  }

  CeilingReport report;
  try {
    std::vector<nlohmann::json> agents;
    for (std::size_t i = 1; i < children.size(); ++i) {
      agents.push_back(read_json_file(result_path(o.run_dir, children[i]->name())));
    }
    report = build_report(o, read_json_file(result_path(o.run_dir, "service")), agents);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_ceiling: %s; logs in %s\n", e.what(), o.run_dir.c_str());
    return kExitCannotRun;
  }
  std::printf("%s\n", format_report_line(report).c_str());
  for (const std::string& p : report.problems) std::printf("  FAIL %s\n", p.c_str());
  if (!o.json.empty()) {
    std::ofstream out(o.json, std::ios::trunc);
    out << report_json(report).dump(2) << '\n';
    if (!out) {
      std::fprintf(stderr, "dds_ceiling: --json %s: cannot write the file\n", o.json.c_str());
      return kExitCannotRun;
    }
  }
  if (!report.problems.empty()) {
    std::fprintf(stderr, "dds_ceiling: logs in %s\n", o.run_dir.c_str());
    return kExitLost;
  }
  std::error_code ignored;
  fs::remove_all(o.run_dir, ignored);
  return kExitPass;
}

}  // namespace skylink::ceiling
