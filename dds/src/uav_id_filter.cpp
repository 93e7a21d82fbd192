#include "skylink/dds/uav_id_filter.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <stdexcept>

#include "skylink/dds/kpi_sample_filter.hpp"
#include "skylink/dds/topic_traits.hpp"

namespace skylink::dds {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

namespace {

std::uint32_t parse_id(std::string_view whole, std::string_view digits) {
  std::uint32_t value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size()) {
    throw std::invalid_argument(
        "uav_id filter parameter '" + std::string(whole) +
        "': expected an id or a range first-last of ids in [0, 4294967295]");
  }
  return value;
}

template <class T>
std::string type_name_of() {
  return typename TopicTraits<T>::PubSubType().getName();
}

// Every Skylink type's first member is `@key uint32 uav_id` (idl/skylink/*.idl), or, for the
// batch types, `@key uint32 batch_id`: the same filter selects a batch by its id.
bool is_skylink_type(const char* type_name) {
  static const std::array<std::string, 6> names = {
      type_name_of<msg::Registration>(), type_name_of<msg::RegistrationStatus>(),
      type_name_of<msg::LinkKpi>(),      type_name_of<msg::SpeedCommand>(),
      type_name_of<msg::LinkKpiBatch>(), type_name_of<msg::SpeedCommandBatch>()};
  return type_name != nullptr && std::find(names.begin(), names.end(), type_name) != names.end();
}

}  // namespace

UavIdRange parse_uav_id_range(std::string_view text) {
  const std::size_t dash = text.find('-');
  if (dash == std::string_view::npos) {
    const std::uint32_t id = parse_id(text, text);
    return {id, id};
  }
  const UavIdRange range{parse_id(text, text.substr(0, dash)),
                         parse_id(text, text.substr(dash + 1))};
  if (range.first > range.last) {
    throw std::invalid_argument("uav_id filter parameter '" + std::string(text) +
                                "': the first id is above the last");
  }
  return range;
}

std::string format_uav_id_range(const UavIdRange& range) {
  if (range.first == range.last) return std::to_string(range.first);
  return std::to_string(range.first) + "-" + std::to_string(range.last);
}

std::vector<UavIdRange> parse_uav_id_ranges(std::string_view list) {
  std::vector<UavIdRange> ranges;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    ranges.push_back(parse_uav_id_range(list.substr(start, comma - start)));
    if (comma == std::string_view::npos) return ranges;
    start = comma + 1;
  }
}

std::vector<std::string> uav_id_filter_parameters(const std::vector<UavIdRange>& ranges) {
  std::vector<std::string> parameters;
  parameters.reserve(ranges.size());
  for (const UavIdRange& r : ranges) parameters.push_back(format_uav_id_range(r));
  return parameters;
}

std::string registrant_filter_parameter(const RegistrantOctets& octets) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string text(kRegistrantParameterPrefix);
  for (const std::uint8_t octet : octets) {
    text += kHex[octet >> 4];
    text += kHex[octet & 0x0f];
  }
  return text;
}

std::optional<RegistrantOctets> parse_registrant_filter_parameter(std::string_view text) {
  const std::string_view prefix(kRegistrantParameterPrefix);
  if (text.substr(0, prefix.size()) != prefix) return std::nullopt;
  const std::string_view hex = text.substr(prefix.size());
  RegistrantOctets octets{};
  if (hex.size() != 2 * octets.size()) return std::nullopt;
  for (std::size_t i = 0; i < octets.size(); ++i) {
    const auto [end, error] =
        std::from_chars(hex.data() + 2 * i, hex.data() + 2 * i + 2, octets[i], 16);
    if (error != std::errc() || end != hex.data() + 2 * i + 2) return std::nullopt;
  }
  return octets;
}

std::optional<RegistrantOctets> serialized_registrant(const unsigned char* data,
                                                      std::uint32_t length) {
  // Encapsulation (4 bytes), uav_id (4), then octet[16], unaligned: the same in either
  // byte order.
  constexpr std::uint32_t kOffset = 8;
  RegistrantOctets octets{};
  if (data == nullptr || length < kOffset + octets.size() || data[0] != 0 || data[1] > 1) {
    return std::nullopt;
  }
  std::copy(data + kOffset, data + kOffset + octets.size(), octets.begin());
  return octets;
}

std::optional<std::uint32_t> serialized_uav_id(const unsigned char* data, std::uint32_t length) {
  // RTPS encapsulation header (2 bytes scheme, 2 bytes options), then the first member,
  // aligned at 0 (OMG DDS-XTypes 1.3, 7.6.3.1; CDR_BE = 0x0000, CDR_LE = 0x0001).
  constexpr std::uint32_t kHeader = 4;
  if (data == nullptr || length < kHeader + 4 || data[0] != 0 || data[1] > 1) return std::nullopt;
  const unsigned char* b = data + kHeader;
  if (data[1] == 1) {
    return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
           static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
  }
  return static_cast<std::uint32_t>(b[3]) | static_cast<std::uint32_t>(b[2]) << 8 |
         static_cast<std::uint32_t>(b[1]) << 16 | static_cast<std::uint32_t>(b[0]) << 24;
}

bool UavIdFilter::accepts(std::uint32_t uav_id) const {
  return std::any_of(ranges_.begin(), ranges_.end(), [uav_id](const UavIdRange& r) {
    return r.first <= uav_id && uav_id <= r.last;
  });
}

bool UavIdFilter::evaluate(const SerializedPayload& payload, const FilterSampleInfo&,
                           const GUID_t&) const {
  const std::optional<std::uint32_t> id = serialized_uav_id(payload.data, payload.length);
  if (id && !accepts(*id)) return false;
  if (!registrant_) return true;
  const std::optional<RegistrantOctets> writer =
      serialized_registrant(payload.data, payload.length);
  return !writer || *writer == *registrant_;
}

fdds::IContentFilterFactory::ReturnCode_t UavIdFilterFactory::create_content_filter(
    const char* filter_class_name, const char* type_name, const fdds::TopicDataType*,
    const char* filter_expression, const ParameterSeq& filter_parameters,
    fdds::IContentFilter*& filter_instance) {
  if (filter_class_name == nullptr || std::strcmp(filter_class_name, kUavIdFilterClass) != 0 ||
      !is_skylink_type(type_name)) {
    return ReturnCode::RETCODE_BAD_PARAMETER;
  }
  // On an update of the parameters only, Fast DDS passes no expression: the parameters tell.
  std::vector<std::string_view> params;
  for (fdds::LoanableCollection::size_type i = 0; i < filter_parameters.length(); ++i) {
    if (filter_parameters[i] == nullptr) return ReturnCode::RETCODE_BAD_PARAMETER;
    params.emplace_back(filter_parameters[i]);
  }
  const bool sample_expression = filter_expression != nullptr &&
                                 std::strcmp(filter_expression, kKpiSampleFilterExpression) == 0;
  const bool sample_update = filter_expression == nullptr &&
                             std::any_of(params.begin(), params.end(), [](std::string_view p) {
                               return p.rfind(kKpiSampleParameterPrefix, 0) == 0;
                             });
  if (sample_expression || sample_update) {
    std::optional<KpiSample> sample = parse_kpi_sample_parameters(params);
    if (!sample || std::strcmp(type_name, type_name_of<msg::LinkKpi>().c_str()) != 0) {
      return ReturnCode::RETCODE_BAD_PARAMETER;  // the previous instance, if any, stays
    }
    delete static_cast<SkylinkContentFilter*>(filter_instance);
    filter_instance = new KpiSampleFilter(std::move(*sample));
    return ReturnCode::RETCODE_OK;
  }
  const bool with_registrant_expression =
      filter_expression != nullptr &&
      std::strcmp(filter_expression, kUavIdAndRegistrantFilterExpression) == 0;
  if (filter_expression != nullptr && !with_registrant_expression &&
      std::strcmp(filter_expression, kUavIdFilterExpression) != 0) {
    return ReturnCode::RETCODE_BAD_PARAMETER;
  }
  std::vector<UavIdRange> ranges;
  std::optional<RegistrantOctets> registrant;
  ranges.reserve(filter_parameters.length());
  try {
    for (fdds::LoanableCollection::size_type i = 0; i < filter_parameters.length(); ++i) {
      if (filter_parameters[i] == nullptr) return ReturnCode::RETCODE_BAD_PARAMETER;
      const std::string_view parameter = filter_parameters[i];
      if (parameter.rfind(kRegistrantParameterPrefix, 0) == 0) {
        if (registrant) return ReturnCode::RETCODE_BAD_PARAMETER;  // one at most
        registrant = parse_registrant_filter_parameter(parameter);
        if (!registrant) return ReturnCode::RETCODE_BAD_PARAMETER;
      } else {
        ranges.push_back(parse_uav_id_range(parameter));
      }
    }
  } catch (const std::invalid_argument&) {
    return ReturnCode::RETCODE_BAD_PARAMETER;  // the previous instance, if any, stays
  }
  if (ranges.empty()) return ReturnCode::RETCODE_BAD_PARAMETER;
  // The registrant is the status's key member: only there, and only with its expression.
  if (registrant && (std::strcmp(type_name, type_name_of<msg::RegistrationStatus>().c_str()) != 0 ||
                     (filter_expression != nullptr && !with_registrant_expression))) {
    return ReturnCode::RETCODE_BAD_PARAMETER;
  }
  if (with_registrant_expression && !registrant) return ReturnCode::RETCODE_BAD_PARAMETER;
  // Ours (the factory made it), and an update replaces it: deleted through the base that has
  // the virtual destructor.
  delete static_cast<SkylinkContentFilter*>(filter_instance);
  filter_instance = new UavIdFilter(std::move(ranges), registrant);
  return ReturnCode::RETCODE_OK;
}

fdds::IContentFilterFactory::ReturnCode_t UavIdFilterFactory::delete_content_filter(
    const char* filter_class_name, fdds::IContentFilter* filter_instance) {
  if (filter_class_name == nullptr || std::strcmp(filter_class_name, kUavIdFilterClass) != 0) {
    return ReturnCode::RETCODE_BAD_PARAMETER;
  }
  delete static_cast<SkylinkContentFilter*>(filter_instance);
  return ReturnCode::RETCODE_OK;
}

void register_uav_id_filter(fdds::DomainParticipant& participant) {
  static UavIdFilterFactory factory;  // outlives every participant of the process
  const ReturnCode code = participant.register_content_filter_factory(kUavIdFilterClass, &factory);
  if (code != ReturnCode::RETCODE_OK) {
    throw std::runtime_error(std::string("register_content_filter_factory ") + kUavIdFilterClass +
                             " failed");
  }
}

}  // namespace skylink::dds
