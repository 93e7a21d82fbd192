#include "skylink/stress/worker_result.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace skylink::stress {

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(WorkerResult, index, kind, uavs, accepted, rejected,
                                                unanswered, done, expired, timed_out, out_of_order,
                                                other_failures, interrupted, segments, duplicates,
                                                foreign, commands, bad_commands, dying, stalling,
                                                lying, cpu_s, peak_rss_kib)

void write_worker_result(const std::string& path, const WorkerResult& result) {
  std::ofstream out(path);
  out << nlohmann::json(result).dump(2) << '\n';
  if (!out) throw std::runtime_error("cannot write " + path);
}

WorkerResult read_worker_result(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("no result from the agent process: " + path + " is missing");
  try {
    return nlohmann::json::parse(in).get<WorkerResult>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace skylink::stress
