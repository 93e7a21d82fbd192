# DDS types: C++ generated from skylink/*.idl by fastddsgen at build time, into the build tree.
# Nothing generated is committed. The generated code does not pass the project's warning set,
# so it is compiled without skylink_warnings and its include directory is marked SYSTEM.
find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

set(skylink_idl_files registration status kpi command)
set(skylink_idl_gen_root ${CMAKE_CURRENT_BINARY_DIR}/generated)
# Consumers include "skylink/<file>PubSubTypes.h"; the generated sources include each other
# by bare file name, which resolves in the same directory.
set(skylink_idl_gen_dir ${skylink_idl_gen_root}/skylink)
file(MAKE_DIRECTORY ${skylink_idl_gen_dir})

set(skylink_idl_sources)
foreach(name ${skylink_idl_files})
  set(idl ${CMAKE_CURRENT_SOURCE_DIR}/skylink/${name}.idl)
  set(outputs
    ${skylink_idl_gen_dir}/${name}.h
    ${skylink_idl_gen_dir}/${name}.cxx
    ${skylink_idl_gen_dir}/${name}PubSubTypes.h
    ${skylink_idl_gen_dir}/${name}PubSubTypes.cxx
    ${skylink_idl_gen_dir}/${name}TypeObject.h
    ${skylink_idl_gen_dir}/${name}TypeObject.cxx)
  # -typeobject: TypeObject code, registered by the PubSubType constructor; the SQL filter of
  #              a ContentFilteredTopic needs it.
  # -cs:         case-sensitive identifiers (fields such as mean_sinr_dB keep their case).
  # -replace:    overwrite the previous generation.
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${FASTDDSGEN_EXECUTABLE} -typeobject -cs -replace -d ${skylink_idl_gen_dir} ${idl}
    DEPENDS ${idl}
    COMMENT "fastddsgen ${name}.idl"
    VERBATIM)
  list(APPEND skylink_idl_sources ${outputs})
endforeach()

add_library(skylink_idl STATIC ${skylink_idl_sources})
target_include_directories(skylink_idl SYSTEM PUBLIC ${skylink_idl_gen_root})
target_link_libraries(skylink_idl PUBLIC fastcdr fastrtps)
