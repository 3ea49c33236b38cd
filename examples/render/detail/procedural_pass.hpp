#pragma once
// Internal: not for users of the renderer. Passes whose few vertices the vertex shader makes
// up from gl_VertexID, so they need no vertex buffer: the background and the floor.

#include "detail/gl_object.hpp"

namespace render::detail {

class ProceduralPass {
 public:
  ProceduralPass(GlObject program, GLenum mode, GLsizei vertexCount);
  void Draw() const;

 private:
  GlObject program_;
  GlObject vertexArray_;  // Empty, but a core profile draws nothing without one bound.
  GLenum mode_;
  GLsizei vertexCount_;
};

/// Background: one triangle covering the view on the far plane, coloured by each pixel's view
/// ray (SkyColor). Drawn last with depth test GL_LEQUAL, it shades only the uncovered pixels.
ProceduralPass MakeSkyPass();

/// Floor: a quad on y = floorHeight with a filtered checker, lit and shadowed, fading into
/// the horizon colour with distance.
ProceduralPass MakeFloorPass();

}  // namespace render::detail
