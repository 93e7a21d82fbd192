# The DDS edge shared by the service, the agents and the stress tool: topic names, the
# participant wrapper, QoS profiles and overrides, writer identity, and the translation
# between DDS and core types.
set(skylink_qos_xml ${PROJECT_SOURCE_DIR}/deploy/config/skylink_qos.xml)
# The profiles XML is compiled in as the default QoS; re-configure when it changes.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${skylink_qos_xml})
file(READ ${skylink_qos_xml} SKYLINK_QOS_XML)
configure_file(src/embedded_qos_xml.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_qos_xml.cpp @ONLY)

add_library(skylink_dds STATIC
  src/dds_logger.cpp
  src/domain_id.cpp
  src/kpi_sample_filter.cpp
  src/kpi_translation.cpp
  src/participant.cpp
  src/qos_profiles.cpp
  src/registration_translation.cpp
  src/return_code.cpp
  src/security.cpp
  src/status_translation.cpp
  src/uav_id_filter.cpp
  src/writer_identity.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_qos_xml.cpp)
target_include_directories(skylink_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(skylink_dds
  PUBLIC skylink_idl skylink_core fastrtps fastcdr spdlog::spdlog
  PRIVATE skylink_warnings OpenSSL::Crypto)

# The gettid cache (tidcache/include/skylink/tidcache/thread_id_cache.hpp): it interposes
# syscall(2), so it is an object library, in exactly the programs that link it by name and in
# nothing else that links skylink_dds.
add_library(skylink_tid_cache OBJECT tidcache/src/thread_id_cache.cpp)
target_include_directories(skylink_tid_cache PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tidcache/include)
target_link_libraries(skylink_tid_cache PUBLIC ${CMAKE_DL_LIBS} PRIVATE skylink_warnings)
