// skylink-monitor serve --http ADDRESS:PORT: the live fleet map in the browser. The page and
// its script are compiled in; the coverage map is computed once at start from the scenario.
// Viewers are served by the HTTP server's threads from the fleet view: a slow or stuck viewer
// holds one of them until the request timeout, never the DDS readers.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "monitor_session.hpp"
#include "skylink/client/scenario_arg.hpp"
#include "skylink/config/validate_scenario.hpp"
#include "skylink/monitor/commands.hpp"
#include "skylink/monitor/coverage_layer.hpp"
#include "skylink/monitor/http_server.hpp"
#include "skylink/monitor/web_api.hpp"
#include "skylink/monitor/web_assets.hpp"

namespace skylink::monitor {

namespace {

FieldErrors check(const ServeArgs& args) {
  FieldErrors errors;
  if (args.http.empty() || args.http.find(':') == std::string::npos) {
    errors.push_back({"--http", args.http, "ADDRESS:PORT, e.g. 127.0.0.1:8080"});
  }
  if (args.threads < 1 || args.threads > 256) {
    errors.push_back({"--http-threads", std::to_string(args.threads), "1..256"});
  }
  check_kpi_budget(args.kpi_budget_per_s, errors);
  return errors;
}

std::map<std::string, HttpHandler> routes(const WebApi& api, const std::string& map_json) {
  std::map<std::string, HttpHandler> r;
  for (const WebAsset& asset : web_assets()) {
    const HttpResponse response{200, std::string(asset.content_type), std::string(asset.body)};
    r[std::string(asset.path)] = [response](const HttpRequest&) { return response; };
  }
  r["/"] = r["/index.html"];
  r["/api/map"] = [&map_json](const HttpRequest&) {
    return HttpResponse{200, "application/json", map_json};
  };
  r["/api/fleet"] = [&api](const HttpRequest& request) { return api.fleet(request); };
  r["/api/uav"] = [&api](const HttpRequest& request) { return api.uav(request); };
  return r;
}

}  // namespace

int run_serve(const MonitorArgs& common, const ServeArgs& args, StopFlag& stop) {
  return guarded([&] {
    FieldErrors errors = check(args);
    Scenario scenario = client::load_scenario_arg(args.config);
    const FieldErrors scenario_errors = validate_scenario(scenario);
    errors.insert(errors.end(), scenario_errors.begin(), scenario_errors.end());
    const double altitude_m = args.altitude_m.value_or(scenario.uav.altitude_m);
    const auto t0 = std::chrono::steady_clock::now();
    std::string map_json;
    if (errors.empty()) {
      map_json = coverage_layer_json(scenario, altitude_m, args.map_step_m,
                                     std::max(1U, std::thread::hardware_concurrency()));
      spdlog::info("serve: coverage map at {} m, step {} m, in {:.2f} s", altitude_m,
                   args.map_step_m,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    FleetSubscriberConfig subscriber_config;
    subscriber_config.kpi_budget_per_s = args.kpi_budget_per_s;
    MonitorSession session(common, std::move(errors), FleetViewConfig{}, true, subscriber_config);
    WebApi api(session.view(), [&session](std::uint32_t id) { session.subscriber().follow(id); });
    HttpServerConfig http;
    http.listen = args.http;
    http.threads = args.threads;
    HttpServer server(http, routes(api, map_json));
    // With port 0 the system chose one: say which.
    const std::string host = args.http.substr(0, args.http.rfind(':'));
    spdlog::info("serve: http://{}:{}/ ({} viewer threads; Ctrl-C stops)", host, server.port(),
                 args.threads);

    FleetSubscriber& subscriber = session.subscriber();
    for (;;) {
      if (stop.wait_for(std::chrono::seconds(1))) return kExitSignalBase + stop.signal();
      subscriber.adapt_sample();
      api.set_rates({subscriber.estimated_kpis_per_s(), subscriber.sample_modulus()});
    }
  });
}

}  // namespace skylink::monitor
