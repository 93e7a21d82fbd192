#include "world_cache.hpp"

#include "skylink/network/cells_csv.hpp"

namespace skylink::netsvc {

WorldCache::WorldCache(const Scenario& base, std::size_t capacity)
    : base_(base), cells_(build_network(base)), capacity_(capacity) {
  get(base_.link.prb_uav, base_.link.target_rate_bps);  // the scenario's own, built up front
}

std::shared_ptr<const MissionWorld> WorldCache::get(int prb_uav, double target_rate_bps) {
  const Key key{prb_uav, target_rate_bps};
  const std::lock_guard lock(mutex_);
  if (const auto it = worlds_.find(key); it != worlds_.end()) return it->second;
  if (worlds_.size() >= capacity_) {
    std::erase_if(worlds_, [](const auto& entry) { return entry.second.use_count() == 1; });
  }
  Scenario scenario = base_;
  scenario.link.prb_uav = prb_uav;
  scenario.link.target_rate_bps = target_rate_bps;
  auto world = std::make_shared<const MissionWorld>(scenario, cells_);
  worlds_.emplace(key, world);
  return world;
}

std::size_t WorldCache::size() const {
  const std::lock_guard lock(mutex_);
  return worlds_.size();
}

}  // namespace skylink::netsvc
