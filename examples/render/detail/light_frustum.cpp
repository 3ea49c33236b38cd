#include "detail/light_frustum.hpp"

#include <algorithm>
#include <vector>

#include "detail/view_math.hpp"

namespace render::detail {
namespace {

// Below this height of the light direction the floor shadow would stretch to infinity.
constexpr float kMinLightHeight = 0.15f;
// Pad the box by the widest penumbra (24 texels in glsl_common.cpp) plus the 2x2 filter.
constexpr float kPadTexels = 26.f;

Eigen::AlignedBox3f CasterBox(const Scene& scene) {
  Eigen::AlignedBox3f box;
  for (const Sphere& sphere : scene.spheres) {
    if (!(sphere.radius > 0.f)) continue;
    box.extend(sphere.center - Eigen::Vector3f::Constant(sphere.radius));
    box.extend(sphere.center + Eigen::Vector3f::Constant(sphere.radius));
  }
  for (const Mesh& mesh : scene.meshes)
    for (const Eigen::Vector3f& p : mesh.positions) box.extend(p);
  return box;
}

// The caster box's corners and, when there is a floor to receive it, their shadows on it.
std::vector<Eigen::Vector3f> ShadowVolumeCorners(const Eigen::AlignedBox3f& box, const Scene& scene,
                                                 const Eigen::Vector3f& toLight) {
  std::vector<Eigen::Vector3f> points;
  const bool floorShadow = scene.drawFloor && toLight.y() > kMinLightHeight;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3f corner = box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(i));
    points.push_back(corner);
    const float height = corner.y() - scene.floorHeight;
    if (floorShadow && height > 0.f) points.push_back(corner - toLight * (height / toLight.y()));
  }
  return points;
}

}  // namespace

LightFrustum FitLightFrustum(const Scene& scene, int mapSize) {
  LightFrustum frustum;
  const Eigen::AlignedBox3f casters = CasterBox(scene);
  if (casters.isEmpty() || !(scene.lightDirection.norm() > 0.f)) return frustum;
  const Eigen::Vector3f toLight = scene.lightDirection.normalized();
  // Light basis: z towards the light, so the light looks down -z like a camera.
  const Eigen::Vector3f x = AnyPerpendicular(toLight);
  const Eigen::Vector3f y = toLight.cross(x);
  Eigen::Matrix3f rotation;
  rotation << x.transpose(), y.transpose(), toLight.transpose();
  Eigen::AlignedBox3f lightBox;
  for (const Eigen::Vector3f& p : ShadowVolumeCorners(casters, scene, toLight)) {
    lightBox.extend(rotation * p);
  }
  // Square texels: one size for x and y, so a texel's world size is a single number.
  const Eigen::Vector3f size = lightBox.sizes();
  const float side = std::max(size.x(), size.y()) * mapSize / (mapSize - 2.f * kPadTexels);
  const Eigen::Vector3f center = lightBox.center();
  const float depth = size.z() * 1.02f + 1e-3f * side;
  Eigen::Matrix4f viewProj = Eigen::Matrix4f::Identity();
  viewProj.block<1, 3>(0, 0) = (2.f / side) * x.transpose();
  viewProj.block<1, 3>(1, 0) = (2.f / side) * y.transpose();
  viewProj.block<1, 3>(2, 0) = (-2.f / depth) * toLight.transpose();  // Nearest to light: -1.
  viewProj(0, 3) = -2.f * center.x() / side;
  viewProj(1, 3) = -2.f * center.y() / side;
  viewProj(2, 3) = 2.f * center.z() / depth;
  frustum.viewProj = viewProj;
  frustum.texelSize = side / mapSize;
  frustum.depthPerSide = depth / side;
  frustum.valid = true;
  return frustum;
}

}  // namespace render::detail
