// Registrations, one at a time in arrival order (on the service's registration thread): the
// field check against the service's limits, the admission decision (once, in the store), then
// for a new mission the mission is built outside every store lock, its radio map made ready
// (here, not on a segment worker), and admitted.
#pragma once

#include <utility>

#include "counters.hpp"
#include "fleet_store.hpp"
#include "participant_directory.hpp"
#include "skylink/dds/writer_identity.hpp"
#include "skylink/netsvc/registration_check.hpp"
#include "skylink/netsvc/uav_id_owners.hpp"
#include "skylink/registrationPubSubTypes.h"
#include "world_cache.hpp"

namespace skylink::netsvc {

class RegistrationDesk {
 public:
  // `owners` empty: no uav_id allocation. `participants` names the registering participants.
  RegistrationDesk(WorldCache& worlds, FleetStore& store, Counters& counters,
                   RegistrationLimits limits, UavIdOwners owners = {},
                   const ParticipantDirectory* participants = nullptr)
      : worlds_(worlds),
        store_(store),
        counters_(counters),
        limits_(std::move(limits)),
        owners_(std::move(owners)),
        participants_(participants) {}

  void handle(const msg::Registration& sample, const dds::WriterGuid& writer);

 private:
  WorldCache& worlds_;
  FleetStore& store_;
  Counters& counters_;
  RegistrationLimits limits_;
  UavIdOwners owners_;
  const ParticipantDirectory* participants_;
};

}  // namespace skylink::netsvc
