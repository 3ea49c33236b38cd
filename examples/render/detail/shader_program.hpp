#pragma once
// Internal: not for users of the renderer. Compiling and linking GLSL programs.

#include <string>

#include "detail/gl_object.hpp"

namespace render::detail {

/// Uniform block binding point of the per-frame constants (FrameUniforms), shared by all passes.
constexpr GLuint kFrameBlockBinding = 0;
/// Texture units of the shadow map, shared by all passes that receive shadows: once with
/// hardware depth comparison (filtering), once as plain depths (the blocker search).
constexpr GLint kShadowMapUnit = 0;
constexpr GLint kShadowDepthUnit = 1;

/// Compiles a vertex and a fragment shader, each prefixed with the common GLSL (version line,
/// frame block, lighting; shadows for the fragment stage), links them, and wires the frame block
/// and shadow sampler. name labels error messages. Throws std::runtime_error carrying the GLSL
/// compile or link log.
GlObject MakeProgram(const char* name, const std::string& vertexBody,
                     const std::string& fragmentBody);

}  // namespace render::detail
