// The JSON the live page reads (docs/monitor.md, "Web page"): the fleet as deltas since the
// page's last revision, one UAV's detail and history, and the rates. DDS-free: it reads a
// FleetView; the serve command owns the HTTP server and the rate ticker.
#pragma once

#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

#include "skylink/monitor/fleet_view.hpp"
#include "skylink/monitor/http_server.hpp"
#include "skylink/monitor/top_table.hpp"

namespace skylink::monitor {

class WebApi {
 public:
  // `on_follow(uav_id)`: a viewer asked for this UAV's detail (the subscriber then follows
  // it: every KPI of it, not only the sample). Empty = nothing.
  explicit WebApi(const FleetView& view, std::function<void(std::uint32_t)> on_follow = {})
      : view_(view), on_follow_(std::move(on_follow)) {}

  void set_rates(const FleetRates& rates);

  // GET /api/fleet?since=R: counts, rates, and the dots changed after revision R (R = 0 or
  // absent: every dot). 400 for a malformed R.
  HttpResponse fleet(const HttpRequest& request) const;
  // GET /api/uav?id=N: the UAV's state, latest KPI and segment history. 400 for a malformed id,
  // 404 for a UAV the monitor does not know.
  HttpResponse uav(const HttpRequest& request) const;

 private:
  const FleetView& view_;
  std::function<void(std::uint32_t)> on_follow_;
  mutable std::mutex rates_mutex_;
  FleetRates rates_;
};

}  // namespace skylink::monitor
