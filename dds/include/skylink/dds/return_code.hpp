// Every Fast DDS return code is checked and every create_* result null-checked; a failure
// becomes a std::runtime_error that says what was being done.
#pragma once

#include <fastrtps/types/TypesBase.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace skylink::dds {

// "RETCODE_OK", "RETCODE_BAD_PARAMETER", ...
const char* return_code_name(const eprosima::fastrtps::types::ReturnCode_t& code);

// Throws std::runtime_error("<what>: <code name>") unless code is RETCODE_OK.
void check_ok(const eprosima::fastrtps::types::ReturnCode_t& code, std::string_view what);

// Returns *entity; throws std::runtime_error("<what>: returned null") if entity is null.
template <class T>
T& check_created(T* entity, std::string_view what) {
  if (entity == nullptr) {
    throw std::runtime_error(std::string(what) + ": returned null");
  }
  return *entity;
}

}  // namespace skylink::dds
