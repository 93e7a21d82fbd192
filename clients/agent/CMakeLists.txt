# skylink-agent: UAV agents over DDS (library skylink_agent, testable in-process), and the
# fleet report that compares two agent fleets.
add_library(skylink_agent STATIC
  src/agent_app.cpp
  src/agent_logger.cpp
  src/agent_profile.cpp
  src/dds_translation.cpp
  src/fleet_agent.cpp
  src/fleet_agent_impl.cpp
  src/command_outbox.cpp
  src/fleet_outputs.cpp
  src/fleet_report.cpp
  src/fleet_report_plot.cpp
  src/progress_line.cpp
  src/security_args.cpp
  src/uav_agent.cpp
  src/uav_filter.cpp
  src/uav_ids.cpp)
target_include_directories(skylink_agent PUBLIC include)
target_link_libraries(skylink_agent
  PUBLIC skylink_dds skylink_client_common CLI11::CLI11 nlohmann_json::nlohmann_json
         Threads::Threads
  PRIVATE skylink_warnings)

add_executable(skylink-agent main.cpp)
target_link_libraries(skylink-agent PRIVATE skylink_agent skylink_tid_cache skylink_warnings)

add_executable(skylink-fleet-report fleet_report_main.cpp)
target_link_libraries(skylink-fleet-report PRIVATE skylink_agent skylink_warnings)

# Filtering choice of docs/dds.md: per-UAV ContentFilteredTopics against one range-filtered
# reader per process, measured with an echo service in a child process.
add_executable(skylink-agent-filter-bench bench/filter_bench_main.cpp)
target_link_libraries(skylink-agent-filter-bench PRIVATE skylink_agent skylink_warnings)
