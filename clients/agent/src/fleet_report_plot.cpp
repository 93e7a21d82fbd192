// The fleet report's bar chart (fleet_report.hpp, plot_comparison).
#include <spdlog/fmt/fmt.h>

#include <cmath>
#include <fstream>

#include "skylink/agent/fleet_report.hpp"
#include "skylink/client/gnuplot.hpp"
#include "skylink/common/csv.hpp"

namespace skylink::agent {

bool plot_comparison(const FleetComparison& c, const std::string& dir) {
  // gnuplot's enhanced text: T_{tr} is T with subscript tr.
  const char* const labels[4] = {"T_{tr}", "P", "T_D", "R_H"};
  {
    std::ofstream out(dir + "/fleet_report.dat");
    out << "# indicator learner/benchmark benchmark/benchmark\n";
    for (std::size_t i = 0; i < 4; ++i) {
      // A benchmark mean of 0 with a learner mean above it has no finite ratio: no bar.
      const std::string ratio = std::isfinite(c.ratios[i]) ? format_number(c.ratios[i]) : "NaN";
      out << '"' << labels[i] << "\" " << ratio << " 1\n";
    }
  }
  const std::string script = fmt::format(
      "set terminal pngcairo size 900,600 font 'sans,11'\n"
      "set output 'fleet_report.png'\n"
      "set title \"{} against {} on {} common trajectories: f = {:.4f} (a = {},{},{},{})\"\n"
      "set style data histograms\n"
      "set style histogram clustered gap 1\n"
      "set style fill solid 0.85 border -1\n"
      "set boxwidth 0.9\n"
      "set ylabel 'mean over the fleet / benchmark mean'\n"
      "set yrange [0:*]\n"
      "set grid ytics\n"
      "set key top left\n"
      "plot 'fleet_report.dat' using 2:xtic(1) title '{}' lc rgb '#1f77b4', \\\n"
      "     '' using 3 title '{} (benchmark)' lc rgb '#9a9a9a'\n",
      c.learner_policy, c.benchmark_policy, c.matched, c.f, format_number(c.weights[0]),
      format_number(c.weights[1]), format_number(c.weights[2]), format_number(c.weights[3]),
      c.learner_policy, c.benchmark_policy);
  return client::write_and_run_gnuplot(dir + "/fleet_report.gp", script);
}

}  // namespace skylink::agent
