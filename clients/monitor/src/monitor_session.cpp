#include "monitor_session.hpp"

#include <spdlog/spdlog.h>

namespace skylink::monitor {

MonitorSession::MonitorSession(const MonitorArgs& args, FieldErrors errors,
                               const FleetViewConfig& view, bool subscribe,
                               const FleetSubscriberConfig& subscriber)
    : census_(std::make_unique<EndpointCensus>(args.partition)), view_(view) {
  std::string security_line;
  dds::ParticipantConfig config = participant_config(args, errors, security_line);
  if (!errors.empty()) throw InputError(std::move(errors));
  spdlog::info("{}", security_line);
  EndpointCensus* census = census_.get();
  config.on_endpoint = [census](const dds::EndpointEvent& event) { census->on_endpoint(event); };
  participant_ = std::make_unique<dds::Participant>(config);
  census_->set_own_prefix(participant_->domain_participant().guid().guidPrefix);
  if (subscribe) {
    subscriber_ = std::make_unique<FleetSubscriber>(*participant_, view_, subscriber);
  }
}

int guarded(const std::function<int()>& command) {
  try {
    return command();
  } catch (const InputError& e) {
    spdlog::error("monitor: {} bad input field(s):", e.errors().size());
    for (const auto& error : e.errors()) spdlog::error("  {}", error.to_string());
    return kExitBadInput;
  } catch (const std::exception& e) {
    spdlog::error("monitor: {}", e.what());
    return kExitError;
  }
}

}  // namespace skylink::monitor
