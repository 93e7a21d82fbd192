# In-process DDS integration tests (Fast DDS). Only with SKYLINK_BUILD_DDS: the targets below
# need the generated types and dds/.
if(NOT TARGET skylink_dds)
  return()
endif()

# The harness: TestWriter / TestReader, test participants on a pid-derived domain, samples.
add_library(skylink_dds_test_support STATIC support/test_participant.cpp support/sample_factory.cpp)
target_include_directories(skylink_dds_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skylink_dds_test_support PUBLIC skylink_dds PRIVATE skylink_warnings)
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
# The DDS Security file checks, on PKIs made by scripts/make-pki.sh (SKYLINK_SOURCE_DIR).
skylink_add_test(dds_security_test security_test.cpp LIBS skylink_dds_test_support)
skylink_add_test(dds_thread_id_cache_test thread_id_cache_test.cpp LIBS skylink_tid_cache)
# Two properties of the gettid cache, read with nm: no C++ initialisation guard in it (a
# guard waits with syscall(SYS_futex) and so would re-enter the interposer), and no syscall
# in skylink_dds (only the programs that link skylink_tid_cache have one).
set(nm_lacks "out=$(\"$0\" \"$1\") || exit 2; if echo \"$out\" | grep -e \"$2\"; then exit 1; fi")
add_test(NAME dds_thread_id_cache_has_no_init_guard
         COMMAND sh -c "${nm_lacks}" ${CMAKE_NM} $<TARGET_OBJECTS:skylink_tid_cache>
                 "U __cxa_guard")
add_test(NAME dds_library_defines_no_syscall
         COMMAND sh -c "${nm_lacks}" ${CMAKE_NM} $<TARGET_FILE:skylink_dds> " T syscall$")
skylink_add_test(dds_translation_test registration_translation_test.cpp
                 LIBS skylink_dds_test_support)
skylink_add_test(dds_kpi_translation_test kpi_translation_test.cpp LIBS skylink_dds)
skylink_add_test(dds_status_translation_test status_translation_test.cpp LIBS skylink_dds)
skylink_add_test(dds_kpi_sample_filter_test kpi_sample_filter_test.cpp LIBS skylink_dds_test_support)
