#include "skylink/dds/writer_identity.hpp"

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

std::string to_string(const WriterGuid& guid) {
  std::ostringstream out;
  out << guid;
  return out.str();
}

}  // namespace skylink::dds
