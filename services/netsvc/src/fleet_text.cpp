#include "fleet_text.hpp"

#include "skylink/statusPubSubTypes.h"

namespace skylink::netsvc {

const char* reason_code_name(std::uint16_t code) {
  switch (code) {
    case msg::REASON_OK:
      return "ok";
    case msg::REASON_INVALID_FIELD:
      return "invalid_field";
    case msg::REASON_CONFLICTING_REREGISTRATION:
      return "conflicting_reregistration";
    case msg::REASON_WRONG_WRITER:
      return "wrong_writer";
    case msg::REASON_CAPACITY:
      return "capacity";
    case msg::REASON_SHUTTING_DOWN:
      return "shutting_down";
    case msg::REASON_EXPIRED:
      return "expired";
    case msg::REASON_INTERNAL_ERROR:
      return "internal_error";
    case msg::REASON_NOT_ALLOCATED:
      return "not_allocated";
    case msg::REASON_RESUME_CONFLICT:
      return "resume_conflict";
    default:
      return "?";
  }
}

std::string prefix_text(const dds::WriterGuid& guid) {
  std::string text = dds::to_string(guid);
  const auto bar = text.find('|');
  return bar == std::string::npos ? text : text.substr(0, bar);
}

}  // namespace skylink::netsvc
