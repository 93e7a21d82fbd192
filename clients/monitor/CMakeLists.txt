# skylink-monitor: a read-only participant that watches the fleet (docs/monitor.md). The
# fleet view and the table are a library, testable without DDS traffic.
# The web page's files are compiled in (web_assets.hpp); re-configure when one changes.
set(skylink_web_dir ${CMAKE_CURRENT_SOURCE_DIR}/web)
foreach(asset index.html app.js style.css)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${skylink_web_dir}/${asset})
endforeach()
file(READ ${skylink_web_dir}/index.html SKYLINK_WEB_INDEX)
file(READ ${skylink_web_dir}/app.js SKYLINK_WEB_APP)
file(READ ${skylink_web_dir}/style.css SKYLINK_WEB_STYLE)
configure_file(src/web_assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp @ONLY)

find_package(civetweb REQUIRED)

add_library(skylink_monitor STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
  src/coverage_layer.cpp
  src/echo_command.cpp
  src/endpoint_census.cpp
  src/fleet_subscriber.cpp
  src/fleet_view.cpp
  src/http_server.cpp
  src/hz_command.cpp
  src/kpi_format.cpp
  src/list_command.cpp
  src/monitor_options.cpp
  src/monitor_session.cpp
  src/serve_command.cpp
  src/top_command.cpp
  src/top_table.cpp
  src/web_api.cpp)
target_include_directories(skylink_monitor PUBLIC include)
# skylink_agent for the DDS Security options the agents and the monitor share.
target_link_libraries(skylink_monitor
  PUBLIC skylink_dds skylink_agent skylink_client_common CLI11::CLI11
         nlohmann_json::nlohmann_json spdlog::spdlog Threads::Threads
  PRIVATE civetweb::civetweb skylink_warnings)

add_executable(skylink-monitor main.cpp)
target_link_libraries(skylink-monitor PRIVATE skylink_monitor skylink_warnings)
