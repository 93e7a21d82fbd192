# End-to-end tests of the `skylink` command-line tool: the built binary runs as a subprocess.
if(TARGET skylink)
  skylink_add_test(cli_test
    cli_test_support.cpp
    cells_test.cpp
    config_errors_test.cpp
    exit_codes_test.cpp
    fly_test.cpp
    help_test.cpp
    map_test.cpp
    plots_test.cpp
    power_test.cpp
    probe_test.cpp
    sweep_test.cpp
    LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(cli_test PRIVATE SKYLINK_CLI="$<TARGET_FILE:skylink>")
  add_dependencies(cli_test skylink)
endif()

# The other programs' command lines and the scripts around them, as a user meets them. Shell
# tests; the scripts run on copies with stand-in programs, so nothing real is built or removed.
find_program(BASH_PROGRAM bash)
if(NOT BASH_PROGRAM)
  return()
endif()
set(tool_targets skylink skylink-netsvc skylink-agent skylink-fleet-report skylink-stress
                 skylink-monitor)
set(tool_files)
foreach(tool ${tool_targets})
  if(TARGET ${tool})
    list(APPEND tool_files $<TARGET_FILE:${tool}>)
  endif()
endforeach()
add_test(NAME cli_tool_versions
         COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/tool_versions_test.sh
                 ${PROJECT_VERSION} ${tool_files})
add_test(NAME cli_launcher_agents
         COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/launcher_agents_test.sh
                 ${PROJECT_SOURCE_DIR}/deploy/launch/skylink-launch.sh)
add_test(NAME cli_reproduce_paper
         COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_paper_test.sh
                 ${PROJECT_SOURCE_DIR}/scripts/reproduce-paper.sh)
add_test(NAME cli_fleet_script
         COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/fleet_script_test.sh
                 ${PROJECT_SOURCE_DIR}/scripts/fleet.sh)
if(TARGET skylink-fleet-report)
  add_test(NAME cli_fleet_report_inputs
           COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/fleet_report_inputs_test.sh
                   $<TARGET_FILE:skylink-fleet-report>)
endif()
