// One worker's link samplers, one per (world, altitude): world.make_sampler(altitude). A
// sampler is not thread-safe, so each worker owns its cache; the entries hold their world so
// it outlives the sampler. Bounded: past `capacity` entries the cache starts afresh.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <utility>

#include "skylink/mission/link_sampler.hpp"
#include "skylink/mission/mission_world.hpp"

namespace skylink::netsvc {

class SamplerCache {
 public:
  explicit SamplerCache(std::size_t capacity = 64) : capacity_(capacity) {}

  LinkSampler& get(const std::shared_ptr<const MissionWorld>& world, double altitude_m);
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::shared_ptr<const MissionWorld> world;
    std::unique_ptr<LinkSampler> sampler;
  };
  using Key = std::pair<const MissionWorld*, double>;

  std::size_t capacity_;
  std::map<Key, Entry> entries_;
};

}  // namespace skylink::netsvc
