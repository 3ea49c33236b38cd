#pragma once
// Internal: not for users of the renderer. One frame's passes, drawn into the GL context current
// now, whoever made it: OSMesa's (Renderer) or a window's (ContextRenderer).

#include <cstdint>
#include <vector>

#include "detail/gl_object.hpp"
#include "detail/light_frustum.hpp"
#include "detail/line_pass.hpp"
#include "detail/mesh_pass.hpp"
#include "detail/procedural_pass.hpp"
#include "detail/render_targets.hpp"
#include "detail/shadow_map.hpp"
#include "detail/sphere_pass.hpp"
#include "renderer.hpp"

namespace render::detail {

/// Every GL object of a frame of one size: its targets, the shadow map, the passes. Must be
/// destroyed while its context is current.
class FramePainter {
 public:
  /// Throws std::runtime_error on a size or sample count the driver refuses, or a shader error.
  FramePainter(int width, int height, int msaaSamples);

  /// A shadow pass from the light, then spheres, floor, lines and background into the
  /// multisampled sRGB target (RenderTargets). The scene must have passed RequireScene.
  void Paint(const Scene& scene);
  /// Resolves the samples and reads the pixels: top-down RGBA, alpha opaque.
  Image Read();
  /// Resolves the samples into the context's default framebuffer (a window's back buffer).
  void Present() const;

  int Width() const { return width_; }
  int Height() const { return height_; }
  int Samples() const { return samples_; }

 private:
  void Upload(const Scene& scene, const LightFrustum& light);
  void DrawShadowMap(bool anyCaster);
  void DrawView(const Scene& scene);

  int width_, height_, samples_;
  RenderTargets targets_;
  ShadowMap shadowMap_;
  SpherePass spheres_;
  LinePass lines_;
  MeshPass meshes_;
  ProceduralPass sky_, floor_;
  GlObject frameBlock_;
  std::vector<std::uint8_t> pixels_;  // Kept between frames to avoid reallocating.
};

/// Throws std::invalid_argument naming what makes the scene undrawable (a degenerate camera, a
/// non-finite light, a non-positive tile or line width, a mesh whose triangles, normals or
/// opacity do not fit it).
void RequireScene(const Scene& scene);

/// GL keeps rows bottom-up; images are top-down, with alpha opaque.
Image FlipRows(const std::vector<std::uint8_t>& bottomUp, int width, int height);

/// Throws std::runtime_error unless the current context is OpenGL 3.3 or later.
void RequireGl33();

}  // namespace render::detail
