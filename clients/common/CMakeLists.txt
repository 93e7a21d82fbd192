# Helpers shared by the command-line programs: plots, progress bars, output files, starting
# other programs, stop signals, and the version every program prints.
configure_file(include/skylink/client/version.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/include/skylink/client/version.hpp @ONLY)
add_library(skylink_client_common STATIC
  src/gnuplot.cpp
  src/progress_bar.cpp
  src/mission_outputs.cpp
  src/output_files.cpp
  src/scenario_arg.cpp
  src/spawn.cpp
  src/stop_signals.cpp)
target_include_directories(skylink_client_common
  PUBLIC include ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(skylink_client_common
  PUBLIC skylink_core nlohmann_json::nlohmann_json spdlog::spdlog Threads::Threads
  PRIVATE skylink_warnings)
