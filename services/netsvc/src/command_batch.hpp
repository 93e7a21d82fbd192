// A SpeedCommandBatch (batch.idl) in the store's terms: each entry is a SpeedCommand of the
// batch sample's writer, checked by FleetStore::accept_command exactly as one on the per-UAV
// topic, plus what only a batch can get wrong. A malformed entry is refused with its reason
// and the others are served:
//   batch_duplicate  a uav_id that comes more than once: every entry of it (which one is
//                    genuine cannot be told)
//   batch_bound      the entries past MAX_BATCH_UAVS
//   wrong_batch      batch_id 0 (it names no batch), or (accept_command) a UAV registered in
//                    another batch or on the per-UAV topics
// and from accept_command unknown, wrong_writer (a UAV another participant registered),
// done, wrong_segment, bad_speed, shutting_down.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "fleet_store.hpp"
#include "skylink/batch.h"
#include "skylink/dds/writer_identity.hpp"
#include "skylink/netsvc/service_stats.hpp"

namespace skylink::netsvc {

// What refuses an entry before the store looks at it: for each of `uav_ids` (the entries'
// ids in order), nullopt or the reason.
std::vector<std::optional<DropReason>> check_batch_entries(
    const std::vector<std::uint32_t>& uav_ids, std::uint32_t batch_id, std::size_t max_entries);

// Every entry of the batch, in order: its ticket or why it was dropped (counted and logged).
std::vector<FleetStore::CommandOutcome> accept_command_batch(
    FleetStore& store, const msg::SpeedCommandBatch& batch, const dds::WriterGuid& writer,
    std::chrono::steady_clock::time_point received, std::size_t max_entries = msg::MAX_BATCH_UAVS);

}  // namespace skylink::netsvc
