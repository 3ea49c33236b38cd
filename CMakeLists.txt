# 3.18 for file(CONFIGURE); PROJECT_IS_TOP_LEVEL (3.21) is computed below for older ones. The
# presets (CMakePresets.json, version 3) need 3.21 to be read; the build itself does not.
cmake_minimum_required(VERSION 3.18)
project(pointmass VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only C++17 integrators of Newton's equation for point masses in games")

# Whether pointmass is the project being built, or a subproject of a game's (add_subdirectory,
# FetchContent); PROJECT_IS_TOP_LEVEL itself is CMake 3.21's.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(pointmass_top_level ON)
else()
  set(pointmass_top_level OFF)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)  # the set's opt-in thread pool (std::thread)

add_library(pointmass INTERFACE)
add_library(pointmass::pointmass ALIAS pointmass)
target_compile_features(pointmass INTERFACE cxx_std_17)
# A game that adds pointmass as a subproject (add_subdirectory, FetchContent) sees its headers as
# system headers, as an installed consumer does, so that the game's own warning flags stay off
# them; pointmass's own build does not, so that its -Werror builds check the headers.
if(pointmass_top_level)
  set(pointmass_system "")
else()
  set(pointmass_system SYSTEM)
endif()
target_include_directories(pointmass ${pointmass_system} INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pointmass INTERFACE Eigen3::Eigen Threads::Threads)

# The determinism mode (docs/determinism.md): the same bits from every build of a scene. Given to
# every consumer of the target: the macro, and no contraction of a * b + c into an FMA.
option(POINTMASS_DETERMINISTIC "Same bits across compilers' flag sets and CPUs (docs/determinism.md)" OFF)
if(POINTMASS_DETERMINISTIC)
  target_compile_definitions(pointmass INTERFACE POINTMASS_DETERMINISTIC)
  target_compile_options(pointmass INTERFACE
    $<$<OR:$<CXX_COMPILER_ID:GNU>,$<CXX_COMPILER_ID:Clang>,$<CXX_COMPILER_ID:AppleClang>>:-ffp-contract=off>)
endif()

# pointmass::instances (docs/compile_time.md): the four (float, double) x (2-D, 3-D) set
# configurations compiled once, one TU each, with this build's flags; whoever links it gets
# POINTMASS_EXTERN_TEMPLATES and compiles none of the step's code itself. Built only when linked.
foreach(config IN ITEMS float_2 float_3 double_2 double_3)
  string(REPLACE "_" ", " arguments ${config})
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/instances/${config}.cpp
       CONTENT "#include <pointmass/pointmass.hpp>\nPOINTMASS_INSTANTIATE(${arguments});\n")
  list(APPEND instance_sources ${CMAKE_CURRENT_BINARY_DIR}/instances/${config}.cpp)
endforeach()
add_library(pointmass_instances STATIC EXCLUDE_FROM_ALL ${instance_sources})
add_library(pointmass::instances ALIAS pointmass_instances)
target_link_libraries(pointmass_instances PUBLIC pointmass::pointmass)
target_compile_definitions(pointmass_instances PUBLIC POINTMASS_EXTERN_TEMPLATES)

option(POINTMASS_BUILD_TESTS "Build the GoogleTest suite" ${pointmass_top_level})
option(POINTMASS_BUILD_EXAMPLES "Build the examples (the jelly cube needs OSMesa and libpng)" ${pointmass_top_level})
option(POINTMASS_BUILD_BENCHMARKS "Build the benchmarks" ${pointmass_top_level})
option(POINTMASS_WARNINGS_AS_ERRORS "Treat warnings as errors in the project's own targets" OFF)
option(POINTMASS_INSTALL "Generate the install target" ${pointmass_top_level})

if(pointmass_top_level OR POINTMASS_BUILD_TESTS OR POINTMASS_BUILD_EXAMPLES OR POINTMASS_BUILD_BENCHMARKS)
  include(cmake/PointmassWarnings.cmake)
endif()
# In pointmass's own build the instances compile every non-template member of the four
# configurations under an engine's strict flags (with -Werror in CI): the headers' check.
if(pointmass_top_level)
  pointmass_engine_warnings(pointmass_instances)
endif()

if(POINTMASS_INSTALL)
  install(TARGETS pointmass EXPORT pointmassTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set(config_dir ${CMAKE_INSTALL_DATADIR}/pointmass/cmake)
  install(EXPORT pointmassTargets NAMESPACE pointmass:: DESTINATION ${config_dir})
  configure_package_config_file(cmake/pointmassConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/pointmassConfig.cmake INSTALL_DESTINATION ${config_dir})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pointmassConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pointmassConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/pointmassConfigVersion.cmake DESTINATION ${config_dir})
endif()

# The examples and the benchmarks register tests of their own (their smoke runs).
if(POINTMASS_BUILD_TESTS OR POINTMASS_BUILD_EXAMPLES OR POINTMASS_BUILD_BENCHMARKS)
  enable_testing()
endif()
if(POINTMASS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
# fuzz/: the replay of the committed fuzz inputs is a test; the libFuzzer harness is opt-in.
option(POINTMASS_BUILD_FUZZERS "Build the libFuzzer harness (clang with -fsanitize=fuzzer)" OFF)
if(POINTMASS_BUILD_TESTS OR POINTMASS_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(POINTMASS_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(POINTMASS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
