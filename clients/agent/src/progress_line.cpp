#include "skylink/agent/progress_line.hpp"

#include <spdlog/fmt/fmt.h>
#include <unistd.h>

#include <cstdio>

namespace skylink::agent {
namespace {

constexpr auto kPipePeriod = std::chrono::seconds(5);  // stderr not a terminal

}  // namespace

std::string format_progress(const FleetProgress& p, double segments_per_s) {
  return fmt::format(
      "agent: uavs={} waiting={} registered={} flying={} done={} failed={} segments={}/{} "
      "{:.0f} seg/s",
      p.uavs, p.waiting, p.registered, p.flying, p.done, p.failed, p.segments_done,
      p.segments_planned, segments_per_s);
}

ProgressLine::ProgressLine()
    : tty_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_),
      last_rate_time_(start_) {}

ProgressLine::~ProgressLine() {
  if (drawn_ && tty_) std::fputc('\n', stderr);
}

void ProgressLine::update(const FleetProgress& progress) {
  const auto now = std::chrono::steady_clock::now();
  const double dt_s = std::chrono::duration<double>(now - last_rate_time_).count();
  if (dt_s >= 1.0) {  // the rate over the last second or so
    rate_ = static_cast<double>(progress.segments_done - last_segments_) / dt_s;
    last_segments_ = progress.segments_done;
    last_rate_time_ = now;
  } else if (last_rate_time_ == start_ && dt_s > 0.0) {  // the first second: since the start
    rate_ = static_cast<double>(progress.segments_done) / dt_s;
  }
  last_ = progress;
  if (tty_) {
    std::fprintf(stderr, "\r%s\033[K", format_progress(progress, rate_).c_str());
    std::fflush(stderr);
    drawn_ = true;
  } else if (now - last_print_ >= kPipePeriod) {
    std::fprintf(stderr, "%s\n", format_progress(progress, rate_).c_str());
    last_print_ = now;
  }
}

void ProgressLine::finish() {
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double mean_rate =
      elapsed_s > 0.0 ? static_cast<double>(last_.segments_done) / elapsed_s : 0.0;
  std::fprintf(stderr, tty_ ? "\r%s\033[K\n" : "%s\n", format_progress(last_, mean_rate).c_str());
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace skylink::agent
