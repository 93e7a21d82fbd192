#include "skylink/dds/writer_identity.hpp"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <sstream>

namespace skylink::dds {

WriterGuid writer_guid(const eprosima::fastdds::dds::SampleInfo& info) {
  return info.sample_identity.writer_guid();
}

bool same_writer(const WriterGuid& a, const WriterGuid& b) {
  return a == b;
}

bool same_participant(const WriterGuid& a, const WriterGuid& b) {
  return a.guidPrefix == b.guidPrefix;
}

bool written_by(const eprosima::fastdds::dds::SampleInfo& info, const WriterGuid& owner,
                OriginLevel level) {
  const WriterGuid writer = writer_guid(info);
  return level == OriginLevel::writer ? same_writer(writer, owner)
                                      : same_participant(writer, owner);
}

GuidOctets to_octets(const WriterGuid& guid) {
  GuidOctets octets{};
  const auto& prefix = guid.guidPrefix.value;
  const auto& entity = guid.entityId.value;
  std::copy(std::begin(prefix), std::end(prefix), octets.begin());
  std::copy(std::begin(entity), std::end(entity), octets.begin() + sizeof(prefix));
  return octets;
}

WriterGuid from_octets(const GuidOctets& octets) {
  WriterGuid guid;
  auto& prefix = guid.guidPrefix.value;
  auto& entity = guid.entityId.value;
  std::copy(octets.begin(), octets.begin() + sizeof(prefix), std::begin(prefix));
  std::copy(octets.begin() + sizeof(prefix), octets.end(), std::begin(entity));
  return guid;
}

std::string to_string(const WriterGuid& guid) {
  std::ostringstream out;
  out << guid;
  return out.str();
}

std::string to_string(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  std::ostringstream out;
  out << prefix;
  return out.str();
}

std::string describe_origin(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  const auto& v = prefix.value;
  char text[64];
  if (v[0] & 0x80) {
    // DDS Security 1.1 9.3.3: a secured participant's prefix starts with bit 1 and a hash of
    // its certificate's subject name.
    return "secured: GUID derived from its certificate";
  }
  if (v[0] == 0x01 && v[1] == 0x0f) {
    // Fast DDS 2.x: octets 0-1 vendor id 01.0f, 2-3 a host id.
    std::snprintf(text, sizeof text, "Fast DDS, unsecured, host id %02x%02x", v[2], v[3]);
  } else {
    std::snprintf(text, sizeof text, "vendor %02x.%02x, unsecured", v[0], v[1]);
  }
  return text;
}

}  // namespace skylink::dds
