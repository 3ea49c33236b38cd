# Unit tests: one GoogleTest executable per file, each registered with ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(pointmass_test_support INTERFACE)
target_include_directories(pointmass_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pointmass_test_support INTERFACE pointmass::pointmass GTest::gtest GTest::gtest_main)

# pointmass_add_test(name): builds tests/<name>.cpp and registers its tests.
function(pointmass_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE pointmass_test_support)
  pointmass_strict_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# One test a header (or concept), in the order of the layers of docs/architecture.md.
pointmass_add_test(integrators_test)
pointmass_add_test(forces_test)
pointmass_add_test(point_mass_test)
pointmass_add_test(point_set_test)
pointmass_add_test(pins_test)
pointmass_add_test(contact_test)
pointmass_add_test(stability_test)
pointmass_add_test(spring_layout_test)
pointmass_add_test(determinism_test)
pointmass_add_test(conservation_test)
pointmass_add_test(validation_test)
pointmass_add_test(scenes_test)

add_subdirectory(package)
pointmass_add_test(allocation_test)
target_sources(allocation_test PRIVATE support/counting_malloc.cpp)
pointmass_add_test(energy_ledger_test)

# The glossary names every public name of the headers.
pointmass_add_test(glossary_test)
target_compile_definitions(glossary_test PRIVATE POINTMASS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
