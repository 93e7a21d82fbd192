// The monitor's DDS edge: read-only readers on the Skylink topics, with the monitor's own
// QoS profiles (skylink_<topic>_reader_monitor in skylink_qos.xml: best effort on the hot
// path, so a monitor that falls behind loses samples of its own and never slows the fleet),
// feeding a FleetView. The listeners only take samples and copy them into the view.
#pragma once

#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "skylink/dds/participant.hpp"
#include "skylink/monitor/fleet_view.hpp"

namespace skylink::monitor {

inline constexpr const char* kMonitorVariant = "monitor";

class FleetSubscriber {
 public:
  // Creates the five readers (statuses, KPIs, commands, and both batch topics). The
  // participant and the view must outlive this object; the destructor deletes the readers.
  FleetSubscriber(dds::Participant& participant, FleetView& view);
  ~FleetSubscriber();
  FleetSubscriber(const FleetSubscriber&) = delete;
  FleetSubscriber& operator=(const FleetSubscriber&) = delete;

 private:
  struct Listener;

  void take_statuses(eprosima::fastdds::dds::DataReader& reader);
  void take_kpis(eprosima::fastdds::dds::DataReader& reader);
  void take_kpi_batches(eprosima::fastdds::dds::DataReader& reader);
  void take_commands(eprosima::fastdds::dds::DataReader& reader);
  void take_command_batches(eprosima::fastdds::dds::DataReader& reader);

  dds::Participant& participant_;
  FleetView& view_;
  std::vector<std::unique_ptr<Listener>> listeners_;  // outlive readers_
  std::vector<eprosima::fastdds::dds::DataReader*> readers_;
  // A disposed status carries no data: its key, from the instance's earlier live samples.
  std::mutex status_keys_mutex_;
  // Instance handles as GUIDs (16 octets alike), for their ordering.
  std::map<eprosima::fastrtps::rtps::GUID_t, msg::RegistrationStatus> status_keys_;
};

}  // namespace skylink::monitor
