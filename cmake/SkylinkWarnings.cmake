# Warnings for every Skylink target; SKYLINK_WERROR (on in CI) turns them into errors.
add_library(skylink_warnings INTERFACE)
target_compile_options(skylink_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                  -Wno-sign-conversion)
if(SKYLINK_WERROR)
  target_compile_options(skylink_warnings INTERFACE -Werror)
endif()
