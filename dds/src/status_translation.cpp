#include "skylink/dds/status_translation.hpp"

namespace skylink::dds {

namespace {

std::string bounded_reason(const std::string& text) {
  if (text.size() <= msg::MAX_REASON_LENGTH) return text;
  return text.substr(0, msg::MAX_REASON_LENGTH - 3) + "...";
}

}  // namespace

msg::RegistrationStatus status_key_sample(const StatusKey& key) {
  msg::RegistrationStatus status;
  status.uav_id(key.uav_id);
  status.registration_writer(to_octets(key.registration_writer));
  return status;
}

WriterGuid registration_writer_of(const msg::RegistrationStatus& status) {
  return from_octets(status.registration_writer());
}

msg::RegistrationStatus accepted_status(const StatusKey& key, const MissionEcho& echo) {
  msg::RegistrationStatus status = status_key_sample(key);
  status.accepted(true);
  status.reason_code(msg::REASON_OK);
  status.reason("");
  status.segments(echo.segments);
  status.v_min_mps(echo.v_min_mps);
  status.v_max_mps(echo.v_max_mps);
  status.v_step_mps(echo.v_step_mps);
  return status;
}

msg::RegistrationStatus rejected_status(const StatusKey& key, std::uint16_t reason_code,
                                        const std::string& reason) {
  msg::RegistrationStatus status = status_key_sample(key);
  status.accepted(false);
  status.reason_code(reason_code);
  status.reason(bounded_reason(reason));
  return status;
}

msg::RegistrationStatus writer_heard_status(const WriterGuid& registration_writer) {
  return rejected_status({msg::WRITER_HEARD_UAV_ID, registration_writer}, msg::REASON_WRITER_HEARD,
                         "the service reads this writer's registrations");
}

bool is_writer_heard(const msg::RegistrationStatus& status) {
  return status.uav_id() == msg::WRITER_HEARD_UAV_ID;
}

}  // namespace skylink::dds
