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
    power_test.cpp
    probe_test.cpp
    sweep_test.cpp
    LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(cli_test PRIVATE SKYLINK_CLI="$<TARGET_FILE:skylink>")
  add_dependencies(cli_test skylink)
endif()
