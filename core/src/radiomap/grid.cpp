#include "skylink/radiomap/grid.hpp"

#include <atomic>
#include <cmath>
#include <mutex>
#include <set>
#include <thread>

namespace skylink {

std::size_t GridSpec::nx() const {
  return static_cast<std::size_t>(std::floor((x_max_m - x_min_m) / step_m + 1e-9)) + 1;
}

std::size_t GridSpec::ny() const {
  return static_cast<std::size_t>(std::floor((y_max_m - y_min_m) / step_m + 1e-9)) + 1;
}

Grid evaluate_grid(const LinkModel& model, const GridSpec& spec, unsigned threads,
                   const GridProgress& progress) {
  Grid grid;
  grid.spec = spec;
  const std::size_t nx = spec.nx();
  const std::size_t ny = spec.ny();
  grid.points.resize(nx * ny);

  std::atomic<std::size_t> next_row{0};
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  auto worker = [&] {
    LinkWorkspace ws = model.make_workspace();
    for (std::size_t j = next_row++; j < ny; j = next_row++) {
      for (std::size_t i = 0; i < nx; ++i) {
        const LinkMetrics m = model.evaluate({spec.x(i), spec.y(j), spec.height_m}, ws);
        GridPoint& p = grid.points[j * nx + i];
        p.serving = static_cast<std::int32_t>(m.serving);
        p.rx_dBm = static_cast<float>(m.rx_dBm);
        p.sinr_dB = static_cast<float>(m.sinr_dB);
        p.se_bps_per_Hz = m.se_bps_per_Hz;
        p.rate_bps = m.rate_bps;
        p.disconnected = m.disconnected;
      }
      const std::size_t total_done = done += nx;
      if (progress) {
        std::lock_guard lock(progress_mutex);
        progress(total_done, nx * ny);
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < std::max(threads, 1u); ++t) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();
  return grid;
}

GridSummary summarise_grid(const Grid& grid) {
  GridSummary summary;
  const std::size_t nx = grid.spec.nx();
  const std::size_t ny = grid.spec.ny();
  std::size_t disconnected = 0;
  std::set<std::int32_t> serving;
  for (const GridPoint& p : grid.points) {
    disconnected += p.disconnected ? 1 : 0;
    serving.insert(p.serving);
  }
  // Straight flights along every row (x direction) and every column (y direction).
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i + 1 < nx; ++i) {
      summary.handovers += grid.at(i, j).serving != grid.at(i + 1, j).serving ? 1 : 0;
    }
  }
  for (std::size_t i = 0; i < nx; ++i) {
    for (std::size_t j = 0; j + 1 < ny; ++j) {
      summary.handovers += grid.at(i, j).serving != grid.at(i, j + 1).serving ? 1 : 0;
    }
  }
  const double segments = static_cast<double>(ny * (nx - 1) + nx * (ny - 1));
  summary.flown_km = segments * grid.spec.step_m / 1000.0;
  summary.disconnected_fraction =
      static_cast<double>(disconnected) / static_cast<double>(grid.points.size());
  summary.serving_cells = serving.size();
  summary.handovers_per_km =
      summary.flown_km > 0.0 ? static_cast<double>(summary.handovers) / summary.flown_km : 0.0;
  return summary;
}

}  // namespace skylink
