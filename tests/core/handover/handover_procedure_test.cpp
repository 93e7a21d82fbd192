// The a3 model's handover procedure (handover_procedure.hpp) on synthetic measurements: event
// A3 with time-to-trigger (TS 36.331 5.5.4.4), preparation and execution, radio link
// monitoring with N310, N311 and T310 (TS 36.331 5.3.11), handover failures and ping-pongs
// (TR 36.839 5.2).
#include "skylink/handover/handover_procedure.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace skylink {
namespace {

constexpr std::int32_t kA = 1, kB = 2, kC = 3;

CellMeasurement cell(std::int32_t id, double rsrp_dBm, double sinr_dB = 10.0) {
  return {id, std::pow(10.0, rsrp_dBm / 10.0), std::pow(10.0, sinr_dB / 10.0)};
}

// No filter, no offset, no delays, no radio link monitoring: each case switches on what it
// tests. L1 every 40 ms, L3 every 200 ms (TR 36.839).
HandoverConfig plain_config() {
  HandoverConfig c;
  c.model = "a3";
  c.l1_period_s = 0.04;
  c.l3_period_s = 0.2;
  c.filter_coefficient = 0;
  c.a3_offset_dB = 0.0;
  c.hysteresis_dB = 0.0;
  c.time_to_trigger_s = 0.0;
  c.preparation_s = 0.0;
  c.execution_s = 0.0;
  c.ping_pong_s = 1.0;
  c.rlf.enabled = false;
  return c;
}

// Every L3 instant its own L1 instant: t_k = k 0.1 s.
HandoverConfig l1_equals_l3_config() {
  HandoverConfig c = plain_config();
  c.l1_period_s = c.l3_period_s = 0.1;
  return c;
}

// Radio link monitoring on, with the defaults of TR 36.839: Qout -8 dB, Qin -6 dB,
// N310 = N311 = 1, T310 1 s, re-establishment 0.5 s.
HandoverConfig rlf_config() {
  HandoverConfig c = plain_config();
  c.rlf = RadioLinkFailureConfig{};
  c.rlf.enabled = true;
  return c;
}

// The measurements of L1 instant k.
using Scene = std::function<std::vector<CellMeasurement>(int k)>;

struct Instant {
  double t_s = 0.0;
  std::int32_t serving = -1;
  HandoverCounters counters;
  double interruption_start_s = 0.0;
  double interruption_end_s = 0.0;
};

// The procedure's state after each L1 instant t_k = k T_L1, k = 0 .. instants - 1. With the
// plain config the L3 period ends with every fifth instant: t = 0.16, 0.36, 0.56, ...
std::vector<Instant> fly(const HandoverConfig& config, int instants, const Scene& scene) {
  HandoverProcedure procedure(config);
  std::vector<Instant> trace;
  for (int k = 0; k < instants; ++k) {
    const double t_s = static_cast<double>(k) * config.l1_period_s;
    const std::vector<CellMeasurement> cells = scene(k);
    procedure.step(t_s, cells);
    trace.push_back({t_s, procedure.serving(), procedure.counters(),
                     procedure.interruption_start_s(), procedure.interruption_end_s()});
  }
  return trace;
}

// The first instant whose serving cell is not trace[0]'s; -1 if none.
int first_change(const std::vector<Instant>& trace) {
  for (std::size_t k = 1; k < trace.size(); ++k) {
    if (trace[k].serving != trace[0].serving) return static_cast<int>(k);
  }
  return -1;
}

// L3 period p (p = 0, 1, ...) of the plain config holds L1 instants 5p .. 5p + 4.
int period(int k) {
  return k / 5;
}

TEST(HandoverProcedure, FirstInstantAttachesToTheStrongest) {
  for (const std::vector<CellMeasurement>& cells :
       {std::vector{cell(kA, -90), cell(kB, -80), cell(kC, -85)},
        std::vector{cell(kC, -70), cell(kA, -95), cell(kB, -71)},
        std::vector{cell(kA, -60), cell(kC, -61)}}) {
    HandoverProcedure procedure(plain_config());
    EXPECT_EQ(procedure.serving(), -1);
    procedure.step(0.0, cells);
    std::int32_t strongest = cells[0].cell;
    double best = cells[0].rsrp_mW;
    for (const CellMeasurement& m : cells) {
      if (m.rsrp_mW > best) strongest = m.cell, best = m.rsrp_mW;
    }
    EXPECT_EQ(procedure.serving(), strongest);
    EXPECT_EQ(procedure.counters().handovers, 0u);
  }
}

// Handovers in 10 instants (L1 = L3): A serves from instant 0, then B measures b_dBm.
int handovers_with_neighbour_at(double b_dBm, double offset_dB, double hysteresis_dB) {
  HandoverConfig c = l1_equals_l3_config();
  c.a3_offset_dB = offset_dB;
  c.hysteresis_dB = hysteresis_dB;
  const auto trace = fly(c, 10, [&](int k) {
    return std::vector{cell(kA, -80.0), cell(kB, k == 0 ? -100.0 : b_dBm)};
  });
  EXPECT_EQ(trace[0].serving, kA);
  return static_cast<int>(trace.back().counters.handovers);
}

TEST(HandoverProcedure, A3NeedsTheNeighbourAboveServingPlusOffsetPlusHysteresisStrictly) {
  // Mn - Hys > Mp + Off: with Off = 4 dB and Hys = 6 dB the neighbour needs more than -70 dBm.
  // Powers of ten in mW are exact in dBm, so -70 dBm is exactly on the boundary.
  EXPECT_EQ(handovers_with_neighbour_at(-70.0, 4.0, 6.0), 0);
  EXPECT_EQ(handovers_with_neighbour_at(-69.99, 4.0, 6.0), 1);
  EXPECT_EQ(handovers_with_neighbour_at(-70.01, 4.0, 6.0), 0);
  // Each of the two alone.
  EXPECT_EQ(handovers_with_neighbour_at(-76.99, 3.0, 0.0), 1);
  EXPECT_EQ(handovers_with_neighbour_at(-77.01, 3.0, 0.0), 0);
  EXPECT_EQ(handovers_with_neighbour_at(-76.99, 0.0, 3.0), 1);
  EXPECT_EQ(handovers_with_neighbour_at(-77.01, 0.0, 3.0), 0);
  // Neither: the neighbour must be strictly stronger.
  EXPECT_EQ(handovers_with_neighbour_at(-80.0, 0.0, 0.0), 0);
  EXPECT_EQ(handovers_with_neighbour_at(-79.99, 0.0, 0.0), 1);
  // A negative offset hands over to a weaker cell, and back: each of the two beats the
  // other, a handover at every L3 instant from instant 1 to 9.
  EXPECT_EQ(handovers_with_neighbour_at(-81.0, -2.0, 0.0), 9);
}

TEST(HandoverProcedure, HandsOverToTheBestTriggeredNeighbour) {
  const auto trace = fly(l1_equals_l3_config(), 5, [](int k) {
    if (k == 0) return std::vector{cell(kA, -80), cell(kB, -90), cell(kC, -90)};
    return std::vector{cell(kA, -80), cell(kB, -75), cell(kC, -72)};
  });
  EXPECT_EQ(trace[1].serving, kC);
  EXPECT_EQ(trace.back().counters.handovers, 1u);
}

// A serves at -80 dBm; B measures b_dBm in the L3 periods `better`, -90 dBm in the others.
Scene neighbour_better_in(std::vector<int> better, double b_dBm = -70.0) {
  return [better = std::move(better), b_dBm](int k) {
    const bool b = std::find(better.begin(), better.end(), period(k)) != better.end();
    return std::vector{cell(kA, -80.0), cell(kB, b ? b_dBm : -90.0)};
  };
}

TEST(HandoverProcedure, TimeToTriggerFiresAtTheFirstL1InstantItHasElapsed) {
  // B better from period 1: the entering condition holds from the L3 instant t = 0.36; TTT
  // is a timer, so it fires at the first L1 instant (every 0.04 s) at or after 0.36 + TTT.
  const std::vector<int> from_period_1{1, 2, 3, 4, 5, 6, 7, 8, 9};
  struct Case {
    double ttt_s;
    double fires_s;
  };
  for (const Case& c : {Case{0.0, 0.36}, Case{0.04, 0.40}, Case{0.16, 0.52}, Case{0.2, 0.56},
                        Case{0.4, 0.76}, Case{0.41, 0.80}, Case{1.024, 1.40}}) {
    SCOPED_TRACE("TTT " + std::to_string(c.ttt_s));
    HandoverConfig config = plain_config();
    config.time_to_trigger_s = c.ttt_s;
    const auto trace = fly(config, 50, neighbour_better_in(from_period_1));
    const int k = first_change(trace);
    ASSERT_GE(k, 0);
    EXPECT_NEAR(trace[static_cast<std::size_t>(k)].t_s, c.fires_s, 1e-9);
    EXPECT_EQ(trace[static_cast<std::size_t>(k)].serving, kB);
    EXPECT_EQ(trace.back().counters.handovers, 1u);
  }
}

TEST(HandoverProcedure, NeighbourBetterForLessThanTimeToTriggerDoesNotTrigger) {
  HandoverConfig config = plain_config();
  config.time_to_trigger_s = 0.2;
  // Held at the L3 instant 0.36 only: TTT would expire at 0.56, the next L3 instant, whose
  // verdict (not better) comes first.
  EXPECT_EQ(first_change(fly(config, 50, neighbour_better_in({1}))), -1);
  // A shorter TTT expires on an L1 instant between the two, while the verdict still holds.
  config.time_to_trigger_s = 0.16;
  EXPECT_EQ(first_change(fly(config, 50, neighbour_better_in({1}))), 13);  // t = 0.52
  config.time_to_trigger_s = 0.4;
  // Held at 0.36 and 0.56: 0.2 s elapsed.
  EXPECT_EQ(first_change(fly(config, 50, neighbour_better_in({1, 2}))), -1);
  // Held at 0.36 and 0.56, lost at 0.76, held again from 0.96: the timer starts again at
  // 0.96 and fires at 1.36, not at 0.76.
  const auto trace = fly(config, 50, neighbour_better_in({1, 2, 4, 5, 6, 7, 8, 9}));
  const int k = first_change(trace);
  ASSERT_GE(k, 0);
  EXPECT_NEAR(trace[static_cast<std::size_t>(k)].t_s, 1.36, 1e-9);
}

TEST(HandoverProcedure, FilteredValuesDecideA3) {
  // k = 4 (a = 1/2): B jumps from -90 to -72 dBm at period 1 against A's -80; its filtered
  // value is -81 at the first L3 instant after the jump (no A3) and -76.5 at the next.
  const std::vector<int> from_period_1{1, 2, 3, 4, 5, 6, 7, 8, 9};
  HandoverConfig config = plain_config();
  config.filter_coefficient = 4;
  const auto filtered = fly(config, 50, neighbour_better_in(from_period_1, -72.0));
  const int k = first_change(filtered);
  ASSERT_GE(k, 0);
  EXPECT_NEAR(filtered[static_cast<std::size_t>(k)].t_s, 0.56, 1e-9);
  // Unfiltered, the jump itself triggers.
  config.filter_coefficient = 0;
  const auto raw = fly(config, 50, neighbour_better_in(from_period_1, -72.0));
  const int j = first_change(raw);
  ASSERT_GE(j, 0);
  EXPECT_NEAR(raw[static_cast<std::size_t>(j)].t_s, 0.36, 1e-9);
}

TEST(HandoverProcedure, PreparationDelaysTheCellChangeToTheFirstL1InstantAfterIt) {
  // Triggered at 0.36 (TTT 0): executed at the first L1 instant >= 0.36 + preparation.
  struct Case {
    double preparation_s;
    double executed_s;
  };
  for (const Case& c : {Case{0.05, 0.44}, Case{0.04, 0.40}, Case{0.08, 0.44}, Case{0.3, 0.68}}) {
    SCOPED_TRACE("preparation " + std::to_string(c.preparation_s));
    HandoverConfig config = plain_config();
    config.preparation_s = c.preparation_s;
    const auto trace = fly(config, 50, neighbour_better_in({1, 2, 3, 4, 5, 6, 7, 8, 9}));
    const int k = first_change(trace);
    ASSERT_GE(k, 0);
    EXPECT_NEAR(trace[static_cast<std::size_t>(k)].t_s, c.executed_s, 1e-9);
    EXPECT_EQ(trace[static_cast<std::size_t>(k - 1)].serving, kA);
    EXPECT_EQ(trace[static_cast<std::size_t>(k - 1)].counters.handovers, 0u);
    EXPECT_EQ(trace.back().counters.handovers, 1u);  // no second trigger while preparing
  }
}

TEST(HandoverProcedure, ExecutionInterruptsDataFromTheExecutionInstant) {
  for (const double execution_s : {0.04, 0.1}) {
    SCOPED_TRACE("execution " + std::to_string(execution_s));
    HandoverConfig config = plain_config();
    config.preparation_s = 0.05;
    config.execution_s = execution_s;
    const auto trace = fly(config, 50, neighbour_better_in({1, 2, 3, 4, 5, 6, 7, 8, 9}));
    const int k = first_change(trace);
    ASSERT_GE(k, 0);
    const Instant& at = trace[static_cast<std::size_t>(k)];
    EXPECT_NEAR(at.t_s, 0.44, 1e-9);
    EXPECT_DOUBLE_EQ(at.interruption_start_s, at.t_s);
    EXPECT_DOUBLE_EQ(at.interruption_end_s, at.t_s + execution_s);
    // Before the execution no interruption covers any instant.
    for (int j = 0; j < k; ++j) {
      const Instant& before = trace[static_cast<std::size_t>(j)];
      EXPECT_FALSE(before.interruption_start_s <= before.t_s &&
                   before.t_s < before.interruption_end_s)
          << "t = " << before.t_s;
    }
  }
}

// A serves, B from 0.5 s for `away_s`, then A again; L1 = L3 = 0.1 s, no delays.
HandoverCounters a_b_a(double away_s, double ping_pong_s) {
  HandoverConfig config = l1_equals_l3_config();
  config.ping_pong_s = ping_pong_s;
  const int away = static_cast<int>(std::lround(away_s / 0.1));
  return fly(config, 60,
             [&](int k) {
               const bool b = k >= 5 && k < 5 + away;
               return std::vector{cell(kA, b ? -80.0 : -70.0), cell(kB, b ? -70.0 : -80.0)};
             })
      .back()
      .counters;
}

TEST(HandoverProcedure, BackToThePreviousCellWithinPingPongTimeIsAPingPong) {
  const HandoverCounters within = a_b_a(0.5, 1.0);
  EXPECT_EQ(within.handovers, 2u);
  EXPECT_EQ(within.ping_pongs, 1u);
  const HandoverCounters beyond = a_b_a(1.5, 1.0);
  EXPECT_EQ(beyond.handovers, 2u);
  EXPECT_EQ(beyond.ping_pongs, 0u);
  // The same path counts with a longer T_pp.
  EXPECT_EQ(a_b_a(1.5, 2.0).ping_pongs, 1u);
}

TEST(HandoverProcedure, OnToAThirdCellIsNoPingPong) {
  HandoverConfig config = l1_equals_l3_config();
  const auto trace = fly(config, 30, [](int k) {
    if (k < 5) return std::vector{cell(kA, -70), cell(kB, -80), cell(kC, -90)};
    if (k < 10) return std::vector{cell(kA, -80), cell(kB, -70), cell(kC, -90)};
    return std::vector{cell(kA, -90), cell(kB, -80), cell(kC, -70)};
  });
  EXPECT_EQ(trace.back().serving, kC);
  EXPECT_EQ(trace.back().counters.handovers, 2u);
  EXPECT_EQ(trace.back().counters.ping_pongs, 0u);
}

// Instants at which no cell serves (re-establishment).
int instants_unserved(const std::vector<Instant>& trace) {
  return static_cast<int>(
      std::count_if(trace.begin(), trace.end(), [](const Instant& i) { return i.serving < 0; }));
}

// The first instant at or after t_s.
const Instant& at(const std::vector<Instant>& trace, double t_s) {
  for (const Instant& i : trace) {
    if (i.t_s >= t_s - 1e-9) return i;
  }
  return trace.back();
}

TEST(HandoverProcedure, T310ExpiryIsARadioLinkFailureThenReestablishmentOnTheStrongest) {
  // A's SINR is -10 dB (below Qout) throughout: out-of-sync at the first L3 instant (0.16)
  // starts T310, which expires 1 s later at the L3 instant 1.16. B, weaker until then,
  // is the strongest afterwards: re-establishment on it at the first L1 instant >= 1.66.
  const auto trace = fly(rlf_config(), 60, [](int k) {
    const bool after = k * 0.04 > 1.17;
    return std::vector{cell(kA, -80, -10), cell(kB, after ? -70 : -90, 0)};
  });
  const Instant& before = at(trace, 1.12);
  EXPECT_EQ(before.serving, kA);
  EXPECT_EQ(before.counters.rlfs, 0u);

  const Instant& failed = at(trace, 1.16);
  EXPECT_NEAR(failed.t_s, 1.16, 1e-9);
  EXPECT_EQ(failed.serving, -1);
  EXPECT_EQ(failed.counters.rlfs, 1u);
  EXPECT_EQ(failed.counters.failures, 0u);
  EXPECT_DOUBLE_EQ(failed.interruption_start_s, failed.t_s);
  EXPECT_TRUE(std::isinf(failed.interruption_end_s));
  EXPECT_EQ(at(trace, 1.64).serving, -1);

  const Instant& back = at(trace, 1.66);
  EXPECT_NEAR(back.t_s, 1.68, 1e-9);
  EXPECT_EQ(back.serving, kB);
  EXPECT_DOUBLE_EQ(back.interruption_start_s, failed.t_s);
  EXPECT_DOUBLE_EQ(back.interruption_end_s, back.t_s);
  EXPECT_EQ(back.counters.handovers, 0u);  // re-establishment is no handover
  EXPECT_EQ(back.counters.rlfs, 1u);
}

// A serves alone with SINR sinr_dB(p) in L3 period p; the instant of the first radio link
// failure, or a negative value.
double first_rlf_s(const HandoverConfig& config, const std::function<double(int)>& sinr_dB) {
  const auto trace =
      fly(config, 150, [&](int k) { return std::vector{cell(kA, -80, sinr_dB(period(k)))}; });
  for (const Instant& i : trace) {
    if (i.counters.rlfs > 0) return i.t_s;
  }
  return -1.0;
}

TEST(HandoverProcedure, T310ExpiresAtTheFirstL1InstantAfterIt) {
  // "A delay ends at the first instant at or after it" (handover_procedure.hpp): T310 runs
  // in time from the out-of-sync indication at 0.16, whatever the L3 period.
  struct Case {
    double t310_s;
    double rlf_s;
  };
  for (const Case& c :
       {Case{1.0, 1.16}, Case{0.2, 0.36}, Case{0.5, 0.68}, Case{0.05, 0.24}, Case{0.1, 0.28}}) {
    SCOPED_TRACE("T310 " + std::to_string(c.t310_s));
    HandoverConfig config = rlf_config();
    config.rlf.t310_s = c.t310_s;
    EXPECT_NEAR(first_rlf_s(config, [](int) { return -10.0; }), c.rlf_s, 1e-9);
  }
}

TEST(HandoverProcedure, N310OutOfSyncIndicationsStartT310) {
  HandoverConfig config = rlf_config();
  config.rlf.n310 = 2;
  // Out of sync from the first L3 instant: the second (0.36) starts T310.
  EXPECT_NEAR(first_rlf_s(config, [](int) { return -10.0; }), 1.36, 1e-9);
  // Between Qout and Qin (-7 dB) counts neither way: the two out-of-sync indications at
  // 0.16 and 0.56 are consecutive ones.
  EXPECT_NEAR(first_rlf_s(config, [](int p) { return p == 1 ? -7.0 : -10.0; }), 1.56, 1e-9);
  // An in-sync indication between them resets the count: out of sync again at 0.56 and
  // 0.76, T310 from 0.76.
  EXPECT_NEAR(first_rlf_s(config, [](int p) { return p == 1 ? -5.0 : -10.0; }), 1.76, 1e-9);
  EXPECT_LT(first_rlf_s(config, [](int p) { return p % 2 == 0 ? -10.0 : -5.0; }), 0.0);
}

TEST(HandoverProcedure, N311InSyncIndicationsStopT310) {
  HandoverConfig config = rlf_config();
  // Out of sync at 0.16 and 0.36, in sync from 0.56: T310 stops, no failure.
  EXPECT_LT(first_rlf_s(config, [](int p) { return p < 2 ? -10.0 : -5.0; }), 0.0);
  // Between Qout and Qin does not stop it.
  EXPECT_NEAR(first_rlf_s(config, [](int p) { return p < 2 ? -10.0 : -7.0; }), 1.16, 1e-9);

  config.rlf.n311 = 2;
  // One in-sync indication (0.56) is not enough: T310 runs on from 0.16.
  EXPECT_NEAR(first_rlf_s(config, [](int p) { return p == 2 ? -5.0 : -10.0; }), 1.16, 1e-9);
  // Two (0.56, 0.76) stop it; out of sync again at 0.96 starts it afresh.
  EXPECT_NEAR(first_rlf_s(config, [](int p) { return p == 2 || p == 3 ? -5.0 : -10.0; }), 1.96,
              1e-9);
}

TEST(HandoverProcedure, RadioLinkMonitoringAveragesTheSinrOverTheL3Period) {
  // -20 dB at the period's last instant (the L3 instant), 0 dB at the four before: the
  // linear mean is (0.01 + 4) / 5 = 0.802, -0.96 dB, in sync. The L3 instant's own sample
  // would be out of sync.
  HandoverConfig config = rlf_config();
  const auto last_low =
      fly(config, 150, [](int k) { return std::vector{cell(kA, -80, k % 5 == 4 ? -20.0 : 0.0)}; });
  EXPECT_EQ(last_low.back().counters.rlfs, 0u);
  // 0 dB at the period's first instant, -20 dB at the other four: (1 + 0.04) / 5 = 0.208,
  // -6.8 dB, neither in nor out of sync; no indication at all, so T310 never starts.
  const auto mostly_low =
      fly(config, 150, [](int k) { return std::vector{cell(kA, -80, k % 5 == 0 ? 0.0 : -20.0)}; });
  EXPECT_EQ(mostly_low.back().counters.rlfs, 0u);
  // -20 dB throughout: out of sync.
  EXPECT_NEAR(first_rlf_s(config, [](int) { return -20.0; }), 1.16, 1e-9);
}

TEST(HandoverProcedure, RadioLinkFailureWhileTimeToTriggerRunsIsAHandoverFailure) {
  HandoverConfig config = rlf_config();
  config.time_to_trigger_s = 5.12;
  // B beats A from instant 1 on (A3 held from 0.16), A is out of sync: T310 expires at 1.16
  // long before the TTT.
  const auto trace = fly(config, 40, [](int k) {
    return std::vector{cell(kA, -80, -10), cell(kB, k == 0 ? -90 : -75, 0)};
  });
  const Instant& failed = at(trace, 1.16);
  EXPECT_EQ(failed.serving, -1);
  EXPECT_EQ(failed.counters.failures, 1u);
  EXPECT_EQ(failed.counters.rlfs, 0u);
  EXPECT_EQ(failed.counters.handovers, 0u);
}

TEST(HandoverProcedure, RadioLinkFailureDuringPreparationIsAHandoverFailure) {
  HandoverConfig config = rlf_config();
  config.preparation_s = 1.0;
  // Triggered at 0.36 (B better from period 1), to execute at 1.36; T310 expires at 1.16.
  const auto trace = fly(config, 60, [](int k) {
    return std::vector{cell(kA, -80, -10), cell(kB, period(k) >= 1 ? -70 : -90, 0)};
  });
  const Instant& failed = at(trace, 1.16);
  EXPECT_EQ(failed.serving, -1);
  EXPECT_EQ(failed.counters.failures, 1u);
  EXPECT_EQ(failed.counters.rlfs, 0u);
  EXPECT_EQ(trace.back().counters.handovers, 0u);
}

// A serves with a good link; B is stronger from period 1 with SINR target_sinr_dB; the
// handover triggers at 0.36 and executes at 0.44.
std::vector<Instant> hand_over_to_target_at(const HandoverConfig& config, double target_sinr_dB) {
  return fly(config, 60, [=](int k) {
    return std::vector{cell(kA, -80, 0), cell(kB, period(k) >= 1 ? -70 : -90, target_sinr_dB)};
  });
}

TEST(HandoverProcedure, TargetBelowQoutAtExecutionIsAHandoverFailure) {
  HandoverConfig config = rlf_config();
  config.preparation_s = 0.05;
  const auto trace = hand_over_to_target_at(config, -10.0);
  const Instant& failed = at(trace, 0.44);
  EXPECT_NEAR(failed.t_s, 0.44, 1e-9);
  EXPECT_EQ(failed.serving, -1);
  EXPECT_EQ(failed.counters.failures, 1u);
  EXPECT_EQ(failed.counters.handovers, 0u);
  EXPECT_EQ(failed.counters.rlfs, 0u);
  EXPECT_DOUBLE_EQ(failed.interruption_start_s, failed.t_s);
  EXPECT_TRUE(std::isinf(failed.interruption_end_s));
  // Re-established on the strongest, B, at the first instant >= 0.94.
  EXPECT_EQ(at(trace, 0.92).serving, -1);
  EXPECT_EQ(at(trace, 0.94).serving, kB);

  // A target between Qout and Qin is good enough.
  const auto fine = hand_over_to_target_at(config, -7.0);
  EXPECT_EQ(at(fine, 0.44).serving, kB);
  EXPECT_EQ(at(fine, 0.44).counters.handovers, 1u);
  EXPECT_EQ(at(fine, 0.44).counters.failures, 0u);
}

TEST(HandoverProcedure, WithoutRadioLinkMonitoringNothingFails) {
  HandoverConfig config = plain_config();  // rlf.enabled = false
  config.preparation_s = 0.05;
  // The target far below Qout: the handover executes.
  const auto trace = hand_over_to_target_at(config, -20.0);
  EXPECT_EQ(at(trace, 0.44).serving, kB);
  EXPECT_EQ(trace.back().counters.handovers, 1u);
  EXPECT_EQ(trace.back().counters.failures, 0u);
  EXPECT_EQ(trace.back().counters.rlfs, 0u);
  // The serving cell far below Qout for 10 s, a neighbour in A3 throughout (TTT never ends).
  config.time_to_trigger_s = 5.12;
  const auto held = fly(config, 250, [](int k) {
    return std::vector{cell(kA, -80, -20), cell(kB, k == 0 ? -90 : -75, -20)};
  });
  EXPECT_EQ(instants_unserved(held), 0);
  EXPECT_EQ(held.back().counters.failures, 0u);
  EXPECT_EQ(held.back().counters.rlfs, 0u);
  EXPECT_EQ(held.back().counters.handovers, 1u);  // after the 5.12 s TTT
}

TEST(HandoverProcedure, WithoutRadioLinkMonitoringATargetLostDuringPreparationIsNoFailure) {
  // HandoverConfig: with rlf off there is "no radio link failure and no handover failure".
  // B triggers A3 at 0.36 and is to be executed at 0.68, but leaves the measured cells
  // from instant 10 on (its track is dropped at the L3 instant 0.56).
  HandoverConfig config = plain_config();
  config.preparation_s = 0.3;
  const auto trace = fly(config, 60, [](int k) {
    if (k >= 10) return std::vector{cell(kA, -80)};
    return std::vector{cell(kA, -80), cell(kB, period(k) >= 1 ? -70 : -90)};
  });
  EXPECT_EQ(instants_unserved(trace), 0);
  EXPECT_EQ(trace.back().counters.failures, 0u);
  EXPECT_EQ(trace.back().counters.rlfs, 0u);
}

}  // namespace
}  // namespace skylink
