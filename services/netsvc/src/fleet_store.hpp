// The fleet: one record per UAV and its state machine
//   REGISTERED -> FLYING -> DONE, or FAILED (internal error) / EXPIRED (silent agent),
// driven by core results (the flown SegmentResult, Mission::feasible_arms()), with the
// protocol's decisions on commands (docs/dds.md, "Service", "Commands") and the application of
// admission decisions (admission.hpp). Time comes from an injected clock.
//
// Work is serialised per UAV by striping: a record lives in stripe uav_id % kStripes, and
// every decision about it is taken under that stripe's mutex, so UAVs of different stripes
// never wait for each other; the counts behind ServiceStats are atomics. (Stripes rather than
// a per-UAV sequencer: one uncontended mutex per decision and no task per event.)
//
// Decisions do not write. Each appends the events it decided (fleet_events.hpp) to its
// stripe's outbox, under the stripe's lock, then publishes the outbox after releasing the
// lock; one thread at a time publishes a stripe's outbox, in order. So the events of one UAV
// reach the publisher in the order they were decided even when several threads decide about
// it (a linger disposal on the timer thread and a new registration of that uav_id on the
// registration thread; a released KPI and the next one), and no lock is held across a write.
// A record moves on before its KPI is written: the agent's next command may arrive before
// the write returns.
//
// A UAV has at most one segment in flight (its record is `busy`): only the holder of its
// SegmentTicket touches its Mission (shared with the ticket) until it completes or fails the
// segment. Per UAV the store keeps no samples, only the Mission (which shares its
// trajectory) and a few fields.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

#include "admission.hpp"
#include "counters.hpp"
#include "expiry_queue.hpp"
#include "fleet_events.hpp"
#include "fleet_log.hpp"
#include "fleet_publisher.hpp"
#include "skylink/dds/writer_identity.hpp"
#include "skylink/mission/mission.hpp"
#include "skylink/mission/mission_world.hpp"
#include "skylink/netsvc/registration_check.hpp"
#include "skylink/netsvc/service_stats.hpp"

namespace skylink::netsvc {

struct StoreLimits {
  using Duration = std::chrono::steady_clock::duration;
  int max_uavs = 10'000;                                 // live (registered + flying) UAVs
  Duration command_deadline = std::chrono::seconds(10);  // silence that expires a live UAV
  Duration linger = std::chrono::seconds(5);             // finished UAVs keep their instances
  // Live UAVs one participant may hold (its share of max_uavs): one participant cannot take
  // the whole capacity. 0: max_uavs.
  int max_uavs_per_participant = 0;
  // The trajectory vertices of all live missions together (registration_path_vertices):
  // bounds the memory of the live trajectories. 0: no bound.
  std::uint64_t max_live_path_vertices = 0;
  // Answers to rejected registrations (loose status instances, kept for the linger) one
  // participant may hold at once; its further rejections are counted, logged and not
  // written, so a flood of bad registrations cannot grow the status writer without bound.
  std::uint64_t max_loose_answers_per_participant = 1000;
  // Resume (docs/dds.md, "When the service restarts"): a restarted service receives each
  // live flight's command history at once (the agents' speed_command writers are
  // TRANSIENT_LOCAL) and flies it again, one segment after another.
  // Commands of one UAV held for later segments while one is in flight.
  std::size_t max_commands_ahead = 1024;
  // Commands that came before their UAV's registration was admitted (the registration and
  // the history travel on two topics; a standby admits after its primary): with
  // service.resume or as a standby only, else they are `unknown` at once):
  // all UAVs together, and how long one is kept while no registration is waiting to be
  // handled; then it is dropped as `unknown`.
  bool keep_early_commands = false;
  std::uint64_t max_early_commands = 200'000;
  Duration early_hold = std::chrono::seconds(10);
};

// A registration in the store's terms, after the field check.
struct RegistrationRequest {
  std::uint32_t uav_id = 0;
  dds::WriterGuid writer;           // the registering DataWriter
  bool fields_ok = true;            // check_registration found no bad field
  std::string field_errors;         // else: the REASON_INVALID_FIELD text
  std::uint64_t path_vertices = 0;  // registration_path_vertices of the registration
  // The uav_id allocation (AdmissionFacts): whether it applies, the registering participant's
  // identity, and the identity the uav_id is allocated to.
  bool allocation_applies = false;
  std::string identity;
  std::optional<std::string> allocated_to;
  std::uint32_t batch_id = 0;  // Registration::batch_id: 0 per-UAV topics, else the batch
  // Whether the registration asks for this mission (same_mission with the sample).
  std::function<bool(const MissionIdentity&, const Trajectory&)> same_mission;
};

// A mission ready to fly, built outside the store's locks.
struct PreparedMission {
  MissionIdentity identity;
  std::shared_ptr<const MissionWorld> world;
  std::shared_ptr<Mission> mission;
};

// A SpeedCommand in the store's terms.
struct CommandRequest {
  std::uint32_t uav_id = 0;
  std::uint32_t segment_index = 0;
  double speed_mps = 0.0;
  dds::WriterGuid writer;  // the commanding DataWriter
  std::chrono::steady_clock::time_point received;
  // The SpeedCommandBatch's batch_id when the command is an entry of one; nullopt on the
  // per-UAV topic (which serves batched UAVs too).
  std::optional<std::uint32_t> batch_id;
  double written_s = 0.0;  // the agent's source timestamp (system clock)
};

// A command kept for later: for a segment after the one in flight, or for a UAV whose
// registration is on its way. It is flown (or refused) in segment order.
struct CommandKept {};

// One accepted command: the segment its holder must fly, then complete or fail.
struct SegmentTicket {
  std::uint32_t uav_id = 0;
  std::uint32_t segment_index = 0;
  std::size_t arm = 0;
  std::chrono::steady_clock::time_point received;
  dds::WriterGuid owner;         // the registering participant (whose KPI reader counts)
  BatchKey batch;                // where its KPI goes (batch_id 0: link_kpi)
  std::uint64_t generation = 0;  // of the record that accepted it
  std::shared_ptr<Mission> mission;
  std::shared_ptr<const MissionWorld> world;  // the mission's world (for the sampler)
  // A kept command's (resume): when the agent wrote it, for the realtime clock.
  bool kept = false;
  double written_s = 0.0;
};

// A segment flown by core: its result and the arms feasible for the next one.
struct FlownSegment {
  SegmentResult segment;
  std::vector<std::size_t> next_feasible_arms;  // Mission::feasible_arms() after it
};

class FleetStore {
 public:
  using Clock = std::chrono::steady_clock;
  using Now = std::function<Clock::time_point()>;
  using CommandOutcome = std::variant<SegmentTicket, DropReason, CommandKept>;
  // Where the tickets of kept commands go (the worker pool); called without a lock held.
  using Flyer = std::function<void(const SegmentTicket&)>;
  static constexpr std::size_t kStripes = 64;

  FleetStore(FleetPublisher& publisher, Counters& counters, ChangeNotifier& changes,
             Now now = &Clock::now);
  FleetStore(const FleetStore&) = delete;
  FleetStore& operator=(const FleetStore&) = delete;

  // Before the service's threads start (not concurrently with decisions).
  void set_limits(const StoreLimits& limits) { limits_ = limits; }
  void set_flyer(Flyer flyer) { flyer_ = std::move(flyer); }
  // A standby keeps each flight's last KPI, to write it again when it takes over.
  void set_keep_last_kpi(bool keep) { keep_last_kpi_ = keep; }
  // Registrations received and not yet handled: early commands are kept while there are any.
  void set_registrations_pending(const std::atomic<std::uint64_t>* pending) {
    registrations_pending_ = pending;
  }

  // While not accepting, registrations are answered REASON_SHUTTING_DOWN and commands dropped.
  void set_accepting(bool accepting) { accepting_.store(accepting); }

  // A registration, decided once (decide_admission on the record's facts) under its stripe's
  // lock; every answer but new_mission is published. On new_mission the caller builds the
  // mission and calls admit() (or reject() if it cannot be built).
  Admission answer(const RegistrationRequest& request);
  // A rejection the caller decided (REASON_INTERNAL_ERROR: the mission could not be built).
  void reject(const RegistrationRequest& request, std::uint16_t reason_code,
              const std::string& reason);
  // Admits the UAV after answer() returned new_mission for it: a fresh record in REGISTERED,
  // replacing a finished one; the accepted status is published.
  void admit(const RegistrationRequest& request, PreparedMission prepared);

  // A command: a ticket for the segment, kept for later (a per-UAV command for a segment after
  // the one in flight, or for a uav_id not admitted yet), or why it is dropped (counted and
  // rate-limit logged). A flight's first command for a segment after 0, or any command past
  // the mission's end, ends the flight (REASON_RESUME_CONFLICT): the history cannot be flown.
  CommandOutcome accept_command(const CommandRequest& command);
  // A command dropped before accept_command (an entry of a malformed SpeedCommandBatch):
  // counted and rate-limit logged as the store's own drops.
  void drop_command(const CommandRequest& command, DropReason reason, const std::string& detail);
  // The ticket's segment was flown: the record moves on (FLYING or DONE) and the KPI is
  // published, unless the owner's command for the next segment is here already (the agent
  // had this KPI: a resumed flight), which is then flown. False if the ticket's record is
  // gone (deactivate gave up waiting for it).
  bool complete_segment(const SegmentTicket& ticket, FlownSegment flown);
  // Whether the owner's command for the segment after the ticket's is kept already (its KPI
  // will not be written: the realtime clock need not wait for it).
  bool next_command_kept(const SegmentTicket& ticket) const;
  // The ticket's segment could not be flown: the UAV is FAILED (REASON_INTERNAL_ERROR).
  void fail_segment(const SegmentTicket& ticket, const std::string& error);

  // Expires live UAVs silent for the command deadline, disposes the instances of finished
  // UAVs (and of rejections without a record) after the linger: whatever is due at `now`.
  void expire_due(Clock::time_point now);

  // Waits until no segment is in flight; false at the deadline (steady_clock).
  bool wait_idle(Clock::time_point deadline) const;
  // A takeover (hot standby): the accepted status of every live flight is published, and the
  // last KPI of every one with no segment in flight is marked for reassert_kpis (the agent
  // may be waiting for it: the old service flew the segment and died). Returns the flights.
  std::size_t reassert_statuses();
  // Publishes the marked KPIs whose owner `ready` says reads KPIs now (a new KPI writer is
  // matched by the agents' readers a moment after it is created); returns how many are left.
  std::size_t reassert_kpis(const std::function<bool(const dds::WriterGuid&)>& ready);

  // Disposes every instance and forgets every UAV (deactivate; call when idle).
  void dispose_all();

  // Logs how many rejection and drop lines the rate limits held back since the last call.
  void log_suppressed(Clock::time_point now) { log_.suppressed(now); }

  // UAVs by state and finished missions: lock-free, any thread, any time.
  void fill(ServiceStats& stats) const;
  std::optional<UavState> state_of(std::uint32_t uav_id) const;

 private:
  struct Record {
    UavState state = UavState::registered;
    dds::WriterGuid owner;       // the registering writer; commands must come from its participant
    std::uint32_t batch_id = 0;  // Registration::batch_id (0: per-UAV topics)
    std::uint64_t path_vertices = 0;  // what the registration counts in max_live_path_vertices
    MissionIdentity identity;
    std::shared_ptr<const MissionWorld> world;
    std::shared_ptr<Mission> mission;
    std::uint64_t generation = 0;            // this record's, among all of its stripe
    std::size_t next_segment = 0;            // the index the next command must carry
    std::vector<std::size_t> feasible_arms;  // for that segment (Mission::feasible_arms())
    bool busy = false;                       // a segment is queued or in flight
    bool kpi_instance = false;        // a KPI of this UAV was written (same key kept); batched: it
                                      // is a member of its batch's instance
    bool silence_queued = false;      // its silence deadline is in the expiry queue
    Clock::time_point last_activity;  // last status or KPI decided
    // The owner's per-UAV commands for segments after next_segment, in segment order (kept
    // while a segment is in flight). A vector: empty, it allocates nothing (a deque does).
    std::vector<CommandRequest> ahead;
    std::unique_ptr<SegmentKpi> last_kpi;  // set_keep_last_kpi: the last KPI decided
    bool reassert_kpi = false;             // reassert_statuses marked last_kpi
  };

  // Per-UAV commands for a uav_id with no live record, in arrival order.
  struct Early {
    std::vector<CommandRequest> commands;
    std::uint64_t generation = 0;  // of its expiry entry
  };

  enum class Due : std::uint8_t {
    silence,    // a live UAV's command deadline
    linger,     // a finished UAV's instances
    rejection,  // a loose status instance (below)
    early       // a uav_id's early commands
  };

  // A status instance: the uav_id and the registration writer it answers (status.idl).
  using StatusInstance = std::pair<std::uint32_t, dds::WriterGuid>;

  struct Stripe {
    mutable std::mutex mutex;
    std::unordered_map<std::uint32_t, Record> records;  // node-based: references stay valid
    // Loose status instances, those that are not a record's own (the answers to rejected
    // registrations, and to another writer of a record's participant): the generation of
    // their linger entry, and back.
    std::map<StatusInstance, std::uint64_t> loose;
    std::unordered_map<std::uint64_t, StatusInstance> loose_by_generation;
    std::unordered_map<std::uint32_t, Early> early;
    ExpiryQueue<Due> due;
    std::uint64_t next_generation = 1;
    std::vector<FleetEvent> outbox;   // decided, not yet published, in decision order
    std::vector<FleetEvent> sending;  // what the publishing thread is writing
    bool publishing = false;          // a thread is writing this stripe's outbox
  };

  Stripe& stripe_of(std::uint32_t uav_id) { return stripes_[uav_id % kStripes]; }
  const Stripe& stripe_of(std::uint32_t uav_id) const { return stripes_[uav_id % kStripes]; }
  static Record* find(Stripe& stripe, std::uint32_t uav_id);
  static Record* find_ticket(Stripe& stripe, const SegmentTicket& ticket);

  // Publishes the stripe's outbox unless another thread does already; releases the lock.
  void publish_outbox(Stripe& stripe, std::unique_lock<std::mutex> lock);

  void reject_locked(Stripe& stripe, const StatusInstance& instance, std::uint16_t reason_code,
                     std::string reason, Clock::time_point now);
  // An answer written to a status instance that is not the uav_id's record's own: it is
  // disposed after the linger time (a later answer to it moves that on). False if its
  // participant holds max_loose_answers_per_participant already: the answer is not written.
  bool keep_loose(Stripe& stripe, const StatusInstance& instance, Clock::time_point now);
  void forget_loose(Stripe& stripe, std::map<StatusInstance, std::uint64_t>::iterator it);
  static StatusAccepted accepted_event(const StatusInstance& instance, const Record& record);
  static BatchKey batch_of(const Record& record) {
    return {record.batch_id, record.owner.guidPrefix};
  }
  // The live records' share of the limits: +1 / -1 when a record becomes / stops being live.
  void count_live(const Record& record, int delta);
  std::uint64_t live_of_participant(const dds::WriterGuid& writer) const;
  void note_activity(Stripe& stripe, std::uint32_t uav_id, Record& record, Clock::time_point now);
  void set_state(Record& record, UavState state);
  void finish(Stripe& stripe, std::uint32_t uav_id, Record& record, UavState state,
              Clock::time_point now);
  void expire(Stripe& stripe, std::uint32_t uav_id, Record& record, Clock::time_point now);
  // One due entry; true if something changed.
  bool handle_due(Stripe& stripe, const ExpiryQueue<Due>::Entry& entry, Clock::time_point now);
  std::uint64_t live_count() const;
  // Kept commands (resume).
  // A live record's command, after the record checks: a ticket, kept for later, dropped, or
  // (from_history: a kept command, or resumable and impossible) the end of the flight.
  CommandOutcome decide_command(Stripe& stripe, std::uint32_t uav_id, Record& record,
                                const CommandRequest& command, bool from_history);
  CommandOutcome keep_early(Stripe& stripe, const CommandRequest& command, Clock::time_point now);
  // The early commands of a record just admitted, in order: each decided as kept ones are; a
  // ticket to fly, if one was made.
  std::optional<SegmentTicket> take_early(Stripe& stripe, std::uint32_t uav_id, Record& record);
  void drop_early(Stripe& stripe, std::uint32_t uav_id, const char* why);
  CommandOutcome keep_ahead(Record& record, const CommandRequest& command);
  // The ticket of record.ahead's first command if it is for next_segment and flyable; else
  // the flight ends (resume_conflict) or the kept commands are dropped; nullopt then.
  std::optional<SegmentTicket> ticket_from_ahead(Stripe& stripe, std::uint32_t uav_id,
                                                 Record& record);
  // Marks the record busy and counts the command accepted.
  SegmentTicket make_ticket(Record& record, const CommandRequest& command, std::size_t arm,
                            bool kept);
  void fly_kept(const SegmentTicket& ticket) {
    if (flyer_) flyer_(ticket);
  }
  // Counts and rate-limit logs a dropped command; `detail` runs only for a logged line.
  DropReason dropped(const CommandRequest& command, DropReason reason,
                     const std::function<std::string()>& detail);
  // Ends a live flight whose command history cannot be flown (REASON_RESUME_CONFLICT).
  void resume_conflict(Stripe& stripe, std::uint32_t uav_id, Record& record, const std::string& why,
                       Clock::time_point now);
  // Why a command's speed cannot fly the record's next segment; nullopt with its arm.
  std::variant<std::size_t, std::string> arm_for(const Record& record, double speed_mps) const;

  StoreLimits limits_;
  FleetPublisher& publisher_;
  Counters& counters_;
  ChangeNotifier& changes_;
  Now now_;
  FleetLog log_;
  Flyer flyer_;
  bool keep_last_kpi_ = false;
  const std::atomic<std::uint64_t>* registrations_pending_ = nullptr;
  std::atomic<std::uint64_t> early_count_{0};

  std::atomic<bool> accepting_{true};
  std::array<std::atomic<std::uint64_t>, kUavStates> state_counts_{};
  std::atomic<std::uint64_t> busy_count_{0};
  std::atomic<std::uint64_t> missions_done_{0};
  std::atomic<std::uint64_t> missions_expired_{0};
  std::atomic<std::uint64_t> missions_failed_{0};
  std::atomic<std::uint64_t> live_path_vertices_{0};
  mutable std::mutex participants_mutex_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, std::uint64_t> live_by_participant_;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, std::uint64_t> loose_by_participant_;
  std::array<Stripe, kStripes> stripes_;
};

}  // namespace skylink::netsvc
