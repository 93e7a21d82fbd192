// Tests of the radio map's disk cache (load_or_build_radio_map): a map written once is read
// back equal, and builders racing on one cache folder (two service shards on one host) leave
// one whole cache file and no temporary files. With one shared temporary file name the race
// test failed about one run in two (a cache file that did not read back, a failed write).
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <filesystem>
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
    scenario_.radio_map.step_m = 50.0;  // builds take long enough to overlap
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
