#pragma once
// Internal: not for users of the renderer. Constants shared by every pass of one frame, laid
// out to match the std140 uniform block "Frame" in glsl_common.cpp.

#include <Eigen/Core>

namespace render::detail {

// DontAlign: the struct is copied byte-for-byte into a buffer and must have no padding.
using Mat4 = Eigen::Matrix<float, 4, 4, Eigen::DontAlign>;
using Vec4 = Eigen::Matrix<float, 4, 1, Eigen::DontAlign>;

struct FrameUniforms {
  Mat4 viewProj;       ///< World to camera clip space.
  Mat4 invViewProj;    ///< Camera clip space to world, for the background's view rays.
  Mat4 lightViewProj;  ///< World to shadow-map clip space (orthographic along the light).
  Vec4 eye;            ///< xyz: eye position [m].
  Vec4 light;          ///< xyz: unit direction towards the light.
  Vec4 floor;          ///< x: floor height [m], y: checker tile size [m], zw: quad centre xz [m].
  Vec4 floorExtent;    ///< x: quad half size [m], y, z: distance where fading starts, ends [m].
  Vec4 viewport;       ///< xy: image size [px], z: line width [px], w: pixel size per depth.
  Vec4 shadow;         ///< x: shadow texel [uv], y: normal offset [m], z: 1 if a map was drawn,
                       ///< w: LightFrustum::depthPerSide.
};

static_assert(sizeof(FrameUniforms) == 3 * 64 + 6 * 16, "FrameUniforms must match std140");

}  // namespace render::detail

#include "detail/light_frustum.hpp"
#include "renderer.hpp"

namespace render::detail {

/// Everything the shaders need for one frame of scene on a width x height image, including
/// the camera's clip range and the floor's extent and fade, derived from the scene's size.
FrameUniforms ComputeFrameUniforms(const Scene& scene, int width, int height,
                                   const LightFrustum& light, int shadowMapSize);

}  // namespace render::detail
