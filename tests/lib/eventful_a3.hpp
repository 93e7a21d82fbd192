// The a3 handover model tuned so that a short test mission has every kind of event: no A3
// offset and a long T_pp (handovers and ping-pongs), and a radio link monitor that declares
// failure early (radio link failures, failed handovers). Tests that carry the events through
// the agent or over DDS use it, so that they are re-tuned in one place.
#pragma once

#include "skylink/config/scenario.hpp"

namespace skylink::test {

inline Scenario with_eventful_a3(Scenario scenario) {
  HandoverConfig& ho = scenario.link.handover;
  ho.model = "a3";
  ho.a3_offset_dB = 0.0;
  ho.ping_pong_s = 10.0;
  ho.rlf.q_out_dB = -3.0;
  ho.rlf.q_in_dB = -1.0;
  ho.rlf.t310_s = 0.2;
  return scenario;
}

}  // namespace skylink::test
