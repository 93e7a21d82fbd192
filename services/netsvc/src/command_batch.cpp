#include "command_batch.hpp"

#include <fmt/format.h>

#include <string>
#include <unordered_map>

namespace skylink::netsvc {

std::vector<std::optional<DropReason>> check_batch_entries(
    const std::vector<std::uint32_t>& uav_ids, std::uint32_t batch_id, std::size_t max_entries) {
  std::vector<std::optional<DropReason>> refused(uav_ids.size());
  if (batch_id == 0) {
    for (auto& r : refused) r = DropReason::wrong_batch;
    return refused;
  }
  const std::size_t served = std::min(uav_ids.size(), max_entries);
  std::unordered_map<std::uint32_t, std::size_t> count;
  count.reserve(served);
  for (std::size_t i = 0; i < served; ++i) ++count[uav_ids[i]];
  for (std::size_t i = 0; i < uav_ids.size(); ++i) {
    if (i >= max_entries) {
      refused[i] = DropReason::batch_bound;
    } else if (count[uav_ids[i]] > 1) {
      refused[i] = DropReason::batch_duplicate;
    }
  }
  return refused;
}

std::vector<FleetStore::CommandOutcome> accept_command_batch(
    FleetStore& store, const msg::SpeedCommandBatch& batch, const dds::WriterGuid& writer,
    std::chrono::steady_clock::time_point received, std::size_t max_entries) {
  const std::vector<msg::SpeedCommand>& commands = batch.commands();
  std::vector<std::uint32_t> ids;
  ids.reserve(commands.size());
  for (const msg::SpeedCommand& c : commands) ids.push_back(c.uav_id());
  const std::vector<std::optional<DropReason>> refused =
      check_batch_entries(ids, batch.batch_id(), max_entries);
  std::vector<FleetStore::CommandOutcome> outcomes;
  outcomes.reserve(commands.size());
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const msg::SpeedCommand& c = commands[i];
    const CommandRequest request{c.uav_id(), c.segment_index(), c.speed_mps(),
                                 writer,     received,          batch.batch_id()};
    if (!refused[i]) {
      outcomes.push_back(store.accept_command(request));
      continue;
    }
    const DropReason reason = *refused[i];
    std::string detail;
    switch (reason) {
      case DropReason::batch_bound:
        detail = fmt::format("entry {} of batch={} round={}: a batch carries at most {} entries", i,
                             batch.batch_id(), batch.round(), max_entries);
        break;
      case DropReason::batch_duplicate:
        detail = fmt::format("the uav_id comes more than once in batch={} round={}",
                             batch.batch_id(), batch.round());
        break;
      default:
        detail = "batch_id 0 names no batch (0 is the per-UAV topics)";
        break;
    }
    store.drop_command(request, reason, detail);
    outcomes.emplace_back(reason);
  }
  return outcomes;
}

}  // namespace skylink::netsvc
