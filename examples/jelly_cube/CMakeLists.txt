# jelly_cube: the article's demo (and its rope and cloth) rendered off-screen to PNG.
find_package(CLI11 CONFIG REQUIRED)

# Everything but main(), so that the tests run the program's own code path.
add_library(jelly_cube_core STATIC scene.cpp picture.cpp program.cpp)
target_include_directories(jelly_cube_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(jelly_cube_core PUBLIC pointmass::pointmass pointmass_render
                                      PRIVATE CLI11::CLI11)
pointmass_strict_warnings(jelly_cube_core)

add_executable(jelly_cube main.cpp)
target_link_libraries(jelly_cube PRIVATE jelly_cube_core)
pointmass_strict_warnings(jelly_cube)

if(POINTMASS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
