// Who wrote a sample. The service binds each UAV to the origin of its registration and
// rejects registrations and commands for that UAV from anyone else, so one agent can never
// steer another agent's UAV.
//
// Two levels, because an agent writes its Registration and its SpeedCommands through two
// different DataWriters of one participant:
//   same_writer:      equal writer GUIDs (GUID prefix + entity id): the same DataWriter.
//                     The rule for re-registrations.
//   same_participant: equal GUID prefixes: the same DomainParticipant, i.e. the same agent
//                     process. The rule for commands against the registering writer.
#pragma once

#include <fastdds/rtps/common/Guid.h>

#include <array>
#include <cstdint>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <string>

namespace skylink::dds {

using WriterGuid = eprosima::fastrtps::rtps::GUID_t;

// The GUID of the DataWriter that wrote the sample (SampleInfo::sample_identity). For valid
// samples it equals the GUID behind SampleInfo::publication_handle.
WriterGuid writer_guid(const eprosima::fastdds::dds::SampleInfo& info);

bool same_writer(const WriterGuid& a, const WriterGuid& b);
bool same_participant(const WriterGuid& a, const WriterGuid& b);

enum class OriginLevel : unsigned char {
  writer,       // the very DataWriter
  participant,  // any DataWriter of the same DomainParticipant
};

// True if the sample comes from `owner` at the given level.
bool written_by(const eprosima::fastdds::dds::SampleInfo& info, const WriterGuid& owner,
                OriginLevel level);

// A GUID as the 16 octets RTPS sends (12 of prefix, 4 of entity id), the IDL's
// `octet registration_writer[16]`, and back.
using GuidOctets = std::array<std::uint8_t, 16>;
GuidOctets to_octets(const WriterGuid& guid);
WriterGuid from_octets(const GuidOctets& octets);

// The GUID as Fast DDS prints it ("<prefix bytes>|<entity id bytes>"), for logs.
std::string to_string(const WriterGuid& guid);

// A GUID prefix as Fast DDS prints it ("01.0f.a2.7c...."), for logs.
std::string to_string(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);

// What a GUID prefix says of its participant, for logs: "secured: GUID derived from its
// certificate", "Fast DDS, unsecured, host id a27c", or another vendor's id. Without DDS
// Security the prefix is whatever the peer claims.
std::string describe_origin(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);

}  // namespace skylink::dds
