include(GoogleTest)

# skylink_add_test(<name> <sources...> [LIBS <libs...>])
# One GoogleTest executable, registered with CTest test by test.
function(skylink_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE skylink_core skylink_warnings GTest::gtest_main GTest::gmock
                                        ${ARG_LIBS})
  # Headers every test may share (tests/lib).
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/lib)
  target_compile_definitions(${name} PRIVATE
    SKYLINK_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SKYLINK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# Tests mirror the code: tests/core/<module> for core/src/<module>, tests/dds for dds/,
# tests/netsvc for services/netsvc, tests/agent for clients/agent, and so on. The order
# matters: netsvc and agent use the DDS test harness of tests/dds.
file(GLOB core_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/core/*)
foreach(dir ${core_test_dirs} cli dds netsvc agent monitor e2e netns stress bench)
  get_filename_component(dir ${dir} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
