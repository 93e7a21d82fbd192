// Registrations, one at a time in arrival order (on the service's registration thread): the
// field check, the admission decision (once, in the store), then for a new mission the mission
// is built outside every store lock and admitted.
#pragma once

#include "counters.hpp"
#include "fleet_store.hpp"
#include "skylink/dds/writer_identity.hpp"
#include "skylink/registrationPubSubTypes.h"
#include "world_cache.hpp"

namespace skylink::netsvc {

class RegistrationDesk {
 public:
  RegistrationDesk(WorldCache& worlds, FleetStore& store, Counters& counters)
      : worlds_(worlds), store_(store), counters_(counters) {}

  void handle(const msg::Registration& sample, const dds::WriterGuid& writer);

 private:
  WorldCache& worlds_;
  FleetStore& store_;
  Counters& counters_;
};

}  // namespace skylink::netsvc
