// A sample of the KPI stream, chosen at the writer: the content filter of a viewer that cannot
// use every KPI of a large fleet (skylink-monitor, docs/monitor.md). It passes a LinkKpi when
//   - the UAV is followed (parameter "follow=<uav_id>", any number), or
//   - it is the mission's last (done: a finished UAV is never missed), or
//   - (segment_index + uav_id) % N == 0 (parameter "sample=<N>", exactly one; N >= 1).
// Adding uav_id spreads the sampled UAVs over time, so a map drawn from the sample moves a
// little at every update rather than all at once every N segments.
//
// Filter class kUavIdFilterClass (uav_id_filter.hpp), expression kKpiSampleFilterExpression,
// on link_kpi only. The service's participant registers the class, so the service's writer
// evaluates it and a KPI not in the sample is never sent: a viewer costs the fleet its
// sample's share of the KPIs. The filter reads the serialized sample (uav_id, segment_index,
// done) without deserialising it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "skylink/dds/uav_id_filter.hpp"

namespace skylink::dds {

inline constexpr const char* kKpiSampleFilterExpression = "uav_id sample";
inline constexpr const char* kKpiSampleParameterPrefix = "sample=";
inline constexpr const char* kKpiFollowParameterPrefix = "follow=";
inline constexpr std::uint32_t kMaxKpiSampleModulus = 1u << 20;

struct KpiSample {
  std::uint32_t modulus = 1;  // N: one KPI in N per UAV, plus the done ones
  std::vector<std::uint32_t> followed;
};

// The filter's parameters, and back; nullopt for parameters that are not a KPI sample
// (no or two "sample=", N outside [1, kMaxKpiSampleModulus], a bad id).
std::vector<std::string> kpi_sample_parameters(const KpiSample& sample);
std::optional<KpiSample> parse_kpi_sample_parameters(const std::vector<std::string_view>& params);

// What the filter reads of a serialized LinkKpi (CDR, either byte order).
struct KpiSampleFields {
  std::uint32_t uav_id = 0;
  std::uint32_t segment_index = 0;
  bool done = false;
};
std::optional<KpiSampleFields> serialized_kpi_fields(const unsigned char* data,
                                                     std::uint32_t length);

bool in_kpi_sample(const KpiSample& sample, const KpiSampleFields& kpi);

// The filter (made by UavIdFilterFactory). A sample whose fields cannot be read passes (the
// reader then decides), as with UavIdFilter.
class KpiSampleFilter final : public SkylinkContentFilter {
 public:
  explicit KpiSampleFilter(KpiSample sample) : sample_(std::move(sample)) {}
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo& sample_info,
                const GUID_t& reader_guid) const override;
  const KpiSample& sample() const { return sample_; }

 private:
  KpiSample sample_;
};

}  // namespace skylink::dds
