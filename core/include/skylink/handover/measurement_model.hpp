// The UAV's L1 measurements in the a3 model (docs/model.md Section 10.1): the serving cell and
// the strongest detected cells, each with its mean received power (paper Section II-B),
// its LoS state and Nakagami-m fading in time.
//
// - Candidates: the neighbour table's cells of the tile, the strongest cell (from the radio
//   map or the exact model) and the serving cell; ranked by mean power (the tile's cells
//   interpolated from its corners when tile_powers is set, else exact), the serving cell and
//   the `measured_cells` strongest others are measured.
// - LoS state per link: drawn from Pr^LoS (TR 36.777 Table B-1) and kept for
//   los_state_distance_m of flight (TR 38.901 Section 7.6.3.1 correlation distance); at
//   h_u >= 100 m every link is LoS.
// - RSRP = mu^xi Omega, Omega from fading_process.hpp (m of the link's state).
// - SINR of cell k: RSRP_k / (sum of the other measured RSRPs + R), where R, the mean power
//   of the cells not measured plus noise, comes from the strongest cell's mean SINR:
//   N + sum_{j != b} mu_j = mu_b / SINR_b.
// Without fading the measurements are the mean powers mu_k (the ideal model's association
// quantity) and R as above.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "skylink/config/scenario.hpp"
#include "skylink/handover/corner_states.hpp"
#include "skylink/handover/fading_process.hpp"
#include "skylink/handover/handover_procedure.hpp"
#include "skylink/handover/neighbour_table.hpp"
#include "skylink/handover/tile_powers.hpp"
#include "skylink/link/link_model.hpp"
#include "skylink/mission/link_sampler.hpp"
#include "skylink/mobility/fast_rng.hpp"

namespace skylink {

// What every a3 mission of one scenario and altitude shares; read-only.
struct MeasurementContext {
  const LinkModel* link = nullptr;
  // Candidates per tile; null: every cell of the network is a candidate at every sample
  // (bench/a3_statistics compares the two).
  std::shared_ptr<const NeighbourTable> neighbours;
  // The candidates' mean powers interpolated from the tile corners (tile_powers.hpp), over
  // neighbours' tiles; null: evaluated exactly at every sample.
  std::shared_ptr<const TilePowers> tile_powers;
  // The data link of a serving cell that is not the strongest (corner_states.hpp); null: the
  // link sampler's sample_cell().
  std::shared_ptr<const CornerStates> corner_states;
  HandoverConfig config;
  double carrier_GHz = 2.0;
  double nakagami_m_los = 3.0;
  double nakagami_m_nlos = 1.0;
};

class MeasurementModel {
 public:
  MeasurementModel(std::shared_ptr<const MeasurementContext> context, std::uint64_t seed);

  // One L1 sample in path sample `sample` (at sample_p, path_m into the path, at speed_mps).
  // Mean powers are those of the path sample, as the data link's (a3_link.hpp): they are
  // computed once per sample. strongest: the link state of the strongest cell there.
  // serving: -1 when none. The measured cells go to out, by cell index.
  void measure(std::size_t sample, const Position3& sample_p, double path_m, double speed_mps,
               const LinkState& strongest, std::int32_t serving, std::vector<CellMeasurement>& out);

 private:
  struct Link {
    std::int32_t cell = -1;
    NakagamiProcess fading;
    bool los = true;
    double state_drawn_m = 0.0;
  };

  void evaluate_candidates(const Position3& p, const LinkState& strongest, std::int32_t serving);
  // The measured set for the current candidates and serving cell: order_ by cell index,
  // residual_mW_, and links_ matched to it (a cell that left the set starts afresh when it
  // returns).
  void select_measured(const LinkState& strongest, std::int32_t serving);

  std::shared_ptr<const MeasurementContext> context_;
  FastRng rng_;
  // One per measured cell, in the order of order_.
  std::vector<Link> links_;
  std::vector<Link> previous_links_;
  // Scratch, reused by every call.
  std::vector<std::int32_t> candidates_;
  std::vector<double> los_mW_, nlos_mW_, los_probability_, mean_mW_;
  std::vector<std::size_t> order_;  // candidates measured, by cell index
  std::vector<std::uint8_t> left_out_;
  std::vector<std::int32_t> exact_entries_;  // tile entries evaluated exactly
  std::vector<std::int32_t> exact_cells_;
  std::vector<double> exact_powers_;
  double residual_mW_ = 0.0;
  std::size_t sample_ = static_cast<std::size_t>(-1);  // the sample the candidates are for
  std::int32_t selected_for_ = -2;                     // the serving cell order_ is for
  double rho_speed_mps_ = -1.0;                        // the speed rho_ is for
  double rho_ = 0.0;
};

}  // namespace skylink
