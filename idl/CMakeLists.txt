# DDS types: C++ generated from skylink/*.idl by fastddsgen at build time, into the build tree.
# Nothing generated is committed. The generated code does not pass the project's warning set,
# so it is compiled without skylink_warnings and its include directory is marked SYSTEM.
find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

set(skylink_idl_files registration status kpi command batch)
set(skylink_idl_gen_root ${CMAKE_CURRENT_BINARY_DIR}/generated)
# Consumers include "skylink/<file>PubSubTypes.h"; the generated sources include each other
# by bare file name, which resolves in the same directory.
set(skylink_idl_gen_dir ${skylink_idl_gen_root}/skylink)
file(MAKE_DIRECTORY ${skylink_idl_gen_dir})

set(skylink_idl_sources)
foreach(name ${skylink_idl_files})
  set(idl ${CMAKE_CURRENT_SOURCE_DIR}/skylink/${name}.idl)
  # batch.idl includes the per-UAV types it carries.
  set(included)
  if(name STREQUAL "batch")
    set(included ${CMAKE_CURRENT_SOURCE_DIR}/skylink/kpi.idl
                 ${CMAKE_CURRENT_SOURCE_DIR}/skylink/command.idl)
  endif()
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
  # fastddsgen also generates the files of every included IDL: batch.idl is generated into a
  # folder of its own and only its own files are copied, so that no two generations write the
  # same file (ninja runs them in parallel).
  set(out_dir ${skylink_idl_gen_dir})
  set(copy_own)
  if(included)
    set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/generated_${name})
    foreach(suffix .h .cxx PubSubTypes.h PubSubTypes.cxx TypeObject.h TypeObject.cxx)
      list(APPEND copy_own COMMAND ${CMAKE_COMMAND} -E copy
           ${out_dir}/${name}${suffix} ${skylink_idl_gen_dir}/${name}${suffix})
    endforeach()
  endif()
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
    COMMAND ${FASTDDSGEN_EXECUTABLE} -typeobject -cs -replace -I ${CMAKE_CURRENT_SOURCE_DIR}/skylink
            -d ${out_dir} ${idl}
    ${copy_own}
    DEPENDS ${idl} ${included}
    COMMENT "fastddsgen ${name}.idl"
    VERBATIM)
  list(APPEND skylink_idl_sources ${outputs})
endforeach()

add_library(skylink_idl STATIC ${skylink_idl_sources})
target_include_directories(skylink_idl SYSTEM PUBLIC ${skylink_idl_gen_root})
target_link_libraries(skylink_idl PUBLIC fastcdr fastrtps)
