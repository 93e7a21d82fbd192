// skylink-stress --plot: stress.png of a short run is drawn from the whole timeline.csv (the
// file is closed before gnuplot reads it), and a plot that is not drawn is reported, never
// left behind as a blank picture.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "skylink/stress/stress_report.hpp"

namespace skylink::stress {
namespace {

namespace fs = std::filesystem;

// A short run: 3 s of loops, 5 per second, so timeline.csv is a few bytes only.
StressReport short_run() {
  StressOptions o;
  o.uavs = 5;
  o.procs = 1;
  std::vector<LoopRecord> loops;
  for (int second = 0; second < 3; ++second) {
    for (int k = 0; k < 5; ++k) {
      loops.push_back({static_cast<float>(second) + 0.1F * static_cast<float>(k), 1500.0F, 0.0F});
    }
  }
  return build_report(o, {}, loops, {}, {}, "");
}

bool is_png(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(8, '\0');
  in.read(head.data(), 8);
  return in && head == "\x89PNG\r\n\x1a\n";
}

class StressPlot : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("stress_plot_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    const char* path = std::getenv("PATH");
    saved_path_ = path != nullptr ? path : "";
  }
  void TearDown() override {
    ::setenv("PATH", saved_path_.c_str(), 1);
    fs::remove_all(dir_);
  }
  fs::path dir_;
  std::string saved_path_;
};

TEST_F(StressPlot, ShortRunIsPlottedFromTheWholeTimeline) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const StressReport r = short_run();
  ASSERT_EQ(r.timeline.size(), 3U);
  // gnuplot fails on a timeline.csv that is still empty (no valid points): drawn means it
  // read the rows.
  EXPECT_TRUE(write_report_files(r, dir_.string(), true));
  EXPECT_TRUE(is_png(dir_ / "stress.png"));
  std::ifstream csv(dir_ / "timeline.csv");
  std::stringstream text;
  text << csv.rdbuf();
  EXPECT_EQ(text.str(),
            "t_s,segments_per_s,loop_p50_ms,loop_p99_ms\n0,5,1.5,1.5\n1,5,1.5,1.5\n2,5,1.5,1.5\n");
}

TEST_F(StressPlot, PlotNotDrawnIsReportedAndLeavesNoPicture) {
  const StressReport r = short_run();
  std::ofstream(dir_ / "stress.png") << "a former run's";
  const fs::path empty = dir_ / "empty-bin";
  fs::create_directories(empty);
  ::setenv("PATH", empty.c_str(), 1);  // no gnuplot
  EXPECT_FALSE(write_report_files(r, dir_.string(), true));
  EXPECT_FALSE(fs::exists(dir_ / "stress.png"));
  EXPECT_TRUE(fs::exists(dir_ / "stress.json"));  // the other outputs are written
  EXPECT_TRUE(fs::exists(dir_ / "summary.txt"));
  EXPECT_TRUE(write_report_files(r, dir_.string(), false));  // no plot asked: nothing failed
}

}  // namespace
}  // namespace skylink::stress
