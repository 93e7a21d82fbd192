// skylink-stress with several service shards: the id split, the --shards checks, and the
// report's sums over the shards.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "skylink/stress/stress_options.hpp"
#include "skylink/stress/stress_report.hpp"

namespace skylink::stress {
namespace {

const FieldError* find_field(const FieldErrors& errors, const std::string& field) {
  for (const auto& e : errors) {
    if (e.field == field) return &e;
  }
  return nullptr;
}

TEST(StressShardRange, ContiguousEvenSplitOfTheIds) {
  StressOptions o;
  o.uavs = 10;
  o.shards = 3;
  // Boundaries floor(i * 10 / 3) = 0, 3, 6, 10 from id 1: [1, 3], [4, 6], [7, 10].
  EXPECT_EQ(shard_range(o, 0).first, 1U);
  EXPECT_EQ(shard_range(o, 0).last, 3U);
  EXPECT_EQ(shard_range(o, 1).first, 4U);
  EXPECT_EQ(shard_range(o, 1).last, 6U);
  EXPECT_EQ(shard_range(o, 2).first, 7U);
  EXPECT_EQ(shard_range(o, 2).last, 10U);
  EXPECT_EQ(shard_range(o, 2).size(), 4U);

  o.uavs = 2000;
  o.shards = 2;
  o.first_uav_id = 1001;  // [1001, 3000] in halves
  EXPECT_EQ(shard_range(o, 0).first, 1001U);
  EXPECT_EQ(shard_range(o, 0).last, 2000U);
  EXPECT_EQ(shard_range(o, 1).first, 2001U);
  EXPECT_EQ(shard_range(o, 1).last, 3000U);

  o.shards = 1;  // one shard serves everything
  EXPECT_EQ(shard_range(o, 0).first, 1001U);
  EXPECT_EQ(shard_range(o, 0).last, 3000U);
}

TEST(StressShardRange, EveryIdOnceAndSizesDifferByAtMostOne) {
  for (std::uint32_t uavs : {1U, 7U, 8U, 100U, 4999U}) {
    for (std::uint32_t shards = 1; shards <= std::min(uavs, kMaxShards); ++shards) {
      StressOptions o;
      o.uavs = uavs;
      o.shards = shards;
      o.first_uav_id = 5;
      std::uint32_t next = o.first_uav_id, smallest = uavs, largest = 0;
      for (std::uint32_t i = 0; i < shards; ++i) {
        const UavRange r = shard_range(o, i);
        ASSERT_EQ(r.first, next) << uavs << " UAVs, shard " << i << " of " << shards;
        ASSERT_LE(r.first, r.last) << uavs << " UAVs, shard " << i << " of " << shards;
        smallest = std::min(smallest, r.size());
        largest = std::max(largest, r.size());
        next = r.last + 1;
      }
      EXPECT_EQ(next, o.first_uav_id + uavs) << uavs << " UAVs over " << shards;
      EXPECT_LE(largest - smallest, 1U) << uavs << " UAVs over " << shards;
    }
  }
}

TEST(StressOptions, ShardsOutOfRangeNameFieldValueAndRange) {
  StressOptions o;
  o.shards = 0;
  const FieldErrors zero = validate_stress_options(o);
  const FieldError* e = find_field(zero, "--shards");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->value, "0");
  EXPECT_EQ(e->allowed, "[1, 8]");
  o.shards = 9;
  e = find_field(validate_stress_options(o), "--shards");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->value, "9");
  EXPECT_EQ(e->allowed, "[1, 8]");
  o.shards = 8;
  EXPECT_TRUE(validate_stress_options(o).empty());
}

TEST(StressOptions, MoreShardsThanUavsIsAnError) {
  StressOptions o;
  o.uavs = 3;
  o.procs = 1;
  o.shards = 4;
  const FieldErrors errors = validate_stress_options(o);
  ASSERT_EQ(errors.size(), 1U);
  EXPECT_EQ(errors[0].field, "--shards");
  EXPECT_EQ(errors[0].value, "4");
  EXPECT_NE(errors[0].allowed.find("at most the 3 UAVs"), std::string::npos) << errors[0].allowed;
  o.shards = 3;  // one UAV each is fine
  EXPECT_TRUE(validate_stress_options(o).empty());
}

std::string write_log(const std::string& name, const std::string& summary) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << "[x] [netsvc] [info] ready: domain=7\n" << summary << '\n';
  return path;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Two shards of 50 UAVs each, 1000 segments in all.
struct StressTwoShards : ::testing::Test {
  StressOptions o;
  WorkerResult w;
  std::vector<ShardRun> shards = std::vector<ShardRun>(2);

  void SetUp() override {
    o.uavs = 100;
    o.procs = 1;
    o.shards = 2;
    w.uavs = 100;
    w.accepted = 100;
    w.done = 100;
    w.segments = 1000;
    shards[0].ids = shard_range(o, 0);
    shards[0].idle = {1.0, 10240.0, 10240.0};  // cpu_s, rss_kib, peak_rss_kib
    shards[0].end = {3.0, 20000.0, 30720.0};
    shards[0].log = write_log("stress_shard0.log",
                              "[x] [netsvc] [info] summary: uavs ... dropped unknown=1 done=2");
    shards[1].ids = shard_range(o, 1);
    shards[1].idle = {0.5, 10240.0, 10240.0};
    shards[1].end = {1.5, 15000.0, 20480.0};
    shards[1].log = write_log(
        "stress_shard1.log", "[x] [netsvc] [info] summary: uavs ... dropped unknown=3 bad_speed=4");
  }
  void TearDown() override {
    for (const ShardRun& s : shards) std::remove(s.log.c_str());
  }
};

TEST_F(StressTwoShards, ServiceFiguresAreSumsOverTheShards) {
  const StressReport r = build_report(o, {w}, {}, shards);
  EXPECT_TRUE(r.problems.empty());
  // CPU: (3.0 + 1.5) - (1.0 + 0.5) = 3.0 s; per segment 3.0 s / 1000 = 3000 us.
  EXPECT_DOUBLE_EQ(r.service_cpu_s, 3.0);
  EXPECT_DOUBLE_EQ(r.service_cpu_us_per_segment, 3000.0);
  // Idle RSS 10240 + 10240 KiB; peak 30720 + 20480 = 51200 KiB; (51200 - 20480) / 100 UAVs.
  EXPECT_DOUBLE_EQ(r.service_idle.rss_kib, 20480.0);
  EXPECT_DOUBLE_EQ(r.service_end.peak_rss_kib, 51200.0);
  EXPECT_DOUBLE_EQ(r.service_kib_per_uav, 307.2);
  // Drops: each reason summed over the two logs' last summary lines.
  EXPECT_EQ(r.service_dropped.at("unknown"), 4U);
  EXPECT_EQ(r.service_dropped.at("done"), 2U);
  EXPECT_EQ(r.service_dropped.at("bad_speed"), 4U);
  // The shards line: ranges [1, 50], [51, 100]; CPU 3.0 - 1.0 and 1.5 - 0.5.
  EXPECT_NE(format_report(r).find("  shards         0: 1-50 CPU 2.0 s  1: 51-100 CPU 1.0 s"),
            std::string::npos)
      << format_report(r);
}

TEST_F(StressTwoShards, StressJsonHasOneEntryPerShard) {
  const StressReport r = build_report(o, {w}, {}, shards);
  const std::string dir = ::testing::TempDir() + "stress_shards_out";
  std::filesystem::create_directories(dir);
  write_report_files(r, dir, false);
  const std::string json = read_text(dir + "/stress.json");
  EXPECT_NE(json.find("\"range\": \"1-50\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"range\": \"51-100\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"shards\": 2"), std::string::npos) << json;  // in "options"
  std::filesystem::remove_all(dir);
}

TEST_F(StressTwoShards, OneShardHasNoShardsLine) {
  o.shards = 1;
  const StressReport r = build_report(o, {w}, {}, shards[0].idle, shards[0].end, shards[0].log);
  ASSERT_EQ(r.shards.size(), 1U);
  EXPECT_EQ(r.shards[0].ids.first, 1U);
  EXPECT_EQ(r.shards[0].ids.last, 100U);
  EXPECT_DOUBLE_EQ(r.service_cpu_s, 2.0);  // 3.0 - 1.0
  EXPECT_EQ(format_report(r).find("shards"), std::string::npos) << format_report(r);
}

}  // namespace
}  // namespace skylink::stress
