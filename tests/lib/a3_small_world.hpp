// The default network on a 2 km x 2 km area under the a3 model, radio maps in memory only:
// the world of the tests of the a3 model's tables, built once per test program.
#pragma once

#include "skylink/mission/mission_world.hpp"

namespace skylink::test {

inline const MissionWorld& a3_small_world() {
  static const MissionWorld w([] {
    Scenario s;
    s.network.area_m = {2000.0, 2000.0};
    s.link.handover.model = "a3";
    s.radio_map.cache_dir = "none";
    return s;
  }());
  return w;
}

}  // namespace skylink::test
