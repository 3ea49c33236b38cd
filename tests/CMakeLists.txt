# Unit tests: one source a header (or concept), in the order of the layers of
# docs/architecture.md, built into one executable in unity batches of 8 sources. The tests link
# pointmass::instances (docs/compile_time.md): the set's step is compiled once for all of them,
# where each TU that stepped a set compiled it again (the test command's time was mostly that).
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(pointmass_test_headers INTERFACE)
target_include_directories(pointmass_test_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pointmass_test_headers INTERFACE pointmass::pointmass GTest::gtest GTest::gtest_main)
add_library(pointmass_test_support INTERFACE)
target_link_libraries(pointmass_test_support INTERFACE pointmass_test_headers pointmass::instances)
# A test's own code at -O1 in a Release build: it is assertions around calls into the instances,
# which are compiled at the build's -O3; -O3 on the unit tests took half the test command's
# compile time. Not for the tests of flags (engine_flags_test, fast_math_test).
function(pointmass_test_code_at_o1 target)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>)
endfunction()

add_executable(pointmass_tests
  integrators_test.cpp forces_test.cpp point_mass_test.cpp point_set_test.cpp pins_test.cpp
  contact_test.cpp point_collisions_test.cpp topology_test.cpp fixed_step_test.cpp stability_test.cpp
  spring_layout_test.cpp determinism_test.cpp conservation_test.cpp validation_test.cpp
  scenes_test.cpp energy_ledger_test.cpp snapshot_test.cpp implicit_euler_test.cpp)
set_target_properties(pointmass_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
target_link_libraries(pointmass_tests PRIVATE pointmass_test_support)
pointmass_test_code_at_o1(pointmass_tests)
pointmass_strict_warnings(pointmass_tests)
gtest_discover_tests(pointmass_tests DISCOVERY_TIMEOUT 120)

# No heap allocation inside a step: its own executable, as it replaces malloc.
add_executable(allocation_test allocation_test.cpp support/counting_malloc.cpp)
target_link_libraries(allocation_test PRIVATE pointmass_test_support)
pointmass_test_code_at_o1(allocation_test)
pointmass_strict_warnings(allocation_test)
gtest_discover_tests(allocation_test DISCOVERY_TIMEOUT 60)

# The glossary names every public name of the headers.
add_executable(glossary_test glossary_test.cpp)
target_link_libraries(glossary_test PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(glossary_test PRIVATE POINTMASS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pointmass_strict_warnings(glossary_test)
# GCC 12 under the sanitizer presets' -O1 warns falsely inside libstdc++'s <regex> (std::function in
# its NFA states); after the strict flags so that it wins.
target_compile_options(glossary_test PRIVATE -Wno-maybe-uninitialized)
gtest_discover_tests(glossary_test)

add_subdirectory(package)

# The headers under an engine's strict flags, in every configuration (the set's members are in
# pointmass::instances, compiled under the same flags).
add_executable(engine_flags_test engine_flags_test.cpp)
target_link_libraries(engine_flags_test PRIVATE pointmass_test_support)
pointmass_engine_warnings(engine_flags_test)
gtest_discover_tests(engine_flags_test)

# The headers under <windows.h>'s min and max macros: its own executable, as the macros must not
# reach the other tests.
add_executable(minmax_macros_test minmax_macros_test.cpp)
target_link_libraries(minmax_macros_test PRIVATE pointmass_test_support)
pointmass_strict_warnings(minmax_macros_test)
gtest_discover_tests(minmax_macros_test)

# The checks of non-finite values under -ffast-math, as an engine may build: header-only, so that
# the library's code is compiled with the flag.
add_executable(fast_math_test fast_math_test.cpp)
target_link_libraries(fast_math_test PRIVATE pointmass_test_headers)
target_compile_options(fast_math_test PRIVATE -ffast-math)
pointmass_strict_warnings(fast_math_test)
gtest_discover_tests(fast_math_test)

# Concurrency (docs/thread_safety.md): const queries from several threads, sets stepped on several
# threads, user callbacks under the pool. Its own executable, so that the tsan preset builds only
# it and threaded_tests (below) and runs them under ThreadSanitizer.
add_executable(concurrency_test concurrency_test.cpp)
target_link_libraries(concurrency_test PRIVATE pointmass_test_support)
pointmass_test_code_at_o1(concurrency_test)
target_compile_definitions(concurrency_test PRIVATE POINTMASS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pointmass_strict_warnings(concurrency_test)
gtest_discover_tests(concurrency_test DISCOVERY_TIMEOUT 60)

# Under ThreadSanitizer (preset tsan) the threaded tests of pointmass_tests, determinism_test.cpp
# (ThreadTest: 1, 2 and 3 threads give the same bits), in an executable of their own: building
# the whole suite with -fsanitize=thread would take most of CI's time for tests the preset
# does not run.
# allocation_test replaces malloc and pthread_create, which ThreadSanitizer's runtime intercepts:
# built so, it crashes when its tests are listed, so a plain build of everything leaves it out.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=thread")
  add_executable(threaded_tests determinism_test.cpp)
  target_link_libraries(threaded_tests PRIVATE pointmass_test_support)
  pointmass_strict_warnings(threaded_tests)
  gtest_discover_tests(threaded_tests TEST_PREFIX "threaded." DISCOVERY_TIMEOUT 60)
  set_target_properties(allocation_test PROPERTIES EXCLUDE_FROM_ALL ON)
endif()

# Implicit Euler's tests built for this CPU (preset native, -march=native: FMA contractions where
# it has them), header-only so that the library's code gets the flag. A jelly cube landing at
# 10^4 N/m gained 200 times its energy only when so built (docs/physics.md); the test command's
# portable build never sees such a bug.
if(CMAKE_CXX_FLAGS MATCHES "-march=native")
  add_executable(implicit_euler_native_test implicit_euler_test.cpp)
  target_link_libraries(implicit_euler_native_test PRIVATE pointmass_test_headers)
  pointmass_strict_warnings(implicit_euler_native_test)
  # GCC 12's own AVX-512 intrinsics trip -Wmaybe-uninitialized falsely, as in bench/speed.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(implicit_euler_native_test PRIVATE -Wno-uninitialized
                           -Wno-maybe-uninitialized)
  endif()
  gtest_discover_tests(implicit_euler_native_test TEST_PREFIX "native." DISCOVERY_TIMEOUT 60)
endif()
