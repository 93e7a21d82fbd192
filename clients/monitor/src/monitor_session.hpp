// What every command starts with: the options checked (with the command's own problems), a
// read-only participant on the fleet's data space, the endpoint census and, unless the
// command reads for itself (echo), the fleet view and its subscriber.
#pragma once

#include <functional>
#include <memory>

#include "skylink/common/field_error.hpp"
#include "skylink/monitor/endpoint_census.hpp"
#include "skylink/monitor/fleet_subscriber.hpp"
#include "skylink/monitor/fleet_view.hpp"
#include "skylink/monitor/monitor_options.hpp"

namespace skylink::monitor {

class MonitorSession {
 public:
  // Throws InputError with `errors` and the common options' problems, if any.
  MonitorSession(const MonitorArgs& args, FieldErrors errors, const FleetViewConfig& view,
                 bool subscribe = true, const FleetSubscriberConfig& subscriber = {});

  dds::Participant& participant() { return *participant_; }
  FleetView& view() { return view_; }
  const EndpointCensus& census() const { return *census_; }
  FleetSubscriber& subscriber() { return *subscriber_; }  // when subscribed

 private:
  std::unique_ptr<EndpointCensus> census_;  // outlives participant_ (its discovery callback)
  FleetView view_;
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<FleetSubscriber> subscriber_;  // deleted before participant_
};

// Runs a command: bad input is listed and gives kExitBadInput, any other failure kExitError.
int guarded(const std::function<int()>& command);

}  // namespace skylink::monitor
