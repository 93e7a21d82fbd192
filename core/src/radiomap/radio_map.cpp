#include "skylink/radiomap/radio_map.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "skylink/common/csv.hpp"
#include "skylink/common/units.hpp"
#include "skylink/config/load_scenario.hpp"
#include "skylink/network/cells_csv.hpp"

namespace skylink {
namespace {

// 2: 32-byte grid points, then the border table (empty unless radio_map.refine).
constexpr std::uint32_t kFormatVersion = 2;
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

namespace {

// The lines of `yaml` (scenario_to_yaml()) in the sections a map depends on: network, antenna,
// channel, link without link.handover (the a3 model reads the map, it does not shape it),
// and radio_map. A key added to any other section leaves every map's key as it was.
std::string map_relevant_yaml(const std::string& yaml) {
  std::istringstream in(yaml);
  std::string line, out;
  bool keep = false, in_handover = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != ' ') {
      const std::string section = line.substr(0, line.find(':'));
      keep = section == "network" || section == "antenna" || section == "channel" ||
             section == "link" || section == "radio_map";
      in_handover = false;
    } else if (keep && line.rfind("  handover:", 0) == 0) {
      in_handover = true;
    } else if (in_handover && line.rfind("    ", 0) != 0) {
      in_handover = false;
    }
    if (keep && !in_handover) out += line + '\n';
  }
  return out;
}

}  // namespace

std::string radio_map_key(const Scenario& scenario, const Cells& cells, double height_m) {
  // Only the sections the link depends on; the mission and learning sections do not matter.
  Scenario relevant;
  relevant.network = scenario.network;
  relevant.network.cells_csv.clear();  // the cells themselves are hashed below
  relevant.antenna = scenario.antenna;
  relevant.channel = scenario.channel;
  relevant.link = scenario.link;
  relevant.radio_map.step_m = scenario.radio_map.step_m;
  relevant.radio_map.refine = scenario.radio_map.refine;
  std::ostringstream text;
  text << map_relevant_yaml(scenario_to_yaml(relevant)) << "height_m=" << format_number(height_m)
       << " version=" << kFormatVersion << '\n';
  write_cells_csv(text, cells);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(text.str())));
  return hex;
}

namespace {

template <class T>
bool read_vector(std::istream& in, std::vector<T>& v, std::uint64_t limit) {
  std::uint64_t count = 0;
  in.read(reinterpret_cast<char*>(&count), sizeof count);
  if (!in || count > limit) return false;
  v.resize(count);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(count * sizeof(T)));
  return static_cast<bool>(in);
}

template <class T>
void write_vector(std::ostream& out, const std::vector<T>& v) {
  const std::uint64_t count = v.size();
  out.write(reinterpret_cast<const char*>(&count), sizeof count);
  out.write(reinterpret_cast<const char*>(v.data()),
            static_cast<std::streamsize>(count * sizeof(T)));
}

// Whether a border table read from a file can be sampled without reading out of bounds.
bool consistent(const BorderTable& t, std::size_t cell_count) {
  for (std::size_t s = 0; s + 1 < t.begin.size(); ++s) {
    if (t.begin[s + 1] < t.begin[s] || t.begin[s + 1] - t.begin[s] > kMaxBorderCandidates) {
      return false;
    }
  }
  for (const BorderCandidate& c : t.candidates) {
    if (c.cell < 0 || static_cast<std::size_t>(c.cell) >= cell_count) return false;
    if (c.fine != kNoFineGrid && std::size_t{c.fine} + kFinePoints > t.fine_rate_bps.size()) {
      return false;
    }
  }
  return true;
}

// The map in a cache file, or nullptr when the file is not one of this spec and format.
std::shared_ptr<const RadioMap> read_map_file(std::istream& in, const GridSpec& spec, bool refined,
                                              std::size_t cell_count) {
  char magic[8];
  std::uint32_t version = 0;
  in.read(magic, sizeof magic);
  in.read(reinterpret_cast<char*>(&version), sizeof version);
  if (!in || !std::equal(magic, magic + 8, kMagic) || version != kFormatVersion) return nullptr;
  const std::uint64_t points = spec.nx() * spec.ny();
  Grid grid;
  grid.spec = spec;
  BorderTable borders;
  if (!read_vector(in, grid.points, points) || grid.points.size() != points) return nullptr;
  const std::uint64_t squares = (spec.nx() - 1) * (spec.ny() - 1);
  if (!read_vector(in, borders.begin, squares + 1) ||
      borders.begin.size() != (refined ? squares + 1 : 0)) {
    return nullptr;
  }
  const std::uint64_t candidates = borders.begin.empty() ? 0 : borders.begin.back();
  if (!read_vector(in, borders.candidates, candidates) || borders.candidates.size() != candidates) {
    return nullptr;
  }
  if (!read_vector(in, borders.fine_rate_bps, candidates * kFinePoints) ||
      !consistent(borders, cell_count)) {
    return nullptr;
  }
  return std::make_shared<const RadioMap>(std::move(grid), std::move(borders));
}

void write_map_file(std::ostream& out, const RadioMap& map) {
  out.write(kMagic, sizeof kMagic);
  out.write(reinterpret_cast<const char*>(&kFormatVersion), sizeof kFormatVersion);
  write_vector(out, map.grid().points);
  write_vector(out, map.borders().begin);
  write_vector(out, map.borders().candidates);
  write_vector(out, map.borders().fine_rate_bps);
}

std::shared_ptr<const RadioMap> build_map(const Scenario& scenario, const LinkModel& model,
                                          const GridSpec& spec, unsigned threads) {
  const auto start = std::chrono::steady_clock::now();
  spdlog::info("radiomap: building h={} m, {} x {} points at {} m", spec.height_m, spec.nx(),
               spec.ny(), spec.step_m);
  Grid grid = evaluate_grid(model, spec, threads);
  const double grid_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  BorderTable borders;
  if (scenario.radio_map.refine) borders = build_border_table(model, grid, threads);
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  auto map = std::make_shared<const RadioMap>(std::move(grid), std::move(borders));
  std::size_t border_squares = 0;
  for (std::size_t s = 0; s < map->borders().squares(); ++s) {
    border_squares += map->borders().begin[s + 1] > map->borders().begin[s] ? 1 : 0;
  }
  spdlog::info(
      "radiomap: h={} m built in {:.1f} s (grid {:.1f} s, borders {:.1f} s: {} squares, {} "
      "candidates), {:.1f} MB",
      spec.height_m, total_s, grid_s, total_s - grid_s, border_squares,
      map->borders().candidates.size(), static_cast<double>(map->memory_bytes()) / 1e6);
  return map;
}

}  // namespace

std::shared_ptr<const RadioMap> load_or_build_radio_map(const Scenario& scenario,
                                                        const LinkModel& model, double height_m,
                                                        unsigned threads) {
  const GridSpec spec = radio_map_spec(scenario, height_m);
  const bool refined = scenario.radio_map.refine;
  const std::string dir = radio_map_cache_dir(scenario.radio_map);
  std::string path;
  if (!dir.empty()) {
    path = dir + "/radiomap-" + radio_map_key(scenario, model.cells(), height_m) + ".bin";
    std::ifstream in(path, std::ios::binary);
    if (in) {
      if (auto map = read_map_file(in, spec, refined, model.cell_count())) {
        spdlog::info("radiomap: h={} m loaded from {}", height_m, path);
        return map;
      }
      spdlog::warn("radiomap: ignoring unreadable cache file {}", path);
    }
  }
  auto map = build_map(scenario, model, spec, threads);
  if (!path.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    // A name of this writer's own: two processes building the same map (two service shards
    // on one host) must not write into one temporary file.
    static std::atomic<unsigned> writes{0};
    const std::string tmp =
        path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(writes++);
    std::ofstream out(tmp, std::ios::binary);
    write_map_file(out, *map);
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

namespace {

// Guard band at coverage-hole edges: a border-square sample whose rate, interpolated on the
// sub-grid, is within kLinkGuard_rel of the target rate is evaluated exactly, because the
// interpolation error could move the hole's edge there. bench/radio_map_error shows no
// connectivity flip from 0.03 % up; 0.1 % leaves a margin (docs/performance.md).
constexpr double kLinkGuard_rel = 0.001;

// Bilinear interpolation over a square's corners (i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1).
double lerp2(double fx, double fy, double va, double vb, double vc, double vd) {
  return (va * (1.0 - fx) + vb * fx) * (1.0 - fy) + (vc * (1.0 - fx) + vd * fx) * fy;
}

template <class T>
double lerp2(double fx, double fy, const T (&v)[4]) {
  return lerp2(fx, fy, v[0], v[1], v[2], v[3]);
}

// Catmull-Rom weights of the points at -1, 0, 1, 2 for a position t in [0, 1] (Keys 1981,
// cubic convolution with a = -1/2): the curve passes through the grid values, and its error
// falls as the cube of the step instead of the square (docs/performance.md).
std::array<double, 4> catmull_rom_weights(double t) {
  const double t2 = t * t, t3 = t2 * t;
  return {0.5 * (-t3 + 2.0 * t2 - t), 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0),
          0.5 * (-3.0 * t3 + 4.0 * t2 + t), 0.5 * (t3 - t2)};
}

// Bicubic SINR and rate in square (i, j), a smooth square (RadioMap::smooth).
LinkState cubic_interpolation(const Grid& grid, std::size_t i, std::size_t j, double fx,
                              double fy) {
  const auto wx = catmull_rom_weights(fx), wy = catmull_rom_weights(fy);
  double sinr_dB = 0.0, rate_bps = 0.0;
  for (std::size_t v = 0; v < 4; ++v) {
    for (std::size_t u = 0; u < 4; ++u) {
      const GridPoint& q = grid.at(i - 1 + u, j - 1 + v);
      sinr_dB += wx[u] * wy[v] * q.sinr_dB;
      rate_bps += wx[u] * wy[v] * q.rate_bps;
    }
  }
  // The points agree on the connectivity; the curve may overshoot between them, so the flag
  // is the points', as for bilinear squares.
  const GridPoint& a = grid.at(i, j);
  return LinkState{a.serving, sinr_dB, rate_bps, a.disconnected};
}

// Whether the 4 x 4 neighbourhood of square (i, j) lies in the grid and agrees on the serving
// cell and the connectivity.
bool smooth_neighbourhood(const Grid& grid, std::size_t i, std::size_t j) {
  if (i < 1 || j < 1 || i + 2 >= grid.spec.nx() || j + 2 >= grid.spec.ny()) return false;
  const GridPoint& a = grid.at(i, j);
  for (std::size_t v = j - 1; v <= j + 2; ++v) {
    for (std::size_t u = i - 1; u <= i + 2; ++u) {
      const GridPoint& q = grid.at(u, v);
      if (q.serving != a.serving || q.disconnected != a.disconnected) return false;
    }
  }
  return true;
}

}  // namespace

RadioMap::RadioMap(Grid grid, BorderTable borders)
    : grid_(std::move(grid)), borders_(std::move(borders)) {
  if (borders_.empty()) return;
  const std::size_t sx = grid_.spec.nx() - 1, sy = grid_.spec.ny() - 1;
  smooth_.assign(sx * sy, 0);
  for (std::size_t j = 0; j < sy; ++j) {
    for (std::size_t i = 0; i < sx; ++i) smooth_[j * sx + i] = smooth_neighbourhood(grid_, i, j);
  }
}

RadioMapSampler::RadioMapSampler(std::shared_ptr<const RadioMap> map, const LinkModel& model,
                                 double hysteresis_dB)
    : map_(std::move(map)),
      exact_(model, hysteresis_dB),
      hysteresis_(hysteresis_dB > 0.0),
      hysteresis_linear_(db_to_linear(hysteresis_dB)),
      model_(model),
      target_rate_bps_(model.target_rate_bps()) {}

bool RadioMapSampler::sample_border(std::size_t square, const Position3& p, double fx, double fy,
                                    std::int32_t previous_serving, LinkState& out) const {
  const BorderTable& table = map_->borders();
  const BorderCandidate* first = table.candidates.data() + table.begin[square];
  const auto n = static_cast<std::size_t>(table.begin[square + 1] - table.begin[square]);
  std::array<std::int32_t, kMaxBorderCandidates> cells{};
  std::array<double, kMaxBorderCandidates> mean_mW{};
  for (std::size_t k = 0; k < n; ++k) cells[k] = first[k].cell;
  // Association from the candidates' exact mean powers (paper Section II-B): the border is
  // where the exact model puts it; only SINR and rate come from the table.
  model_.mean_powers_mW(p, cells.data(), n, mean_mW.data());
  std::size_t best = 0;
  for (std::size_t k = 1; k < n; ++k) {
    if (mean_mW[k] > mean_mW[best]) best = k;  // sorted by cell: ties keep the lowest index
  }
  std::size_t serving = best;
  if (hysteresis_ && previous_serving >= 0 && previous_serving != cells[best]) {
    const auto* previous = std::find(cells.begin(), cells.begin() + n, previous_serving);
    if (previous == cells.begin() + n) return false;  // the previous cell is no candidate
    const auto k = static_cast<std::size_t>(previous - cells.begin());
    // select_serving(): the previous cell stays unless the strongest beats it by more than
    // the hysteresis.
    if (mean_mW[best] <= mean_mW[k] * hysteresis_linear_) serving = k;
  }
  return candidate_state(first[serving], fx, fy, out);
}

bool RadioMapSampler::candidate_state(const BorderCandidate& c, double fx, double fy,
                                      LinkState& out) const {
  const BorderTable& table = map_->borders();
  double rate_bps = 0.0;
  if (c.fine == kNoFineGrid) {
    // Every corner is more than kHoleBand_rel from the target: so is the whole square.
    rate_bps = lerp2(fx, fy, c.rate_bps);
  } else {
    constexpr auto kSub = static_cast<double>(kSubdivisions);
    const auto u = std::min(static_cast<std::size_t>(fx * kSub), kSubdivisions - 1);
    const auto v = std::min(static_cast<std::size_t>(fy * kSub), kSubdivisions - 1);
    const float* f = table.fine_rate_bps.data() + c.fine + v * (kSubdivisions + 1) + u;
    rate_bps = lerp2(fx * kSub - static_cast<double>(u), fy * kSub - static_cast<double>(v), f[0],
                     f[1], f[kSubdivisions + 1], f[kSubdivisions + 2]);
    if (std::abs(rate_bps - target_rate_bps_) < kLinkGuard_rel * target_rate_bps_) return false;
  }
  out = {c.cell, lerp2(fx, fy, c.sinr_dB), rate_bps, rate_bps < target_rate_bps_};
  return true;
}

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
    const double fx = gx - static_cast<double>(i), fy = gy - static_cast<double>(j);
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
      if (map_->smooth(j * (spec.nx() - 1) + i)) return cubic_interpolation(grid, i, j, fx, fy);
      // Written out here as before the border table: the compiler's contraction of this
      // expression into fused multiply-adds is part of the unrefined map's output.
      auto bilinear = [&](double va, double vb, double vc, double vd) {
        return (va * (1.0 - fx) + vb * fx) * (1.0 - fy) + (vc * (1.0 - fx) + vd * fx) * fy;
      };
      return {a.serving, bilinear(a.sinr_dB, b.sinr_dB, c.sinr_dB, d.sinr_dB),
              bilinear(a.rate_bps, b.rate_bps, c.rate_bps, d.rate_bps), a.disconnected};
    }
    LinkState state;
    if (!map_->borders().empty() && !(same_cell && same_link) &&
        sample_border(j * (spec.nx() - 1) + i, p, fx, fy, previous_serving, state)) {
      ++map_samples_;
      ++border_samples_;
      return state;
    }
  }
  ++exact_samples_;
  return exact_.sample(index, p, previous_serving);
}

LinkState RadioMapSampler::sample_cell(const Position3& p, std::int32_t cell) {
  // The square is found as in sample(), written out again on purpose: moving sample()'s
  // lines into a shared function changed the compiler's fused multiply-adds in the
  // interpolations that follow, and with them the last bits of the ideal model's output.
  const GridSpec& spec = map_->grid().spec;
  const double gx = (p.x_m - spec.x_min_m) / spec.step_m;
  const double gy = (p.y_m - spec.y_min_m) / spec.step_m;
  const auto nx = static_cast<double>(spec.nx()), ny = static_cast<double>(spec.ny());
  if (p.z_m == spec.height_m && gx >= 0.0 && gy >= 0.0 && gx <= nx - 1.0 && gy <= ny - 1.0) {
    const auto i = std::min(static_cast<std::size_t>(gx), spec.nx() - 2);
    const auto j = std::min(static_cast<std::size_t>(gy), spec.ny() - 2);
    const std::size_t square = j * (spec.nx() - 1) + i;
    const Grid& grid = map_->grid();
    const std::int32_t corner = grid.at(i, j).serving;
    const bool uniform = corner == grid.at(i + 1, j).serving &&
                         corner == grid.at(i, j + 1).serving &&
                         corner == grid.at(i + 1, j + 1).serving;
    const BorderTable& table = map_->borders();
    if (uniform && corner == cell) {
      const LinkState state = sample(0, p, -1);
      if (state.serving == cell) return state;
    } else if (!table.empty() && table.begin[square + 1] > table.begin[square]) {
      const BorderCandidate* first = table.candidates.data() + table.begin[square];
      const BorderCandidate* last = table.candidates.data() + table.begin[square + 1];
      const auto* c =
          std::find_if(first, last, [cell](const BorderCandidate& b) { return b.cell == cell; });
      LinkState state;
      if (c != last &&
          candidate_state(*c, gx - static_cast<double>(i), gy - static_cast<double>(j), state)) {
        ++map_samples_;
        ++border_samples_;
        return state;
      }
    }
    LinkState state;
    if (corner_interpolation(i, j, gx - static_cast<double>(i), gy - static_cast<double>(j), cell,
                             state)) {
      ++map_samples_;
      return state;
    }
  }
  ++exact_samples_;
  return exact_.sample_cell(p, cell);
}

bool RadioMapSampler::corner_interpolation(std::size_t i, std::size_t j, double fx, double fy,
                                           std::int32_t cell, LinkState& out) {
  // Bounds the memory of a sampler that lives through many missions (a sweep's worker).
  constexpr std::size_t kMaxCornerStates = 1u << 20;
  if (corner_states_.size() > kMaxCornerStates) corner_states_.clear();
  const GridSpec& spec = map_->grid().spec;
  double sinr_dB[4], rate_bps[4];
  const std::size_t points[4] = {j * spec.nx() + i, j * spec.nx() + i + 1, (j + 1) * spec.nx() + i,
                                 (j + 1) * spec.nx() + i + 1};
  for (int k = 0; k < 4; ++k) {
    const auto key =
        (static_cast<std::uint64_t>(points[k]) << 32) | static_cast<std::uint32_t>(cell);
    auto [it, inserted] = corner_states_.try_emplace(key);
    if (inserted) {
      const std::size_t pi = points[k] % spec.nx(), pj = points[k] / spec.nx();
      const LinkState corner = exact_.sample_cell({spec.x(pi), spec.y(pj), spec.height_m}, cell);
      it->second = {corner.sinr_dB, corner.rate_bps};
    }
    sinr_dB[k] = it->second.first;
    rate_bps[k] = it->second.second;
  }
  // As in a uniform square: the corners agree on connectivity, each clear of the target by
  // the hole band, so the interpolated rate is on their side of it.
  for (const double r : rate_bps) {
    if (std::abs(r - target_rate_bps_) < kHoleBand_rel * target_rate_bps_) return false;
    if ((r < target_rate_bps_) != (rate_bps[0] < target_rate_bps_)) return false;
  }
  const double rate = lerp2(fx, fy, rate_bps);
  out = {cell, lerp2(fx, fy, sinr_dB), rate, rate < target_rate_bps_};
  return true;
}

}  // namespace skylink
