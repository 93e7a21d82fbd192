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
  const RegistrationCheck check = check_registration(sample, worlds_.base(), limits_);
  RegistrationRequest request;
  request.uav_id = sample.uav_id();
  request.writer = writer;
  request.fields_ok = check.ok();
  // Any uint32 is a valid batch_id: 0 asks for the per-UAV topics, anything else names the
  // batch of this participant that the UAV is delivered in.
  request.batch_id = sample.batch_id();
  if (!check.ok()) request.field_errors = joined(check.errors);
  if (!owners_.empty()) {
    request.allocation_applies = true;
    request.allocated_to = owners_.owner_of(sample.uav_id());
    if (participants_ != nullptr) {
      request.identity = participants_->identity_of(writer.guidPrefix).value_or("");
    }
  }
  // What the mission holds for its whole flight, counted against the fleet's bound.
  if (check.ok()) {
    request.path_vertices = registration_path_vertices(sample, worlds_.base().network.area_m);
  }
  request.same_mission = [&sample](const MissionIdentity& identity, const Trajectory& path) {
    return same_mission(sample, identity, path);
  };
  if (store_.answer(request) != Admission::new_mission) return;
  // The decision stays valid while the mission is built: registrations are handled one at a
  // time on this thread, and only this thread creates or replaces a record. Other threads can
  // only finish a live UAV (done, failed, expired) or dispose a finished one, which frees
  // capacity and leaves "no live record of this uav_id" true. A stop that began meanwhile
  // finds the UAV admitted, as if it had come just before.
  PreparedMission prepared;
  try {
    const dds::UavRegistration& registration = check.registration;
    prepared.identity = mission_identity(sample);
    prepared.world = worlds_.get(registration.prb_uav, registration.target_rate_bps);
    // The altitude is one of the served ones, built at configure for the scenario's link
    // values; a world of other link values builds its map now, so that no segment worker
    // builds one (under the world's lock, on every core) while other UAVs wait for it.
    if (prepared.world->scenario().radio_map.enabled) {
      prepared.world->radio_map(registration.uav.altitude_m);
    }
    prepared.mission = std::make_shared<Mission>(
        prepared.world->make_mission(make_registration_plan(*prepared.world, registration)));
  } catch (const std::exception& e) {
    store_.reject(request, msg::REASON_INTERNAL_ERROR,
                  std::string("the mission could not be built: ") + e.what());
    return;
  }
  store_.admit(request, std::move(prepared));
}

}  // namespace skylink::netsvc
