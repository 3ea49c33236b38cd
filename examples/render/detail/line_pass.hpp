#pragma once
// Internal: not for users of the renderer. Lines, drawn as screen-aligned quads.

#include <vector>

#include "detail/gl_object.hpp"
#include "renderer.hpp"

namespace render::detail {

/// Core-profile GL drops wide lines, so each segment is one instanced quad that the vertex
/// shader widens to the wanted width in pixels; MSAA then smooths its edges.
class LinePass {
 public:
  LinePass();  ///< Compiles the program; throws std::runtime_error.
  void Upload(const std::vector<Line>& lines);
  void Draw() const;

 private:
  GlObject program_, instances_, vertexArray_;
  GLsizei instanceCount_ = 0;
};

}  // namespace render::detail
