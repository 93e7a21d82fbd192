// A one-line progress bar with elapsed time and ETA on stderr, drawn only when stderr is a
// terminal (logs and CI output stay clean).
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace skylink::client {

class ProgressBar {
 public:
  ProgressBar(std::string label, std::size_t total);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(std::size_t done);
  void finish();
  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  std::size_t total_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace skylink::client
