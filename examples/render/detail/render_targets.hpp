#pragma once
// Internal: not for users of the renderer. Where a frame is drawn and how it is read back.

#include <cstdint>
#include <vector>

#include "detail/gl_object.hpp"

namespace render::detail {

/// A multisampled sRGB colour + depth framebuffer to draw into, resolved by a blit into a
/// single-sample sRGB framebuffer to read from. sRGB storage means shading, blending and the
/// MSAA resolve all happen in linear light while the bytes read back are sRGB-encoded.
class RenderTargets {
 public:
  /// samples <= 1 draws without multisampling. Throws std::runtime_error if the driver
  /// cannot build either framebuffer.
  RenderTargets(int width, int height, int samples);

  void BindForDrawing() const;
  /// Resolves the samples and reads the pixels: RGBA8, sRGB, rows bottom-up as GL stores them.
  void ResolveAndRead(std::vector<std::uint8_t>& rgba) const;
  /// Resolves the samples and copies them, bytes as they are (sRGB-encoded), to the lower left
  /// corner of `framebuffer` (0: the default framebuffer of a window), then binds it.
  void ResolveInto(GLuint framebuffer) const;

 private:
  void Resolve() const;  // Multisampled into single-sample, in linear light.

  int width_, height_;
  GlObject drawColor_, drawDepth_, drawFramebuffer_, readColor_, readFramebuffer_;
};

}  // namespace render::detail
