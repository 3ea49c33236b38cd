// FrameBox: the one camera helper of the public interface.
#include <Eigen/Geometry>  // cross(): declared by Core, defined only here.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "detail/view_math.hpp"
#include "renderer.hpp"

namespace render {
namespace {

constexpr float kMargin = 1.1f;  // The box fills at most 1 / 1.1 of the view each way.

void Require(bool ok, const char* parameter, float value) {
  if (!ok) {
    throw std::invalid_argument(std::string("render::FrameBox: bad ") + parameter + " = " +
                                std::to_string(value));
  }
}

}  // namespace

Camera FrameBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, float azimuthDeg,
                float elevationDeg, float aspect, float fovYDegrees) {
  Require(std::isfinite(aspect) && aspect > 0.f, "aspect", aspect);
  Require(fovYDegrees > 0.f && fovYDegrees < 180.f, "fovYDegrees", fovYDegrees);
  Require(std::isfinite(azimuthDeg), "azimuthDeg", azimuthDeg);
  Require(std::abs(elevationDeg) <= 90.f, "elevationDeg", elevationDeg);
  const Eigen::Vector3f center = 0.5f * (lo + hi);
  // The camera's basis: back from the box towards the eye, up, right = up x back.
  const Camera unit = OrbitCamera(center, azimuthDeg, elevationDeg, 1.f, fovYDegrees);
  const Eigen::Vector3f back = unit.eye - center, up = unit.up, right = up.cross(back);
  const float tanY = std::tan(0.5f * fovYDegrees * detail::kDegrees) / kMargin;
  const float tanX = aspect * tanY;
  // A corner at (x, y, z) in this basis fits when |x| <= tanX (d - z) and |y| <= tanY (d - z).
  float distance = 1e-3f + 0.5f * (hi - lo).norm();
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3f p((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(),
                            (corner & 4) ? hi.z() : lo.z());
    const Eigen::Vector3f q = p - center;
    const float z = q.dot(back);
    distance =
        std::max({distance, z + std::abs(q.dot(right)) / tanX, z + std::abs(q.dot(up)) / tanY});
  }
  return OrbitCamera(center, azimuthDeg, elevationDeg, distance, fovYDegrees);
}

Camera OrbitCamera(const Eigen::Vector3f& target, float azimuthDeg, float elevationDeg,
                   float distance, float fovYDegrees) {
  // Right stays horizontal, which also holds looking straight down, where up x back would vanish.
  const float az = azimuthDeg * detail::kDegrees, el = elevationDeg * detail::kDegrees;
  const Eigen::Vector3f back(std::cos(el) * std::sin(az), std::sin(el),
                             std::cos(el) * std::cos(az));
  const Eigen::Vector3f right(std::cos(az), 0.f, -std::sin(az));
  Camera camera;
  camera.target = target;
  camera.eye = target + distance * back;
  camera.up = back.cross(right);
  camera.fovYDegrees = fovYDegrees;
  return camera;
}

}  // namespace render
