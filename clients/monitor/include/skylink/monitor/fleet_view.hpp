// The monitor's picture of the fleet, built only from what the service publishes on the
// Skylink topics: each UAV's state, latest KPI and recent segments, plus
// fleet-wide counters. No DDS entity in here: the subscriber (fleet_subscriber.hpp) feeds it
// samples, the commands (list, top, serve) read copies. Thread-safe: one mutex, held only to
// copy a few fields in or out.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "skylink/dds/writer_identity.hpp"
#include "skylink/kpiPubSubTypes.h"
#include "skylink/monitor/uav_state.hpp"
#include "skylink/statusPubSubTypes.h"

namespace skylink::monitor {

struct FleetViewConfig {
  // UAVs tracked at most; samples of further uav_ids are counted (untracked), not kept, so a
  // flood of invented ids cannot grow the monitor without bound.
  std::size_t max_uavs = 100000;
  // [-] A flying UAV whose latest segment spent at least this fraction of its time below the
  // target rate (rho_D) shows as disconnected. In [0, 1].
  double disconnected_rho_d = 0.5;
  // Most recent segments kept per UAV for its charts.
  std::size_t history_segments = 256;
};

// One finished segment of a UAV, as its charts show it. Floats: display precision.
struct SegmentPoint {
  std::uint32_t segment_index = 0;
  float mean_sinr_dB = 0.0F;
  float mean_rate_bps = 0.0F;
  float rho_d = 0.0F;
  float mean_speed_mps = 0.0F;  // [m/s] distance_m / duration_s of the segment
  std::uint32_t ho_count_total = 0;
};

struct UavView {
  std::uint32_t uav_id = 0;
  UavState state = UavState::accepted;
  std::uint16_t reason_code = 0;       // of the status that set the state (msg::REASON_*)
  std::string reason;                  // its text: why rejected or expired; "" otherwise
  std::uint32_t segments = 0;          // of the accepted mission; 0 if not known
  std::optional<msg::LinkKpi> latest;  // the latest KPI heard
  std::uint32_t kpis_heard = 0;        // KPIs of this mission heard
  std::uint32_t kpis_missed = 0;       // segments not heard: outside the sample, or lost
  double disconnected_s = 0.0;         // [s] sum of rho_D * duration_s over the KPIs heard
  std::vector<SegmentPoint> history;   // oldest first, at most history_segments
  std::uint64_t revision = 0;          // the view's revision of this UAV's last change
};

// [m/s] A KPI's mean ground speed over its segment (distance_m / duration_s); 0 for a segment
// of no duration.
double mean_speed_mps(const msg::LinkKpi& kpi);

struct FleetCounters {
  std::uint64_t kpis = 0;             // LinkKpi samples and batch entries heard
  std::uint64_t commands = 0;         // SpeedCommand samples and batch entries heard
  std::uint64_t kpi_batches = 0;      // LinkKpiBatch samples heard
  std::uint64_t command_batches = 0;  // SpeedCommandBatch samples heard
  std::uint64_t statuses = 0;         // RegistrationStatus samples heard
  std::uint64_t stale_kpis = 0;       // KPIs for a segment at or before the latest one
  std::uint64_t untracked = 0;        // samples of uav_ids past max_uavs
  std::uint64_t foreign_kpis = 0;     // KPIs from another participant than the UAV's service
};

using StateCounts = std::array<std::size_t, kAllUavStates.size()>;

// A UAV as the live map draws it: small, so that the whole fleet is cheap to copy.
struct UavDot {
  std::uint32_t uav_id = 0;
  UavState state = UavState::accepted;
  bool positioned = false;  // a KPI told where it is
  float x_m = 0.0F;         // [m] east, at the end of its latest segment
  float y_m = 0.0F;         // [m] north
};

// What changed after a revision: the UAVs changed or added, and the ones no longer shown.
// `full`: the revision was too old (or 0) to tell what was removed since; `dots` then holds
// every UAV, and a client replaces its whole picture.
struct FleetDelta {
  std::uint64_t revision = 0;  // the view's revision now: ask from it next time
  bool full = false;
  std::vector<UavDot> dots;
  std::vector<std::uint32_t> removed;
};

class FleetView {
 public:
  explicit FleetView(FleetViewConfig config = {});

  // A live status sample, or (alive = false) its instance disposed by the service. `writer`
  // wrote the sample: the participant that accepts a UAV is its service.
  void on_status(const msg::RegistrationStatus& status, bool alive, const dds::WriterGuid& writer);
  // Only the UAV's service speaks for it, as for an agent (docs/dds.md, "Threat model"): a KPI
  // from another participant is counted (foreign_kpis) and not shown.
  void on_kpi(const msg::LinkKpi& kpi, const dds::WriterGuid& writer);
  // `n` SpeedCommands (or batch entries) heard: counted only (hz), they change no UAV.
  void count_commands(std::size_t n);
  void on_kpi_batch() { count_batch(counters_.kpi_batches); }
  void on_command_batch() { count_batch(counters_.command_batches); }

  std::optional<UavView> uav(std::uint32_t uav_id) const;
  std::vector<UavView> uavs() const;  // ascending uav_id
  // The UAVs changed after `revision`, as the map draws them: dots, not whole views (no
  // history copied).
  FleetDelta delta_since(std::uint64_t revision) const;
  StateCounts state_counts() const;
  FleetCounters counters() const;
  const FleetViewConfig& config() const { return config_; }

 private:
  struct Uav {
    UavView view;
    dds::WriterGuid owner;    // the registration writer of the accepted mission
    dds::WriterGuid service;  // the writer of the status that accepted it
    bool owned = false;
  };

  Uav* find_or_add(std::uint32_t uav_id);  // nullptr past max_uavs; mutex_ held
  void touch(Uav& uav);                    // mutex_ held
  void start_mission(Uav& uav);            // mutex_ held: forget the previous mission
  UavState flying_state(const msg::LinkKpi& kpi) const;
  void count_batch(std::uint64_t& counter);
  void forget(std::uint32_t uav_id);  // mutex_ held

  // Removals are remembered this many at most; older ones make a delta full.
  static constexpr std::size_t kRemovalsKept = 65536;

  FleetViewConfig config_;
  mutable std::mutex mutex_;
  std::unordered_map<std::uint32_t, Uav> uavs_;
  FleetCounters counters_;
  std::uint64_t revision_ = 0;
  std::deque<std::pair<std::uint64_t, std::uint32_t>> removals_;  // (revision, uav_id)
  std::uint64_t removals_floor_ = 0;  // deltas from before this revision are full
};

}  // namespace skylink::monitor
