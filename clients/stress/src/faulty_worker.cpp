// Faulty agents of a stress run, on plain DDS entities (no learner): they register like any
// agent and then misbehave, one behaviour per UAV in turn (workers.hpp).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <condition_variable>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <map>
#include <mutex>
#include <thread>
#include <unordered_map>

#include "skylink/agent/agent_profile.hpp"
#include "skylink/agent/dds_translation.hpp"
#include "skylink/dds/participant.hpp"
#include "skylink/dds/topic_traits.hpp"
#include "skylink/dds/topics.hpp"
#include "skylink/dds/uav_id_filter.hpp"
#include "skylink/stress/process_usage.hpp"
#include "skylink/stress/worker_result.hpp"
#include "skylink/stress/workers.hpp"

namespace skylink::stress {
namespace {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;

enum class Behaviour { dying, stalling, lying };
enum class Phase { waiting, flying, ended };

constexpr std::uint32_t kDiesAfterSegment = 2;  // the third segment's KPI is never answered
constexpr std::uint32_t kStallEvery = 5;        // segments
constexpr double kLieExtra_mps = 1000.0;        // above any speed set

struct FaultyUav {
  Behaviour behaviour = Behaviour::dying;
  Phase phase = Phase::waiting;
};

class FaultyFleet final : public fdds::DataReaderListener {
 public:
  FaultyFleet(const StressOptions& o, std::uint32_t first, std::uint32_t last)
      : stall_(std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(0.5 * o.command_deadline_s))),
        profile_(agent::make_agent_profile(stress_scenario(o), parse_policy_spec("random"))) {
    for (std::uint32_t id = first; id <= last; ++id) {
      uavs_[id].behaviour = static_cast<Behaviour>((id - first) % 3);
    }
    dds::ParticipantConfig pc;
    pc.domain_id = o.domain;
    pc.qos_file = o.qos_file;
    pc.overrides.udp_only = o.udp_only;
    pc.security = stress_agent_security(o);
    pc.name = "skylink-stress-faulty";
    participant_ = std::make_unique<dds::Participant>(pc);
    // Writers first: a listener may answer as soon as a reader exists.
    commands_ = &participant_->create_writer(dds::TopicId::speed_command);
    registrations_ = &participant_->create_writer(dds::TopicId::registration);
    const std::vector<std::string> range = {dds::format_uav_id_range({first, last})};
    dds::ReaderOptions status_options;
    status_options.listener = this;
    status_options.mask = fdds::StatusMask::data_available();
    status_options.filtered_topic = &participant_->create_filtered_topic(
        dds::TopicId::registration_status, "skylink/registration_status/faulty",
        dds::kUavIdFilterExpression, range, dds::kUavIdFilterClass);
    status_reader_ =
        &participant_->create_reader(dds::TopicId::registration_status, status_options);
    dds::ReaderOptions kpi_options = status_options;
    kpi_options.filtered_topic = &participant_->create_filtered_topic(
        dds::TopicId::link_kpi, "skylink/link_kpi/faulty", dds::kUavIdFilterExpression, range,
        dds::kUavIdFilterClass);
    kpi_reader_ = &participant_->create_reader(dds::TopicId::link_kpi, kpi_options);
    delayed_thread_ = std::thread([this] { send_delayed(); });
  }

  ~FaultyFleet() override {
    {
      const std::lock_guard lock(mutex_);
      closing_ = true;
    }
    cv_.notify_all();
    delayed_thread_.join();
    participant_.reset();  // no listener runs after this
  }

  void start(double ramp_s) {
    const auto t0 = Clock::now();
    std::size_t k = 0;
    for (const auto& [id, uav] : uavs_) {
      const double share = static_cast<double>(k++) / static_cast<double>(uavs_.size());
      std::this_thread::sleep_until(t0 + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(ramp_s * share)));
      msg::Registration registration =
          agent::make_registration(profile_, id, profile_.scenario.mission.seed + id);
      registrations_->write(&registration, fdds::HANDLE_NIL);
    }
  }

  // Until every UAV ended or the stop signal; the dying ones end when the service expires them.
  void wait(const std::atomic<int>& stop_signal) {
    std::unique_lock lock(mutex_);
    while (ended_ < uavs_.size() && stop_signal == 0) {
      cv_.wait_for(lock, std::chrono::milliseconds(50));
    }
  }

  void fill(WorkerResult& r) const {
    const std::lock_guard lock(mutex_);
    r = result_;
    r.uavs = uavs_.size();
    for (const auto& [id, uav] : uavs_) {
      if (uav.phase == Phase::waiting) ++r.unanswered;
      if (uav.phase == Phase::flying) ++r.interrupted;
      if (uav.behaviour == Behaviour::dying) ++r.dying;
      if (uav.behaviour == Behaviour::stalling) ++r.stalling;
      if (uav.behaviour == Behaviour::lying) ++r.lying;
    }
  }

  void on_data_available(fdds::DataReader* reader) override {
    if (reader == status_reader_) {
      take_statuses();
    } else {
      take_kpis();
    }
  }

 private:
  void take_statuses() {
    msg::RegistrationStatus s;
    fdds::SampleInfo info;
    while (status_reader_->take_next_sample(&s, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) continue;
      const std::lock_guard lock(mutex_);
      const auto it = uavs_.find(s.uav_id());
      if (it == uavs_.end() || it->second.phase == Phase::ended) continue;
      FaultyUav& uav = it->second;
      if (s.accepted() && uav.phase == Phase::waiting) {
        uav.phase = Phase::flying;
        ++result_.accepted;
        // Staying at v_min is always feasible from the entry speed v_min.
        answer(s.uav_id(), uav, 0, s.v_min_mps(), s.v_max_mps());
      } else if (!s.accepted()) {
        if (s.reason_code() == msg::REASON_EXPIRED) {
          ++result_.expired;
        } else if (uav.phase == Phase::waiting) {
          ++result_.rejected;
        } else {
          ++result_.other_failures;
        }
        end(uav);
      }
    }
  }

  void take_kpis() {
    msg::LinkKpi k;
    fdds::SampleInfo info;
    while (kpi_reader_->take_next_sample(&k, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) continue;
      const std::lock_guard lock(mutex_);
      const auto it = uavs_.find(k.uav_id());
      if (it == uavs_.end() || it->second.phase != Phase::flying) continue;
      FaultyUav& uav = it->second;
      ++result_.segments;
      if (k.done()) {
        ++result_.done;
        end(uav);
        continue;
      }
      const std::uint32_t next = k.segment_index() + 1;
      if (uav.behaviour == Behaviour::dying && k.segment_index() >= kDiesAfterSegment) continue;
      if (uav.behaviour == Behaviour::stalling && next % kStallEvery == 0) {
        delayed_.emplace(Clock::now() + stall_, command(k.uav_id(), next, k.next_v_lo_mps()));
        cv_.notify_all();
        continue;
      }
      answer(k.uav_id(), uav, next, k.next_v_lo_mps(), k.next_v_hi_mps());
    }
  }

  static msg::SpeedCommand command(std::uint32_t uav_id, std::uint32_t segment, double speed) {
    msg::SpeedCommand c;
    c.uav_id(uav_id);
    c.segment_index(segment);
    c.speed_mps(speed);
    return c;
  }

  // Under mutex_. Synchronous writes to another process: no listener of ours runs inside.
  void answer(std::uint32_t uav_id, const FaultyUav& uav, std::uint32_t segment, double speed,
              double v_hi) {
    if (uav.behaviour == Behaviour::lying) {
      msg::SpeedCommand lie = command(uav_id, segment, v_hi + kLieExtra_mps);
      if (commands_->write(&lie, fdds::HANDLE_NIL) == ReturnCode::RETCODE_OK) {
        ++result_.bad_commands;
      }
    }
    msg::SpeedCommand c = command(uav_id, segment, speed);
    if (commands_->write(&c, fdds::HANDLE_NIL) == ReturnCode::RETCODE_OK) ++result_.commands;
  }

  void end(FaultyUav& uav) {
    uav.phase = Phase::ended;
    ++ended_;
    cv_.notify_all();
  }

  void send_delayed() {
    std::unique_lock lock(mutex_);
    while (!closing_) {
      if (delayed_.empty()) {
        cv_.wait(lock);
        continue;
      }
      const auto due = delayed_.begin()->first;
      if (Clock::now() < due) {
        cv_.wait_until(lock, due);
        continue;
      }
      msg::SpeedCommand c = delayed_.begin()->second;
      delayed_.erase(delayed_.begin());
      const auto it = uavs_.find(c.uav_id());
      if (it == uavs_.end() || it->second.phase != Phase::flying) continue;
      if (commands_->write(&c, fdds::HANDLE_NIL) == ReturnCode::RETCODE_OK) ++result_.commands;
    }
  }

  const Clock::duration stall_;
  const agent::AgentProfile profile_;
  std::unique_ptr<dds::Participant> participant_;
  fdds::DataReader* status_reader_ = nullptr;
  fdds::DataReader* kpi_reader_ = nullptr;
  fdds::DataWriter* commands_ = nullptr;
  fdds::DataWriter* registrations_ = nullptr;
  mutable std::mutex mutex_;  // guards everything below
  std::condition_variable cv_;
  std::map<std::uint32_t, FaultyUav> uavs_;
  std::multimap<Clock::time_point, msg::SpeedCommand> delayed_;
  std::size_t ended_ = 0;
  bool closing_ = false;
  WorkerResult result_;
  std::thread delayed_thread_;
};

}  // namespace

int run_faulty_worker(const StressOptions& o, std::chrono::steady_clock::time_point,
                      const std::atomic<int>& stop_signal) {
  const FleetSplit split = split_fleet(o);
  const std::uint32_t first = split.first(o, o.worker_index);
  const std::uint32_t last = split.last(o, o.worker_index);
  WorkerResult r;
  {
    FaultyFleet fleet(o, first, last);
    fleet.start(o.ramp_s);
    fleet.wait(stop_signal);
    fleet.fill(r);
  }
  r.index = o.worker_index;
  r.kind = "faulty";
  const ProcessUsage usage = own_usage();
  r.cpu_s = usage.cpu_s;
  r.peak_rss_kib = usage.peak_rss_kib;
  write_worker_result(fmt::format("{}/worker-{}.json", o.out, o.worker_index), r);
  spdlog::info("faulty agents: uavs {}-{} done={} expired={} bad commands={}", first, last, r.done,
               r.expired, r.bad_commands);
  return 0;
}

}  // namespace skylink::stress
