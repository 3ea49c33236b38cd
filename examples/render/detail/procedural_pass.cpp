#include "detail/procedural_pass.hpp"

#include <utility>

namespace render::detail {

ProceduralPass::ProceduralPass(GlObject program, GLenum mode, GLsizei vertexCount)
    : program_(std::move(program)),
      vertexArray_(MakeVertexArray()),
      mode_(mode),
      vertexCount_(vertexCount) {}

void ProceduralPass::Draw() const {
  gl::UseProgram(program_.Get());
  gl::BindVertexArray(vertexArray_.Get());
  gl::DrawArrays(mode_, 0, vertexCount_);
}

}  // namespace render::detail
