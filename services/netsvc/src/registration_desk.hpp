// Registrations, one at a time in arrival order (on the service's registration thread):
// what the registry can answer at once, then the field checks, then the mission is built
// (outside the registry's lock) and admitted.
#pragma once

#include "counters.hpp"
#include "fleet_registry.hpp"
#include "skylink/dds/writer_identity.hpp"
#include "skylink/registrationPubSubTypes.h"
#include "world_cache.hpp"

namespace skylink::netsvc {

class RegistrationDesk {
 public:
  RegistrationDesk(WorldCache& worlds, FleetRegistry& registry, Counters& counters)
      : worlds_(worlds), registry_(registry), counters_(counters) {}

  void handle(const msg::Registration& sample, const dds::WriterGuid& writer);

 private:
  WorldCache& worlds_;
  FleetRegistry& registry_;
  Counters& counters_;
};

}  // namespace skylink::netsvc
