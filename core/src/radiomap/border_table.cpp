#include "skylink/radiomap/border_table.hpp"

#include <algorithm>
#include <atomic>
#include <thread>

namespace skylink {
namespace {

// Candidates per corner: the serving (strongest) cell and the runner-up. A third cell can
// only win inside a 5 m square where it is nowhere among the two strongest at the corners;
// bench/radio_map_error counts any serving-cell difference this leaves.
constexpr std::size_t kCandidatesPerCorner = 2;

// The kCandidatesPerCorner strongest cells by mean power (ties: lowest index, as
// LinkModel::strongest).
void strongest_cells(const CellPowers& powers, std::vector<std::int32_t>& out) {
  const Eigen::Index n = powers.mean_mW.size();
  std::int32_t first = -1, second = -1;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double p = powers.mean_mW[k];
    if (first < 0 || p > powers.mean_mW[first]) {
      second = first;
      first = static_cast<std::int32_t>(k);
    } else if (second < 0 || p > powers.mean_mW[second]) {
      second = static_cast<std::int32_t>(k);
    }
  }
  if (first >= 0) out.push_back(first);
  if (second >= 0 && kCandidatesPerCorner > 1) out.push_back(second);
}

// The candidates of one border square, sorted by cell index.
// Whether the candidate's rate comes near the target rate at any corner, or crosses it.
bool near_hole_edge(const BorderCandidate& c, double target_bps) {
  const auto [lo, hi] = std::minmax_element(std::begin(c.rate_bps), std::end(c.rate_bps));
  return *lo < target_bps * (1.0 + kHoleBand_rel) && *hi > target_bps * (1.0 - kHoleBand_rel);
}

// The sub-grid rates of the square's candidates near a hole edge, appended to `fine`.
void refine_hole_edge(const LinkModel& model, const GridSpec& spec, std::size_t i, std::size_t j,
                      LinkWorkspace& ws, BorderCandidate* first, std::size_t n,
                      std::vector<float>& fine) {
  std::vector<std::size_t> refined;
  for (std::size_t k = 0; k < n; ++k) {
    if (!near_hole_edge(first[k], model.target_rate_bps())) continue;
    first[k].fine = static_cast<std::uint32_t>(fine.size());
    fine.resize(fine.size() + kFinePoints);
    refined.push_back(k);
  }
  if (refined.empty()) return;
  const double sub_m = spec.step_m / static_cast<double>(kSubdivisions);
  for (std::size_t v = 0; v <= kSubdivisions; ++v) {
    for (std::size_t u = 0; u <= kSubdivisions; ++u) {
      const bool corner_u = u == 0 || u == kSubdivisions, corner_v = v == 0 || v == kSubdivisions;
      if (corner_u && corner_v) {  // the square's own corner: already evaluated
        const std::size_t corner = (v == 0 ? 0 : 2) + (u == 0 ? 0 : 1);
        for (std::size_t k : refined) {
          fine[first[k].fine + v * (kSubdivisions + 1) + u] =
              static_cast<float>(first[k].rate_bps[corner]);
        }
        continue;
      }
      model.compute_powers({spec.x(i) + static_cast<double>(u) * sub_m,
                            spec.y(j) + static_cast<double>(v) * sub_m, spec.height_m},
                           ws);
      for (std::size_t k : refined) {
        fine[first[k].fine + v * (kSubdivisions + 1) + u] =
            static_cast<float>(model.metrics(ws, static_cast<std::size_t>(first[k].cell)).rate_bps);
      }
    }
  }
}

void refine_square(const LinkModel& model, const Grid& grid, std::size_t i, std::size_t j,
                   LinkWorkspace& ws, std::vector<BorderCandidate>& out, std::vector<float>& fine) {
  const GridSpec& spec = grid.spec;
  const GridPoint* points[4] = {&grid.at(i, j), &grid.at(i + 1, j), &grid.at(i, j + 1),
                                &grid.at(i + 1, j + 1)};
  const Position3 corners[4] = {{spec.x(i), spec.y(j), spec.height_m},
                                {spec.x(i + 1), spec.y(j), spec.height_m},
                                {spec.x(i), spec.y(j + 1), spec.height_m},
                                {spec.x(i + 1), spec.y(j + 1), spec.height_m}};
  std::vector<std::int32_t> cells;
  for (const Position3& p : corners) {
    model.compute_powers(p, ws);
    strongest_cells(ws.powers, cells);
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  const std::size_t first = out.size();
  out.resize(first + cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k) out[first + k].cell = cells[k];
  for (int corner = 0; corner < 4; ++corner) {
    model.compute_powers(corners[corner], ws);
    for (std::size_t k = 0; k < cells.size(); ++k) {
      BorderCandidate& c = out[first + k];
      const GridPoint& point = *points[corner];
      if (cells[k] == point.serving) {  // the grid point holds this very evaluation
        c.sinr_dB[corner] = point.sinr_dB;
        c.rate_bps[corner] = point.rate_bps;
        continue;
      }
      const LinkMetrics m = model.metrics(ws, static_cast<std::size_t>(cells[k]));
      c.sinr_dB[corner] = static_cast<float>(m.sinr_dB);
      c.rate_bps[corner] = m.rate_bps;
    }
  }
  refine_hole_edge(model, spec, i, j, ws, out.data() + first, cells.size(), fine);
}

}  // namespace

bool is_border_square(const Grid& grid, std::size_t i, std::size_t j) {
  const GridPoint& a = grid.at(i, j);
  const GridPoint& b = grid.at(i + 1, j);
  const GridPoint& c = grid.at(i, j + 1);
  const GridPoint& d = grid.at(i + 1, j + 1);
  const bool same_cell = a.serving == b.serving && a.serving == c.serving && a.serving == d.serving;
  const bool same_link = a.disconnected == b.disconnected && a.disconnected == c.disconnected &&
                         a.disconnected == d.disconnected;
  return !same_cell || !same_link;
}

BorderTable build_border_table(const LinkModel& model, const Grid& grid, unsigned threads) {
  const GridSpec& spec = grid.spec;
  const std::size_t sx = spec.nx() - 1, sy = spec.ny() - 1;
  // One row of squares per task; the rows are joined in order afterwards.
  std::vector<std::vector<BorderCandidate>> rows(sy);
  std::vector<std::vector<float>> fine_rows(sy);
  std::vector<std::vector<std::uint32_t>> counts(sy, std::vector<std::uint32_t>(sx, 0));
  std::atomic<std::size_t> next_row{0};
  auto worker = [&] {
    LinkWorkspace ws = model.make_workspace();
    for (std::size_t j = next_row++; j < sy; j = next_row++) {
      for (std::size_t i = 0; i < sx; ++i) {
        if (!is_border_square(grid, i, j)) continue;
        const std::size_t before = rows[j].size();
        refine_square(model, grid, i, j, ws, rows[j], fine_rows[j]);
        counts[j][i] = static_cast<std::uint32_t>(rows[j].size() - before);
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < std::max(threads, 1u); ++t) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();

  BorderTable table;
  table.begin.reserve(sx * sy + 1);
  std::size_t total = 0, fine_total = 0;
  for (std::size_t j = 0; j < sy; ++j) {
    total += rows[j].size();
    fine_total += fine_rows[j].size();
  }
  table.candidates.reserve(total);
  table.fine_rate_bps.reserve(fine_total);
  table.begin.push_back(0);
  for (std::size_t j = 0; j < sy; ++j) {
    for (std::size_t i = 0; i < sx; ++i) {
      table.begin.push_back(table.begin.back() + counts[j][i]);
    }
    const auto fine_offset = static_cast<std::uint32_t>(table.fine_rate_bps.size());
    for (BorderCandidate& c : rows[j]) {
      if (c.fine != kNoFineGrid) c.fine += fine_offset;
    }
    table.candidates.insert(table.candidates.end(), rows[j].begin(), rows[j].end());
    table.fine_rate_bps.insert(table.fine_rate_bps.end(), fine_rows[j].begin(), fine_rows[j].end());
    rows[j] = {};
    fine_rows[j] = {};
  }
  return table;
}

}  // namespace skylink
