# Renderer of the examples: scene in, image out. pointmass_render_gl holds the passes, which draw
# into whatever OpenGL context is current (the viewer's window: ContextRenderer); pointmass_render
# adds the off-screen context (OSMesa: Renderer) of the PNG path.
find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()

add_library(pointmass_render_gl STATIC
  context_renderer.cpp
  frame_box.cpp
  png_writer.cpp
  view_ray.cpp
  detail/frame_painter.cpp
  detail/frame_uniforms.cpp
  detail/gl_functions.cpp
  detail/glsl_common.cpp
  detail/light_frustum.cpp
  detail/line_pass.cpp
  detail/mesh_pass.cpp
  detail/procedural_pass.cpp
  detail/render_targets.cpp
  detail/shader_program.cpp
  detail/shadow_map.cpp
  detail/sky_pass.cpp
  detail/floor_pass.cpp
  detail/sphere_pass.cpp
  detail/view_math.cpp)
target_compile_features(pointmass_render_gl PUBLIC cxx_std_17)
target_include_directories(pointmass_render_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# No GL library: every entry point is a pointer from the context's loader (gl_functions.hpp).
target_link_libraries(pointmass_render_gl PUBLIC Eigen3::Eigen PRIVATE PNG::PNG)
pointmass_strict_warnings(pointmass_render_gl)

# OSMesa only, never also libGL / OpenGL::GL: with both, gl* calls can reach GLVND's dispatcher,
# which has no context under OSMesa, and every image comes out black.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(pointmass_render STATIC renderer.cpp detail/osmesa_context.cpp)
target_link_libraries(pointmass_render PUBLIC pointmass_render_gl PRIVATE PkgConfig::OSMESA)
pointmass_strict_warnings(pointmass_render)

if(POINTMASS_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(render_test render_test.cpp)
  # The test decodes the PNG back itself, so it links libpng directly too.
  target_link_libraries(render_test PRIVATE pointmass_render PNG::PNG GTest::gtest_main)
  pointmass_strict_warnings(render_test)
  # OSMesa keeps a few hundred bytes per context that LeakSanitizer reports; lsan.supp names
  # only Mesa's and LLVM's libraries, so leaks of ours still fail a sanitizer build.
  gtest_discover_tests(render_test
    PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp"
    DISCOVERY_MODE PRE_TEST)
endif()
