// A content filter class of our own for ContentFilteredTopics over uav_id: a set of id ranges,
// checked against the first four bytes of the serialized sample. Every Skylink type starts
// with `@key uint32 uav_id`, so no deserialisation is needed.
//
// Why not DDS-SQL: Fast DDS 2.9's DDS-SQL filter turns every sample into a DynamicData before
// it evaluates the expression (and throws and catches an exception on the way); a profile of
// the service showed about a fifth of its CPU there (docs/performance.md, "DDS").
//
// Use: filter class kUavIdFilterClass, expression kUavIdFilterExpression ("uav_id"), and one
// parameter per range, "17" or "1-50" (at most 100 parameters, a Fast DDS 2.9 limit). Both
// sides register the class: the writer's participant to filter before sending, the reader's
// to filter what a writer without the class sends anyway. Participant does that.
//
// On registration_status, expression kUavIdAndRegistrantFilterExpression also matches the
// status's second key member, the registration writer (status.idl), given as one more
// parameter "registration_writer=<32 hex digits>": an agent then receives only the answers to
// its own registrations, and nobody can fill its reader with instances of other GUIDs.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace eprosima::fastdds::dds {
class DomainParticipant;
}

namespace skylink::dds {

inline constexpr const char* kUavIdFilterClass = "SKYLINK_UAV_ID";
inline constexpr const char* kUavIdFilterExpression = "uav_id";
inline constexpr const char* kUavIdAndRegistrantFilterExpression = "uav_id registration_writer";
inline constexpr const char* kRegistrantParameterPrefix = "registration_writer=";
using RegistrantOctets = std::array<std::uint8_t, 16>;

struct UavIdRange {
  std::uint32_t first = 0;
  std::uint32_t last = 0;  // inclusive
  friend bool operator==(const UavIdRange&, const UavIdRange&) = default;
};

// "17" -> [17, 17], "1-50" -> [1, 50]; throws std::invalid_argument naming the text and the
// expected form on anything else (first > last included).
UavIdRange parse_uav_id_range(std::string_view text);
std::string format_uav_id_range(const UavIdRange& range);
// A comma-separated list of ranges, "1-100,200" (no spaces); throws as above, also on "".
std::vector<UavIdRange> parse_uav_id_ranges(std::string_view list);
// The filter's parameters for ranges; at most this many (Fast DDS 2.9's expression_parameters).
inline constexpr std::size_t kMaxUavIdRanges = 100;
std::vector<std::string> uav_id_filter_parameters(const std::vector<UavIdRange>& ranges);
// "registration_writer=<32 lowercase hex digits>", and back (nullopt for anything else).
std::string registrant_filter_parameter(const RegistrantOctets& octets);
std::optional<RegistrantOctets> parse_registrant_filter_parameter(std::string_view text);

// The uav_id of a serialized Skylink sample (CDR, either byte order); nullopt if the payload
// is too short or not CDR (for instance a key-only payload).
std::optional<std::uint32_t> serialized_uav_id(const unsigned char* data, std::uint32_t length);
// The registration_writer of a serialized RegistrationStatus (the 16 octets after uav_id);
// nullopt if the payload is too short or not CDR.
std::optional<RegistrantOctets> serialized_registrant(const unsigned char* data,
                                                      std::uint32_t length);

// The filters the class makes (UavIdFilter here, KpiSampleFilter in kpi_sample_filter.hpp):
// IContentFilter has no virtual destructor, this base gives them one, so that the factory
// deletes whichever it made.
class SkylinkContentFilter : public eprosima::fastdds::dds::IContentFilter {
 public:
  SkylinkContentFilter() = default;
  SkylinkContentFilter(const SkylinkContentFilter&) = default;
  SkylinkContentFilter& operator=(const SkylinkContentFilter&) = default;
  virtual ~SkylinkContentFilter() = default;
};

// The filter: true if the sample's uav_id is in one of the ranges (and, with a registrant, its
// registration_writer is that one). A sample whose fields cannot be read passes (the reader
// then decides), so the filter never hides a sample by mistake.
class UavIdFilter final : public SkylinkContentFilter {
 public:
  explicit UavIdFilter(std::vector<UavIdRange> ranges,
                       std::optional<RegistrantOctets> registrant = std::nullopt)
      : ranges_(std::move(ranges)), registrant_(registrant) {}
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo& sample_info,
                const GUID_t& reader_guid) const override;
  bool accepts(std::uint32_t uav_id) const;
  const std::vector<UavIdRange>& ranges() const { return ranges_; }
  const std::optional<RegistrantOctets>& registrant() const { return registrant_; }

 private:
  std::vector<UavIdRange> ranges_;
  std::optional<RegistrantOctets> registrant_;
};

// Creates UavIdFilters for the Skylink types, and KpiSampleFilters on LinkKpi with
// kKpiSampleFilterExpression; refuses other types and other expressions.
class UavIdFilterFactory final : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(
      const char* filter_class_name, const char* type_name,
      const eprosima::fastdds::dds::TopicDataType* data_type, const char* filter_expression,
      const ParameterSeq& filter_parameters,
      eprosima::fastdds::dds::IContentFilter*& filter_instance) override;
  ReturnCode_t delete_content_filter(
      const char* filter_class_name,
      eprosima::fastdds::dds::IContentFilter* filter_instance) override;
};

// Registers the class with the participant (the factory is a process-wide singleton).
void register_uav_id_filter(eprosima::fastdds::dds::DomainParticipant& participant);

}  // namespace skylink::dds
