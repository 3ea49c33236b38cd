#pragma once
// Internal: not for users of the renderer. The depth texture the spheres' shadows come from.

#include "detail/gl_object.hpp"

namespace render::detail {

class ShadowMap {
 public:
  explicit ShadowMap(int size);  ///< size x size texels; throws std::runtime_error.

  /// Binds the map as the depth target, sets the viewport and clears it to "nothing here".
  void BeginDrawing() const;
  /// Binds the map to both shadow units: with hardware depth comparison, and as raw depths.
  void BindForSampling() const;
  int Size() const { return size_; }

 private:
  int size_;
  GlObject texture_, framebuffer_;
  GlObject rawDepthSampler_;  // Overrides the texture's comparison mode on the raw unit.
};

}  // namespace render::detail
