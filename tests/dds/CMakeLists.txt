# In-process DDS integration tests (Fast DDS). Only with SKYLINK_BUILD_DDS: the targets below
# need the generated types and services/common.
if(NOT TARGET skylink_dds_common)
  return()
endif()

# The harness: TestWriter / TestReader, test participants on a pid-derived domain, samples.
add_library(skylink_dds_test_support STATIC support/test_participant.cpp support/sample_factory.cpp)
target_include_directories(skylink_dds_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skylink_dds_test_support PUBLIC skylink_dds_common PRIVATE skylink_warnings)
target_compile_definitions(skylink_dds_test_support
  PRIVATE SKYLINK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

skylink_add_test(dds_types_test types_test.cpp LIBS skylink_dds_test_support)
skylink_add_test(dds_qos_test qos_profiles_test.cpp LIBS skylink_dds_test_support)
# Its own process: nothing in it loads the QoS file, so the embedded copy is what it sees.
skylink_add_test(dds_embedded_qos_test embedded_qos_test.cpp LIBS skylink_dds_test_support)
skylink_add_test(dds_participant_test participant_test.cpp LIBS skylink_dds_test_support)
skylink_add_test(dds_instances_test instances_test.cpp LIBS skylink_dds_test_support)
skylink_add_test(dds_durability_test durability_test.cpp LIBS skylink_dds_test_support)
skylink_add_test(dds_filter_test content_filter_test.cpp LIBS skylink_dds_test_support)
skylink_add_test(dds_uav_id_filter_test uav_id_filter_test.cpp LIBS skylink_dds_test_support)
skylink_add_test(dds_identity_test writer_identity_test.cpp LIBS skylink_dds_test_support)
skylink_add_test(dds_thread_id_cache_test thread_id_cache_test.cpp LIBS skylink_dds_test_support)
skylink_add_test(dds_translation_test registration_translation_test.cpp
                 LIBS skylink_dds_test_support)
add_subdirectory(netsvc)
add_subdirectory(agent)
