# Examples. The hello example needs only the library; the rendered scenes need OSMesa and libpng.
add_executable(hello hello.cpp)
target_link_libraries(hello PRIVATE pointmass::pointmass)
pointmass_strict_warnings(hello)
