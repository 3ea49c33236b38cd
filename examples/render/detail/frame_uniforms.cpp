#include "detail/frame_uniforms.hpp"

#include <algorithm>
#include <cmath>

#include "detail/view_math.hpp"

namespace render::detail {
namespace {

// The floor fades out between these multiples of the eye-target distance: far enough to
// ground the scene, near enough that the horizon stays a soft blend rather than a line.
constexpr float kFadeStart = 2.5f, kFadeEnd = 8.f;
// Normal offset of shadow lookups, in shadow texels: enough to stop acne at grazing light.
constexpr float kNormalOffsetTexels = 1.5f;

Eigen::AlignedBox3f ContentBox(const Scene& scene) {
  Eigen::AlignedBox3f box(scene.camera.target, scene.camera.target);
  for (const Sphere& s : scene.spheres) {
    if (!(s.radius > 0.f)) continue;
    box.extend(s.center - Eigen::Vector3f::Constant(s.radius));
    box.extend(s.center + Eigen::Vector3f::Constant(s.radius));
  }
  for (const Line& l : scene.lines) box.extend(l.a).extend(l.b);
  for (const Mesh& mesh : scene.meshes)
    for (const Eigen::Vector3f& p : mesh.positions) box.extend(p);
  return box;
}

float FarthestCorner(const Eigen::AlignedBox3f& box, const Eigen::Vector3f& eye) {
  float farthest = 0.f;
  for (int i = 0; i < 8; ++i) {
    const auto corner = static_cast<Eigen::AlignedBox3f::CornerType>(i);
    farthest = std::max(farthest, (box.corner(corner) - eye).norm());
  }
  return farthest;
}

// Near plane as far out as the nearest content allows (depth precision), far plane past the
// content and the floor's faded edge.
Eigen::Vector2f ClipRange(const Scene& scene, float distance) {
  const Camera& camera = scene.camera;
  const Eigen::AlignedBox3f box = ContentBox(scene);
  float nearest = box.exteriorDistance(camera.eye);
  float farthest = FarthestCorner(box, camera.eye);
  if (scene.drawFloor) {
    nearest = std::min(nearest, std::abs(camera.eye.y() - scene.floorHeight));
    farthest = std::max(farthest, 2.f * (kFadeEnd + 1.f) * distance);
  }
  const float nearZ = std::clamp(0.5f * nearest, 1e-3f * distance, 0.5f * distance);
  return {nearZ, 1.5f * farthest + distance};
}

Vec4 Point(const Eigen::Vector3f& p) { return {p.x(), p.y(), p.z(), 1.f}; }

}  // namespace

FrameUniforms ComputeFrameUniforms(const Scene& scene, int width, int height,
                                   const LightFrustum& light, int shadowMapSize) {
  const Camera& camera = scene.camera;
  const float distance = (camera.target - camera.eye).norm();
  const Eigen::Vector2f clip = ClipRange(scene, distance);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const Eigen::Matrix4f viewProj =
      Perspective(camera.fovYDegrees * kDegrees, aspect, clip.x(), clip.y()) *
      LookAt(camera.eye, camera.target, camera.up);
  FrameUniforms frame;
  frame.viewProj = viewProj;
  frame.invViewProj = viewProj.inverse();
  frame.lightViewProj = light.viewProj;
  frame.eye = Point(camera.eye);
  const Eigen::Vector3f toLight = scene.lightDirection.normalized();
  frame.light = {toLight.x(), toLight.y(), toLight.z(), 0.f};
  frame.floor = {scene.floorHeight, scene.floorTileSize, camera.target.x(), camera.target.z()};
  frame.floorExtent = {(kFadeEnd + 1.f) * distance, kFadeStart * distance, kFadeEnd * distance,
                       0.f};
  frame.viewport = {
      static_cast<float>(width), static_cast<float>(height), scene.lineWidthPixels,
      2.f * std::tan(0.5f * camera.fovYDegrees * kDegrees) / static_cast<float>(height)};
  frame.shadow = {1.f / static_cast<float>(shadowMapSize), kNormalOffsetTexels * light.texelSize,
                  light.valid ? 1.f : 0.f, light.depthPerSide};
  return frame;
}

}  // namespace render::detail
