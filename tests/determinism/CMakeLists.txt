# The determinism mode's test (docs/determinism.md): a game's build of hash_scene.cpp, consuming
# pointmass through add_subdirectory with POINTMASS_DETERMINISTIC as it chooses. Configured with
# the flags to compare in CMAKE_CXX_FLAGS (and no build type) by scripts/determinism.sh.
cmake_minimum_required(VERSION 3.21)
project(pointmass_determinism LANGUAGES CXX)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. pointmass)
add_executable(hash_scene hash_scene.cpp)
target_link_libraries(hash_scene PRIVATE pointmass::pointmass)
target_compile_options(hash_scene PRIVATE -Wall -Wextra -Wpedantic -Werror)
# GCC 12's own AVX-512 intrinsics (reached through Eigen's packets under -march=native) trip
# -Wmaybe-uninitialized falsely, as in bench/speed.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(hash_scene PRIVATE -Wno-uninitialized -Wno-maybe-uninitialized)
endif()
