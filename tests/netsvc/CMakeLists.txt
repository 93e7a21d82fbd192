# skylink-netsvc: configuration and registration checks (no DDS), then the service in-process
# on this process's test domain with small in-test agents (test_agent.hpp).
if(NOT TARGET skylink_netsvc OR NOT TARGET skylink_dds_test_support)
  return()
endif()

add_library(skylink_netsvc_test_support STATIC
  mission_reference.cpp service_fixture.cpp test_agent.cpp)
target_include_directories(skylink_netsvc_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skylink_netsvc_test_support
  PUBLIC skylink_netsvc skylink_dds_test_support GTest::gtest
  PRIVATE skylink_warnings)

skylink_add_test(netsvc_config_test service_config_test.cpp LIBS skylink_netsvc)
skylink_add_test(netsvc_registration_check_test registration_check_test.cpp LIBS skylink_netsvc)
skylink_add_test(netsvc_uav_id_owners_test uav_id_owners_test.cpp LIBS skylink_netsvc)
skylink_add_test(netsvc_registration_test registration_test.cpp
                 LIBS skylink_netsvc_test_support)
skylink_add_test(netsvc_registration_limits_test registration_limits_test.cpp
                 LIBS skylink_netsvc_test_support)
skylink_add_test(netsvc_command_test command_test.cpp LIBS skylink_netsvc_test_support)
skylink_add_test(netsvc_expiry_test expiry_test.cpp LIBS skylink_netsvc_test_support)
skylink_add_test(netsvc_equivalence_test equivalence_test.cpp LIBS skylink_netsvc_test_support)
skylink_add_test(netsvc_lifecycle_test lifecycle_test.cpp LIBS skylink_netsvc_test_support)
# The service's internal parts (headers in services/netsvc/src).
skylink_add_test(netsvc_internals_test internals_test.cpp LIBS skylink_netsvc)
target_include_directories(netsvc_internals_test PRIVATE ${PROJECT_SOURCE_DIR}/services/netsvc/src)
# The fleet's parts against fakes (fleet_fakes.hpp): no DDS, no sleeps (the test support library
# only for its small scenario).
foreach(part admission command_batch expiry_queue fleet_store fleet_store_resume kpi_hold)
  skylink_add_test(netsvc_${part}_test ${part}_test.cpp LIBS skylink_netsvc_test_support)
  target_include_directories(netsvc_${part}_test
    PRIVATE ${PROJECT_SOURCE_DIR}/services/netsvc/src ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
