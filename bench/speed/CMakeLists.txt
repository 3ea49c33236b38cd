# Speed benchmark against the peers of issue 5 (docs/performance.md): Boost.Odeint (headers, found
# in bench/CMakeLists.txt) and Bullet's soft body, both from Debian.
find_library(POINTMASS_BULLET_SOFTBODY BulletSoftBody-float64 REQUIRED)
find_library(POINTMASS_BULLET_DYNAMICS BulletDynamics-float64 REQUIRED)
find_library(POINTMASS_BULLET_COLLISION BulletCollision-float64 REQUIRED)
find_library(POINTMASS_BULLET_LINEARMATH LinearMath-float64 REQUIRED)
find_path(POINTMASS_BULLET_INCLUDE btBulletDynamicsCommon.h PATH_SUFFIXES bullet REQUIRED)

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
add_test(NAME speed_smoke COMMAND pointmass_speed --smoke)
add_test(NAME mesh_speed_smoke COMMAND pointmass_mesh_speed --smoke)
set_tests_properties(speed_smoke mesh_speed_smoke PROPERTIES TIMEOUT 120 LABELS benchmark)
