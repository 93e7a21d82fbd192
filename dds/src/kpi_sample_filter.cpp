#include "skylink/dds/kpi_sample_filter.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <algorithm>
#include <charconv>

#include "skylink/kpiPubSubTypes.h"

namespace skylink::dds {

namespace {

constexpr std::uint32_t kHeader = 4;  // RTPS encapsulation: scheme (2 bytes), options (2)

std::optional<std::uint32_t> parse_u32(std::string_view digits) {
  std::uint32_t value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size()) {
    return std::nullopt;
  }
  return value;
}

// Where `done` sits in a serialized LinkKpi: found once by serializing two samples that
// differ only there, so the offset follows the IDL (kpi.idl) without a hand-kept table.
std::uint32_t done_offset() {
  static const std::uint32_t offset = [] {
    msg::LinkKpiPubSubType type;
    msg::LinkKpi a, b;
    b.done(true);
    eprosima::fastrtps::rtps::SerializedPayload_t pa(type.m_typeSize), pb(type.m_typeSize);
    type.serialize(&a, &pa);
    type.serialize(&b, &pb);
    for (std::uint32_t i = 0; i < std::min(pa.length, pb.length); ++i) {
      if (pa.data[i] != pb.data[i]) return i;
    }
    return std::uint32_t{0};
  }();
  return offset;
}

std::uint32_t read_u32(const unsigned char* b, bool little_endian) {
  if (little_endian) {
    return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
           static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
  }
  return static_cast<std::uint32_t>(b[3]) | static_cast<std::uint32_t>(b[2]) << 8 |
         static_cast<std::uint32_t>(b[1]) << 16 | static_cast<std::uint32_t>(b[0]) << 24;
}

}  // namespace

std::vector<std::string> kpi_sample_parameters(const KpiSample& sample) {
  std::vector<std::string> params{kKpiSampleParameterPrefix + std::to_string(sample.modulus)};
  for (const std::uint32_t id : sample.followed) {
    params.push_back(kKpiFollowParameterPrefix + std::to_string(id));
  }
  return params;
}

std::optional<KpiSample> parse_kpi_sample_parameters(const std::vector<std::string_view>& params) {
  KpiSample sample;
  bool modulus_seen = false;
  const std::string_view sample_prefix(kKpiSampleParameterPrefix);
  const std::string_view follow_prefix(kKpiFollowParameterPrefix);
  for (const std::string_view p : params) {
    if (p.substr(0, sample_prefix.size()) == sample_prefix) {
      const auto n = parse_u32(p.substr(sample_prefix.size()));
      if (modulus_seen || !n || *n < 1 || *n > kMaxKpiSampleModulus) return std::nullopt;
      sample.modulus = *n;
      modulus_seen = true;
    } else if (p.substr(0, follow_prefix.size()) == follow_prefix) {
      const auto id = parse_u32(p.substr(follow_prefix.size()));
      if (!id) return std::nullopt;
      sample.followed.push_back(*id);
    } else {
      return std::nullopt;
    }
  }
  if (!modulus_seen) return std::nullopt;
  return sample;
}

std::optional<KpiSampleFields> serialized_kpi_fields(const unsigned char* data,
                                                     std::uint32_t length) {
  const std::uint32_t done_at = done_offset();
  if (data == nullptr || done_at == 0 || length <= done_at || data[0] != 0 || data[1] > 1) {
    return std::nullopt;
  }
  const bool little_endian = data[1] == 1;
  KpiSampleFields f;
  f.uav_id = read_u32(data + kHeader, little_endian);             // @key uint32 uav_id
  f.segment_index = read_u32(data + kHeader + 4, little_endian);  // uint32 segment_index
  f.done = data[done_at] != 0;
  return f;
}

bool in_kpi_sample(const KpiSample& sample, const KpiSampleFields& kpi) {
  if (kpi.done) return true;
  if (std::find(sample.followed.begin(), sample.followed.end(), kpi.uav_id) !=
      sample.followed.end()) {
    return true;
  }
  const std::uint64_t phase = std::uint64_t{kpi.segment_index} + kpi.uav_id;
  return phase % sample.modulus == 0;
}

bool KpiSampleFilter::evaluate(const SerializedPayload& payload, const FilterSampleInfo&,
                               const GUID_t&) const {
  const std::optional<KpiSampleFields> kpi = serialized_kpi_fields(payload.data, payload.length);
  return !kpi || in_kpi_sample(sample_, *kpi);
}

}  // namespace skylink::dds
