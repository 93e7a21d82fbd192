# skylink-stress's pure parts: option checks, the fleet and shard splits, percentiles, the
# service's summary line, the verdict, the sums over shards.
if(NOT TARGET skylink_stress)
  return()
endif()
skylink_add_test(stress_report_test stress_report_test.cpp LIBS skylink_stress)
# Several service shards: the id split, the --shards checks, the report's sums.
skylink_add_test(stress_shards_test stress_shards_test.cpp LIBS skylink_stress)
# --plot: stress.png drawn from the closed timeline.csv; a plot not drawn is reported.
skylink_add_test(stress_plot_test stress_plot_test.cpp LIBS skylink_stress)
# The service's /metrics as skylink-stress reads them.
skylink_add_test(stress_metrics_scrape_test metrics_scrape_test.cpp LIBS skylink_stress)
