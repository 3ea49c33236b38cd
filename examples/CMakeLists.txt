# Examples. The hello example needs only the library; the rendered scenes need OSMesa and libpng.
add_executable(hello hello.cpp)
target_link_libraries(hello PRIVATE pointmass::pointmass)
pointmass_strict_warnings(hello)

add_subdirectory(render)      # pointmass_render: scene in, image out (OSMesa, libpng)
add_subdirectory(jelly_cube)  # jelly_cube: cube, rope and cloth to PNG, PNG sequence, MP4, GIF
add_subdirectory(viewer)      # viewer: the same scenes live in a window (GLFW, Dear ImGui)

# The frame loop of docs/game_loop.md; run as a test: it checks what it prints. It and job_system
# link the set compiled once, as a game of many TUs would (docs/compile_time.md); hello stays
# header-only.
add_executable(game_loop game_loop.cpp)
target_link_libraries(game_loop PRIVATE pointmass::instances)
pointmass_strict_warnings(game_loop)
add_test(NAME example.game_loop COMMAND game_loop)

# The engine's job system runs the set's parallel sweeps (docs/thread_safety.md); run as a test:
# it fails unless the bits equal the built-in pool's and one thread's.
add_executable(job_system job_system.cpp)
target_link_libraries(job_system PRIVATE pointmass::instances)
pointmass_strict_warnings(job_system)
add_test(NAME example.job_system COMMAND job_system)
