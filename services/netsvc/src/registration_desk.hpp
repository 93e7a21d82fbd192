// Registrations, one at a time in arrival order (on the service's registration thread): the
// field check against the service's limits, the admission decision (once, in the store), then
// for a new mission the mission is built outside every store lock, its radio map made ready
// (here, not on a segment worker), and admitted.
#pragma once

#include <utility>

#include "counters.hpp"
#include "fleet_store.hpp"
#include "skylink/dds/writer_identity.hpp"
#include "skylink/netsvc/registration_check.hpp"
#include "skylink/registrationPubSubTypes.h"
#include "world_cache.hpp"

namespace skylink::netsvc {

class RegistrationDesk {
 public:
  RegistrationDesk(WorldCache& worlds, FleetStore& store, Counters& counters,
                   RegistrationLimits limits)
      : worlds_(worlds), store_(store), counters_(counters), limits_(std::move(limits)) {}

  void handle(const msg::Registration& sample, const dds::WriterGuid& writer);

 private:
  WorldCache& worlds_;
  FleetStore& store_;
  Counters& counters_;
  RegistrationLimits limits_;
};

}  // namespace skylink::netsvc
