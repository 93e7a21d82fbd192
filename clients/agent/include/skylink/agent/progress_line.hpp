// The live one-line progress of skylink-agent on stderr:
//   agent: uavs=100 waiting=0 registered=2 flying=88 done=9 failed=1 segments=9120/20000 4210 seg/s
// On a terminal the line is redrawn in place; otherwise a line is printed every few seconds
// (logs and CI output stay readable).
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

#include "skylink/agent/fleet_agent.hpp"

namespace skylink::agent {

std::string format_progress(const FleetProgress& progress, double segments_per_s);

class ProgressLine {
 public:
  ProgressLine();
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void update(const FleetProgress& progress);
  void finish();  // ends the line (terminal) and prints the last state

 private:
  bool tty_;
  bool drawn_ = false;
  FleetProgress last_;
  std::chrono::steady_clock::time_point start_, last_print_;
  std::size_t last_segments_ = 0;
  std::chrono::steady_clock::time_point last_rate_time_;
  double rate_ = 0.0;
};

}  // namespace skylink::agent
