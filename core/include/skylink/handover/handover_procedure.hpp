// The UAV's side of mobility in the a3 model (docs/model.md Section 10): L1 measurements in,
// serving cell, interruptions and events out.
//
// - Every L1 period the caller hands in the measured cells' RSRP and wideband SINR.
// - Every L3 period (a whole number of L1 periods) each cell's L1 samples are averaged
//   (linear, TR 36.839) into M_n in dBm and filtered (TS 36.331 5.5.3.2, l3_filter.hpp).
// - Event A3 (TS 36.331 5.5.4.4), with Ofn = Ocn = Ofp = Ocp = 0:
//     entering condition  Mn - Hys > Mp + Off   (filtered values, at L3 instants),
//   held for timeToTrigger (timed at every L1 instant), then the handover to the best
//   triggered cell after the preparation delay; execution interrupts data for the
//   execution time.
// - Radio link monitoring (TS 36.133 7.6, TS 36.331 5.3.11): the serving cell's SINR averaged
//   over the L3 period gives one indication: out-of-sync below Qout, in-sync above Qin.
//   N310 consecutive out-of-sync start T310, N311 consecutive in-sync stop it, its expiry is
//   a radio link failure; data stops until re-establishment on the strongest cell after the
//   re-establishment delay.
// - Handover failure (TR 36.839 5.2): a radio link failure while A3 is held (TTT running)
//   or during preparation, or a target below Qout (or no longer measured) at execution.
// - Ping-pong (TR 36.839): a handover back to the previous cell within T_pp of the last one.
// Events fall on measurement instants: a delay ends at the first instant at or after it.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "skylink/config/scenario.hpp"
#include "skylink/handover/l3_filter.hpp"

namespace skylink {

struct CellMeasurement {
  std::int32_t cell = -1;
  double rsrp_mW = 0.0;  // L1 sample, fading included
  double sinr = 0.0;     // linear wideband SINR were this cell serving, fading included
};

struct HandoverCounters {
  std::uint32_t handovers = 0;  // executed handovers (ping-pongs included)
  std::uint32_t failures = 0;   // handover failures
  std::uint32_t rlfs = 0;       // radio link failures outside a handover
  std::uint32_t ping_pongs = 0;
};

class HandoverProcedure {
 public:
  explicit HandoverProcedure(const HandoverConfig& config);

  // One L1 instant at mission time t_s (instants come in increasing order); cells in
  // increasing cell index are found fastest. The first instant attaches to the strongest
  // measured cell. The serving cell must be measured.
  void step(double t_s, std::span<const CellMeasurement> cells);

  std::int32_t serving() const { return serving_; }  // -1 while re-establishing
  // The current data interruption, [start, end); end is infinite while re-establishing.
  double interruption_start_s() const { return interruption_start_s_; }
  double interruption_end_s() const { return interruption_end_s_; }
  const HandoverCounters& counters() const { return counters_; }

 private:
  enum class Phase { kIdle, kConnected, kPreparing, kReestablishing };

  struct Track {
    std::int32_t cell = -1;
    double rsrp_sum_mW = 0.0;
    int samples = 0;  // L1 samples in the current L3 period
    double last_sinr = 0.0;
    L3Filter filter;
    double entered_s = -1.0;  // when A3's entering condition began to hold; < 0: not held
  };

  // The track of `cell`, made if new; from: where to start looking, moved to it.
  Track& track(std::size_t& from, std::int32_t cell);
  void add_track(std::size_t at, std::int32_t cell);
  const Track* find(std::int32_t cell) const;
  void l3_instant(double t_s);
  void monitor_radio_link(double t_s);
  void evaluate_a3(double t_s);
  void trigger_held(double t_s);
  bool t310_expired(double t_s) const;
  void execute(double t_s);
  void fail(double t_s);
  void reestablish(double t_s, std::span<const CellMeasurement> cells);
  void interrupt(double from_s, double until_s);
  void clear_a3();
  bool a3_held() const;

  HandoverConfig config_;
  double weight_;
  int l1_per_l3_;
  int l1_count_ = 0;
  std::vector<Track> tracks_;  // by cell index
  double serving_sinr_sum_ = 0.0;
  int serving_sinr_samples_ = 0;

  Phase phase_ = Phase::kIdle;
  std::int32_t serving_ = -1;
  std::int32_t target_ = -1;
  double execute_at_s_ = 0.0;
  double reestablish_at_s_ = 0.0;
  std::int32_t previous_cell_ = -1;  // the source of the last handover
  double last_handover_s_ = -1e300;
  int out_of_sync_ = 0;
  int in_sync_ = 0;
  double t310_started_s_ = -1.0;  // < 0: T310 not running
  double interruption_start_s_ = 0.0;
  double interruption_end_s_ = 0.0;
  HandoverCounters counters_;
};

}  // namespace skylink
