#include "skylink/dds/return_code.hpp"

namespace skylink::dds {

using eprosima::fastrtps::types::ReturnCode_t;

const char* return_code_name(const ReturnCode_t& code) {
  switch (code()) {
    case ReturnCode_t::RETCODE_OK:
      return "RETCODE_OK";
    case ReturnCode_t::RETCODE_ERROR:
      return "RETCODE_ERROR";
    case ReturnCode_t::RETCODE_UNSUPPORTED:
      return "RETCODE_UNSUPPORTED";
    case ReturnCode_t::RETCODE_BAD_PARAMETER:
      return "RETCODE_BAD_PARAMETER";
    case ReturnCode_t::RETCODE_PRECONDITION_NOT_MET:
      return "RETCODE_PRECONDITION_NOT_MET";
    case ReturnCode_t::RETCODE_OUT_OF_RESOURCES:
      return "RETCODE_OUT_OF_RESOURCES";
    case ReturnCode_t::RETCODE_NOT_ENABLED:
      return "RETCODE_NOT_ENABLED";
    case ReturnCode_t::RETCODE_IMMUTABLE_POLICY:
      return "RETCODE_IMMUTABLE_POLICY";
    case ReturnCode_t::RETCODE_INCONSISTENT_POLICY:
      return "RETCODE_INCONSISTENT_POLICY";
    case ReturnCode_t::RETCODE_ALREADY_DELETED:
      return "RETCODE_ALREADY_DELETED";
    case ReturnCode_t::RETCODE_TIMEOUT:
      return "RETCODE_TIMEOUT";
    case ReturnCode_t::RETCODE_NO_DATA:
      return "RETCODE_NO_DATA";
    case ReturnCode_t::RETCODE_ILLEGAL_OPERATION:
      return "RETCODE_ILLEGAL_OPERATION";
    case ReturnCode_t::RETCODE_NOT_ALLOWED_BY_SECURITY:
      return "RETCODE_NOT_ALLOWED_BY_SECURITY";
    default:
      return "RETCODE_<unknown>";
  }
}

void check_ok(const ReturnCode_t& code, std::string_view what) {
  if (code != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(std::string(what) + ": " + return_code_name(code));
  }
}

}  // namespace skylink::dds
