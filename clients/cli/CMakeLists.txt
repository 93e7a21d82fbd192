# The offline command-line tool `skylink`: the model without DDS.
add_library(skylink_cli_commands STATIC
  cells_command.cpp
  fly_command.cpp
  map_command.cpp
  map_plots.cpp
  option_checks.cpp
  power_command.cpp
  probe_command.cpp
  run_command.cpp
  sweep_command.cpp
  sweep_plot.cpp)
target_include_directories(skylink_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skylink_cli_commands
  PUBLIC skylink_client_common CLI11::CLI11
  PRIVATE skylink_warnings)

add_executable(skylink main.cpp)
target_link_libraries(skylink PRIVATE skylink_cli_commands skylink_warnings)
