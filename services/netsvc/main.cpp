// skylink-netsvc: the network-side service. Validates UAV registrations, flies every accepted
// UAV's mission segment by segment with core at the commanded speeds, and publishes one
// LinkKpi per segment (docs/dds.md, "Service"). SIGINT / SIGTERM stop it cleanly (exit 0); a
// second signal during the stop ends it at once (exit 128 + signal).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <exception>
#include <mutex>

#include "skylink/client/stop_signals.hpp"
#include "skylink/client/version.hpp"
#include "skylink/config/load_scenario.hpp"
#include "skylink/netsvc/command_line.hpp"
#include "skylink/netsvc/loggers.hpp"
#include "skylink/netsvc/network_service.hpp"
#include "skylink/netsvc/systemd_notifier.hpp"

namespace {

constexpr int kExitConfig = 2;
constexpr int kExitRuntime = 1;

// The first stop signal, handed from the signal thread (client::take_stop_signals) to main,
// which does the stopping itself: no work in a signal handler nor in the signal thread.
class StopRequest {
 public:
  void set(int signal_number) {
    {
      const std::lock_guard lock(mutex_);
      signal_ = signal_number;
    }
    changed_.notify_all();
  }
  // The signal, or 0 if none came within `timeout`.
  int wait_for(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, timeout, [this] { return signal_ != 0; });
    return signal_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  int signal_ = 0;
};

// systemd's STATUS= line: what `systemctl status` shows.
std::string status_text(const skylink::netsvc::NetworkService& service) {
  using skylink::netsvc::UavState;
  const skylink::netsvc::ServiceStats s = service.stats();
  return fmt::format(
      "serving: {} UAVs flying, {} registered; {} done, {} expired since start; "
      "{} KPIs published",
      s.in(UavState::flying), s.in(UavState::registered), s.missions_done, s.missions_expired,
      s.kpis_published);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace skylink;
  CLI::App app{
      "skylink-netsvc: computes the radio link KPIs of every registered UAV over DDS and flies "
      "its mission at the speeds its agent commands"};
  app.set_version_flag("--version", std::string("skylink-netsvc ") + client::kVersion);
  netsvc::CommandLine command_line;
  netsvc::add_command_line(app, command_line);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a bad command line is a bad configuration.
    return app.exit(e) == 0 ? 0 : kExitConfig;
  }

  const auto level = spdlog::level::from_str(command_line.log_level);
  if (level == spdlog::level::off && command_line.log_level != "off") {
    fmt::print(stderr,
               "skylink-netsvc: --log-level: got {}, allowed trace, debug, info, warn, "
               "error, critical or off\n",
               command_line.log_level);
    return kExitConfig;
  }
  netsvc::NetsvcConfig config;
  try {
    config = netsvc::resolve_config(command_line);
  } catch (const InputError& e) {
    fmt::print(stderr, "skylink-netsvc: invalid configuration:\n{}\n", e.what());
    return kExitConfig;
  }
  if (command_line.print_config) {
    fmt::print("{}\n{}\n", scenario_to_yaml(config.scenario),
               netsvc::service_config_to_yaml(config.service));
    return 0;
  }
  netsvc::set_log_level(level);
  spdlog::set_level(level);

  // Before the service starts its threads, so that every one of them inherits the mask. A
  // signal during configure or activate is kept and stops the service once it is active.
  static StopRequest stop_request;
  client::take_stop_signals([](int signal_number) { stop_request.set(signal_number); });
  auto log = netsvc::logger(netsvc::kNetsvcLog);
  try {
    netsvc::NetworkService service(config);
    service.configure();
    service.activate();
    log->info("ready: domain={} (SIGINT or SIGTERM to stop)", config.service.domain_id);
    netsvc::SystemdNotifier systemd;
    systemd.ready(status_text(service));
    // While it serves, systemd hears what it does, and its watchdog a ping from this thread.
    const auto period = systemd.ping_period(std::chrono::seconds(5));
    int signal_number = 0;
    while ((signal_number = stop_request.wait_for(period)) == 0) {
      systemd.status(status_text(service));
    }
    log->info("signal={}: stopping", signal_number == SIGINT ? "SIGINT" : "SIGTERM");
    systemd.stopping("stopping: finishing the segments in flight, disposing every instance");
    service.deactivate();
    service.shutdown();
  } catch (const InputError& e) {
    log->error("invalid configuration:\n{}", e.what());
    return kExitConfig;
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return kExitRuntime;
  }
  return 0;
}
