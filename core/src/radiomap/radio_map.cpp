#include "skylink/radiomap/radio_map.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "skylink/common/csv.hpp"
#include "skylink/config/load_scenario.hpp"
#include "skylink/network/cells_csv.hpp"

namespace skylink {
namespace {

constexpr std::uint32_t kFormatVersion = 1;
constexpr char kMagic[8] = {'S', 'K', 'Y', 'R', 'M', 'A', 'P', '\0'};

// FNV-1a, 64 bit: a stable digest for cache file names (not for security).
std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

std::string radio_map_cache_dir(const RadioMapConfig& config) {
  if (config.cache_dir == "none") return "";
  if (!config.cache_dir.empty()) return config.cache_dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    return std::string(xdg) + "/skylink";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return std::string(home) + "/.cache/skylink";
  }
  return "";
}

GridSpec radio_map_spec(const Scenario& scenario, double height_m) {
  GridSpec spec;
  spec.x_min_m = -scenario.network.area_m[0] / 2;
  spec.x_max_m = scenario.network.area_m[0] / 2;
  spec.y_min_m = -scenario.network.area_m[1] / 2;
  spec.y_max_m = scenario.network.area_m[1] / 2;
  spec.step_m = scenario.radio_map.step_m;
  spec.height_m = height_m;
  return spec;
}

std::string radio_map_key(const Scenario& scenario, const Cells& cells, double height_m) {
  // Only the sections the link depends on; the mission and learning sections do not matter.
  Scenario relevant;
  relevant.network = scenario.network;
  relevant.network.cells_csv.clear();  // the cells themselves are hashed below
  relevant.antenna = scenario.antenna;
  relevant.channel = scenario.channel;
  relevant.link = scenario.link;
  relevant.radio_map.step_m = scenario.radio_map.step_m;
  std::ostringstream text;
  text << scenario_to_yaml(relevant) << "height_m=" << format_number(height_m)
       << " version=" << kFormatVersion << '\n';
  write_cells_csv(text, cells);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(text.str())));
  return hex;
}

std::shared_ptr<const RadioMap> load_or_build_radio_map(const Scenario& scenario,
                                                        const LinkModel& model, double height_m,
                                                        unsigned threads) {
  const GridSpec spec = radio_map_spec(scenario, height_m);
  const std::string dir = radio_map_cache_dir(scenario.radio_map);
  std::string path;
  if (!dir.empty()) {
    path = dir + "/radiomap-" + radio_map_key(scenario, model.cells(), height_m) + ".bin";
    std::ifstream in(path, std::ios::binary);
    if (in) {
      char magic[8];
      std::uint32_t version = 0;
      std::uint64_t count = 0;
      in.read(magic, sizeof magic);
      in.read(reinterpret_cast<char*>(&version), sizeof version);
      in.read(reinterpret_cast<char*>(&count), sizeof count);
      Grid grid;
      grid.spec = spec;
      if (in && std::equal(magic, magic + 8, kMagic) && version == kFormatVersion &&
          count == spec.nx() * spec.ny()) {
        grid.points.resize(count);
        in.read(reinterpret_cast<char*>(grid.points.data()),
                static_cast<std::streamsize>(count * sizeof(GridPoint)));
        if (in) {
          spdlog::info("radiomap: h={} m loaded from {}", height_m, path);
          return std::make_shared<const RadioMap>(std::move(grid));
        }
      }
      spdlog::warn("radiomap: ignoring unreadable cache file {}", path);
    }
  }
  spdlog::info("radiomap: building h={} m, {} x {} points at {} m", height_m, spec.nx(), spec.ny(),
               spec.step_m);
  auto map = std::make_shared<const RadioMap>(evaluate_grid(model, spec, threads));
  if (!path.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    // A name of this writer's own: two processes building the same map (two service shards
    // on one host) must not write into one temporary file.
    static std::atomic<unsigned> writes{0};
    const std::string tmp =
        path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(writes++);
    std::ofstream out(tmp, std::ios::binary);
    const std::uint64_t count = map->grid().points.size();
    out.write(kMagic, sizeof kMagic);
    out.write(reinterpret_cast<const char*>(&kFormatVersion), sizeof kFormatVersion);
    out.write(reinterpret_cast<const char*>(&count), sizeof count);
    out.write(reinterpret_cast<const char*>(map->grid().points.data()),
              static_cast<std::streamsize>(count * sizeof(GridPoint)));
    out.close();
    if (out) {
      std::filesystem::rename(tmp, path, ec);  // atomic: readers never see a partial file
      if (!ec) spdlog::info("radiomap: cached to {}", path);
    }
    if (!out || ec) {
      spdlog::warn("radiomap: could not write cache file {}", path);
      std::filesystem::remove(tmp, ec);
    }
  }
  return map;
}

RadioMapSampler::RadioMapSampler(std::shared_ptr<const RadioMap> map, const LinkModel& model,
                                 double hysteresis_dB)
    : map_(std::move(map)), exact_(model, hysteresis_dB), hysteresis_(hysteresis_dB > 0.0) {}

LinkState RadioMapSampler::sample(std::size_t index, const Position3& p,
                                  std::int32_t previous_serving) {
  const Grid& grid = map_->grid();
  const GridSpec& spec = grid.spec;
  const double gx = (p.x_m - spec.x_min_m) / spec.step_m;
  const double gy = (p.y_m - spec.y_min_m) / spec.step_m;
  const auto nx = static_cast<double>(spec.nx()), ny = static_cast<double>(spec.ny());
  if (p.z_m == spec.height_m && gx >= 0.0 && gy >= 0.0 && gx <= nx - 1.0 && gy <= ny - 1.0) {
    const auto i = std::min(static_cast<std::size_t>(gx), spec.nx() - 2);
    const auto j = std::min(static_cast<std::size_t>(gy), spec.ny() - 2);
    const GridPoint& a = grid.at(i, j);
    const GridPoint& b = grid.at(i + 1, j);
    const GridPoint& c = grid.at(i, j + 1);
    const GridPoint& d = grid.at(i + 1, j + 1);
    const bool same_cell =
        a.serving == b.serving && a.serving == c.serving && a.serving == d.serving;
    const bool same_link = a.disconnected == b.disconnected && a.disconnected == c.disconnected &&
                           a.disconnected == d.disconnected;
    // With hysteresis the serving cell depends on the previous one: only where the corners'
    // strongest cell is the one already serving is the map's answer the exact one.
    const bool no_memory = !hysteresis_ || previous_serving < 0 || previous_serving == a.serving;
    if (same_cell && same_link && no_memory) {
      ++map_samples_;
      const double fx = gx - static_cast<double>(i), fy = gy - static_cast<double>(j);
      auto lerp2 = [&](double va, double vb, double vc, double vd) {
        return (va * (1.0 - fx) + vb * fx) * (1.0 - fy) + (vc * (1.0 - fx) + vd * fx) * fy;
      };
      return {a.serving, lerp2(a.sinr_dB, b.sinr_dB, c.sinr_dB, d.sinr_dB),
              lerp2(a.rate_bps, b.rate_bps, c.rate_bps, d.rate_bps), a.disconnected};
    }
  }
  ++exact_samples_;
  return exact_.sample(index, p, previous_serving);
}

}  // namespace skylink
