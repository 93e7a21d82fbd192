# bench/: skylink_dds_ceiling's smoke run (a small fleet, every KPI once and in order). Only
# when bench/ builds it (SKYLINK_BUILD_BENCHMARKS and the DDS library); bench/ is added after
# tests/, so the condition is bench/'s own rather than the target.
if(NOT SKYLINK_BUILD_BENCHMARKS OR NOT TARGET skylink_dds OR NOT TARGET skylink_tid_cache)
  return()
endif()
add_test(NAME dds_ceiling_smoke
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dds_ceiling_smoke.sh
                 $<TARGET_FILE:skylink_dds_ceiling>)
# RUN_SERIAL: three DDS processes; their domain and partition keep them apart from other
# tests, but they should not compete for the cores.
set_tests_properties(dds_ceiling_smoke PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE LABELS e2e)
