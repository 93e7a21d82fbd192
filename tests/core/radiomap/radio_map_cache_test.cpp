// Tests of the radio map's disk cache (load_or_build_radio_map): a map written once is read
// back equal, and builders racing on one cache folder (two service shards on one host) leave
// one whole cache file and no temporary files. With one shared temporary file name the race
// test failed about one run in two (a cache file that did not read back, a failed write).
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "skylink/network/hex_layout.hpp"
#include "skylink/radiomap/radio_map.hpp"

namespace skylink {
namespace {

namespace fs = std::filesystem;

class RadioMapCacheTest : public testing::Test {
 protected:
  RadioMapCacheTest() {
    dir_ = fs::temp_directory_path() /
           ("skylink-radiomap-cache-test-" + std::to_string(::getpid()) + "-" +
            testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    scenario_.radio_map.step_m = 50.0;   // builds take long enough to overlap
    scenario_.radio_map.refine = false;  // the border table has a test of its own below
    scenario_.radio_map.cache_dir = dir_.string();
  }
  ~RadioMapCacheTest() override { fs::remove_all(dir_); }

  std::vector<fs::path> files() const {
    std::vector<fs::path> out;
    if (!fs::exists(dir_)) return out;
    for (const auto& entry : fs::directory_iterator(dir_)) out.push_back(entry.path());
    return out;
  }

  fs::path dir_;
  Scenario scenario_;
  LinkModel model_{scenario_, make_hex_layout(scenario_.network, scenario_.antenna)};
};

void expect_same_points(const RadioMap& a, const RadioMap& b) {
  ASSERT_EQ(a.grid().points.size(), b.grid().points.size());
  for (std::size_t i = 0; i < a.grid().points.size(); ++i) {
    EXPECT_EQ(a.grid().points[i].serving, b.grid().points[i].serving) << i;
    EXPECT_EQ(a.grid().points[i].se_bps_per_Hz, b.grid().points[i].se_bps_per_Hz) << i;
  }
}

TEST_F(RadioMapCacheTest, WrittenOnceThenReadBackEqual) {
  const auto built = load_or_build_radio_map(scenario_, model_, 150.0, 1);
  const auto on_disk = files();
  ASSERT_EQ(on_disk.size(), 1U);
  EXPECT_EQ(on_disk[0].extension(), ".bin") << on_disk[0];
  const auto loaded = load_or_build_radio_map(scenario_, model_, 150.0, 1);
  ASSERT_GT(built->grid().points.size(), 0U);
  expect_same_points(*built, *loaded);
}

// A refined map over a small area: its border table reads back equal, and a file whose
// table is cut short or points out of bounds is rebuilt, never sampled.
class RefinedRadioMapCacheTest : public RadioMapCacheTest {
 protected:
  RefinedRadioMapCacheTest() {
    scenario_.network.area_m = {1000.0, 1000.0};
    scenario_.radio_map.step_m = 10.0;
    scenario_.radio_map.refine = true;
  }
};

void expect_same_borders(const RadioMap& a, const RadioMap& b) {
  ASSERT_EQ(a.borders().begin, b.borders().begin);
  ASSERT_EQ(a.borders().fine_rate_bps, b.borders().fine_rate_bps);
  ASSERT_EQ(a.borders().candidates.size(), b.borders().candidates.size());
  for (std::size_t k = 0; k < a.borders().candidates.size(); ++k) {
    EXPECT_EQ(a.borders().candidates[k].cell, b.borders().candidates[k].cell) << k;
    EXPECT_EQ(a.borders().candidates[k].fine, b.borders().candidates[k].fine) << k;
    EXPECT_EQ(a.borders().candidates[k].rate_bps[3], b.borders().candidates[k].rate_bps[3]) << k;
  }
}

TEST_F(RefinedRadioMapCacheTest, BorderTableReadBackEqual) {
  const auto built = load_or_build_radio_map(scenario_, model_, 150.0, 1);
  ASSERT_FALSE(built->borders().candidates.empty());
  ASSERT_FALSE(built->borders().fine_rate_bps.empty());
  const auto loaded = load_or_build_radio_map(scenario_, model_, 150.0, 1);
  expect_same_points(*built, *loaded);
  expect_same_borders(*built, *loaded);
}

TEST_F(RefinedRadioMapCacheTest, DamagedBorderTableIsRebuilt) {
  const auto built = load_or_build_radio_map(scenario_, model_, 150.0, 1);
  const auto on_disk = files();
  ASSERT_EQ(on_disk.size(), 1U);
  const auto size = fs::file_size(on_disk[0]);
  // Cut in the middle of the fine rates; then a candidate whose sub-grid lies past the end.
  fs::resize_file(on_disk[0], size - 8);
  std::ostringstream log;
  const auto previous = spdlog::default_logger();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>(
      "radiomap-test", std::make_shared<spdlog::sinks::ostream_sink_mt>(log)));
  const auto rebuilt = load_or_build_radio_map(scenario_, model_, 150.0, 1);
  {
    // The first candidate's `fine` index sits after the grid points and the begin table.
    std::fstream f(on_disk[0], std::ios::in | std::ios::out | std::ios::binary);
    const std::streamoff points =
        8 + 4 + 8 + static_cast<std::streamoff>(built->grid().points.size() * sizeof(GridPoint));
    const std::streamoff begin =
        8 + static_cast<std::streamoff>(built->borders().begin.size() * sizeof(std::uint32_t));
    f.seekp(points + begin + 8 + 4);
    const std::uint32_t past_the_end = 0x7fffffffu;
    f.write(reinterpret_cast<const char*>(&past_the_end), sizeof past_the_end);
  }
  const auto rebuilt_again = load_or_build_radio_map(scenario_, model_, 150.0, 1);
  spdlog::set_default_logger(previous);
  const std::string text = log.str();
  std::size_t unreadable = 0;
  for (auto at = text.find("unreadable"); at != std::string::npos;
       at = text.find("unreadable", at + 1)) {
    ++unreadable;
  }
  EXPECT_EQ(unreadable, 2U) << text;
  expect_same_borders(*built, *rebuilt);
  expect_same_borders(*built, *rebuilt_again);
}

TEST_F(RadioMapCacheTest, RacingBuildersLeaveOneWholeFileAndNoTemporaries) {
  // The cache's log lines, to check that no builder failed to write its copy.
  std::ostringstream log;
  const auto previous = spdlog::default_logger();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>(
      "radiomap-test", std::make_shared<spdlog::sinks::ostream_sink_mt>(log)));
  constexpr int kBuilders = 8;
  std::vector<std::shared_ptr<const RadioMap>> maps(kBuilders);
  std::vector<std::thread> builders;
  for (int i = 0; i < kBuilders; ++i) {
    builders.emplace_back([&, i] {
      maps[static_cast<std::size_t>(i)] = load_or_build_radio_map(scenario_, model_, 150.0, 1);
    });
  }
  for (std::thread& t : builders) t.join();
  const auto on_disk = files();
  // The file left must read back whole: the next load takes it instead of building again.
  const std::size_t before_load = log.str().size();
  const auto loaded = load_or_build_radio_map(scenario_, model_, 150.0, 1);
  spdlog::set_default_logger(previous);
  const std::string text = log.str();
  EXPECT_EQ(text.find("could not write"), std::string::npos) << text;
  EXPECT_EQ(text.find("unreadable"), std::string::npos) << text;
  EXPECT_NE(text.find("loaded from", before_load), std::string::npos) << text;
  ASSERT_EQ(on_disk.size(), 1U) << "left: " << (on_disk.empty() ? "" : on_disk.back().string());
  EXPECT_EQ(on_disk[0].extension(), ".bin") << on_disk[0];
  for (const auto& map : maps) expect_same_points(*map, *loaded);
}

}  // namespace
}  // namespace skylink
