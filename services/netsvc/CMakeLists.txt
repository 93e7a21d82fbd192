# skylink-netsvc: the library skylink_netsvc (the whole service, testable in-process) and a
# thin main that maps SIGINT/SIGTERM to a clean stop.
# The Prometheus endpoint (service.metrics_listen): Debian's prometheus-cpp-dev.
find_package(prometheus-cpp CONFIG REQUIRED)
# systemd's Type=notify (READY=1, STATUS=, the watchdog): Debian's libsystemd-dev.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSYSTEMD REQUIRED IMPORTED_TARGET libsystemd)

add_library(skylink_netsvc STATIC
  src/admission.cpp
  src/command_batch.cpp
  src/command_line.cpp
  src/counters.cpp
  src/fleet_log.cpp
  src/fleet_store.cpp
  src/fleet_text.cpp
  src/fleet_writers.cpp
  src/kpi_batcher.cpp
  src/kpi_hold.cpp
  src/latency_window.cpp
  src/loggers.cpp
  src/network_service.cpp
  src/registration_check.cpp
  src/registration_desk.cpp
  src/sampler_cache.cpp
  src/segment_flight.cpp
  src/shard_speakers.cpp
  src/service_config.cpp
  src/service_metrics.cpp
  src/service_stats.cpp
  src/systemd_notifier.cpp
  src/timer_thread.cpp
  src/uav_id_owners.cpp
  src/worker_pool.cpp
  src/world_cache.cpp)
target_include_directories(skylink_netsvc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(skylink_netsvc
  PUBLIC skylink_dds skylink_core CLI11::CLI11 spdlog::spdlog Threads::Threads
  PRIVATE skylink_warnings yaml-cpp prometheus-cpp::pull PkgConfig::LIBSYSTEMD)

add_executable(skylink-netsvc main.cpp)
target_link_libraries(skylink-netsvc
  PRIVATE skylink_netsvc skylink_client_common skylink_tid_cache skylink_warnings)
