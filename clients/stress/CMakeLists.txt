# skylink-stress: a fleet-sized load generator for skylink-netsvc (docs/performance.md).
add_library(skylink_stress STATIC
  src/child_process.cpp
  src/coordinator.cpp
  src/faulty_worker.cpp
  src/healthy_worker.cpp
  src/loop_log.cpp
  src/metrics_scrape.cpp
  src/process_usage.cpp
  src/stress_options.cpp
  src/stress_report.cpp
  src/stress_scenario.cpp
  src/worker_result.cpp)
target_include_directories(skylink_stress PUBLIC include)
target_link_libraries(skylink_stress PUBLIC skylink_agent PRIVATE skylink_warnings)

add_executable(skylink-stress main.cpp)
target_link_libraries(skylink-stress PRIVATE skylink_stress skylink_tid_cache skylink_warnings)
