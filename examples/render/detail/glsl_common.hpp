#pragma once
// Internal: not for users of the renderer.

namespace render::detail {

/// GLSL put before every shader: version line, the "Frame" block (FrameUniforms), the palette,
/// and the lighting and shadow functions that spheres and floor share.
extern const char* const kGlslCommon;

}  // namespace render::detail
