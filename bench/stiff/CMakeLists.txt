# Stiff springs at a game's frame rate (issue 12): velocity Verlet at its stable step against
# implicit Euler at 1/60 s and 1/120 s, for the cube and the cloth as k grows (docs/benchmarks.md).
pointmass_benchmark(pointmass_stiff stiff_bench.cpp)

add_test(NAME stiff_smoke COMMAND pointmass_stiff --smoke)
set_tests_properties(stiff_smoke PROPERTIES TIMEOUT 120 LABELS benchmark)
