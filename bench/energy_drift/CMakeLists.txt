# Energy drift, accuracy and stability of every algorithm (issue 4). See docs/benchmarks.md.
add_executable(energy_drift main.cpp)
target_link_libraries(energy_drift PRIVATE pointmass::pointmass)
# The closed forms of theory.hpp are shared with the tests.
target_include_directories(energy_drift PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
pointmass_strict_warnings(energy_drift)

# CI: the quick mode checks its own summary against the theory bounds and exits non-zero when one
# is violated.
add_test(NAME energy_drift_quick
         COMMAND energy_drift --quick --out ${CMAKE_CURRENT_BINARY_DIR}/quick)
set_tests_properties(energy_drift_quick PROPERTIES TIMEOUT 120 LABELS benchmark)

# The one command for docs/benchmarks.md: full run, then the plots and the tables spliced into the
# docs. Debian's matplotlib lives under /usr/bin/python3, not under a virtualenv's python3.
set(POINTMASS_PLOT_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with matplotlib for the plots")
add_custom_target(energy_drift_report
  COMMAND energy_drift --allow-failures --out ${CMAKE_CURRENT_BINARY_DIR}/full
  COMMAND ${POINTMASS_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plot_energy_drift.py
          --results ${CMAKE_CURRENT_BINARY_DIR}/full
          --images ${PROJECT_SOURCE_DIR}/docs/images/energy_drift
          --docs ${PROJECT_SOURCE_DIR}/docs/benchmarks.md
  DEPENDS energy_drift
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Energy drift: full run, plots and tables for docs/benchmarks.md"
  VERBATIM USES_TERMINAL)
