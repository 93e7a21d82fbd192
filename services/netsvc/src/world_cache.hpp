// A small cache of MissionWorlds keyed by the link values a registration may choose
// (prb_uav, target_rate_bps). Each world is the service's scenario with those two values;
// the cells are built once and shared. Worlds no UAV uses any more are dropped when the
// cache is full; worlds in use are never dropped (UAVs hold them by shared_ptr).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "skylink/config/scenario.hpp"
#include "skylink/mission/mission_world.hpp"
#include "skylink/network/cell.hpp"

namespace skylink::netsvc {

class WorldCache {
 public:
  // Throws what MissionWorld throws for a scenario it cannot build.
  explicit WorldCache(const Scenario& base, std::size_t capacity = 16);

  const Scenario& base() const { return base_; }

  // The world for these link values, built on first use. Thread-safe.
  std::shared_ptr<const MissionWorld> get(int prb_uav, double target_rate_bps);

  std::size_t size() const;

 private:
  using Key = std::pair<int, double>;

  Scenario base_;
  Cells cells_;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::map<Key, std::shared_ptr<const MissionWorld>> worlds_;
};

}  // namespace skylink::netsvc
