// skylink-stress reads the service's /metrics: the text format, the drops by reason, the sums
// over shards, and a real HTTP GET on loopback (against the service's exposer, in-process).
#include "skylink/stress/metrics_scrape.hpp"

#include <gtest/gtest.h>

#include "skylink/stress/stress_report.hpp"

namespace skylink::stress {
namespace {

const char* kText =
    "# HELP skylink_commands_dropped_total SpeedCommands dropped, by reason\n"
    "# TYPE skylink_commands_dropped_total counter\n"
    "skylink_commands_dropped_total{reason=\"bad_speed\"} 20\n"
    "skylink_commands_dropped_total{reason=\"unknown\"} 3\n"
    "skylink_kpis_published_total 586\n"
    "skylink_missions_total{outcome=\"done\"} 58\n"
    "skylink_missions_total{outcome=\"expired\"} 2\n"
    "skylink_registrations_total{outcome=\"accepted\"} 60\n"
    "skylink_commands_total{outcome=\"received\"} 609\n"
    "skylink_commands_total{outcome=\"accepted\"} 586\n"
    "exposer_request_latencies{quantile=\"0.5\"} Nan\n"
    "skylink_segment_compute_seconds_sum 0.19105456899999991\n";

TEST(MetricsScrape, ParsesTheTextFormat) {
  const MetricSeries s = parse_prometheus_text(kText);
  EXPECT_EQ(series_value(s, "skylink_kpis_published_total"), 586.0);
  EXPECT_EQ(series_value(s, "skylink_missions_total{outcome=\"expired\"}"), 2.0);
  EXPECT_DOUBLE_EQ(series_value(s, "skylink_segment_compute_seconds_sum"), 0.19105456899999991);
  EXPECT_EQ(series_value(s, "no_such_series"), 0.0);
  EXPECT_EQ(s.count("# TYPE skylink_commands_dropped_total"), 0U);
}

TEST(MetricsScrape, DropsByReasonAsTheSummaryNamesThem) {
  const auto drops = dropped_counts(parse_prometheus_text(kText));
  ASSERT_EQ(drops.size(), 2U);
  EXPECT_EQ(drops.at("bad_speed"), 20U);
  EXPECT_EQ(drops.at("unknown"), 3U);
}

TEST(MetricsScrape, TheReportSumsTheShardsFigures) {
  StressOptions o;
  o.uavs = 60;
  ShardRun a, b;
  a.metrics = parse_prometheus_text(kText);
  b.metrics = parse_prometheus_text(kText);
  const StressReport r = build_report(o, {}, {}, std::vector<ShardRun>{a, b});
  EXPECT_EQ(r.service_figures.source, "metrics");
  EXPECT_EQ(r.service_figures.registrations_accepted, 120U);
  EXPECT_EQ(r.service_figures.missions_done, 116U);
  EXPECT_EQ(r.service_figures.kpis_published, 1172U);
  EXPECT_EQ(r.service_figures.commands_received, 1218U);
  EXPECT_EQ(r.service_dropped.at("bad_speed"), 40U);
  EXPECT_NE(format_report(r).find("service says   registrations accepted 120  missions done 116"),
            std::string::npos);
}

TEST(MetricsScrape, AServiceWithoutMetricsHasItsDropsFromItsLog) {
  StressOptions o;
  o.uavs = 1;
  ShardRun old;
  old.log = "no_such.log";
  const StressReport r = build_report(o, {}, {}, std::vector<ShardRun>{old});
  EXPECT_EQ(r.service_figures.source, "log");
  EXPECT_EQ(format_report(r).find("service says"), std::string::npos);
}

TEST(MetricsScrape, NothingListeningIsNoAnswer) {
  const int port = free_loopback_port();
  ASSERT_GT(port, 0);
  EXPECT_FALSE(http_get_loopback(port, "/metrics", std::chrono::milliseconds(500)).has_value());
}

}  // namespace
}  // namespace skylink::stress
