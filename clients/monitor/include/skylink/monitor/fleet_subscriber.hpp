// The monitor's DDS edge: read-only readers on the Skylink topics, with the monitor's own
// QoS profiles (skylink_<topic>_reader_monitor in skylink_qos.xml: best effort on the hot
// path, so a monitor that falls behind loses samples of its own and never slows the fleet),
// feeding a FleetView. The listeners only take samples and copy them into the view.
#pragma once

#include <atomic>
#include <chrono>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "skylink/dds/participant.hpp"
#include "skylink/monitor/fleet_view.hpp"

namespace skylink::monitor {

inline constexpr const char* kMonitorVariant = "monitor";

struct FleetSubscriberConfig {
  // Read speed_command and speed_command_batch too (hz): every agent then sends each command
  // once more, to the monitor.
  bool commands = false;
  // [1/s] The per-UAV KPIs the monitor asks for at most: above it, the service's writer sends
  // only a sample (kpi_sample_filter.hpp), one KPI in N per UAV plus every done one, N
  // adapted to the fleet's rate. 0 = every KPI.
  double kpi_budget_per_s = 500.0;
};

class FleetSubscriber {
 public:
  // Creates the readers: statuses, KPIs (through the sample filter unless the budget is 0),
  // KPI batches, and with `commands` both command topics. The participant and the view must
  // outlive this object; the destructor deletes the readers.
  FleetSubscriber(dds::Participant& participant, FleetView& view,
                  const FleetSubscriberConfig& config = {});
  ~FleetSubscriber();
  FleetSubscriber(const FleetSubscriber&) = delete;
  FleetSubscriber& operator=(const FleetSubscriber&) = delete;

  // Called every second or so by the command's loop: sets N so that the KPIs received stay
  // within the budget (up at once, down only after 30 s well under it).
  void adapt_sample();
  // A viewer looks at this UAV: every KPI of it for the next minute (at most 16 UAVs).
  void follow(std::uint32_t uav_id);
  std::uint32_t sample_modulus() const;
  // [1/s] The fleet's KPIs per second, estimated from the sample (the segments its UAVs
  // advanced), plus the entries of batches (not sampled).
  double estimated_kpis_per_s() const;

 private:
  struct Listener;

  void take_statuses(eprosima::fastdds::dds::DataReader& reader);
  void take_kpis(eprosima::fastdds::dds::DataReader& reader);
  void take_kpi_batches(eprosima::fastdds::dds::DataReader& reader);
  void take_commands(eprosima::fastdds::dds::DataReader& reader);
  void take_command_batches(eprosima::fastdds::dds::DataReader& reader);

  void apply_sample();  // sample_mutex_ held

  dds::Participant& participant_;
  FleetView& view_;
  FleetSubscriberConfig config_;
  eprosima::fastdds::dds::ContentFilteredTopic* sample_topic_ = nullptr;  // owned by participant_
  // The fleet's per-UAV KPIs, counted from the sample whatever N: the segments the UAVs
  // advanced between the KPIs received (a KPI of segment 40 after one of 8 counts 32).
  // Counting received KPIs times N instead ran away: a new N reaches the writer a discovery
  // round trip later, so the old N's rate was multiplied by the new N.
  std::atomic<std::uint64_t> segments_advanced_{0};
  std::unordered_map<std::uint32_t, std::uint32_t> last_segment_;  // KPI listener thread only
  std::atomic<std::uint64_t> batch_kpis_{0};                       // batch entries received
  mutable std::mutex sample_mutex_;                                // guards the members below
  std::uint32_t modulus_ = 1;
  std::vector<std::pair<std::uint32_t, std::chrono::steady_clock::time_point>> followed_;
  std::chrono::steady_clock::time_point adapted_at_ = std::chrono::steady_clock::now();
  std::optional<std::chrono::steady_clock::time_point> low_since_;  // the estimate wants N / 2
  std::uint64_t adapted_segments_ = 0, adapted_batch_kpis_ = 0;
  double estimated_kpis_per_s_ = 0.0;
  std::vector<std::unique_ptr<Listener>> listeners_;  // outlive readers_
  std::vector<eprosima::fastdds::dds::DataReader*> readers_;
  // A disposed status carries no data: its key, from the instance's earlier live samples.
  std::mutex status_keys_mutex_;
  // Instance handles as GUIDs (16 octets alike), for their ordering.
  std::map<eprosima::fastrtps::rtps::GUID_t, msg::RegistrationStatus> status_keys_;
};

}  // namespace skylink::monitor
