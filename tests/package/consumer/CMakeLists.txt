# A game's build: consumes pointmass through find_package or add_subdirectory.
cmake_minimum_required(VERSION 3.21)
project(pointmass_consumer LANGUAGES CXX)
set(POINTMASS_CONSUME "find_package" CACHE STRING "find_package or add_subdirectory")
if(POINTMASS_CONSUME STREQUAL "find_package")
  find_package(pointmass 0.1 REQUIRED)
else()
  add_subdirectory(${POINTMASS_SOURCE} pointmass)
endif()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pointmass::pointmass)
# -Wsign-conversion, which the headers do not meet yet (issue 14), checks that they reach the
# consumer as system headers both ways (installed, and as a subproject).
target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Wsign-conversion -Werror)
