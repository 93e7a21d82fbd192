#include "registration_desk.hpp"

#include <exception>
#include <string>

#include "skylink/netsvc/registration_check.hpp"
#include "skylink/statusPubSubTypes.h"

namespace skylink::netsvc {

namespace {

std::string joined(const FieldErrors& errors) {
  std::string text;
  for (const FieldError& error : errors) {
    if (!text.empty()) text += "; ";
    text += error.to_string();
  }
  return text;
}

}  // namespace

void RegistrationDesk::handle(const msg::Registration& sample, const dds::WriterGuid& writer) {
  Counters::bump(counters_.registrations_received);
  // Shutting down, another participant's live UAV, or the same mission again.
  if (registry_.try_answer(sample, writer, false)) return;
  const RegistrationCheck check = check_registration(sample, worlds_.base());
  if (!check.ok()) {
    registry_.reject(sample.uav_id(), msg::REASON_INVALID_FIELD, joined(check.errors));
    return;
  }
  // A different mission for a live UAV, or no room for another.
  if (registry_.try_answer(sample, writer, true)) return;
  PreparedMission prepared;
  try {
    const dds::UavRegistration& registration = check.registration;
    prepared.identity = mission_identity(sample);
    prepared.world = worlds_.get(registration.prb_uav, registration.target_rate_bps);
    prepared.mission = std::make_unique<Mission>(
        prepared.world->make_mission(make_registration_plan(*prepared.world, registration)));
  } catch (const std::exception& e) {
    registry_.reject(sample.uav_id(), msg::REASON_INTERNAL_ERROR,
                     std::string("the mission could not be built: ") + e.what());
    return;
  }
  registry_.admit(sample, writer, std::move(prepared));
}

}  // namespace skylink::netsvc
