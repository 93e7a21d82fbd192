#include "service_metrics.hpp"

#include <prometheus/collectable.h>
#include <prometheus/exposer.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>

#include <stdexcept>

#include "fleet_text.hpp"

namespace skylink::netsvc {

namespace {

using prometheus::ClientMetric;
using prometheus::MetricFamily;
using prometheus::MetricType;

MetricFamily family(const char* name, const char* help, MetricType type) {
  MetricFamily f;
  f.name = name;
  f.help = help;
  f.type = type;
  return f;
}

void add(MetricFamily& f, double value, std::vector<ClientMetric::Label> labels = {}) {
  ClientMetric m;
  m.label = std::move(labels);
  if (f.type == MetricType::Counter) {
    m.counter.value = value;
  } else {
    m.gauge.value = value;
  }
  f.metric.push_back(std::move(m));
}

double d(std::uint64_t v) {
  return static_cast<double>(v);
}

}  // namespace

class ServiceMetrics::StatsCollectable final : public prometheus::Collectable {
 public:
  explicit StatsCollectable(MetricsSource source) : source_(std::move(source)) {}

  std::vector<MetricFamily> Collect() const override {
    const ServiceStats s = source_.stats();
    std::vector<MetricFamily> out;
    MetricFamily uavs = family("skylink_uavs",
                               "UAVs the service holds now, by state (finished ones until "
                               "their linger ends)",
                               MetricType::Gauge);
    for (std::size_t i = 0; i < kUavStates; ++i) {
      add(uavs, d(s.uavs[i]), {{"state", state_name(static_cast<UavState>(i))}});
    }
    out.push_back(std::move(uavs));
    MetricFamily registrations =
        family("skylink_registrations_total", "Registrations by outcome", MetricType::Counter);
    add(registrations, d(s.registrations_received), {{"outcome", "received"}});
    add(registrations, d(s.registrations_accepted), {{"outcome", "accepted"}});
    add(registrations, d(s.registrations_answered_again), {{"outcome", "answered_again"}});
    out.push_back(std::move(registrations));
    MetricFamily rejections =
        family("skylink_rejections_total",
               "RegistrationStatus samples with accepted = false, by reason (rejected "
               "registrations, and UAVs that expired or failed)",
               MetricType::Counter);
    for (std::uint16_t code = 1; code < kReasonCodes; ++code) {
      add(rejections, d(s.rejected(code)), {{"reason", reason_code_name(code)}});
    }
    out.push_back(std::move(rejections));
    MetricFamily commands =
        family("skylink_commands_total", "SpeedCommands (and batch entries) by outcome",
               MetricType::Counter);
    add(commands, d(s.commands_received), {{"outcome", "received"}});
    add(commands, d(s.commands_accepted), {{"outcome", "accepted"}});
    out.push_back(std::move(commands));
    MetricFamily drops = family("skylink_commands_dropped_total",
                                "SpeedCommands dropped, by reason", MetricType::Counter);
    for (std::size_t r = 0; r < kDropReasons; ++r) {
      add(drops, d(s.commands_dropped[r]),
          {{"reason", drop_reason_name(static_cast<DropReason>(r))}});
    }
    out.push_back(std::move(drops));
    MetricFamily kpis =
        family("skylink_kpis_published_total",
               "LinkKpis published (per-UAV samples and batch entries)", MetricType::Counter);
    add(kpis, d(s.kpis_published));
    out.push_back(std::move(kpis));
    MetricFamily resumed =
        family("skylink_resume_total",
               "Resumed flights: commands flown from a kept history, and KPIs not written because "
               "the agent's next command was already there",
               MetricType::Counter);
    add(resumed, d(s.commands_replayed), {{"what", "commands_replayed"}});
    add(resumed, d(s.kpis_superseded), {{"what", "kpis_superseded"}});
    out.push_back(std::move(resumed));
    MetricFamily batches =
        family("skylink_batches_total", "Batch samples, by direction", MetricType::Counter);
    add(batches, d(s.command_batches_received), {{"direction", "in"}});
    add(batches, d(s.kpi_batches_published), {{"direction", "out"}});
    out.push_back(std::move(batches));
    MetricFamily missions =
        family("skylink_missions_total", "Missions ended, by outcome", MetricType::Counter);
    add(missions, d(s.missions_done), {{"outcome", "done"}});
    add(missions, d(s.missions_expired), {{"outcome", "expired"}});
    add(missions, d(s.missions_failed), {{"outcome", "failed"}});
    out.push_back(std::move(missions));
    MetricFamily held =
        family("skylink_kpis_held", "KPIs flown and waiting for a link_kpi reader of their agent",
               MetricType::Gauge);
    add(held, d(s.kpis_held));
    out.push_back(std::move(held));
    MetricFamily withheld =
        family("skylink_answers_withheld_total",
               "Rejections not written: the participant held its maximum of foreign answers",
               MetricType::Counter);
    add(withheld, d(s.answers_withheld));
    out.push_back(std::move(withheld));
    MetricFamily shard = family("skylink_shard_info",
                                "The uav_ids this service serves (\"all\" unsharded) and its "
                                "capacity; the value is always 1",
                                MetricType::Gauge);
    add(shard, 1.0,
        {{"uav_ids", source_.shard.empty() ? "all" : source_.shard},
         {"max_uavs", std::to_string(source_.max_uavs)}});
    out.push_back(std::move(shard));
    return out;
  }

 private:
  MetricsSource source_;
};

ServiceMetrics::ServiceMetrics(const std::string& listen, MetricsSource source)
    : stats_(std::make_shared<StatsCollectable>(std::move(source))),
      registry_(std::make_shared<prometheus::Registry>()) {
  // [s] Buckets around what docs/performance.md measures: ~13 us of model per segment, loops
  // of a few ms at 100 UAVs up to about a second at 10,000 in lock-step.
  const prometheus::Histogram::BucketBoundaries compute_buckets{
      1e-5, 2e-5, 5e-5, 1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 0.1};
  const prometheus::Histogram::BucketBoundaries loop_buckets{
      5e-4, 1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0};
  compute_ = &prometheus::BuildHistogram()
                  .Name("skylink_segment_compute_seconds")
                  .Help("Time a worker took to fly one segment with the model")
                  .Register(*registry_)
                  .Add({}, compute_buckets);
  loop_ = &prometheus::BuildHistogram()
               .Name("skylink_loop_latency_seconds")
               .Help(
                   "From a command's receipt to its segment's KPI written (lock-step: the "
                   "service's share of a UAV's loop)")
               .Register(*registry_)
               .Add({}, loop_buckets);
  try {
    exposer_ = std::make_unique<prometheus::Exposer>(listen, 2);
  } catch (const std::exception& e) {
    throw std::runtime_error("service.metrics_listen: cannot listen on " + listen + ": " +
                             e.what() + " (is the port in use, or the address not of this host?)");
  }
  exposer_->RegisterCollectable(stats_);
  exposer_->RegisterCollectable(registry_);
}

ServiceMetrics::~ServiceMetrics() = default;

void ServiceMetrics::observe_segment_compute_s(double seconds) {
  compute_->Observe(seconds);
}

void ServiceMetrics::observe_loop_s(double seconds) {
  loop_->Observe(seconds);
}

int ServiceMetrics::port() const {
  const std::vector<int> ports = exposer_->GetListeningPorts();
  return ports.empty() ? 0 : ports.front();
}

}  // namespace skylink::netsvc
