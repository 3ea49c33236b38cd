#pragma once
// Internal: not for users of the renderer.

namespace render::detail {

/// GLSL put before every shader: version line, the "Frame" block (FrameUniforms), the palette
/// and the ambient and sky colours.
extern const char* const kGlslCommon;

/// GLSL put between kGlslCommon and every fragment shader: the soft shadow lookup.
extern const char* const kGlslFragmentCommon;

}  // namespace render::detail
