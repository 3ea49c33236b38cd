#pragma once
// Internal: not for users of the renderer. Spheres, drawn as ray-cast impostors.

#include <vector>

#include "detail/gl_object.hpp"
#include "renderer.hpp"

namespace render::detail {

/// Each sphere is one quad facing the eye (or the light) whose fragment shader intersects the
/// view ray with the exact sphere and writes its depth. Against a tessellated mesh this keeps
/// silhouettes round at any size and costs two triangles per sphere instead of a thousand,
/// which on llvmpipe is the difference between a jelly cube and a cloth at interactive speed.
/// Edges are anti-aliased by writing the analytic pixel coverage as alpha-to-coverage.
class SpherePass {
 public:
  SpherePass();  ///< Compiles the programs; throws std::runtime_error.

  /// Copies the spheres' centres, radii and colours to the instance buffer for this frame.
  void Upload(const std::vector<Sphere>& spheres);
  /// Lit and shadowed, into the bound colour + depth framebuffer.
  void DrawLit() const;
  /// Depth only, into the bound shadow map.
  void DrawDepth() const;

 private:
  void Draw(GLuint program) const;

  GlObject litProgram_, depthProgram_;
  GlObject instances_, vertexArray_;
  GLsizei instanceCount_ = 0;
};

}  // namespace render::detail
