# Examples. The hello example needs only the library; the rendered scenes need OSMesa and libpng.
add_executable(hello hello.cpp)
target_link_libraries(hello PRIVATE pointmass::pointmass)
pointmass_strict_warnings(hello)

add_subdirectory(render)      # pointmass_render: scene in, image out (OSMesa, libpng)
add_subdirectory(jelly_cube)  # jelly_cube: cube, rope and cloth to PNG, PNG sequence, MP4, GIF
