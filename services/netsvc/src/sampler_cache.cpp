#include "sampler_cache.hpp"

namespace skylink::netsvc {

LinkSampler& SamplerCache::get(const std::shared_ptr<const MissionWorld>& world,
                               double altitude_m) {
  // Keyed by address: the entry holds the world, so the address cannot be reused meanwhile.
  const Key key{world.get(), altitude_m};
  if (const auto it = entries_.find(key); it != entries_.end()) return *it->second.sampler;
  if (entries_.size() >= capacity_) entries_.clear();
  Entry entry{world, world->make_sampler(altitude_m)};
  return *entries_.emplace(key, std::move(entry)).first->second.sampler;
}

}  // namespace skylink::netsvc
