// A small agent for in-process service tests, on the DDS harness's domain and partition: one
// participant, a registration and a command writer, a status and a KPI reader. It records
// every status event (disposals included) and KPI per UAV, and can fly UAVs itself (a pilot
// per UAV on its own thread) exactly as protocol steps 3-5 say: segment 0 among
// feasible_arms(speeds, v_min, a_max, path / segments), then among the arms in each KPI's
// [next_v_lo, next_v_hi], with core's SegmentLearner (the step API skylink-agent uses).
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/InstanceState.hpp>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "skylink/commandPubSubTypes.h"
#include "skylink/config/scenario.hpp"
#include "skylink/dds/participant.hpp"
#include "skylink/dds/writer_identity.hpp"
#include "skylink/kpiPubSubTypes.h"
#include "skylink/mission/policy_spec.hpp"
#include "skylink/registrationPubSubTypes.h"
#include "skylink/statusPubSubTypes.h"
#include "support/wait_state.hpp"

namespace skylink::netsvc::testing {

struct StatusEvent {
  bool valid = false;  // false: the instance changed state (disposed, no writers), no data
  msg::RegistrationStatus status;
  eprosima::fastdds::dds::InstanceStateKind instance_state =
      eprosima::fastdds::dds::ALIVE_INSTANCE_STATE;
  dds::WriterGuid writer;
};

// How a pilot flies: the policy and the learning parameters (reward) of this scenario.
struct PilotSpec {
  explicit PilotSpec(Scenario s, PolicySpec p = parse_policy_spec("ucb"))
      : scenario(std::move(s)), policy(std::move(p)) {}

  Scenario scenario;
  PolicySpec policy;
  // Do not command this segment; a restart (a new accepted status) lifts the hold.
  std::optional<std::uint32_t> hold_before;
};

// One flight of a piloted UAV: from an accepted status to done (or to a restart).
struct Flight {
  std::vector<double> speeds_mps;  // commanded, per segment
  std::vector<msg::LinkKpi> kpis;
  bool done = false;
};

// Turns Fast DDS's intraprocess delivery off for this process, before its first participant:
// the service and the in-test agents then talk over the shared-memory and UDP transports, as
// separate processes do. (With intraprocess delivery, ASYNCHRONOUS writers in Fast DDS 2.9
// were seen here to stall or lose a sample now and then.) Idempotent.
void use_transports_in_process();

class TestAgent {
 public:
  using Clock = std::chrono::steady_clock;
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

  // `command_qos` edits the command writer's QoS (a flooding agent uses KEEP_ALL).
  explicit TestAgent(const std::string& name, dds::WriterQosEdit command_qos = {});
  ~TestAgent();
  TestAgent(const TestAgent&) = delete;
  TestAgent& operator=(const TestAgent&) = delete;

  // Each of the four endpoints matched at least `count` service endpoints.
  bool wait_matched(std::size_t count = 1,
                    std::chrono::milliseconds timeout = dds::testing::kDiscoveryTimeout);

  void register_uav(const msg::Registration& registration);
  ReturnCode send_command(std::uint32_t uav_id, std::uint32_t segment_index, double speed_mps);

  // The first status event of the UAV (in arrival order) that satisfies `predicate`.
  std::optional<StatusEvent> wait_status(
      std::uint32_t uav_id, const std::function<bool(const StatusEvent&)>& predicate,
      std::chrono::milliseconds timeout = dds::testing::kDataTimeout);
  // Waits for an accepted / rejected (with that reason) status.
  std::optional<StatusEvent> wait_accepted(std::uint32_t uav_id);
  std::optional<StatusEvent> wait_rejected(std::uint32_t uav_id, std::uint16_t reason_code);
  // Waits until the UAV's status instance was disposed.
  bool wait_status_disposed(std::uint32_t uav_id,
                            std::chrono::milliseconds timeout = dds::testing::kDataTimeout);
  // The UAV's first `count` KPIs (fewer on timeout).
  std::vector<msg::LinkKpi> wait_kpis(
      std::uint32_t uav_id, std::size_t count,
      std::chrono::milliseconds timeout = dds::testing::kDataTimeout);
  std::vector<StatusEvent> statuses(std::uint32_t uav_id);
  std::vector<msg::LinkKpi> kpis(std::uint32_t uav_id);

  // Registers the UAV and flies it on the pilot thread.
  void fly(const msg::Registration& registration, PilotSpec spec);
  bool wait_done(std::uint32_t uav_id,
                 std::chrono::milliseconds timeout = dds::testing::kDataTimeout);
  // Waits until the pilot stopped at its hold_before segment.
  bool wait_held(std::uint32_t uav_id,
                 std::chrono::milliseconds timeout = dds::testing::kDataTimeout);
  // Lifts the hold: the pilot commands the held segment.
  void release(std::uint32_t uav_id);
  std::vector<Flight> flights(std::uint32_t uav_id);

  dds::WriterGuid guid();
  dds::WriterGuid registration_writer_guid();
  dds::Participant& participant() { return *participant_; }

 private:
  struct Pilot;
  struct Log {
    std::vector<StatusEvent> statuses;
    std::vector<msg::LinkKpi> kpis;
  };
  struct Event {
    enum Kind { status, kpi, release } kind = status;
    std::uint32_t uav_id = 0;
    StatusEvent status_event;
    msg::LinkKpi kpi_sample;
  };
  class StatusListener;
  class KpiListener;
  class MatchListener;

  void on_status(const StatusEvent& event);
  void on_kpi(const msg::LinkKpi& kpi);
  void drive();  // the pilot thread
  struct Command {
    std::uint32_t uav_id = 0;
    std::uint32_t segment_index = 0;
    double speed_mps = 0.0;
    dds::WriterGuid service;  // a GUID of the service participant that accepted the UAV
    std::vector<dds::WriterGuid> stale_readers;  // matched before the service went away
  };
  // Under the lock: what the pilot does about the event.
  std::optional<Command> handle(const Event& event);
  static Command choose(Pilot& pilot, const std::vector<std::size_t>& arms, std::uint32_t segment);

  std::unique_ptr<dds::Participant> participant_;
  dds::testing::WaitState state_;  // guards logs_, pilots_, events_, matched_
  std::map<std::uint32_t, Log> logs_;
  std::map<std::uint32_t, std::unique_ptr<Pilot>> pilots_;
  std::deque<Event> events_;
  std::array<std::size_t, 4> matched_{};
  std::vector<dds::WriterGuid> command_readers_;  // readers the command writer is matched with
  bool stopping_ = false;

  std::unique_ptr<StatusListener> status_listener_;
  std::unique_ptr<KpiListener> kpi_listener_;
  std::array<std::unique_ptr<MatchListener>, 2> writer_listeners_;
  eprosima::fastdds::dds::DataWriter* registration_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* command_writer_ = nullptr;
  eprosima::fastdds::dds::DataReader* status_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* kpi_reader_ = nullptr;
  std::thread pilot_thread_;
};

}  // namespace skylink::netsvc::testing
