// DDS domain ids derived from the process id, so that test processes running in parallel on
// one host do not see each other's entities.
#pragma once

#include <cstdint>

namespace skylink::dds {

// Fast DDS's default port mapping (7400 + 250 * domain + offsets) stays below 65536 up to
// domain 232 (RTPS 2.2 Section 9.6.1.1); 1 + pid % 200 keeps clear of 0, the default domain.
inline constexpr std::uint32_t kTestDomainCount = 200;

constexpr std::uint32_t domain_id_for_pid(std::int64_t pid) {
  const std::int64_t count = kTestDomainCount;
  return static_cast<std::uint32_t>(1 + ((pid % count) + count) % count);
}

// domain_id_for_pid(getpid()).
std::uint32_t domain_id_for_this_process();

}  // namespace skylink::dds
