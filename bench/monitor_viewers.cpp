// skylink_monitor_viewers: N viewers of skylink-monitor's page, as far as the monitor can tell:
// each polls /api/fleet?since=<its last revision> every period, as app.js does, and keeps
// what it got (docs/performance.md, "The operator's view"). No rendering: a viewer's browser
// runs on the viewer's machine, not beside the fleet. Runs until SIGTERM/SIGINT or
// --duration-s, then prints one JSON object: updates per second per viewer, payload per update,
// answer time.
//   skylink_monitor_viewers --port P [--viewers 10] [--period-ms 400] [--duration-s 60]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>
#include <vector>

#include "skylink/stress/metrics_scrape.hpp"

namespace {

std::atomic<bool> g_stop{false};

struct ViewerLog {
  std::vector<double> bytes;       // per answer
  std::vector<double> busy_bytes;  // per answer that carried at least one changed UAV
  std::vector<double> answer_ms;   // per answer
  std::size_t failures = 0;
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"skylink_monitor_viewers: viewers polling skylink-monitor's /api/fleet"};
  int port = 0, viewers = 10, period_ms = 400;
  double duration_s = 60.0;
  app.add_option("--port", port, "skylink-monitor serve's port on 127.0.0.1")->required();
  app.add_option("--viewers", viewers, "Viewers polling at once")->capture_default_str();
  app.add_option("--period-ms", period_ms, "Between a viewer's polls (app.js: 400)")
      ->capture_default_str();
  app.add_option("--duration-s", duration_s, "Stop after this long")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGTERM, [](int) { g_stop = true; });
  std::signal(SIGINT, [](int) { g_stop = true; });

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto end = start + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(duration_s));
  std::vector<ViewerLog> logs(static_cast<std::size_t>(viewers));
  std::vector<std::thread> threads;
  const std::regex revision_re("\"revision\":([0-9]+)");
  for (int v = 0; v < viewers; ++v) {
    threads.emplace_back([&, v] {
      ViewerLog& log = logs[static_cast<std::size_t>(v)];
      std::uint64_t revision = 0;
      auto next = Clock::now();
      while (!g_stop && Clock::now() < end) {
        const auto asked = Clock::now();
        const auto body = skylink::stress::http_get_loopback(
            port, "/api/fleet?since=" + std::to_string(revision), std::chrono::seconds(5));
        if (!body) {
          ++log.failures;
        } else {
          log.bytes.push_back(static_cast<double>(body->size()));
          if (body->find("\"dots\":[]") == std::string::npos) {
            log.busy_bytes.push_back(static_cast<double>(body->size()));
          }
          log.answer_ms.push_back(
              std::chrono::duration<double, std::milli>(Clock::now() - asked).count());
          // As the page does: ask next time from the revision of this answer (the API puts it
          // first).
          std::smatch m;
          const std::string head = body->substr(0, std::min<std::size_t>(body->size(), 256));
          if (std::regex_search(head, m, revision_re)) {
            revision = std::stoull(m[1]);
          } else {
            ++log.failures;
          }
        }
        next += std::chrono::milliseconds(period_ms);
        std::this_thread::sleep_until(next);
      }
    });
  }
  for (std::thread& t : threads) t.join();
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  std::vector<double> bytes, busy_bytes, answer_ms, updates_per_s;
  std::size_t failures = 0;
  for (const ViewerLog& log : logs) {
    bytes.insert(bytes.end(), log.bytes.begin(), log.bytes.end());
    busy_bytes.insert(busy_bytes.end(), log.busy_bytes.begin(), log.busy_bytes.end());
    answer_ms.insert(answer_ms.end(), log.answer_ms.begin(), log.answer_ms.end());
    updates_per_s.push_back(static_cast<double>(log.bytes.size()) / elapsed_s);
    failures += log.failures;
  }
  const nlohmann::json out{
      {"viewers", viewers},
      {"period_ms", period_ms},
      {"elapsed_s", elapsed_s},
      {"updates_per_s_per_viewer",
       {{"min", percentile(updates_per_s, 0.0)}, {"p50", percentile(updates_per_s, 0.5)}}},
      {"bytes_per_update", {{"p50", percentile(bytes, 0.5)}, {"max", percentile(bytes, 1.0)}}},
      // Updates that carried changed UAVs: the fleet in flight.
      {"bytes_per_busy_update",
       {{"count", busy_bytes.size()},
        {"p50", percentile(busy_bytes, 0.5)},
        {"max", percentile(busy_bytes, 1.0)}}},
      {"answer_ms", {{"p50", percentile(answer_ms, 0.5)}, {"p99", percentile(answer_ms, 0.99)}}},
      {"failures", failures}};
  std::cout << out.dump() << std::endl;
  return failures == 0 ? 0 : 1;
}
