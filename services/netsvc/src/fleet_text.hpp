// Text for the fleet's log lines and reasons.
#pragma once

#include <cstdint>
#include <string>

#include "skylink/dds/writer_identity.hpp"

namespace skylink::netsvc {

// "invalid_field", "wrong_writer", ... for a RegistrationStatus reason code.
const char* reason_code_name(std::uint16_t code);

// The GUID prefix of a writer as Fast DDS prints it: the participant, for logs.
std::string prefix_text(const dds::WriterGuid& guid);

}  // namespace skylink::netsvc
