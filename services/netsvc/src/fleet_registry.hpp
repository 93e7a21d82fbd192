// The fleet: one record per UAV and its state machine
//   REGISTERED -> FLYING -> DONE, or FAILED (internal error) / EXPIRED (silent agent),
// with the decisions of the protocol (docs/dds.md, "Service"): who may register or command a
// UAV, which registration is answered again, conflicting or over capacity, which command is
// valid. One mutex guards everything, and the statuses and KPIs of the decisions are written
// under it, so the writes about one UAV go out in the order they were decided.
//
// A UAV has at most one segment in flight (its record is `busy`): the holder of its
// SegmentTicket is then the only one touching its Mission, and finishes it with
// complete_segment or fail_segment. Per UAV the registry keeps no samples, only the Mission
// (which shares its trajectory) and a few fields.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

#include "counters.hpp"
#include "fleet_publisher.hpp"
#include "rate_limited_log.hpp"
#include "skylink/commandPubSubTypes.h"
#include "skylink/dds/writer_identity.hpp"
#include "skylink/mission/mission.hpp"
#include "skylink/mission/mission_world.hpp"
#include "skylink/netsvc/registration_check.hpp"
#include "skylink/netsvc/service_stats.hpp"
#include "skylink/registrationPubSubTypes.h"

namespace skylink::netsvc {

struct RegistryLimits {
  using Duration = std::chrono::steady_clock::duration;
  int max_uavs = 10'000;                                 // live (registered + flying) UAVs
  Duration command_deadline = std::chrono::seconds(10);  // silence that expires a live UAV
  Duration linger = std::chrono::seconds(5);             // finished UAVs keep their instances
};

// A mission ready to fly, built outside the registry's lock.
struct PreparedMission {
  MissionIdentity identity;
  std::shared_ptr<const MissionWorld> world;
  std::unique_ptr<Mission> mission;
};

// One accepted command: the segment its holder must fly, then complete or fail.
struct SegmentTicket {
  std::uint32_t uav_id = 0;
  std::uint32_t segment_index = 0;
  std::size_t arm = 0;
  std::chrono::steady_clock::time_point received;
  Mission* mission = nullptr;                 // owned by the registry
  std::shared_ptr<const MissionWorld> world;  // the mission's world (for the sampler)
};

class FleetRegistry {
 public:
  using Clock = std::chrono::steady_clock;
  using CommandOutcome = std::variant<SegmentTicket, DropReason>;

  FleetRegistry(RegistryLimits limits, FleetPublisher& publisher, Counters& counters,
                ChangeNotifier& changes);

  // While not accepting, registrations are answered REASON_SHUTTING_DOWN and commands dropped.
  void set_accepting(bool accepting);

  // Registrations, in arrival order, from one thread.
  // Answers what needs no new mission: SHUTTING_DOWN, WRONG_WRITER (a live UAV of another
  // participant), an identical registration (answered again); when `valid`, also
  // CONFLICTING_REREGISTRATION and CAPACITY. True if it answered.
  bool try_answer(const msg::Registration& sample, const dds::WriterGuid& writer, bool valid);
  // A rejection the caller decided (REASON_INVALID_FIELD, REASON_INTERNAL_ERROR).
  void reject(std::uint32_t uav_id, std::uint16_t reason_code, const std::string& reason);
  // Decides again with the mission at hand and, if it is still a new mission, accepts it.
  void admit(const msg::Registration& sample, const dds::WriterGuid& writer,
             PreparedMission prepared);

  // A command: a ticket for the segment, or why it is dropped.
  CommandOutcome accept_command(const msg::SpeedCommand& command, const dds::WriterGuid& writer,
                                Clock::time_point received);
  // The ticket's segment was flown: publishes its KPI; the UAV is FLYING or DONE. If the
  // link_kpi writer has no reader of the UAV's participant yet (discovery is still under way:
  // a VOLATILE sample written now would never reach it), the KPI is held, the UAV stays in
  // flight, and release_held() publishes it. False when held.
  bool complete_segment(const SegmentTicket& ticket, const msg::LinkKpi& kpi,
                        std::vector<std::size_t> next_feasible_arms);
  // Publishes the KPIs held for that participant's UAVs (its first KPI reader matched).
  void release_held(const dds::WriterGuid& participant);
  // Publishes every held KPI (shutdown).
  void release_all_held();
  // The ticket's segment could not be flown: the UAV is FAILED (REASON_INTERNAL_ERROR).
  void fail_segment(const SegmentTicket& ticket, const std::string& error);

  // Expires live UAVs silent past the deadline; disposes finished UAVs (and rejections)
  // past the linger time.
  void expire_and_dispose(Clock::time_point now);

  // Waits until no segment is in flight; false at the deadline.
  bool wait_idle(Clock::time_point deadline);
  // Disposes every instance and forgets every UAV (shutdown; call when idle).
  void dispose_all();

  // Logs how many rejection lines the rate limit held back since the last call.
  void log_suppressed(Clock::time_point now);

  void fill(ServiceStats& stats) const;
  std::optional<UavState> state_of(std::uint32_t uav_id) const;

 private:
  struct HeldKpi {
    msg::LinkKpi kpi;
    std::vector<std::size_t> next_feasible_arms;
    std::uint32_t segment_index = 0;
    Clock::time_point since;
  };

  struct Record {
    UavState state = UavState::registered;
    dds::WriterGuid owner;  // the registering writer; commands must come from its participant
    MissionIdentity identity;
    std::shared_ptr<const MissionWorld> world;
    std::unique_ptr<Mission> mission;
    std::size_t next_segment = 0;            // the index the next command must carry
    std::vector<std::size_t> feasible_arms;  // for that segment (Mission::feasible_arms())
    bool busy = false;                       // a segment is queued or in flight
    bool kpi_instance = false;               // the KPI writer holds this UAV's instance
    std::unique_ptr<HeldKpi> held;           // a KPI waiting for the agent's reader
    Clock::time_point last_activity;         // last status or KPI published
    Clock::time_point finished_at;           // when it became done, failed or expired
  };

  enum class Decision {
    shutting_down,
    wrong_writer,
    answer_again,
    conflicting,
    capacity,
    new_mission,
    undecided  // needs a valid registration to decide
  };

  Decision decide(const msg::Registration& sample, const dds::WriterGuid& writer, bool valid,
                  const Record* record) const;
  // Publishes the answer of a decision other than new_mission / undecided.
  void answer(Decision decision, const msg::Registration& sample, Record* record);
  void publish_rejection(std::uint32_t uav_id, std::uint16_t reason_code, const std::string& reason,
                         bool has_record);
  void publish_accepted(std::uint32_t uav_id, const Record& record);
  void set_state(Record& record, UavState state);
  // The segment's end: the record moves on and its KPI is written.
  void publish_segment(std::uint32_t uav_id, Record& record, const msg::LinkKpi& kpi,
                       std::vector<std::size_t> next_feasible_arms, Clock::time_point now);
  void finish(std::uint32_t uav_id, Record& record, UavState state, Clock::time_point now);
  Record* find(std::uint32_t uav_id);
  const Record* find(std::uint32_t uav_id) const;
  // Whether the rate limit lets this drop's line through (it logs what it held back).
  bool log_drop(DropReason reason, Clock::time_point now);

  RegistryLimits limits_;
  FleetPublisher& publisher_;
  Counters& counters_;
  ChangeNotifier& changes_;

  mutable std::mutex mutex_;
  std::condition_variable idle_cv_;
  bool accepting_ = true;
  std::unordered_map<std::uint32_t, Record> records_;      // node-based: references stay valid
  std::map<std::uint32_t, Clock::time_point> rejections_;  // status instances with no record
  std::array<std::uint64_t, kUavStates> state_counts_{};
  std::size_t busy_count_ = 0;
  std::size_t held_count_ = 0;
  std::uint64_t missions_done_ = 0;
  std::uint64_t missions_expired_ = 0;
  std::uint64_t missions_failed_ = 0;

  RateLimitedLog<kDropReasons> drop_log_;
  RateLimitedLog<kReasonCodes> rejection_log_;
};

}  // namespace skylink::netsvc
