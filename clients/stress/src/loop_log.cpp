#include "skylink/stress/loop_log.hpp"

#include <fstream>
#include <stdexcept>

namespace skylink::stress {

void LoopLog::add(std::chrono::steady_clock::duration loop, double scheduled_s) {
  const auto now = std::chrono::steady_clock::now();
  LoopRecord r;
  r.t_s = static_cast<float>(std::chrono::duration<double>(now - start_).count());
  const double loop_us = std::chrono::duration<double, std::micro>(loop).count();
  r.loop_us = static_cast<float>(loop_us);
  r.late_us = static_cast<float>(loop_us - scheduled_s * 1e6);
  const std::lock_guard lock(mutex_);
  records_.push_back(r);
}

std::vector<LoopRecord> LoopLog::records() const {
  const std::lock_guard lock(mutex_);
  return records_;
}

void write_loop_records(const std::string& path, const std::vector<LoopRecord>& records) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(records.data()),
            static_cast<std::streamsize>(records.size() * sizeof(LoopRecord)));
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::vector<LoopRecord> read_loop_records(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return {};
  const auto bytes = static_cast<std::size_t>(in.tellg());
  std::vector<LoopRecord> records(bytes / sizeof(LoopRecord));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(records.data()),
          static_cast<std::streamsize>(records.size() * sizeof(LoopRecord)));
  return records;
}

}  // namespace skylink::stress
