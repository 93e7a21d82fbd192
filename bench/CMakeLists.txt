# Google Benchmark programs; figures go into docs/performance.md. Not run by the tests.
foreach(name link_bench mission_bench radio_map_error a3_statistics a3_shortcut_error)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE skylink_core skylink_warnings benchmark::benchmark)
endforeach()

# skylink_dds_ceiling: Fast DDS's lock-step ceiling with Skylink's topics, types, QoS profiles
# and endpoints, nothing else (scripts/ceiling-vs-stress.sh). A process tool like
# skylink-stress, not a Google Benchmark program; it links the gettid cache as skylink-netsvc,
# skylink-agent and skylink-stress do, so that it pays Fast DDS's costs as they pay them.
if(TARGET skylink_dds AND TARGET skylink_tid_cache)
  add_executable(skylink_dds_ceiling
    dds_ceiling.cpp
    dds_ceiling_agent.cpp
    dds_ceiling_coordinator.cpp
    dds_ceiling_latency.cpp
    dds_ceiling_options.cpp
    dds_ceiling_report.cpp
    dds_ceiling_run.cpp
    dds_ceiling_service.cpp)
  target_link_libraries(skylink_dds_ceiling PRIVATE
    skylink_dds skylink_idl skylink_client_common skylink_tid_cache CLI11::CLI11
    nlohmann_json::nlohmann_json Threads::Threads skylink_warnings)
endif()

# skylink_monitor_viewers: viewers polling skylink-monitor's page API, for the monitor's
# figures (scripts/monitor-load.sh).
if(TARGET skylink_stress)
  add_executable(skylink_monitor_viewers monitor_viewers.cpp)
  target_link_libraries(skylink_monitor_viewers PRIVATE
    skylink_stress CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads skylink_warnings)
endif()
