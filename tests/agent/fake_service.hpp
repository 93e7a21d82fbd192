// A minimal service for the agent tests: the protocol of docs/dds.md ("The intended exchange"),
// implemented with core's Mission directly. Each accepted registration becomes a core Mission
// on the scenario's network; each valid command flies one segment with the exact sampler and
// publishes its LinkKpi. Rules make it misbehave on purpose (reject, expire, go silent).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <vector>

#include "skylink/config/scenario.hpp"
#include "skylink/dds/participant.hpp"
#include "skylink/kpiPubSubTypes.h"
#include "skylink/mission/mission.hpp"
#include "skylink/mission/mission_plan.hpp"
#include "skylink/mission/mission_world.hpp"
#include "skylink/statusPubSubTypes.h"

namespace skylink::agent::testing {

struct FakeServiceRules {
  std::set<std::uint32_t> reject;                    // answered REASON_INVALID_FIELD
  std::map<std::uint32_t, std::uint32_t> expire_at;  // uav -> segment: EXPIRED on its command
  std::set<std::uint32_t> silent;                    // accepted; commands never answered
  // uav -> segment: on its command the service "restarts" for that UAV: it disposes the UAV's
  // status and KPI instances (no EXPIRED) and accepts the registration again with a fresh
  // mission, as a restarted service does with a TRANSIENT_LOCAL registration. Once per UAV.
  std::map<std::uint32_t, std::uint32_t> restart_at;
  // With restart_at: the restarted service resumes (service.resume, kept commands): it flies
  // the commands so far again and then that segment, writing only its KPI. Else it waits
  // for segment 0.
  bool resume = false;
  // The hello to each registration writer its registration reader matches (status.idl),
  // written this long after the match (on a thread of its own); none when false.
  bool hello = true;
  std::chrono::milliseconds hello_delay{0};
};

// The LinkKpi of a flown segment, as protocol step 4 defines it: serving cell at the end, the
// feasible range of the next segment from Mission::feasible_arms() (0, 0 when done).
msg::LinkKpi make_link_kpi(std::uint32_t uav_id, const SegmentResult& segment,
                           const Mission& mission);

class FakeService {
 public:
  FakeService(const Scenario& scenario, FakeServiceRules rules = {});
  ~FakeService();
  FakeService(const FakeService&) = delete;
  FakeService& operator=(const FakeService&) = delete;

  // Waits until `agents` agent participants are matched on all four topics, and `kpi_readers`
  // readers (default: agents) on link_kpi.
  bool wait_for_agents(std::size_t agents, std::chrono::milliseconds timeout,
                       std::size_t kpi_readers = 0);
  // Waits until at least `count` valid commands were taken (flown or not).
  bool wait_for_commands(std::size_t count, std::chrono::milliseconds timeout);

  // Waits until the agents withdrew (disposed) at least `count` registrations: an agent does
  // so once a UAV is done or failed after being accepted.
  bool wait_for_disposed_registrations(std::size_t count, std::chrono::milliseconds timeout);

  // When the first hello was written and the first Registration taken (empty: not yet).
  std::optional<std::chrono::steady_clock::time_point> first_hello_at() const;
  std::optional<std::chrono::steady_clock::time_point> first_registration_at() const;

  std::size_t commands_rejected() const;
  std::size_t kpis_written() const;

 private:
  struct Uav {
    MissionPlan plan;
    std::unique_ptr<Mission> mission;
    std::unique_ptr<LinkSampler> sampler;
    eprosima::fastrtps::rtps::GUID_t owner;
    bool ended = false;  // expired
    msg::RegistrationStatus accepted;
    std::vector<std::size_t> arms;  // flown so far (a restart flies them again)
  };
  struct Listener;

  void on_registration(eprosima::fastdds::dds::DataReader& reader);
  void on_command(eprosima::fastdds::dds::DataReader& reader);
  void on_matched(int topic, int change);
  void on_registration_writer(const eprosima::fastrtps::rtps::GUID_t& writer);

  Scenario scenario_;
  FakeServiceRules rules_;
  MissionWorld world_;
  mutable std::mutex mutex_;  // guards everything below
  std::condition_variable cv_;
  std::map<std::uint32_t, Uav> uavs_;
  std::size_t matched_[4] = {0, 0, 0, 0};
  std::size_t commands_ = 0, rejected_ = 0, disposed_ = 0, kpis_ = 0;
  std::optional<std::chrono::steady_clock::time_point> first_hello_at_, first_registration_at_;
  bool closing_ = false;
  std::vector<std::thread> hello_threads_;  // joined before the participant goes
  std::unique_ptr<Listener> listener_;
  std::unique_ptr<dds::Participant> participant_;  // last: destroyed first
  eprosima::fastdds::dds::DataWriter* status_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* kpi_writer_ = nullptr;
};

}  // namespace skylink::agent::testing
