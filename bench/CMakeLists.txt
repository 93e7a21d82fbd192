# Google Benchmark programs; figures go into docs/performance.md. Not run by the tests.
foreach(name link_bench mission_bench radio_map_error)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE skylink_core skylink_warnings benchmark::benchmark)
endforeach()
