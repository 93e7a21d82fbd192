// The radio map cache: the exact model evaluated once on a grid per altitude, then read by
// missions. Inside a grid square whose four corners agree on the serving cell and on being
// connected or not, SINR and rate are interpolated: bicubically where the 4 x 4 neighbourhood
// agrees too, else bilinearly. A square on a cell border or at the edge of a coverage hole is
// resolved by the border table (border_table.hpp); only a sample whose rate is within a
// guard band of the target rate there is evaluated exactly. With radio_map.refine false the
// map is the one before the border table: bilinear squares, and the exact model on every
// sample of a border square. docs/performance.md measures both against the exact path.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "skylink/mission/exact_sampler.hpp"
#include "skylink/radiomap/border_table.hpp"
#include "skylink/radiomap/grid.hpp"

namespace skylink {

class RadioMap {
 public:
  // A refined map (non-empty borders) also marks its smooth squares, derived from the grid.
  explicit RadioMap(Grid grid, BorderTable borders = {});
  const Grid& grid() const { return grid_; }
  const BorderTable& borders() const { return borders_; }
  // Whether square (i, j) = j * (nx - 1) + i is interpolated bicubically: its whole 4 x 4
  // neighbourhood has one serving cell and one connectivity. Always false when not refined.
  bool smooth(std::size_t square) const { return !smooth_.empty() && smooth_[square] != 0; }
  std::size_t memory_bytes() const {
    return grid_.points.size() * sizeof(GridPoint) + borders_.memory_bytes() + smooth_.size();
  }

 private:
  Grid grid_;
  BorderTable borders_;               // empty unless radio_map.refine
  std::vector<std::uint8_t> smooth_;  // per square; empty unless radio_map.refine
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
// otherwise builds it (the grid, then the border table when radio_map.refine) on
// `threads` threads and, when cache_dir is set, writes it there.
std::shared_ptr<const RadioMap> load_or_build_radio_map(const Scenario& scenario,
                                                        const LinkModel& model, double height_m,
                                                        unsigned threads);

class RadioMapSampler final : public LinkSampler {
 public:
  RadioMapSampler(std::shared_ptr<const RadioMap> map, const LinkModel& model,
                  double hysteresis_dB);

  LinkState sample(std::size_t index, const Position3& p, std::int32_t previous_serving) override;
  // From the map where the cell is the corners' serving one or a border candidate; else
  // interpolated bilinearly from the cell's exact states at the square's corners, kept for
  // the sampler's life (corner_states_); the exact model where those corners disagree on
  // connectivity or lie within kHoleBand_rel of the target rate.
  LinkState sample_cell(const Position3& p, std::int32_t cell) override;
  std::size_t cached_corners() const { return corner_states_.size(); }

  std::size_t exact_samples() const { return exact_samples_; }
  std::size_t map_samples() const { return map_samples_; }
  std::size_t border_samples() const { return border_samples_; }  // of map_samples()

 private:
  // The state from a border square's candidates; false when the sample falls in the guard
  // band (or the previous cell is no candidate, with hysteresis) and needs the exact model.
  bool sample_border(std::size_t square, const Position3& p, double fx, double fy,
                     std::int32_t previous_serving, LinkState& out) const;
  bool corner_interpolation(std::size_t i, std::size_t j, double fx, double fy, std::int32_t cell,
                            LinkState& out);
  // A candidate's interpolated state; false in the guard band around the target rate.
  bool candidate_state(const BorderCandidate& c, double fx, double fy, LinkState& out) const;

  std::shared_ptr<const RadioMap> map_;
  ExactSampler exact_;
  bool hysteresis_;
  double hysteresis_linear_;
  const LinkModel& model_;
  double target_rate_bps_;
  // Exact SINR (dB) and rate of a cell at a grid point, by (point << 32 | cell).
  std::unordered_map<std::uint64_t, std::pair<double, double>> corner_states_;
  std::size_t exact_samples_ = 0;
  std::size_t map_samples_ = 0;
  std::size_t border_samples_ = 0;
};

}  // namespace skylink
