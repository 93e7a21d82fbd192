# skylink-stress's pure parts: option checks, the fleet split, percentiles, the service's
# summary line, the verdict.
if(NOT TARGET skylink_stress)
  return()
endif()
skylink_add_test(stress_report_test stress_report_test.cpp LIBS skylink_stress)
