// The page's API: deltas since a revision, one UAV's detail, and bad parameters refused with
// the reason; the HTTP server's routes, 404 and 405, and the query parser.
#include "skylink/monitor/web_api.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "monitor_samples.hpp"

namespace skylink::monitor {
namespace {

using testing::kOwner;
using testing::kpi;
using testing::kService;
using testing::status;

nlohmann::json body(const HttpResponse& r) {
  return nlohmann::json::parse(r.body);
}

TEST(WebApi, TheFirstAnswerHoldsTheWholeFleetThenOnlyWhatChanged) {
  FleetView view;
  view.on_status(status(1, kOwner, true), true, kService);
  view.on_kpi(kpi(2, 0), kService);
  WebApi api(view);
  api.set_rates({12.5, 4});
  const nlohmann::json first = body(api.fleet({"/api/fleet", ""}));
  EXPECT_TRUE(first["full"].get<bool>());
  EXPECT_EQ(first["uavs"], 2);
  EXPECT_EQ(first["counts"]["accepted"], 1);
  EXPECT_EQ(first["counts"]["connected"], 1);
  EXPECT_EQ(first["rates"]["kpis_per_s"], 12.5);
  EXPECT_EQ(first["rates"]["sample_modulus"], 4);
  ASSERT_EQ(first["dots"].size(), 2U);
  EXPECT_EQ(first["dots"][0], nlohmann::json({1, 0}));  // no KPI: no position
  EXPECT_EQ(first["dots"][1].size(), 4U);               // uav_id, state, x_m, y_m
  const std::uint64_t revision = first["revision"];

  view.on_kpi(kpi(2, 1, 0.9), kService);
  const nlohmann::json next = body(api.fleet({"/api/fleet", "since=" + std::to_string(revision)}));
  EXPECT_FALSE(next["full"].get<bool>());
  ASSERT_EQ(next["dots"].size(), 1U);
  EXPECT_EQ(next["dots"][0][0], 2);
  EXPECT_EQ(next["states"][next["dots"][0][1].get<int>()], "disconnected");
  const nlohmann::json idle =
      body(api.fleet({"/api/fleet", "since=" + std::to_string(next["revision"].get<int>())}));
  EXPECT_TRUE(idle["dots"].empty());
}

TEST(WebApi, AUavThatLeavesTheViewIsListedAsRemoved) {
  FleetView view;
  view.on_status(status(5, kOwner, true), true, kService);
  WebApi api(view);
  const std::uint64_t revision = body(api.fleet({"/api/fleet", ""}))["revision"];
  view.on_status(status(5, kOwner, true), false, kService);  // withdrawn, never seen flying
  const nlohmann::json next = body(api.fleet({"/api/fleet", "since=" + std::to_string(revision)}));
  EXPECT_EQ(next["removed"], nlohmann::json({5}));
  EXPECT_EQ(next["uavs"], 0);
}

TEST(WebApi, OneUavsDetailCarriesItsLatestKpiAndHistory) {
  FleetView view;
  view.on_status(status(7, kOwner, true), true, kService);
  view.on_kpi(kpi(7, 0), kService);
  view.on_kpi(kpi(7, 1), kService);
  std::vector<std::uint32_t> followed;
  WebApi api(view, [&followed](std::uint32_t id) { followed.push_back(id); });
  const HttpResponse r = api.uav({"/api/uav", "id=7"});
  ASSERT_EQ(r.status, 200);
  EXPECT_EQ(followed, std::vector<std::uint32_t>{7});  // a viewer looks at it: follow it
  const nlohmann::json u = body(r);
  EXPECT_EQ(u["state"], "connected");
  EXPECT_EQ(u["segments"], 40);
  EXPECT_EQ(u["latest"]["segment_index"], 1);
  EXPECT_EQ(u["latest"]["mean_sinr_dB"].get<double>(), kpi(7, 1).mean_sinr_dB());
  EXPECT_FALSE(u.contains("commanded_speed_mps"));  // the monitor reads no commands
  EXPECT_EQ(u["history"]["segment_index"], nlohmann::json({0, 1}));
}

TEST(WebApi, BadParametersAreRefusedWithTheReason) {
  FleetView view;
  WebApi api(view);
  for (const char* query : {"since=abc", "since=-1", "since=1e3"}) {
    const HttpResponse r = api.fleet({"/api/fleet", query});
    EXPECT_EQ(r.status, 400) << query;
    EXPECT_NE(body(r)["error"].get<std::string>().find("not a revision"), std::string::npos);
  }
  for (const char* query : {"", "id=", "id=x", "id=4294967296"}) {
    const HttpResponse r = api.uav({"/api/uav", query});
    EXPECT_EQ(r.status, 400) << query;
    EXPECT_NE(body(r)["error"].get<std::string>().find("not a uav_id"), std::string::npos);
  }
  const HttpResponse unknown = api.uav({"/api/uav", "id=9"});
  EXPECT_EQ(unknown.status, 404);
  EXPECT_NE(body(unknown)["error"].get<std::string>().find("not known"), std::string::npos);
}

TEST(HttpServer, QueryValuesAreFoundByKey) {
  EXPECT_EQ(query_value("since=12&x=3", "since"), "12");
  EXPECT_EQ(query_value("x=3&since=12", "since"), "12");
  EXPECT_EQ(query_value("sincere=1", "since"), "");
  EXPECT_EQ(query_value("", "since"), "");
  EXPECT_EQ(query_value("flag", "flag"), "");
}

TEST(HttpServer, APortInUseIsRefusedWithTheAddress) {
  HttpServerConfig config;
  config.listen = "127.0.0.1:0";
  HttpServer first(config, {});
  ASSERT_GT(first.port(), 0);
  config.listen = "127.0.0.1:" + std::to_string(first.port());
  try {
    HttpServer second(config, {});
    FAIL() << "a second server on the same port started";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot listen on " + config.listen), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace skylink::monitor
