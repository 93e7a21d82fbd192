#include "skylink/dds/domain_id.hpp"

#include <unistd.h>

namespace skylink::dds {

std::uint32_t domain_id_for_this_process() {
  return domain_id_for_pid(::getpid());
}

}  // namespace skylink::dds
