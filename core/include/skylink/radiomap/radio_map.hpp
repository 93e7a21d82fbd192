// The radio map cache: the exact model evaluated once on a grid per altitude, then read by
// missions. Inside a grid square whose four corners agree on the serving cell and on being
// connected or not, SINR and rate are interpolated bilinearly; anywhere else (a cell border
// or the edge of a coverage hole) the sample is evaluated exactly, so every handover and
// every disconnection border is placed by the exact model. docs/performance.md measures the
// error against the exact path.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "skylink/mission/exact_sampler.hpp"
#include "skylink/radiomap/grid.hpp"

namespace skylink {

class RadioMap {
 public:
  explicit RadioMap(Grid grid) : grid_(std::move(grid)) {}
  const Grid& grid() const { return grid_; }
  std::size_t memory_bytes() const { return grid_.points.size() * sizeof(GridPoint); }

 private:
  Grid grid_;
};

// The grid of a scenario's area at one height, at radio_map.step_m.
GridSpec radio_map_spec(const Scenario& scenario, double height_m);

// A hex digest of everything the map depends on: network, cells, antenna, channel, link,
// height, step and the file format version.
std::string radio_map_key(const Scenario& scenario, const Cells& cells, double height_m);

// The folder of the disk cache: radio_map.cache_dir, where "" means $XDG_CACHE_HOME/skylink
// (or $HOME/.cache/skylink) and "none" means no disk cache ("" is returned).
std::string radio_map_cache_dir(const RadioMapConfig& config);

// Loads the map from the cache folder when a file with the same key exists and reads back whole;
// otherwise builds it on `threads` threads and, when cache_dir is set, writes it there.
std::shared_ptr<const RadioMap> load_or_build_radio_map(const Scenario& scenario,
                                                         const LinkModel& model,
                                                         double height_m, unsigned threads);

class RadioMapSampler final : public LinkSampler {
 public:
  RadioMapSampler(std::shared_ptr<const RadioMap> map, const LinkModel& model,
                  double hysteresis_dB);

  LinkState sample(std::size_t index, const Position3& p, std::int32_t previous_serving) override;

  std::size_t exact_samples() const { return exact_samples_; }
  std::size_t map_samples() const { return map_samples_; }

 private:
  std::shared_ptr<const RadioMap> map_;
  ExactSampler exact_;
  bool hysteresis_;
  std::size_t exact_samples_ = 0;
  std::size_t map_samples_ = 0;
};

}  // namespace skylink
