#pragma once
// Internal: not for users of the renderer. Spheres, drawn as instances of one icosphere.

#include "detail/gl_object.hpp"
#include "renderer.hpp"

#include <vector>

namespace render::detail {

class SpherePass {
 public:
  SpherePass();  ///< Compiles the programs and uploads the mesh; throws std::runtime_error.

  /// Copies the spheres' centres, radii and colours to the instance buffer for this frame.
  void Upload(const std::vector<Sphere>& spheres);
  /// Lit and shadowed, into the bound colour + depth framebuffer.
  void DrawLit() const;
  /// Depth only, into the bound shadow map.
  void DrawDepth() const;

 private:
  void Draw(GLuint program) const;

  GlObject litProgram_, depthProgram_;
  GlObject meshVertices_, meshIndices_, instances_, vertexArray_;
  GLsizei indexCount_ = 0, instanceCount_ = 0;
};

}  // namespace render::detail
