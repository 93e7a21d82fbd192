// The disk cache's key covers what a map depends on and nothing else.
#include <gtest/gtest.h>

#include "skylink/network/cells_csv.hpp"
#include "skylink/radiomap/radio_map.hpp"

namespace skylink {
namespace {

std::string key_of(const Scenario& s, double height_m = 150.0) {
  return radio_map_key(s, build_network(s), height_m);
}

TEST(RadioMapKey, IgnoresSectionsTheMapDoesNotDependOn) {
  const Scenario base;
  Scenario other = base;
  other.learning.beta_h = 7.0;
  other.learning.beta_hof = 2.0;
  other.mission.path_length_m = 5000.0;
  other.uav.v_max_mps = 20.0;
  other.link.handover.model = "a3";  // reads the map, does not shape it
  other.link.handover.time_to_trigger_s = 0.48;
  other.link.handover.rlf.t310_s = 2.0;
  EXPECT_EQ(key_of(other), key_of(base));
}

TEST(RadioMapKey, ChangesWithWhatTheMapDependsOn) {
  const Scenario base;
  const std::string k = key_of(base);
  EXPECT_NE(key_of(base, 100.0), k);
  Scenario s = base;
  s.link.target_rate_bps = 200'000.0;
  EXPECT_NE(key_of(s), k);
  s = base;
  s.link.handover_hysteresis_dB = 3.0;  // the ideal model's association reads the map's cells
  EXPECT_NE(key_of(s), k);
  s = base;
  s.channel.nakagami_m_los = 2.0;
  EXPECT_NE(key_of(s), k);
  s = base;
  s.radio_map.refine = false;
  EXPECT_NE(key_of(s), k);
  s = base;
  s.antenna.electrical_tilt_deg = 100.0;
  EXPECT_NE(key_of(s), k);
}

}  // namespace
}  // namespace skylink
