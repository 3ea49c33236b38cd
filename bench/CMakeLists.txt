# Benchmarks: energy drift and accuracy (energy_drift/), speed against peers (speed/), stiff
# springs at a frame step (stiff/), collisions between points (collisions/).
# Google Benchmark, Boost's headers (Odeint) and threads, for the timed benchmarks.
find_package(benchmark REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)

option(POINTMASS_BENCH_NATIVE "Compile the speed benchmark for this machine's CPU (-march=native)" ON)

# A benchmark: the library, Google Benchmark, Boost's headers and threads, built for this CPU.
function(pointmass_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pointmass::pointmass benchmark::benchmark Boost::headers
    Threads::Threads)
  if(POINTMASS_BENCH_NATIVE)
    target_compile_options(${name} PRIVATE -march=native)
  endif()
  pointmass_strict_warnings(${name})
  # GCC 12's own AVX-512 intrinsics (_mm512_undefined_pd, reached through Eigen's packets) trip
  # -Wuninitialized falsely; after the strict flags so that they win.
  if(POINTMASS_BENCH_NATIVE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${name} PRIVATE -Wno-uninitialized -Wno-maybe-uninitialized)
  endif()
endfunction()

add_subdirectory(energy_drift)
add_subdirectory(speed)
add_subdirectory(stiff)
add_subdirectory(collisions)
