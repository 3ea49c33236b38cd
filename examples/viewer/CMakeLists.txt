# viewer: the scenes of jelly_cube in a window (GLFW), with a Dear ImGui panel, drawn by the
# renderer's passes (pointmass_render_gl) into the window's context: no OSMesa in this process.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # Debian's, with its GLFW and GL3 backends
find_package(CLI11 CONFIG REQUIRED)

add_executable(viewer main.cpp app.cpp orbit_camera.cpp)
# libimgui.a's backends call GLFW, so GLFW comes after it.
target_link_libraries(viewer PRIVATE jelly_scene pointmass_render_gl CLI11::CLI11 PkgConfig::IMGUI
                                     PkgConfig::GLFW3 ${CMAKE_DL_LIBS})
pointmass_strict_warnings(viewer)

if(POINTMASS_BUILD_TESTS)
  find_package(PNG REQUIRED)
  add_executable(viewer_probe tests/probe.cpp)
  target_link_libraries(viewer_probe PRIVATE PNG::PNG)
  pointmass_strict_warnings(viewer_probe)
  # Without a display the viewer must say so and fail, not crash or hang.
  add_test(NAME viewer.no_display
           COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
                   $<TARGET_FILE:viewer>)
  set_tests_properties(viewer.no_display PROPERTIES WILL_FAIL TRUE)
  add_test(NAME viewer.no_display_message
           COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
                   $<TARGET_FILE:viewer> --exit-after-frames 1)
  set_tests_properties(viewer.no_display_message PROPERTIES
                       PASS_REGULAR_EXPRESSION "cannot open a window.*DISPLAY is not set")
  # A press, a drag and a release under Xvfb, driven by xdotool (docs/viewer.md).
  find_program(XVFB_RUN xvfb-run REQUIRED)
  find_program(XDOTOOL xdotool REQUIRED)
  add_test(NAME viewer.drag
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24"
                   bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/drag_test.sh $<TARGET_FILE:viewer>
                   $<TARGET_FILE:viewer_probe> ${CMAKE_CURRENT_BINARY_DIR}/drag_test)
  set_tests_properties(viewer.drag PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endif()
