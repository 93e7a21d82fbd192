// The KPI sample filter (kpi_sample_filter.hpp): its parameters, the fields it reads from a
// serialized LinkKpi, its decision, the factory, and over DDS: a sampled reader gets exactly
// the sample, and a change of N takes effect.
#include "skylink/dds/kpi_sample_filter.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <fastdds/dds/core/LoanableSequence.hpp>
#include <set>
#include <utility>

#include "skylink/dds/topic_traits.hpp"
#include "support/filter_parameters.hpp"
#include "support/sample_factory.hpp"
#include "support/test_participant.hpp"
#include "support/test_reader.hpp"
#include "support/test_writer.hpp"

namespace skylink::dds {
namespace {

using eprosima::fastrtps::types::ReturnCode_t;
using testing::make_kpi;

std::vector<std::string_view> views(const std::vector<std::string>& strings) {
  return {strings.begin(), strings.end()};
}

TEST(KpiSampleParameters, RoundTripAndRefusals) {
  const KpiSample sample{8, {3, 17}};
  const std::vector<std::string> params = kpi_sample_parameters(sample);
  EXPECT_EQ(params, (std::vector<std::string>{"sample=8", "follow=3", "follow=17"}));
  const std::optional<KpiSample> back = parse_kpi_sample_parameters(views(params));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->modulus, 8U);
  EXPECT_EQ(back->followed, (std::vector<std::uint32_t>{3, 17}));
  for (const std::vector<std::string>& bad :
       std::vector<std::vector<std::string>>{{},
                                             {"follow=3"},
                                             {"sample=0"},
                                             {"sample=2", "sample=3"},
                                             {"sample=x"},
                                             {"sample=2097152"},
                                             {"sample=2", "follow=-1"},
                                             {"sample=2", "1-5"}}) {
    EXPECT_FALSE(parse_kpi_sample_parameters(views(bad)).has_value())
        << (bad.empty() ? "" : bad[0]);
  }
}

// The bytes, not the SerializedPayload_t: its copy is shallow (a double free).
std::vector<unsigned char> serialize(msg::LinkKpi kpi) {
  msg::LinkKpiPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(&kpi, &payload));
  return {payload.data, payload.data + payload.length};
}

std::optional<KpiSampleFields> fields(const std::vector<unsigned char>& bytes,
                                      std::size_t length = 0) {
  return serialized_kpi_fields(bytes.data(),
                               static_cast<std::uint32_t>(length > 0 ? length : bytes.size()));
}

TEST(KpiSampleFields, AreReadFromTheSerializedKpi) {
  msg::LinkKpi kpi = make_kpi(4'000'000'001U, 77);  // every field set, done false
  kpi.done(false);
  std::vector<unsigned char> payload = serialize(kpi);
  std::optional<KpiSampleFields> f = fields(payload);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->uav_id, 4'000'000'001U);
  EXPECT_EQ(f->segment_index, 77U);
  EXPECT_FALSE(f->done);
  kpi.done(true);
  payload = serialize(kpi);
  f = fields(payload);
  ASSERT_TRUE(f.has_value());
  EXPECT_TRUE(f->done);
  EXPECT_FALSE(fields(payload, 20).has_value());  // too short
}

TEST(KpiSampleDecision, OneInNPerUavPlusDoneAndFollowed) {
  const KpiSample sample{4, {9}};
  std::set<std::pair<std::uint32_t, std::uint32_t>> passed;
  for (std::uint32_t uav = 0; uav < 10; ++uav) {
    for (std::uint32_t seg = 0; seg < 8; ++seg) {
      if (in_kpi_sample(sample, {uav, seg, false})) passed.emplace(uav, seg);
    }
  }
  for (std::uint32_t uav = 0; uav < 9; ++uav) {
    for (std::uint32_t seg = 0; seg < 8; ++seg) {
      EXPECT_EQ(passed.count({uav, seg}) == 1, (uav + seg) % 4 == 0) << uav << " " << seg;
    }
  }
  for (std::uint32_t seg = 0; seg < 8; ++seg) EXPECT_EQ(passed.count({9, seg}), 1U);  // followed
  EXPECT_TRUE(in_kpi_sample(sample, {1, 1, true}));  // done always passes
  EXPECT_TRUE(in_kpi_sample({1, {}}, {1, 1, false}));
}

TEST(KpiSampleFactory, MakesTheFilterOnLinkKpiOnlyAndTakesUpdates) {
  UavIdFilterFactory factory;
  const std::string kpi_type = TopicTraits<msg::LinkKpi>::PubSubType().getName();
  const std::string status_type = TopicTraits<msg::RegistrationStatus>::PubSubType().getName();
  eprosima::fastdds::dds::IContentFilter* instance = nullptr;
  const auto create = [&](const std::string& type, const char* expression,
                          std::vector<std::string> parameters) {
    const testing::FilterParameters seq(std::move(parameters));
    return factory.create_content_filter(kUavIdFilterClass, type.c_str(), nullptr, expression,
                                         seq.seq(), instance) == ReturnCode_t::RETCODE_OK;
  };
  EXPECT_FALSE(create(status_type, kKpiSampleFilterExpression, {"sample=2"}));
  EXPECT_FALSE(create(kpi_type, kKpiSampleFilterExpression, {"1-5"}));
  ASSERT_TRUE(create(kpi_type, kKpiSampleFilterExpression, {"sample=2"}));
  ASSERT_NE(dynamic_cast<KpiSampleFilter*>(static_cast<SkylinkContentFilter*>(instance)), nullptr);
  // An update brings no expression: the parameters say which filter.
  ASSERT_TRUE(create(kpi_type, nullptr, {"sample=5", "follow=1"}));
  const auto* updated =
      dynamic_cast<KpiSampleFilter*>(static_cast<SkylinkContentFilter*>(instance));
  ASSERT_NE(updated, nullptr);
  EXPECT_EQ(updated->sample().modulus, 5U);
  EXPECT_FALSE(create(kpi_type, nullptr, {"sample=0"}));  // refused: the instance stays
  EXPECT_EQ(updated->sample().modulus, 5U);
  factory.delete_content_filter(kUavIdFilterClass, instance);
}

TEST(KpiSampleOverDds, TheReaderGetsExactlyTheSampleAndANewNTakesEffect) {
  auto service = testing::make_test_participant("service");
  auto monitor = testing::make_test_participant("monitor");
  auto& sampled =
      monitor->create_filtered_topic(TopicId::link_kpi, "kpi_sample", kKpiSampleFilterExpression,
                                     kpi_sample_parameters({3, {}}), kUavIdFilterClass);
  testing::TestReader<msg::LinkKpi> sample_reader(*monitor);
  sample_reader.filter(sampled).init();
  testing::TestReader<msg::LinkKpi> everything(*monitor);
  everything.init();
  testing::TestWriter<msg::LinkKpi> writer(*service);
  writer.init();
  ASSERT_TRUE(writer.wait_discovery(2));
  // Both sides matched: a VOLATILE reader that matches the writer only after the first
  // samples went out does not get them.
  ASSERT_TRUE(sample_reader.wait_discovery(1));
  ASSERT_TRUE(everything.wait_discovery(1));
  std::vector<std::pair<std::uint32_t, std::uint32_t>> expected;
  for (std::uint32_t seg = 0; seg < 6; ++seg) {
    for (std::uint32_t uav = 1; uav <= 5; ++uav) {
      msg::LinkKpi kpi = make_kpi(uav, seg);
      kpi.done(seg == 5 && uav == 1);
      ASSERT_EQ(writer.send(kpi), ReturnCode_t::RETCODE_OK);
      if ((uav + seg) % 3 == 0 || kpi.done()) expected.emplace_back(uav, seg);
    }
  }
  EXPECT_EQ(everything.block_for(30).size(), 30U);
  const auto got = sample_reader.block_for(expected.size());
  std::vector<std::pair<std::uint32_t, std::uint32_t>> seen;
  for (const auto& r : got) seen.emplace_back(r.data.uav_id(), r.data.segment_index());
  EXPECT_EQ(seen, expected);

  ASSERT_EQ(sampled.set_expression_parameters(kpi_sample_parameters({1, {}})),
            ReturnCode_t::RETCODE_OK);
  // The new parameters reach the writer through discovery (the reader's side applies them at
  // once): every KPI passes from then on.
  bool all_pass = false;
  for (std::uint32_t seg = 100; seg < 200 && !all_pass; ++seg) {
    // Of two KPIs a segment index 1000 apart, one at most is in a sample of 1 in 3.
    for (const std::uint32_t s : {seg, seg + 1000}) {
      msg::LinkKpi kpi = make_kpi(2, s);
      kpi.done(false);
      ASSERT_EQ(writer.send(kpi), ReturnCode_t::RETCODE_OK);
    }
    const auto next = sample_reader.block_for(2, std::chrono::milliseconds(100));
    all_pass = next.size() == 2;
  }
  EXPECT_TRUE(all_pass) << "a sample of 1 in 1 never passed every KPI";
}

}  // namespace
}  // namespace skylink::dds
