#pragma once
// Internal: not for users of the renderer. Compiling and linking GLSL programs.

#include "detail/gl_object.hpp"

#include <string>

namespace render::detail {

/// Uniform block binding point of the per-frame constants (FrameUniforms), shared by all passes.
constexpr GLuint kFrameBlockBinding = 0;
/// Texture unit of the shadow map, shared by all passes that receive shadows.
constexpr GLint kShadowMapUnit = 0;

/// Compiles a vertex and a fragment shader, each prefixed with the common GLSL (version line,
/// frame block, lighting functions), links them, and wires the frame block and shadow sampler.
/// name labels error messages. Throws std::runtime_error carrying the GLSL compile or link log.
GlObject MakeProgram(const char* name, const std::string& vertexBody,
                     const std::string& fragmentBody);

}  // namespace render::detail
