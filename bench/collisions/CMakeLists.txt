# Collisions between points (issue 13): a granular pile of 10^3 to 10^6 balls (docs/performance.md).
pointmass_benchmark(pointmass_collisions collisions_bench.cpp)
add_test(NAME collisions_smoke COMMAND pointmass_collisions --smoke)
set_tests_properties(collisions_smoke PROPERTIES TIMEOUT 120 LABELS benchmark)
