#include "skylink/stress/stress_report.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "skylink/stress/stress_options.hpp"

namespace skylink::stress {
namespace {

bool has_field(const FieldErrors& errors, const std::string& field) {
  for (const auto& e : errors) {
    if (e.field == field) return true;
  }
  return false;
}

TEST(StressOptions, DefaultsAreValidAndBadValuesNameTheirField) {
  EXPECT_TRUE(validate_stress_options(StressOptions{}).empty());
  StressOptions o;
  o.uavs = 0;
  o.procs = 0;
  o.faulty_pct = 101;
  o.clock = "sometimes";
  o.time_scale = 0;
  o.max_segments = 0;
  o.command_deadline_s = -1;
  const FieldErrors errors = validate_stress_options(o);
  for (const char* field : {"--uavs", "--procs", "--faulty-pct", "--clock", "--time-scale",
                            "--max-segments", "--command-deadline"}) {
    EXPECT_TRUE(has_field(errors, field)) << field;
  }
  StressOptions too_many_procs;
  too_many_procs.uavs = 3;
  too_many_procs.procs = 4;
  EXPECT_TRUE(has_field(validate_stress_options(too_many_procs), "--procs"));
}

TEST(FleetSplit, HealthyIdsSplitEvenlyThenTheFaultyOnes) {
  StressOptions o;
  o.uavs = 10;
  o.procs = 3;
  o.faulty_pct = 20;  // 2 faulty: ids 9 and 10
  const FleetSplit s = split_fleet(o);
  EXPECT_EQ(s.healthy, 8U);
  EXPECT_EQ(s.faulty, 2U);
  // 8 over 3 processes: [1, 2], [3, 5], [6, 8] (floor(i * 8 / 3) boundaries).
  EXPECT_EQ(s.first(o, 0), 1U);
  EXPECT_EQ(s.last(o, 0), 2U);
  EXPECT_EQ(s.first(o, 1), 3U);
  EXPECT_EQ(s.last(o, 1), 5U);
  EXPECT_EQ(s.first(o, 2), 6U);
  EXPECT_EQ(s.last(o, 2), 8U);
  EXPECT_EQ(s.first(o, 3), 9U);
  EXPECT_EQ(s.last(o, 3), 10U);
  o.faulty_pct = 0;
  const FleetSplit none = split_fleet(o);
  EXPECT_GT(none.first(o, 3), none.last(o, 3));  // no faulty process
}

TEST(Percentiles, NearestRank) {
  // 1..100: p50 = 50, p90 = 90, p99 = 99 by nearest rank (ceil(q n)-th smallest).
  std::vector<float> v;
  for (int i = 100; i >= 1; --i) v.push_back(static_cast<float>(i));
  const Percentiles p = percentiles(v);
  EXPECT_EQ(p.count, 100U);
  EXPECT_EQ(p.p50, 50.0);
  EXPECT_EQ(p.p90, 90.0);
  EXPECT_EQ(p.p99, 99.0);
  EXPECT_EQ(p.max, 100.0);
  EXPECT_EQ(percentiles({}).count, 0U);
  EXPECT_EQ(percentiles({7.0F}).p99, 7.0);
}

TEST(ServiceLog, LastSummaryLineGivesTheDropCounts) {
  const std::string path = ::testing::TempDir() + "stress_netsvc.log";
  {
    std::ofstream log(path);
    log << "[x] [netsvc] [info] summary: uavs ... dropped unknown=1 done=0 bad_speed=2\n"
        << "[x] [registry] [warning] uav=3 seg=1: command dropped reason=bad_speed\n"
        << "[x] [netsvc] [info] summary: uavs ... dropped unknown=4 done=5 bad_speed=6\n";
  }
  const auto counts = last_dropped_counts(path);
  EXPECT_EQ(counts.at("unknown"), 4U);
  EXPECT_EQ(counts.at("done"), 5U);
  EXPECT_EQ(counts.at("bad_speed"), 6U);
  EXPECT_TRUE(last_dropped_counts(path + ".missing").empty());
  std::remove(path.c_str());
}

TEST(Verdict, LostDuplicatedAndUnansweredAreProblems) {
  StressOptions o;
  o.uavs = 4;
  WorkerResult w;
  w.uavs = 4;
  w.accepted = 4;
  w.done = 4;
  w.segments = 40;
  EXPECT_TRUE(build_report(o, {w}, {}, {}, {}, "").problems.empty());
  WorkerResult lost = w;
  lost.done = 3;
  lost.timed_out = 1;
  lost.duplicates = 2;
  const StressReport r = build_report(o, {lost}, {}, {}, {}, "");
  EXPECT_EQ(r.kpis_lost, 1U);
  EXPECT_EQ(r.problems.size(), 2U);  // a lost KPI, duplicates
  WorkerResult faulty;
  faulty.kind = "faulty";
  faulty.uavs = 3;
  faulty.dying = faulty.stalling = faulty.lying = 1;
  faulty.expired = 0;  // the dying one should have expired
  faulty.done = 3;
  EXPECT_EQ(build_report(o, {w, faulty}, {}, {}, {}, "").problems.size(), 2U);
}

TEST(Throughput, SegmentsOverTheLoopsSpanAndTheSustainedMedian) {
  StressOptions o;
  std::vector<LoopRecord> loops;
  // 4 s of loops: 10, 20, 30, 40 per second; sustained = median of the inner seconds 20, 30.
  for (int second = 0; second < 4; ++second) {
    for (int k = 0; k < 10 * (second + 1); ++k) {
      loops.push_back({static_cast<float>(second) +
                           0.5F * static_cast<float>(k) / static_cast<float>(10 * (second + 1)),
                       1000.0F, 0.0F});
    }
  }
  const StressReport r = build_report(o, {}, loops, {}, {}, "");
  ASSERT_EQ(r.timeline.size(), 4U);
  EXPECT_EQ(r.timeline[2].segments, 30U);
  EXPECT_EQ(r.sustained_segments_per_s, 20.0);  // nearest-rank median of {20, 30}
  EXPECT_EQ(r.loop_ms.p50, 1.0);
}

}  // namespace
}  // namespace skylink::stress
