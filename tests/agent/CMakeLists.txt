# skylink-agent: the learner, the DDS host against a fake service, the program's outputs and
# exit codes, and the fleet report. In-process; each process on its own pid-derived domain.
if(NOT TARGET skylink_agent OR NOT TARGET skylink_dds_test_support)
  return()
endif()

add_library(skylink_agent_test_support STATIC agent_test_support.cpp fake_service.cpp)
target_include_directories(skylink_agent_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skylink_agent_test_support
  PUBLIC skylink_agent skylink_dds_test_support PRIVATE skylink_warnings)

skylink_add_test(agent_uav_ids_test uav_ids_test.cpp LIBS skylink_agent_test_support)
skylink_add_test(agent_learner_test uav_agent_test.cpp LIBS skylink_agent_test_support)
skylink_add_test(agent_fleet_test fleet_agent_test.cpp LIBS skylink_agent_test_support)
skylink_add_test(agent_app_test agent_app_test.cpp LIBS skylink_agent_test_support)
skylink_add_test(agent_fleet_report_test fleet_report_test.cpp LIBS skylink_agent_test_support)
