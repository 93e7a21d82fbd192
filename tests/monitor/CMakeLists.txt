# skylink-monitor: the fleet view, the endpoint census and the formats, without DDS traffic
# (the end-to-end test e2e_monitor runs the program against a real fleet).
if(NOT TARGET skylink_monitor)
  return()
endif()

skylink_add_test(monitor_fleet_view_test fleet_view_test.cpp LIBS skylink_monitor)
skylink_add_test(monitor_endpoint_census_test endpoint_census_test.cpp LIBS skylink_monitor)
skylink_add_test(monitor_format_test format_test.cpp LIBS skylink_monitor)
skylink_add_test(monitor_web_api_test web_api_test.cpp LIBS skylink_monitor)
