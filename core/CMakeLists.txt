# The model library: radio, power, mobility, learning and missions. It never includes a DDS header.
add_library(skylink_core STATIC)
target_include_directories(skylink_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(skylink_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE skylink_warnings yaml-cpp spdlog::spdlog nlohmann_json::nlohmann_json)
# The hot loops batch over cells with Eigen; let the compiler use this machine's vector units.
option(SKYLINK_NATIVE "Compile core for the build machine's CPU (-march=native)" ON)
if(SKYLINK_NATIVE)
  # GCC 12 reports a false -Wmaybe-uninitialized inside its own avx512fintrin.h when Eigen
  # uses AVX-512 (GCC bug 105593); it is not about our code.
  target_compile_options(skylink_core PUBLIC -march=native -Wno-maybe-uninitialized)
endif()

# Each module lists its own sources in src/<module>/CMakeLists.txt.
foreach(module common config network channel antenna link power mobility bandit mission radiomap handover)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
endforeach()
