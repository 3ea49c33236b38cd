# jelly_cube: the article's demo (and its rope and cloth) rendered off-screen to PNG.
find_package(CLI11 CONFIG REQUIRED)

# The scenes and their frames, shared with the viewer (which draws them in a window, not OSMesa).
add_library(jelly_scene STATIC scene.cpp picture.cpp)
target_include_directories(jelly_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(jelly_scene PUBLIC pointmass::pointmass pointmass_render_gl)
pointmass_strict_warnings(jelly_scene)

# Everything but main(), so that the tests run the program's own code path.
add_library(jelly_cube_core STATIC program.cpp)
target_link_libraries(jelly_cube_core PUBLIC jelly_scene pointmass_render PRIVATE CLI11::CLI11)
pointmass_strict_warnings(jelly_cube_core)

add_executable(jelly_cube main.cpp)
target_link_libraries(jelly_cube PRIVATE jelly_cube_core)
pointmass_strict_warnings(jelly_cube)

if(POINTMASS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
