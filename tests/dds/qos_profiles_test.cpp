// The QoS profiles XML loads, holds the QoS chosen per topic (docs/dds.md), and the C++
// overrides change what they say and nothing else.
#include "skylink/dds/qos_profiles.hpp"

#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "support/sample_factory.hpp"
#include "support/test_participant.hpp"
#include "support/test_reader.hpp"
#include "support/test_writer.hpp"

namespace skylink::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
using testing::make_test_participant;
using testing::qos_file_path;

constexpr std::int32_t kFleet = 10'000;  // the fleet size the XML is sized for

struct ExpectedQos {
  TopicId topic;
  fdds::DurabilityQosPolicyKind durability;
  std::int32_t writer_depth;
  std::int32_t reader_depth;  // samples per UAV: the depth, or the KEEP_ALL bound
  fdds::HistoryQosPolicyKind reader_history;
  fdds::PublishModeQosPolicyKind publish_mode;
  eprosima::fastrtps::rtps::MemoryManagementPolicy_t writer_memory;
  eprosima::fastrtps::rtps::MemoryManagementPolicy_t reader_memory;
};

// The table of docs/dds.md "QoS per topic".
const ExpectedQos kExpected[] = {
    {TopicId::registration, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, 1, 4, fdds::KEEP_ALL_HISTORY_QOS,
     fdds::SYNCHRONOUS_PUBLISH_MODE, eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE,
     eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE},
    {TopicId::registration_status, fdds::TRANSIENT_LOCAL_DURABILITY_QOS, 1, 4,
     fdds::KEEP_LAST_HISTORY_QOS, fdds::SYNCHRONOUS_PUBLISH_MODE,
     eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE,
     eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE},
    {TopicId::link_kpi, fdds::VOLATILE_DURABILITY_QOS, 4, 4, fdds::KEEP_LAST_HISTORY_QOS,
     fdds::SYNCHRONOUS_PUBLISH_MODE,
     eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE,
     eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE},
    {TopicId::speed_command, fdds::VOLATILE_DURABILITY_QOS, 4, 8, fdds::KEEP_ALL_HISTORY_QOS,
     fdds::SYNCHRONOUS_PUBLISH_MODE,
     eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE,
     eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE},
};

TEST(QosProfiles, XmlFileLoadsWithRetcodeOk) {
  EXPECT_EQ(fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(qos_file_path()),
            ReturnCode_t::RETCODE_OK);
  fdds::DomainParticipantQos qos;
  EXPECT_EQ(fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
                kParticipantProfile, qos),
            ReturnCode_t::RETCODE_OK);
}

TEST(QosProfiles, ProfileNamesFollowTopicAndSide) {
  EXPECT_EQ(writer_profile(TopicId::registration), "skylink_registration_writer");
  EXPECT_EQ(reader_profile(TopicId::registration_status), "skylink_registration_status_reader");
  EXPECT_EQ(writer_profile(TopicId::link_kpi), "skylink_link_kpi_writer");
  EXPECT_EQ(reader_profile(TopicId::speed_command), "skylink_speed_command_reader");
}

TEST(QosProfiles, EveryProfileHoldsTheChosenQos) {
  auto participant = make_test_participant("qos");
  for (const ExpectedQos& expected : kExpected) {
    SCOPED_TRACE(topic_name(expected.topic));
    const fdds::DataWriterQos w = writer_qos(participant->publisher(), expected.topic, {});
    EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
    EXPECT_EQ(w.durability().kind, expected.durability);
    EXPECT_EQ(w.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
    EXPECT_EQ(w.history().depth, expected.writer_depth);
    // The status writer has an instance per registration, not per UAV: unbounded (the
    // service caps what one participant holds), like the service's readers below.
    const bool status_writer = expected.topic == TopicId::registration_status;
    EXPECT_EQ(w.resource_limits().max_instances, status_writer ? 0 : kFleet);
    EXPECT_EQ(w.resource_limits().max_samples_per_instance, expected.writer_depth);
    EXPECT_EQ(w.resource_limits().max_samples, status_writer ? 0 : kFleet * expected.writer_depth);
    EXPECT_EQ(w.publish_mode().kind, expected.publish_mode);
    EXPECT_EQ(w.endpoint().history_memory_policy, expected.writer_memory);
    // Unregistering an instance disposes it (the service's disposal of a UAV relies on it).
    EXPECT_TRUE(w.writer_data_lifecycle().autodispose_unregistered_instances);
    // Lost samples are repaired within 0.1 s, not Fast DDS's default 3 s.
    EXPECT_EQ(w.reliable_writer_qos().times.heartbeatPeriod,
              eprosima::fastrtps::Duration_t(0, 100'000'000u));
    // One event-thread wake per reader and 5 ms, not per sample (Fast DDS's default 0).
    EXPECT_EQ(w.reliable_writer_qos().times.nackSupressionDuration,
              eprosima::fastrtps::Duration_t(0, 5'000'000u));
    // The agents' writers leave content filtering to the readers (docs/dds.md "Shards").
    const bool agents_writer =
        expected.topic == TopicId::registration || expected.topic == TopicId::speed_command;
    EXPECT_EQ(w.writer_resource_limits().reader_filters_allocation.maximum,
              agents_writer ? 0U : 32U);

    const fdds::DataReaderQos r = reader_qos(participant->subscriber(), expected.topic, {});
    EXPECT_EQ(r.reliability().kind,
              fdds::RELIABLE_RELIABILITY_QOS);  // Fast DDS default: BEST_EFFORT
    EXPECT_EQ(r.durability().kind, expected.durability);
    EXPECT_EQ(r.history().kind, expected.reader_history);
    if (expected.reader_history == fdds::KEEP_LAST_HISTORY_QOS) {
      EXPECT_EQ(r.history().depth, expected.reader_depth);
    }
    // The service's readers: no instance table a participant could fill.
    EXPECT_EQ(r.resource_limits().max_instances, agents_writer ? 0 : kFleet);
    EXPECT_EQ(r.resource_limits().max_samples_per_instance, expected.reader_depth);
    EXPECT_EQ(r.resource_limits().max_samples, agents_writer ? 0 : kFleet * expected.reader_depth);
    EXPECT_EQ(r.endpoint().history_memory_policy, expected.reader_memory);
  }
}

TEST(QosProfiles, FastDdsAcceptsEveryProfile) {
  // Creating the entities runs Fast DDS's own consistency checks on each QoS.
  auto participant = make_test_participant("qos");
  for (const TopicId id : kAllTopics) {
    SCOPED_TRACE(topic_name(id));
    EXPECT_NO_THROW(participant->create_writer(id));
    EXPECT_NO_THROW(participant->create_reader(id));
  }
}

TEST(QosProfiles, EmbeddedCopyIsTheFile) {
  std::ifstream file(qos_file_path());
  ASSERT_TRUE(file.good());
  std::ostringstream content;
  content << file.rdbuf();
  EXPECT_EQ(embedded_qos_xml(), content.str());
}

TEST(QosProfiles, MissingFileIsAnErrorNamingIt) {
  try {
    load_qos_profiles("no_such_dir/skylink_qos.xml");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_dir/skylink_qos.xml"), std::string::npos)
        << e.what();
  }
}

TEST(QosOverridesTest, FleetSizeSetsInstancesAndSamplesOnBothSides) {
  QosOverrides overrides;
  overrides.fleet_size = 25'000;
  auto participant = make_test_participant("qos", overrides);
  const auto& w = participant->create_writer(TopicId::link_kpi).get_qos();
  EXPECT_EQ(w.resource_limits().max_instances, 25'000);
  EXPECT_EQ(w.resource_limits().max_samples, 25'000 * 4);  // depth 4 per UAV
  EXPECT_EQ(w.resource_limits().max_samples_per_instance, 4);
  const auto& r = participant->create_reader(TopicId::link_kpi).get_qos();
  EXPECT_EQ(r.resource_limits().max_instances, 25'000);
  EXPECT_EQ(r.resource_limits().max_samples, 25'000 * 4);
  EXPECT_EQ(r.history().kind, fdds::KEEP_LAST_HISTORY_QOS);  // the rest of the profile is untouched
  // An unbounded profile stays unbounded (the service's command reader).
  const auto& commands = participant->create_reader(TopicId::speed_command).get_qos();
  EXPECT_EQ(commands.resource_limits().max_instances, 0);
  EXPECT_EQ(commands.resource_limits().max_samples_per_instance, 8);
  EXPECT_EQ(commands.history().kind, fdds::KEEP_ALL_HISTORY_QOS);
}

// A shard's readers receive every UAV's samples: no instance or sample bound, even under the
// fleet-size override, and KEEP_LAST for commands (skylink_qos.xml, "Shards").
TEST(QosOverridesTest, ShardReadersStayUnboundedUnderTheFleetSize) {
  QosOverrides overrides;
  overrides.fleet_size = 2'000;
  auto participant = make_test_participant("qos", overrides);
  for (const TopicId id : {TopicId::registration, TopicId::speed_command}) {
    SCOPED_TRACE(topic_name(id));
    ReaderOptions options;
    options.profile_variant = kShardVariant;
    const auto& r = participant->create_reader(id, options).get_qos();
    EXPECT_EQ(r.resource_limits().max_instances, 0);
    EXPECT_EQ(r.resource_limits().max_samples, 0);
    EXPECT_EQ(r.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
    EXPECT_EQ(r.history().depth, id == TopicId::speed_command ? 8 : 4);
    EXPECT_EQ(r.durability().kind, id == TopicId::speed_command
                                       ? fdds::VOLATILE_DURABILITY_QOS
                                       : fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
    EXPECT_EQ(r.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  }
  // The readers of the agents' side are still sized for the fleet; the service's plain
  // readers are unbounded like a shard's.
  EXPECT_EQ(participant->create_reader(TopicId::link_kpi).get_qos().resource_limits().max_instances,
            2'000);
  EXPECT_EQ(
      participant->create_reader(TopicId::speed_command).get_qos().resource_limits().max_instances,
      0);
}

// Resume (service.resume, skylink-agent --keep-commands): the agents' command writers keep a
// flight's commands and the service's command readers, plain and shard, ask for them.
TEST(QosOverridesTest, CommandHistoryKeepsEveryCommandOfAFlight) {
  QosOverrides overrides;
  overrides.command_history = 200;
  overrides.fleet_size = 2'000;
  auto participant = make_test_participant("qos", overrides);
  const auto& w = participant->create_writer(TopicId::speed_command).get_qos();
  EXPECT_EQ(w.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(w.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(w.history().depth, 200);
  EXPECT_EQ(w.resource_limits().max_samples_per_instance, 200);
  EXPECT_EQ(w.resource_limits().max_samples, 2'000 * 200);
  for (const std::string& variant : {std::string(), std::string(kShardVariant)}) {
    SCOPED_TRACE(variant);
    ReaderOptions options;
    options.profile_variant = variant;
    const auto& r = participant->create_reader(TopicId::speed_command, options).get_qos();
    EXPECT_EQ(r.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
    EXPECT_EQ(r.resource_limits().max_samples_per_instance, kResumeReaderDepth);
  }
  // Other topics are untouched.
  EXPECT_EQ(participant->create_writer(TopicId::link_kpi).get_qos().durability().kind,
            fdds::VOLATILE_DURABILITY_QOS);
  // Without the override, the profiles' VOLATILE commands.
  auto plain = make_test_participant("qos");
  EXPECT_EQ(plain->create_writer(TopicId::speed_command).get_qos().durability().kind,
            fdds::VOLATILE_DURABILITY_QOS);
}

// An agent process's command writer allocates its fleet's whole kept history up front: Fast
// DDS 2.9 sizes a matched reader's list of the writer's changes at allocated_samples and
// grows it one entry at a time past that (O(n^2) for a restarted service matching n kept
// commands).
TEST(QosOverridesTest, CommandHistoryUavsAllocateTheWholeHistory) {
  QosOverrides overrides;
  overrides.command_history = 200;
  overrides.command_history_uavs = 250;
  auto agent = make_test_participant("qos", overrides);
  const auto& w = agent->create_writer(TopicId::speed_command).get_qos();
  EXPECT_EQ(w.resource_limits().allocated_samples, 250 * 200);
  EXPECT_EQ(w.resource_limits().max_samples_per_instance, 200);
  // Without it, the profile's allocation.
  QosOverrides unsized;
  unsized.command_history = 200;
  auto plain = make_test_participant("qos", unsized);
  EXPECT_EQ(
      plain->create_writer(TopicId::speed_command).get_qos().resource_limits().allocated_samples,
      1'000);
  // Never more than max_samples (max_instances * depth).
  QosOverrides many = overrides;
  many.command_history_uavs = 20'000;
  many.fleet_size = 100;
  auto big = make_test_participant("qos", many);
  const auto& limits = big->create_writer(TopicId::speed_command).get_qos().resource_limits();
  EXPECT_EQ(limits.allocated_samples, limits.max_samples);
  // Refused when not positive.
  QosOverrides zero = overrides;
  zero.command_history_uavs = 0;
  auto refused = make_test_participant("qos", zero);
  EXPECT_THROW(refused->create_writer(TopicId::speed_command), std::runtime_error);
}

TEST(QosOverridesTest, NonPositiveFleetSizeIsRefused) {
  QosOverrides overrides;
  overrides.fleet_size = 0;
  auto participant = make_test_participant("qos", overrides);
  EXPECT_THROW(participant->create_writer(TopicId::link_kpi), std::runtime_error);
}

TEST(QosOverridesTest, FlowLimitPutsEveryWriterAsynchronousUnderTheController) {
  QosOverrides overrides;
  overrides.flow_limit = FlowLimit{64'000, 10};
  auto service = make_test_participant("service", overrides);
  const auto& controllers = service->domain_participant().get_qos().flow_controllers();
  ASSERT_EQ(controllers.size(), 1U);
  EXPECT_STREQ(controllers[0]->name, kFlowControllerName);
  EXPECT_EQ(controllers[0]->max_bytes_per_period, 64'000);
  EXPECT_EQ(controllers[0]->period_ms, 10U);

  // A flow controller only acts on asynchronous writers: none is left synchronous.
  const auto& status_writer = service->create_writer(TopicId::registration_status);
  EXPECT_EQ(status_writer.get_qos().publish_mode().kind, fdds::ASYNCHRONOUS_PUBLISH_MODE);
  EXPECT_STREQ(status_writer.get_qos().publish_mode().flow_controller_name, kFlowControllerName);

  // Data still flows through the controlled writer.
  auto agent = make_test_participant("agent");
  testing::TestReader<msg::LinkKpi> reader(*agent);
  reader.init();
  testing::TestWriter<msg::LinkKpi> writer(*service);
  writer.init();
  EXPECT_EQ(writer.writer().get_qos().publish_mode().kind, fdds::ASYNCHRONOUS_PUBLISH_MODE);
  EXPECT_STREQ(writer.writer().get_qos().publish_mode().flow_controller_name, kFlowControllerName);
  ASSERT_TRUE(writer.wait_discovery(1));
  ASSERT_EQ(writer.send(testing::make_kpi(1, 0)), ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(reader.block_for(1).size(), 1U);
}

TEST(QosOverridesTest, FilteredReaderSlotsGoOnTheKpiWriterOnly) {
  QosOverrides overrides;
  overrides.kpi_filtered_readers_max = 500;
  auto participant = make_test_participant("qos", overrides);
  const auto& kpi = participant->create_writer(TopicId::link_kpi).get_qos();
  EXPECT_EQ(kpi.writer_resource_limits().reader_filters_allocation.maximum, 500U);
  const auto& status = participant->create_writer(TopicId::registration_status).get_qos();
  EXPECT_EQ(status.writer_resource_limits().reader_filters_allocation.maximum, 32U);  // default
  // The agents' command writer filters for nobody, override or not.
  const auto& command = participant->create_writer(TopicId::speed_command).get_qos();
  EXPECT_EQ(command.writer_resource_limits().reader_filters_allocation.maximum, 0U);
}

}  // namespace
}  // namespace skylink::dds
