#include "skylink/dds/writer_identity.hpp"

#include <algorithm>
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

}  // namespace skylink::dds
