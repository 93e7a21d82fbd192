include(GoogleTest)

# skylink_add_test(<name> <sources...> [LIBS <libs...>])
# One GoogleTest executable, registered with CTest test by test.
function(skylink_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE skylink_core skylink_warnings GTest::gtest_main GTest::gmock
                                        ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    SKYLINK_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SKYLINK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# Tests mirror the code: tests/core/<module> for core/src/<module>, and so on.
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/core/* ${CMAKE_CURRENT_SOURCE_DIR}/cli
     ${CMAKE_CURRENT_SOURCE_DIR}/dds ${CMAKE_CURRENT_SOURCE_DIR}/e2e ${CMAKE_CURRENT_SOURCE_DIR}/netns
     ${CMAKE_CURRENT_SOURCE_DIR}/stress)
foreach(dir ${test_dirs})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
