#include "skylink/mission/mission_run.hpp"

namespace skylink {

MissionSummary make_summary(std::size_t segments, double distance_m, double travel_time_s,
                            double energy_J, double disconnected_s, std::uint32_t handovers,
                            const HandoverEventTotals& events) {
  MissionSummary s;
  s.ho_failures = events.ho_failures;
  s.rlfs = events.rlfs;
  s.ping_pongs = events.ping_pongs;
  s.interruption_s = events.interruption_s;
  s.segments = segments;
  s.distance_m = distance_m;
  s.travel_time_s = travel_time_s;
  s.energy_J = energy_J;
  s.disconnected_s = disconnected_s;
  s.handovers = handovers;
  if (travel_time_s > 0.0) {
    s.mean_power_W = energy_J / travel_time_s;
    s.ho_rate_per_s = handovers / travel_time_s;
    s.mean_speed_mps = distance_m / travel_time_s;
  }
  if (distance_m > 0.0) s.ho_rate_per_km = handovers / (distance_m / 1000.0);
  return s;
}

}  // namespace skylink
