#include "map_plots.hpp"

#include <spdlog/fmt/fmt.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <vector>

#include "skylink/client/gnuplot.hpp"
#include "skylink/common/csv.hpp"
#include "skylink/network/cells_csv.hpp"

namespace skylink::cli {
namespace {

void write_raster(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
}

// A colour per serving cell: hues spread by the golden ratio so neighbours differ.
void cell_colour(std::int32_t index, std::uint8_t rgb[3]) {
  const double hue = std::fmod(index * 0.6180339887498949, 1.0) * 6.0;
  const double s = 0.55, v = 0.95;
  const double f = hue - std::floor(hue);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (static_cast<int>(hue)) {
    case 1: r = q, g = v, b = p; break;
    case 2: r = p, g = v, b = t; break;
    case 3: r = p, g = q, b = v; break;
    case 4: r = t, g = p, b = v; break;
    case 5: r = v, g = p, b = q; break;
    default: break;
  }
  rgb[0] = static_cast<std::uint8_t>(255 * r);
  rgb[1] = static_cast<std::uint8_t>(255 * g);
  rgb[2] = static_cast<std::uint8_t>(255 * b);
}

std::string plot_header(const Grid& grid, const std::string& png, const std::string& title) {
  const GridSpec& s = grid.spec;
  return fmt::format(
      "set terminal pngcairo size 900,860 font 'sans,11'\n"
      "set output '{}'\n"
      "set title \"{}\"\n"
      "set size ratio -1\nunset key\nunset colorbox\n"
      "set xlabel 'x [m]'\nset ylabel 'y [m]'\n"
      "set xrange [{}:{}]\nset yrange [{}:{}]\n",
      png, title, s.x_min_m - s.step_m / 2, s.x_max_m + s.step_m / 2, s.y_min_m - s.step_m / 2,
      s.y_max_m + s.step_m / 2);
}

std::string raster_source(const Grid& grid, const std::string& file, const std::string& format) {
  const GridSpec& s = grid.spec;
  return fmt::format("'{}' binary array=({},{}) format='{}' origin=({},{}) dx={} dy={}", file,
                     s.nx(), s.ny(), format, s.x_min_m, s.y_min_m, s.step_m, s.step_m);
}

void write_sites(const Cells& cells, const std::string& path) {
  std::ofstream out(path);
  write_cells_csv(out, cells);
}


}  // namespace

bool plot_coverage(const Grid& grid, const Cells& cells, const std::string& dir) {
  std::vector<std::uint8_t> raster(grid.points.size());
  for (std::size_t k = 0; k < raster.size(); ++k) raster[k] = grid.points[k].disconnected ? 0 : 1;
  write_raster(dir + "/coverage.u8", raster);
  write_sites(cells, dir + "/cells.csv");
  const std::string script =
      plot_header(grid, "coverage.png",
                  fmt::format("Disconnected areas (black) at h = {} m", grid.spec.height_m)) +
      "set palette defined (0 'black', 1 '#e8e8e8')\nset cbrange [0:1]\n"
      "set datafile separator ','\n"
      "plot " + raster_source(grid, "coverage.u8", "%uchar") + " with image, \\\n"
      "     'cells.csv' every ::1 using 3:4 with points pt 7 ps 0.6 lc rgb '#d62728'\n";
  return client::write_and_run_gnuplot(dir + "/coverage.gp", script);
}

static void write_cells_raster(const Grid& grid, const std::string& path) {
  const std::size_t nx = grid.spec.nx(), ny = grid.spec.ny();
  std::vector<std::uint8_t> raster(3 * grid.points.size());
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      const std::int32_t serving = grid.at(i, j).serving;
      const bool border = (i + 1 < nx && grid.at(i + 1, j).serving != serving) ||
                          (j + 1 < ny && grid.at(i, j + 1).serving != serving);
      std::uint8_t* rgb = &raster[3 * (j * nx + i)];
      if (border) {
        rgb[0] = rgb[1] = rgb[2] = 0;
      } else {
        cell_colour(serving, rgb);
      }
    }
  }
  write_raster(path, raster);
}

bool plot_serving_cells(const Grid& grid, const Cells& cells, const std::string& dir) {
  write_cells_raster(grid, dir + "/cells.rgb");
  write_sites(cells, dir + "/cells.csv");
  const std::string script =
      plot_header(grid, "cells.png",
                  fmt::format("Serving cells and handover borders at h = {} m",
                              grid.spec.height_m)) +
      "set datafile separator ','\n"
      "plot " + raster_source(grid, "cells.rgb", "%uchar%uchar%uchar") + " with rgbimage, \\\n"
      "     'cells.csv' every ::1 using 3:4 with points pt 7 ps 0.6 lc rgb 'black'\n";
  return client::write_and_run_gnuplot(dir + "/cells.gp", script);
}

bool plot_trajectory(const Grid& grid, const Cells& cells, const std::string& dir,
                     const std::string& samples_csv, const std::vector<SampleRecord>& samples,
                     const std::string& title) {
  write_cells_raster(grid, dir + "/trajectory_cells.rgb");
  write_sites(cells, dir + "/cells.csv");
  // Every cell colour is a light tint, one of them green: the path is a saturated green / red
  // line over a black outline, so that it shows on any cell, and the markers have a black rim.
  constexpr const char* kConnected = "#00d000";
  constexpr const char* kDisconnected = "#ff2020";
  constexpr const char* kStart = "#1f4fff";
  constexpr const char* kEnd = "#ffd000";
  std::string script = plot_header(grid, "trajectory.png", title);
  script += fmt::format(
      "set datafile separator ','\n"
      "set key top left box opaque font ',10' samplen 2.5 spacing 1.2\n"
      "set palette defined (0 '{}', 1 '{}')\nset cbrange [0:1]\n",
      kConnected, kDisconnected);
  if (!samples.empty()) {
    // The two ends as inline data, first row the start.
    script += fmt::format("$ends << EOD\n{},{}\n{},{}\nEOD\n", format_number(samples.front().x_m),
                          format_number(samples.front().y_m), format_number(samples.back().x_m),
                          format_number(samples.back().y_m));
  }
  script += fmt::format(
      "plot {} with rgbimage notitle, \\\n"
      "     'cells.csv' every ::1 using 3:4 with points pt 7 ps 0.5 lc rgb 'black' title 'sites',"
      " \\\n"
      "     '{}' every ::1 using 2:3 with lines lw 6 lc rgb 'black' notitle, \\\n"
      "     '{}' every ::1 using 2:3:8 with lines lw 3 lc palette notitle, \\\n"
      "     NaN with lines lw 3 lc rgb '{}' title 'connected', \\\n"
      "     NaN with lines lw 3 lc rgb '{}' title 'disconnected'",
      raster_source(grid, "trajectory_cells.rgb", "%uchar%uchar%uchar"), samples_csv, samples_csv,
      kConnected, kDisconnected);
  if (!samples.empty()) {
    script += fmt::format(
        ", \\\n"
        "     $ends every ::0::0 with points pt 7 ps 2.6 lc rgb 'black' notitle, \\\n"
        "     $ends every ::0::0 with points pt 7 ps 1.9 lc rgb '{}' title 'start', \\\n"
        "     $ends every ::1::1 with points pt 5 ps 2.6 lc rgb 'black' notitle, \\\n"
        "     $ends every ::1::1 with points pt 5 ps 1.9 lc rgb '{}' title 'end'",
        kStart, kEnd);
  }
  script += "\n";
  return client::write_and_run_gnuplot(dir + "/trajectory.gp", script);
}

}  // namespace skylink::cli
