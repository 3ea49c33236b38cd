#pragma once
// Internal: not for users of the renderer. Fitting the shadow map's orthographic frustum.

#include <Eigen/Core>

#include "renderer.hpp"

namespace render::detail {

struct LightFrustum {
  Eigen::Matrix4f viewProj = Eigen::Matrix4f::Identity();  ///< World to shadow clip space.
  float texelSize = 0.f;     ///< Edge of one shadow-map texel in the world [m].
  float depthPerSide = 0.f;  ///< Depth range over map width, both in the world: turns a depth
                             ///< difference in [0, 1] into a distance in map widths (uv).
  bool valid = false;        ///< False when nothing casts a shadow; then no map is drawn.
};

/// The tightest light-aligned box holding every sphere and mesh and their shadow on the floor,
/// padded by the penumbra, so the map's texels are spent only where a shadow can fall.
LightFrustum FitLightFrustum(const Scene& scene, int mapSize);

}  // namespace render::detail
