#include "fake_service.hpp"

#include <fastdds/rtps/common/InstanceHandle.h>

#include <cmath>
#include <condition_variable>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <optional>

#include "skylink/dds/registration_translation.hpp"
#include "skylink/dds/status_translation.hpp"
#include "skylink/dds/topic_traits.hpp"
#include "skylink/dds/writer_identity.hpp"
#include "skylink/mission/mission_plan.hpp"
#include "support/test_participant.hpp"

namespace skylink::agent::testing {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

namespace {

enum Matched { registration_reader, status_writer, kpi_writer, command_reader };

}  // namespace

msg::LinkKpi make_link_kpi(std::uint32_t uav_id, const SegmentResult& r, const Mission& mission) {
  msg::LinkKpi k;
  k.uav_id(uav_id);
  k.segment_index(static_cast<std::uint32_t>(r.index));
  k.x_m(r.end_position.x_m);
  k.y_m(r.end_position.y_m);
  k.z_m(mission.plan().altitude_m);
  k.serving_cell(r.serving_cells.empty() ? msg::NO_CELL : r.serving_cells.back());
  k.mean_sinr_dB(r.mean_sinr_dB);
  k.mean_rate_bps(r.mean_rate_bps);
  k.rho_d(r.rho_d);
  k.ho_count_segment(r.ho_count);
  k.ho_count_total(r.ho_total);
  k.ho_failures_segment(r.ho_failures);
  k.rlf_count_segment(r.rlf_count);
  k.ping_pongs_segment(r.ping_pongs);
  k.interruption_s(r.interruption_s);
  k.mean_power_W(r.mean_power_W);
  k.energy_J(r.energy_J);
  k.duration_s(r.duration_s);
  k.distance_m(r.distance_m);
  const std::vector<std::size_t> next = mission.feasible_arms();
  const auto& v = mission.plan().speeds_mps;
  k.next_v_lo_mps(next.empty() ? 0.0 : v[next.front()]);
  k.next_v_hi_mps(next.empty() ? 0.0 : v[next.back()]);
  k.done(r.done);
  return k;
}

struct FakeService::Listener : fdds::DataReaderListener, fdds::DataWriterListener {
  explicit Listener(FakeService& s) : service(s) {}
  void on_data_available(fdds::DataReader* reader) override {
    if (reader->get_topicdescription()->get_name() == dds::kRegistrationTopic) {
      service.on_registration(*reader);
    } else {
      service.on_command(*reader);
    }
  }
  void on_subscription_matched(fdds::DataReader* reader,
                               const fdds::SubscriptionMatchedStatus& s) override {
    const bool registration = reader->get_topicdescription()->get_name() == dds::kRegistrationTopic;
    service.on_matched(registration ? registration_reader : command_reader, s.current_count_change);
    if (registration && s.current_count_change > 0) {
      service.on_registration_writer(
          eprosima::fastrtps::rtps::iHandle2GUID(s.last_publication_handle));
    }
  }
  void on_publication_matched(fdds::DataWriter* writer,
                              const fdds::PublicationMatchedStatus& s) override {
    const bool status = writer->get_topic()->get_name() == dds::kRegistrationStatusTopic;
    service.on_matched(status ? status_writer : kpi_writer, s.current_count_change);
  }
  FakeService& service;
};

FakeService::FakeService(const Scenario& scenario, FakeServiceRules rules)
    : scenario_(scenario), rules_(std::move(rules)), world_(scenario) {
  listener_ = std::make_unique<Listener>(*this);
  participant_ = dds::testing::make_test_participant("fake_service");
  dds::ReaderOptions ro;
  ro.listener = listener_.get();
  participant_->create_reader(dds::TopicId::speed_command, ro);
  // Fast DDS 2.9 drops a dispose arriving over a transport at a DYNAMIC_REUSABLE reader (the
  // registration profile's memory policy): to see the agents withdraw, this reader preallocates.
  ro.edit_qos = [](fdds::DataReaderQos& qos) {
    qos.endpoint().history_memory_policy =
        eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  };
  participant_->create_reader(dds::TopicId::registration, ro);
  dds::WriterOptions wo;
  wo.listener = listener_.get();
  status_writer_ = &participant_->create_writer(dds::TopicId::registration_status, wo);
  kpi_writer_ = &participant_->create_writer(dds::TopicId::link_kpi, wo);
}

FakeService::~FakeService() {
  {
    const std::lock_guard lock(mutex_);
    closing_ = true;
  }
  cv_.notify_all();
  for (std::thread& t : hello_threads_) t.join();
  participant_.reset();
}

// As skylink-netsvc does: the hello once the registration reader heard the writer. Off the DDS
// thread, after rules_.hello_delay (cut short by the destructor).
void FakeService::on_registration_writer(const eprosima::fastrtps::rtps::GUID_t& writer) {
  if (!rules_.hello) return;
  const std::lock_guard lock(mutex_);
  if (closing_) return;
  hello_threads_.emplace_back([this, writer] {
    {
      std::unique_lock wait_lock(mutex_);
      if (cv_.wait_for(wait_lock, rules_.hello_delay, [&] { return closing_; })) return;
      if (!first_hello_at_) first_hello_at_ = std::chrono::steady_clock::now();
    }
    msg::RegistrationStatus hello = dds::writer_heard_status(writer);
    status_writer_->write(&hello, fdds::HANDLE_NIL);
  });
}

std::optional<std::chrono::steady_clock::time_point> FakeService::first_hello_at() const {
  const std::lock_guard lock(mutex_);
  return first_hello_at_;
}

std::optional<std::chrono::steady_clock::time_point> FakeService::first_registration_at() const {
  const std::lock_guard lock(mutex_);
  return first_registration_at_;
}

void FakeService::on_matched(int topic, int change) {
  {
    const std::lock_guard lock(mutex_);
    matched_[topic] = static_cast<std::size_t>(static_cast<int>(matched_[topic]) + change);
  }
  cv_.notify_all();
}

bool FakeService::wait_for_agents(std::size_t agents, std::chrono::milliseconds timeout,
                                  std::size_t kpi_readers) {
  std::unique_lock lock(mutex_);
  return cv_.wait_for(lock, timeout, [&] {
    return matched_[registration_reader] >= agents && matched_[status_writer] >= agents &&
           matched_[command_reader] >= agents &&
           matched_[kpi_writer] >= std::max(agents, kpi_readers);
  });
}

bool FakeService::wait_for_commands(std::size_t count, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  return cv_.wait_for(lock, timeout, [&] { return commands_ >= count; });
}

bool FakeService::wait_for_disposed_registrations(std::size_t count,
                                                  std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  return cv_.wait_for(lock, timeout, [&] { return disposed_ >= count; });
}

std::size_t FakeService::commands_rejected() const {
  const std::lock_guard lock(mutex_);
  return rejected_;
}
std::size_t FakeService::kpis_written() const {
  const std::lock_guard lock(mutex_);
  return kpis_;
}

// Writes happen after the lock is released: a synchronous write is delivered in this thread
// to the agent's listener (same process), which may answer straight into our other listener.
void FakeService::on_registration(fdds::DataReader& reader) {
  msg::Registration sample;
  fdds::SampleInfo info;
  while (reader.take_next_sample(&sample, &info) == ReturnCode::RETCODE_OK) {
    msg::RegistrationStatus status;
    if (!info.valid_data) {
      {
        const std::lock_guard lock(mutex_);
        if (info.instance_state == fdds::NOT_ALIVE_DISPOSED_INSTANCE_STATE) ++disposed_;
      }
      cv_.notify_all();
      continue;
    }
    {
      const std::lock_guard lock(mutex_);
      if (!first_registration_at_) first_registration_at_ = std::chrono::steady_clock::now();
      const dds::RegistrationTranslation t = dds::to_core(sample, scenario_.uav);
      status.uav_id(sample.uav_id());
      // The answer's instance: this registration's writer (status.idl).
      status.registration_writer(dds::to_octets(dds::writer_guid(info)));
      if (!t.ok() || rules_.reject.count(sample.uav_id()) > 0) {
        status.accepted(false);
        status.reason_code(msg::REASON_INVALID_FIELD);
        status.reason("uav.altitude_m = 150 (allowed: anything but this test's rule)");
      } else {
        Scenario flown = scenario_;
        flown.uav = t.registration.uav;
        flown.mission = t.registration.mission;
        Uav& uav = uavs_[sample.uav_id()];
        uav.plan = make_mission_plan(flown, t.registration.mission.seed);
        uav.mission = std::make_unique<Mission>(world_.make_mission(uav.plan));
        uav.sampler = world_.make_exact_sampler();
        uav.owner = dds::writer_guid(info);
        status.accepted(true);
        status.reason_code(msg::REASON_OK);
        status.segments(sample.segments());
        status.v_min_mps(sample.v_min_mps());
        status.v_max_mps(sample.v_max_mps());
        status.v_step_mps(sample.v_step_mps());
        uav.accepted = status;
      }
    }
    cv_.notify_all();
    status_writer_->write(&status, fdds::HANDLE_NIL);
  }
}

void FakeService::on_command(fdds::DataReader& reader) {
  msg::SpeedCommand command;
  fdds::SampleInfo info;
  while (reader.take_next_sample(&command, &info) == ReturnCode::RETCODE_OK) {
    if (!info.valid_data) continue;
    std::optional<msg::LinkKpi> kpi;
    std::optional<msg::RegistrationStatus> expired, accepted_again;
    bool fly = false;  // the command's segment is flown (after a restart's replay)
    {
      const std::lock_guard lock(mutex_);
      ++commands_;
      const auto it = uavs_.find(command.uav_id());
      if (it == uavs_.end() || it->second.ended ||
          !dds::written_by(info, it->second.owner, dds::OriginLevel::participant) ||
          rules_.silent.count(command.uav_id()) > 0) {
        ++rejected_;
      } else if (const auto expire = rules_.expire_at.find(command.uav_id());
                 expire != rules_.expire_at.end() && expire->second == command.segment_index()) {
        it->second.ended = true;
        expired.emplace();
        expired->uav_id(command.uav_id());
        expired->registration_writer(it->second.accepted.registration_writer());
        expired->accepted(false);
        expired->reason_code(msg::REASON_EXPIRED);
        expired->reason("no valid command within the deadline (test rule)");
      } else if (const auto restart = rules_.restart_at.find(command.uav_id());
                 restart != rules_.restart_at.end() && restart->second == command.segment_index()) {
        rules_.restart_at.erase(restart);
        Uav& uav = it->second;
        uav.mission = std::make_unique<Mission>(world_.make_mission(uav.plan));
        uav.sampler = world_.make_exact_sampler();
        accepted_again = uav.accepted;
        if (rules_.resume) {
          for (const std::size_t arm : uav.arms) uav.mission->fly_segment(arm, *uav.sampler);
          fly = true;
        } else {
          uav.arms.clear();
        }
      } else {
        fly = true;
      }
      if (fly) {
        Mission& mission = *it->second.mission;
        const auto& speeds = mission.plan().speeds_mps;
        std::size_t arm = speeds.size();
        for (const std::size_t a : mission.feasible_arms()) {
          if (std::abs(speeds[a] - command.speed_mps()) <= 1e-9) arm = a;
        }
        if (mission.done() || command.segment_index() != mission.next_segment() ||
            arm == speeds.size()) {
          ++rejected_;
        } else {
          const SegmentResult r = mission.fly_segment(arm, *it->second.sampler);
          it->second.arms.push_back(arm);
          kpi = make_link_kpi(command.uav_id(), r, mission);
          ++kpis_;
        }
      }
    }
    cv_.notify_all();
    if (accepted_again) {
      msg::LinkKpi key;
      key.uav_id(command.uav_id());
      kpi_writer_->dispose(&key, fdds::HANDLE_NIL);
      status_writer_->dispose(&*accepted_again, fdds::HANDLE_NIL);
      status_writer_->write(&*accepted_again, fdds::HANDLE_NIL);
    }
    if (kpi) kpi_writer_->write(&*kpi, fdds::HANDLE_NIL);
    if (expired) {
      // Protocol step 6: EXPIRED, then the UAV's KPI and status instances are disposed.
      status_writer_->write(&*expired, fdds::HANDLE_NIL);
      msg::LinkKpi key;
      key.uav_id(command.uav_id());
      kpi_writer_->dispose(&key, fdds::HANDLE_NIL);
      status_writer_->dispose(&*expired, fdds::HANDLE_NIL);
    }
  }
}

}  // namespace skylink::agent::testing
