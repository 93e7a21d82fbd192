#include "sweep_plot.hpp"

#include <spdlog/fmt/fmt.h>

#include <fstream>

#include "skylink/client/gnuplot.hpp"
#include "skylink/common/csv.hpp"

namespace skylink::cli {
namespace {

// Columns of sweep_plot.dat, one block per learner: value, then (mean, ci95) for each of
// the five panels, then f, f_lo, f_hi.
const Stat SweepRow::*const kPanels[] = {&SweepRow::speed_mps, &SweepRow::travel_time_s,
                                         &SweepRow::mean_power_W, &SweepRow::disconnected_s,
                                         &SweepRow::ho_rate_per_s};
const char* const kLabels[] = {"mean speed [m/s]", "T_{tr} [s]", "mean power P_u [W]", "T_D [s]",
                               "HO rate R_H [1/s]"};
const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

void write_plot_data(const SweepResult& result, const std::string& path) {
  std::ofstream out(path);
  for (const PolicySpec& policy : result.spec.policies) {
    out << "# " << policy.text << '\n';
    for (const SweepRow& row : result.rows) {
      if (row.policy != policy.text) continue;
      out << format_number(row.value);
      for (const auto member : kPanels) {
        out << ' ' << format_number((row.*member).mean) << ' ' << format_number((row.*member).ci95);
      }
      out << ' ' << format_number(row.f) << ' ' << format_number(row.f_lo) << ' '
          << format_number(row.f_hi) << '\n';
    }
    out << "\n\n";
  }
}

}  // namespace

bool plot_sweep(const SweepResult& result, const std::string& dir) {
  write_plot_data(result, dir + "/sweep_plot.dat");
  const SweepRow* benchmark = nullptr;
  for (const SweepRow& row : result.rows) {
    if (row.policy == "random") benchmark = &row;
  }
  const std::string& param = result.spec.param;
  std::string script = fmt::format(
      "set terminal pngcairo size 1500,900 font 'sans,11'\nset output 'sweep.png'\n"
      "set key top right font ',9'\nset grid\n"
      "set multiplot layout 2,3 title \"Sweep of {} ({} runs per point, weights a = {},{},{},{})\"\n"
      "set xlabel '{}'\nset offsets graph 0.03, graph 0.03, 0, 0\n",
      param, result.spec.runs, result.spec.weights[0], result.spec.weights[1],
      result.spec.weights[2], result.spec.weights[3], param);
  const std::size_t learners = result.spec.policies.size();
  for (std::size_t panel = 0; panel < 6; ++panel) {
    const bool is_f = panel == 5;
    script += fmt::format("set ylabel '{}'\n", is_f ? "objective f" : kLabels[panel]);
    const double level = is_f ? 1.0 : (benchmark->*kPanels[panel]).mean;
    script += fmt::format("plot {} with lines lw 2 dt 2 lc rgb 'black' title 'benchmark (random)'",
                          format_number(level));
    const std::size_t mean_col = 2 + 2 * panel;
    for (std::size_t k = 0; k < learners; ++k) {
      const std::string columns =
          is_f ? "1:12:13:14" : fmt::format("1:{}:{}", mean_col, mean_col + 1);
      script += fmt::format(
          ", \\\n  'sweep_plot.dat' index {} using {} with yerrorlines lw 2 pt 7 lc rgb '{}' "
          "title '{}'",
          k, columns, kColours[k % 6], result.spec.policies[k].text);
    }
    script += "\n";
  }
  script += "unset multiplot\n";
  return client::write_and_run_gnuplot(dir + "/sweep.gp", script);
}

}  // namespace skylink::cli
