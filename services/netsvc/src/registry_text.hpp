// Text for the registry's statuses and log lines.
#pragma once

#include <cstdint>
#include <string>

#include "skylink/dds/writer_identity.hpp"

namespace skylink::netsvc {

// The reason text, cut to the IDL bound (msg::MAX_REASON_LENGTH) with a visible "..."
// (fastddsgen's fixed_string cuts silently).
std::string bounded_reason(const std::string& text);

// "invalid_field", "wrong_writer", ... for a RegistrationStatus reason code.
const char* reason_code_name(std::uint16_t code);

// The GUID prefix of a writer as Fast DDS prints it: the participant, for logs.
std::string prefix_text(const dds::WriterGuid& guid);

}  // namespace skylink::netsvc
