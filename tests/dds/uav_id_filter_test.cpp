// The Skylink uav_id filter class: parameter parsing, reading uav_id from a serialized
// sample of each type, and the filter's decision.
#include "skylink/dds/uav_id_filter.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <fastdds/dds/core/LoanableSequence.hpp>
#include <optional>
#include <stdexcept>
#include <utility>

#include "skylink/dds/topic_traits.hpp"
#include "support/filter_parameters.hpp"
#include "support/sample_factory.hpp"

namespace skylink::dds {
namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;

TEST(UavIdRangeParse, IdsAndRanges) {
  EXPECT_EQ(parse_uav_id_range("17"), (UavIdRange{17, 17}));
  EXPECT_EQ(parse_uav_id_range("1-50"), (UavIdRange{1, 50}));
  EXPECT_EQ(parse_uav_id_range("0-4294967295"), (UavIdRange{0, 4'294'967'295U}));
  EXPECT_EQ(parse_uav_id_ranges("1-100,200,300-301"),
            (std::vector<UavIdRange>{{1, 100}, {200, 200}, {300, 301}}));
  EXPECT_EQ(uav_id_filter_parameters({{1, 100}, {200, 200}}),
            (std::vector<std::string>{"1-100", "200"}));
}

TEST(UavIdRangeParse, BadTextNamesItself) {
  for (const char* bad : {"", "-", "5-", "-5", "a", "1-2-3", "9-2", "4294967296", " 1", "1,"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(parse_uav_id_ranges(bad), std::invalid_argument);
  }
  try {
    parse_uav_id_range("9-2");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'9-2'"), std::string::npos) << e.what();
  }
}

template <class T>
SerializedPayload_t serialize(T sample) {
  typename TopicTraits<T>::PubSubType type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return payload;
}

TEST(SerializedUavId, ReadsTheFirstMemberOfEveryType) {
  const auto registration_payload = serialize(testing::make_registration(123'456));
  EXPECT_EQ(serialized_uav_id(registration_payload.data, registration_payload.length), 123'456U);
  msg::RegistrationStatus status;
  status.uav_id(7);
  status.reason("a reason that makes the sample longer");
  const auto status_payload = serialize(status);
  EXPECT_EQ(serialized_uav_id(status_payload.data, status_payload.length), 7U);
  const auto kpi_payload = serialize(testing::make_kpi(4'000'000'000U, 3));
  EXPECT_EQ(serialized_uav_id(kpi_payload.data, kpi_payload.length), 4'000'000'000U);
  msg::SpeedCommand command;
  command.uav_id(65'536);
  const auto command_payload = serialize(command);
  EXPECT_EQ(serialized_uav_id(command_payload.data, command_payload.length), 65'536U);
}

TEST(SerializedUavId, BothByteOrdersAndShortPayloads) {
  // Encapsulation CDR_BE (00 00) and CDR_LE (00 01), then 0x01020304.
  const unsigned char big[] = {0, 0, 0, 0, 1, 2, 3, 4};
  const unsigned char little[] = {0, 1, 0, 0, 4, 3, 2, 1};
  EXPECT_EQ(serialized_uav_id(big, 8), 0x01020304U);
  EXPECT_EQ(serialized_uav_id(little, 8), 0x01020304U);
  EXPECT_FALSE(serialized_uav_id(little, 7));
  EXPECT_FALSE(serialized_uav_id(nullptr, 8));
  const unsigned char parameter_list[] = {0, 3, 0, 0, 4, 3, 2, 1};  // PL_CDR_LE: not ours
  EXPECT_FALSE(serialized_uav_id(parameter_list, 8));
}

TEST(UavIdFilter, PassesItsRangesAndUnreadableSamples) {
  const UavIdFilter filter({{2, 4}, {8, 8}});
  for (std::uint32_t id = 0; id < 10; ++id) {
    SCOPED_TRACE(id);
    const bool mine = (id >= 2 && id <= 4) || id == 8;
    EXPECT_EQ(filter.accepts(id), mine);
    const auto payload = serialize(testing::make_kpi(id, 0));
    EXPECT_EQ(filter.evaluate(payload, {}, {}), mine);
  }
  SerializedPayload_t key_only(0);  // e.g. a dispose without a serialized key
  EXPECT_TRUE(filter.evaluate(key_only, {}, {}));
}

RegistrantOctets some_registrant(std::uint8_t first) {
  RegistrantOctets octets{};
  for (std::size_t i = 0; i < octets.size(); ++i) {
    octets[i] = static_cast<std::uint8_t>(first + 17 * i);
  }
  return octets;
}

msg::RegistrationStatus status_of(std::uint32_t id, const RegistrantOctets& registrant) {
  msg::RegistrationStatus status;
  status.uav_id(id);
  status.registration_writer(registrant);
  status.reason("some text after the key");
  return status;
}

TEST(RegistrantFilter, TheParameterIsThe32HexDigitsOfTheGuid) {
  const RegistrantOctets octets = some_registrant(0xf0);
  const std::string text = registrant_filter_parameter(octets);
  EXPECT_EQ(text.rfind("registration_writer=f001", 0), 0u) << text;
  EXPECT_EQ(text.size(), std::string("registration_writer=").size() + 32);
  EXPECT_EQ(parse_registrant_filter_parameter(text), octets);
  const std::vector<std::string> bads{
      "registration_writer=", "registration_writer=0g" + text.substr(22), text + "0",
      text.substr(0, text.size() - 1), "17"};
  for (const std::string& bad : bads) {
    EXPECT_FALSE(parse_registrant_filter_parameter(bad)) << bad;
  }
}

TEST(RegistrantFilter, ReadsTheStatusKeyAndPassesOnlyThatWriter) {
  const RegistrantOctets mine = some_registrant(1);
  const auto payload = serialize(status_of(7, mine));
  EXPECT_EQ(serialized_registrant(payload.data, payload.length), mine);
  const UavIdFilter filter({{2, 8}}, mine);
  EXPECT_TRUE(filter.evaluate(payload, {}, {}));
  EXPECT_FALSE(filter.evaluate(serialize(status_of(7, some_registrant(2))), {}, {}));
  EXPECT_FALSE(filter.evaluate(serialize(status_of(9, mine)), {}, {}));
  SerializedPayload_t key_only(0);
  EXPECT_TRUE(filter.evaluate(key_only, {}, {}));
}

TEST(RegistrantFilter, TheFactoryTakesItOnlyForStatusesWithItsExpression) {
  UavIdFilterFactory factory;
  const std::string status_type = TopicTraits<msg::RegistrationStatus>::PubSubType().getName();
  const std::string kpi_type = TopicTraits<msg::LinkKpi>::PubSubType().getName();
  const std::string registrant = registrant_filter_parameter(some_registrant(3));
  const auto create = [&](const std::string& type, const char* expression,
                          std::vector<std::string> parameters) {
    const testing::FilterParameters seq(std::move(parameters));
    eprosima::fastdds::dds::IContentFilter* instance = nullptr;
    const auto code = factory.create_content_filter(kUavIdFilterClass, type.c_str(), nullptr,
                                                    expression, seq.seq(), instance);
    const bool ok = code == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
    std::optional<RegistrantOctets> made;
    if (ok) made = static_cast<UavIdFilter*>(instance)->registrant();
    if (instance != nullptr) factory.delete_content_filter(kUavIdFilterClass, instance);
    return std::make_pair(ok, made);
  };
  EXPECT_EQ(create(status_type, kUavIdAndRegistrantFilterExpression, {"1-5", registrant}),
            std::make_pair(true, std::optional<RegistrantOctets>(some_registrant(3))));
  // The expression without its parameter, the parameter without its expression, twice, or on
  // another type: refused.
  EXPECT_FALSE(create(status_type, kUavIdAndRegistrantFilterExpression, {"1-5"}).first);
  EXPECT_FALSE(create(status_type, kUavIdFilterExpression, {"1-5", registrant}).first);
  EXPECT_FALSE(
      create(status_type, kUavIdAndRegistrantFilterExpression, {"1", registrant, registrant})
          .first);
  EXPECT_FALSE(create(kpi_type, kUavIdAndRegistrantFilterExpression, {"1", registrant}).first);
  EXPECT_EQ(create(status_type, kUavIdFilterExpression, {"1-5"}),
            std::make_pair(true, std::optional<RegistrantOctets>()));
}

}  // namespace
}  // namespace skylink::dds
