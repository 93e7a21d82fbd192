#include "test_agent.hpp"

#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastrtps/attributes/LibrarySettingsAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "skylink/bandit/policy.hpp"
#include "skylink/dds/kpi_translation.hpp"
#include "skylink/dds/return_code.hpp"
#include "skylink/mission/reward.hpp"
#include "skylink/mission/segment_learner.hpp"
#include "skylink/mobility/speed_profile.hpp"
#include "skylink/mobility/speed_set.hpp"
#include "skylink/power/rotary_wing_power.hpp"
#include "support/test_participant.hpp"

namespace skylink::netsvc::testing {

namespace fdds = eprosima::fastdds::dds;

namespace {

enum Endpoint : std::size_t { kRegistrationWriter, kCommandWriter, kStatusReader, kKpiReader };

}  // namespace

void use_transports_in_process() {
  static std::once_flag once;
  std::call_once(once, [] {
    eprosima::fastrtps::LibrarySettingsAttributes settings;
    settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
    eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
  });
}

struct TestAgent::Pilot {
  explicit Pilot(PilotSpec s) : spec(std::move(s)) {}

  PilotSpec spec;
  msg::Registration registration;
  std::vector<double> speeds_mps;
  std::unique_ptr<SpeedPolicy> policy;
  std::optional<SegmentLearner> learner;  // core's Algorithm 1 step API, as skylink-agent uses it
  std::vector<Flight> flights;
  bool started = false;
  bool lost = false;  // the status instance went away (service stopped): restart on acceptance
  bool held = false;
  std::vector<std::size_t> held_arms;  // the arms of the held segment
  dds::WriterGuid service;             // the status writer of the flight's acceptance
  // Command readers matched when the status instance went away: a reactivated service on the
  // same participant has a new reader, and the old one may still count as matched a while.
  std::vector<dds::WriterGuid> stale_readers;
  std::size_t arm = 0;
  std::uint32_t next_segment = 0;
};

class TestAgent::StatusListener final : public fdds::DataReaderListener {
 public:
  explicit StatusListener(TestAgent& agent) : agent_(agent) {}
  void on_data_available(fdds::DataReader* reader) override {
    msg::RegistrationStatus status;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&status, &info) == ReturnCode::RETCODE_OK) {
      StatusEvent event;
      event.valid = info.valid_data;
      event.instance_state = info.instance_state;
      event.writer = dds::writer_guid(info);
      {
        // A sample without data carries only its instance handle, and Fast DDS 2.9 has no
        // get_key_value (RETCODE_UNSUPPORTED): the uav_id comes from an earlier sample.
        const std::lock_guard lock(mutex_);
        if (info.valid_data) {
          event.status = status;
          ids_[info.instance_handle] = status.uav_id();
        } else {
          const auto it = ids_.find(info.instance_handle);
          if (it == ids_.end()) continue;
          event.status.uav_id(it->second);
        }
      }
      agent_.on_status(event);
    }
  }
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& status) override {
    agent_.state_.update(
        [&] { agent_.matched_[kStatusReader] = static_cast<std::size_t>(status.current_count); });
  }

 private:
  TestAgent& agent_;
  std::mutex mutex_;
  std::map<fdds::InstanceHandle_t, std::uint32_t> ids_;
};

class TestAgent::KpiListener final : public fdds::DataReaderListener {
 public:
  explicit KpiListener(TestAgent& agent) : agent_(agent) {}
  void on_data_available(fdds::DataReader* reader) override {
    msg::LinkKpi kpi;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&kpi, &info) == ReturnCode::RETCODE_OK) {
      if (info.valid_data) agent_.on_kpi(kpi);
    }
  }
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& status) override {
    agent_.state_.update(
        [&] { agent_.matched_[kKpiReader] = static_cast<std::size_t>(status.current_count); });
  }

 private:
  TestAgent& agent_;
};

class TestAgent::MatchListener final : public fdds::DataWriterListener {
 public:
  MatchListener(TestAgent& agent, std::size_t index) : agent_(agent), index_(index) {}
  void on_publication_matched(fdds::DataWriter*,
                              const fdds::PublicationMatchedStatus& status) override {
    agent_.state_.update([&] {
      agent_.matched_[index_] = static_cast<std::size_t>(status.current_count);
      if (index_ != kCommandWriter) return;
      const dds::WriterGuid reader =
          eprosima::fastrtps::rtps::iHandle2GUID(status.last_subscription_handle);
      auto& readers = agent_.command_readers_;
      if (status.current_count_change > 0) {
        readers.push_back(reader);
      } else {
        readers.erase(std::remove(readers.begin(), readers.end(), reader), readers.end());
      }
    });
  }

 private:
  TestAgent& agent_;
  std::size_t index_;
};

namespace {

std::unique_ptr<dds::Participant> make_agent_participant(const std::string& name) {
  use_transports_in_process();
  return dds::testing::make_test_participant(name);
}

}  // namespace

TestAgent::TestAgent(const std::string& name, dds::WriterQosEdit command_qos)
    : participant_(make_agent_participant(name)),
      status_listener_(std::make_unique<StatusListener>(*this)),
      kpi_listener_(std::make_unique<KpiListener>(*this)),
      writer_listeners_{std::make_unique<MatchListener>(*this, kRegistrationWriter),
                        std::make_unique<MatchListener>(*this, kCommandWriter)} {
  dds::WriterOptions registration_options;
  registration_options.listener = writer_listeners_[0].get();
  registration_writer_ =
      &participant_->create_writer(dds::TopicId::registration, registration_options);
  dds::WriterOptions command_options;
  command_options.listener = writer_listeners_[1].get();
  command_options.edit_qos = std::move(command_qos);
  command_writer_ = &participant_->create_writer(dds::TopicId::speed_command, command_options);
  dds::ReaderOptions status_options;
  status_options.listener = status_listener_.get();
  status_reader_ = &participant_->create_reader(dds::TopicId::registration_status, status_options);
  dds::ReaderOptions kpi_options;
  kpi_options.listener = kpi_listener_.get();
  kpi_reader_ = &participant_->create_reader(dds::TopicId::link_kpi, kpi_options);
  pilot_thread_ = std::thread([this] { drive(); });
}

TestAgent::~TestAgent() {
  state_.update([&] { stopping_ = true; });
  pilot_thread_.join();
  participant_.reset();  // deletes the endpoints before their listeners go
}

bool TestAgent::wait_matched(std::size_t count, std::chrono::milliseconds timeout) {
  return state_.wait_for(timeout, [&] {
    for (const std::size_t m : matched_) {
      if (m < count) return false;
    }
    return true;
  });
}

void TestAgent::register_uav(const msg::Registration& registration) {
  msg::Registration copy = registration;
  dds::check_ok(registration_writer_->write(&copy, fdds::HANDLE_NIL), "write registration");
}

TestAgent::ReturnCode TestAgent::send_command(std::uint32_t uav_id, std::uint32_t segment_index,
                                              double speed_mps) {
  msg::SpeedCommand command = dds::make_speed_command(uav_id, segment_index, speed_mps);
  return command_writer_->write(&command, fdds::HANDLE_NIL);
}

void TestAgent::on_status(const StatusEvent& event) {
  state_.update([&] {
    logs_[event.status.uav_id()].statuses.push_back(event);
    if (pilots_.count(event.status.uav_id()) != 0) {
      events_.push_back({Event::status, event.status.uav_id(), event, {}});
    }
  });
}

void TestAgent::on_kpi(const msg::LinkKpi& kpi) {
  state_.update([&] {
    logs_[kpi.uav_id()].kpis.push_back(kpi);
    if (pilots_.count(kpi.uav_id()) != 0) events_.push_back({Event::kpi, kpi.uav_id(), {}, kpi});
  });
}

std::optional<StatusEvent> TestAgent::wait_status(
    std::uint32_t uav_id, const std::function<bool(const StatusEvent&)>& predicate,
    std::chrono::milliseconds timeout) {
  std::optional<StatusEvent> found;
  state_.wait_for(timeout, [&] {
    for (const StatusEvent& event : logs_[uav_id].statuses) {
      if (predicate(event)) {
        found = event;
        return true;
      }
    }
    return false;
  });
  return found;
}

std::optional<StatusEvent> TestAgent::wait_accepted(std::uint32_t uav_id) {
  return wait_status(uav_id, [](const StatusEvent& e) { return e.valid && e.status.accepted(); });
}

std::optional<StatusEvent> TestAgent::wait_rejected(std::uint32_t uav_id,
                                                    std::uint16_t reason_code) {
  return wait_status(uav_id, [&](const StatusEvent& e) {
    return e.valid && !e.status.accepted() && e.status.reason_code() == reason_code;
  });
}

bool TestAgent::wait_status_disposed(std::uint32_t uav_id, std::chrono::milliseconds timeout) {
  return wait_status(
             uav_id,
             [](const StatusEvent& e) {
               return !e.valid && e.instance_state == fdds::NOT_ALIVE_DISPOSED_INSTANCE_STATE;
             },
             timeout)
      .has_value();
}

std::vector<msg::LinkKpi> TestAgent::wait_kpis(std::uint32_t uav_id, std::size_t count,
                                               std::chrono::milliseconds timeout) {
  std::vector<msg::LinkKpi> out;
  state_.wait_for(timeout, [&] { return logs_[uav_id].kpis.size() >= count; });
  state_.locked([&] {
    const auto& all = logs_[uav_id].kpis;
    out.assign(all.begin(), all.begin() + static_cast<long>(std::min(count, all.size())));
  });
  return out;
}

std::vector<StatusEvent> TestAgent::statuses(std::uint32_t uav_id) {
  return state_.locked([&] { return logs_[uav_id].statuses; });
}

std::vector<msg::LinkKpi> TestAgent::kpis(std::uint32_t uav_id) {
  return state_.locked([&] { return logs_[uav_id].kpis; });
}

void TestAgent::fly(const msg::Registration& registration, PilotSpec spec) {
  auto pilot = std::make_unique<Pilot>(std::move(spec));
  pilot->registration = registration;
  pilot->speeds_mps =
      make_speed_set(registration.v_min_mps(), registration.v_max_mps(), registration.v_step_mps());
  state_.update([&] { pilots_[registration.uav_id()] = std::move(pilot); });
  register_uav(registration);
}

bool TestAgent::wait_done(std::uint32_t uav_id, std::chrono::milliseconds timeout) {
  return state_.wait_for(timeout, [&] {
    const auto it = pilots_.find(uav_id);
    return it != pilots_.end() && !it->second->flights.empty() && it->second->flights.back().done;
  });
}

bool TestAgent::wait_held(std::uint32_t uav_id, std::chrono::milliseconds timeout) {
  return state_.wait_for(timeout, [&] {
    const auto it = pilots_.find(uav_id);
    return it != pilots_.end() && it->second->held;
  });
}

void TestAgent::release(std::uint32_t uav_id) {
  state_.update([&] { events_.push_back({Event::release, uav_id, {}, {}}); });
}

std::vector<Flight> TestAgent::flights(std::uint32_t uav_id) {
  return state_.locked([&]() -> std::vector<Flight> {
    const auto it = pilots_.find(uav_id);
    return it == pilots_.end() ? std::vector<Flight>{} : it->second->flights;
  });
}

dds::WriterGuid TestAgent::guid() {
  return participant_->domain_participant().guid();
}

dds::WriterGuid TestAgent::registration_writer_guid() {
  return registration_writer_->guid();
}

TestAgent::Command TestAgent::choose(Pilot& pilot, const std::vector<std::size_t>& arms,
                                     std::uint32_t segment) {
  pilot.arm = pilot.learner->select(arms);
  pilot.next_segment = segment;
  const double speed_mps = pilot.speeds_mps[pilot.arm];
  pilot.flights.back().speeds_mps.push_back(speed_mps);
  return {pilot.registration.uav_id(), segment, speed_mps, pilot.service, pilot.stale_readers};
}

std::optional<TestAgent::Command> TestAgent::handle(const Event& event) {
  Pilot& pilot = *pilots_.at(event.uav_id);
  const msg::Registration& r = pilot.registration;
  // Holds the segment if asked to, else picks its speed.
  const auto next = [&](std::vector<std::size_t> arms,
                        std::uint32_t segment) -> std::optional<Command> {
    if (pilot.spec.hold_before == segment) {
      pilot.held = true;
      pilot.held_arms = std::move(arms);
      pilot.next_segment = segment;
      return std::nullopt;
    }
    return choose(pilot, arms, segment);
  };
  if (event.kind == Event::release) {
    pilot.spec.hold_before.reset();
    if (!pilot.held) return std::nullopt;
    pilot.held = false;
    return choose(pilot, pilot.held_arms, pilot.next_segment);
  }
  if (event.kind == Event::status) {
    const StatusEvent& status = event.status_event;
    if (!status.valid) {
      pilot.lost = true;
      pilot.stale_readers = command_readers_;
      return std::nullopt;
    }
    if (!status.status.accepted() || (pilot.started && !pilot.lost)) return std::nullopt;
    if (pilot.started) {
      // A new service took the flight over (docs/dds.md, "When the service restarts"): it
      // flies the commands already given again, from the command writer's history; the
      // flight goes on where it is. A held segment is commanded now.
      pilot.lost = false;
      pilot.service = status.writer;
      pilot.spec.hold_before.reset();
      if (!pilot.held) return std::nullopt;
      pilot.held = false;
      return choose(pilot, pilot.held_arms, pilot.next_segment);
    }
    // Protocol step 3: the accepted status starts the mission at segment 0.
    pilot.started = true;
    pilot.lost = false;
    pilot.held = false;
    pilot.service = status.writer;
    pilot.learner.reset();
    pilot.policy =
        make_policy(pilot.spec.policy, pilot.speeds_mps, pilot.spec.scenario.learning, r.rd_seed());
    pilot.learner.emplace(*pilot.policy,
                          RewardFunction(pilot.spec.scenario.learning, pilot.speeds_mps,
                                         RotaryWingPower(pilot.spec.scenario.uav.power)),
                          pilot.spec.policy.text, r.rd_seed());
    pilot.flights.emplace_back();
    const double segment_m = r.path_length_m() / static_cast<double>(r.segments());
    return next(
        feasible_arms(pilot.speeds_mps, pilot.speeds_mps.front(), r.a_max_mps2(), segment_m), 0);
  }
  const msg::LinkKpi& kpi = event.kpi_sample;
  if (!pilot.started || pilot.held || pilot.flights.back().done ||
      kpi.segment_index() != pilot.next_segment) {
    return std::nullopt;  // not the KPI of the segment this flight commanded
  }
  // Protocol step 5.
  Flight& flight = pilot.flights.back();
  flight.kpis.push_back(kpi);
  // The reward reads neither the entry speed nor the start time: they stay 0 here.
  pilot.learner->observe(
      dds::to_core_segment(kpi, {pilot.arm, pilot.speeds_mps[pilot.arm], 0.0, 0.0}));
  if (kpi.done()) {
    flight.done = true;
    return std::nullopt;
  }
  return next(dds::arms_in_range(pilot.speeds_mps, kpi.next_v_lo_mps(), kpi.next_v_hi_mps()),
              kpi.segment_index() + 1);
}

void TestAgent::drive() {
  for (;;) {
    Event event;
    bool have = false;
    bool stop = false;
    state_.wait_for(std::chrono::hours(1), [&] { return stopping_ || !events_.empty(); });
    std::optional<Command> command;
    state_.update([&] {
      if (stopping_) {
        stop = true;
        return;
      }
      if (events_.empty()) return;
      event = std::move(events_.front());
      events_.pop_front();
      have = true;
      command = handle(event);
    });
    if (stop) return;
    if (!have || !command) continue;
    // A command written before the command writer matched the service's reader is lost
    // (VOLATILE): wait for the match with that service first (after a restart, the old
    // service's reader may still count as matched for a while).
    state_.wait_for(dds::testing::kDiscoveryTimeout, [&] {
      return stopping_ || std::any_of(command_readers_.begin(), command_readers_.end(),
                                      [&](const dds::WriterGuid& reader) {
                                        return dds::same_participant(reader, command->service);
                                      });
    });
    send_command(command->uav_id, command->segment_index, command->speed_mps);
  }
}

}  // namespace skylink::netsvc::testing
