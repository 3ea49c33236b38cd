# Speed benchmark against the peers of issue 5 (docs/performance.md). Google Benchmark, Boost.Odeint
# (headers) and Bullet's soft body, all from Debian.
find_package(benchmark REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_library(POINTMASS_BULLET_SOFTBODY BulletSoftBody-float64 REQUIRED)
find_library(POINTMASS_BULLET_DYNAMICS BulletDynamics-float64 REQUIRED)
find_library(POINTMASS_BULLET_COLLISION BulletCollision-float64 REQUIRED)
find_library(POINTMASS_BULLET_LINEARMATH LinearMath-float64 REQUIRED)
find_path(POINTMASS_BULLET_INCLUDE btBulletDynamicsCommon.h PATH_SUFFIXES bullet REQUIRED)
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

pointmass_benchmark(pointmass_speed speed_bench.cpp bullet_peer.cpp
                    ${PROJECT_SOURCE_DIR}/tests/support/counting_malloc.cpp)
target_include_directories(pointmass_speed PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(pointmass_speed PRIVATE ${POINTMASS_BULLET_SOFTBODY}
  ${POINTMASS_BULLET_DYNAMICS} ${POINTMASS_BULLET_COLLISION} ${POINTMASS_BULLET_LINEARMATH})
# Bullet's headers warn under -Wpedantic/-Wshadow: include them as system headers. Debian's
# -float64 libraries need BT_USE_DOUBLE_PRECISION.
target_include_directories(pointmass_speed SYSTEM PRIVATE ${POINTMASS_BULLET_INCLUDE})
target_compile_definitions(pointmass_speed PRIVATE BT_USE_DOUBLE_PRECISION)

# The meshes users bring (issue 11): the lattice from coordinates, shuffled, tetrahedra, cloth.
pointmass_benchmark(pointmass_mesh_speed mesh_bench.cpp)

# CI's smoke runs: tiny sizes, every peer (every mesh's sweep) verified, token timings (< 30 s).
if(POINTMASS_BUILD_TESTS)
  add_test(NAME speed_smoke COMMAND pointmass_speed --smoke)
  add_test(NAME mesh_speed_smoke COMMAND pointmass_mesh_speed --smoke)
  set_tests_properties(speed_smoke mesh_speed_smoke PROPERTIES TIMEOUT 120 LABELS benchmark)
endif()
