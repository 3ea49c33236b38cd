#include "orbit_camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace viewer {
namespace {

constexpr float kDegrees = 3.14159265358979f / 180.f;

// The distance along the ray at which it enters the sphere, if it does ahead of the eye.
std::optional<float> RaySphere(const Eigen::Vector3f& eye, const Eigen::Vector3f& direction,
                               const Eigen::Vector3f& center, float radius) {
  const Eigen::Vector3f toCenter = center - eye;
  const float along = toCenter.dot(direction);
  const float miss2 = toCenter.squaredNorm() - along * along;
  if (miss2 > radius * radius) return std::nullopt;
  const float t = along - std::sqrt(radius * radius - miss2);
  if (t > 0.f) return t;
  return along > 0.f ? std::optional<float>(along) : std::nullopt;  // the eye inside the sphere
}

}  // namespace

OrbitCamera OrbitCamera::Around(const render::Camera& camera) {
  OrbitCamera orbit;
  orbit.target = camera.target;
  const Eigen::Vector3f back = camera.eye - camera.target;
  orbit.distance = back.norm();
  orbit.elevationDeg = std::asin(std::clamp(back.y() / orbit.distance, -1.f, 1.f)) / kDegrees;
  orbit.azimuthDeg = std::atan2(back.x(), back.z()) / kDegrees;
  orbit.fovYDegrees = camera.fovYDegrees;
  return orbit;
}

render::Camera OrbitCamera::ToCamera() const {
  return render::OrbitCamera(target, azimuthDeg, elevationDeg, distance, fovYDegrees);
}

void OrbitCamera::Orbit(float dxPixels, float dyPixels) {
  azimuthDeg = std::remainder(azimuthDeg - 0.3f * dxPixels, 360.f);
  elevationDeg = std::clamp(elevationDeg + 0.3f * dyPixels, -89.f, 89.f);
}

void OrbitCamera::Zoom(float steps, float distance0) {
  distance = std::clamp(distance * std::pow(0.9f, steps), 0.05f * distance0, 50.f * distance0);
}

std::optional<std::size_t> PickPoint(const jelly::Simulation& simulation,
                                     const Eigen::Vector3f& eye, const Eigen::Vector3f& direction,
                                     float slack) {
  const jelly::Set& set = simulation.Points();
  const float radius = slack * static_cast<float>(simulation.PointRadius());
  std::optional<std::size_t> nearest;
  float nearestT = 0.f;
  for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i) {
    const std::optional<float> t =
        RaySphere(eye, direction, set.Polozenie(i).cast<float>(), radius);
    if (t && (!nearest || *t < nearestT)) nearest = i, nearestT = *t;
  }
  return nearest;
}

std::optional<std::size_t> Hand::Press(jelly::Simulation& simulation, const render::Camera& camera,
                                       const Eigen::Vector3f& direction) {
  const std::optional<std::size_t> point = PickPoint(simulation, camera.eye, direction);
  if (!point) return std::nullopt;
  planePoint_ = simulation.Points().Polozenie(*point);
  normal_ = (camera.target - camera.eye).cast<double>().normalized();
  target_ = planePoint_;
  simulation.GrabPoint(*point, target_);
  holding_ = true;
  return point;
}

void Hand::Drag(jelly::Simulation& simulation, const render::Camera& camera,
                const Eigen::Vector3f& direction, double seconds) {
  if (!holding_) return;
  const Eigen::Vector3d eye = camera.eye.cast<double>(), d = direction.cast<double>();
  const double facing = d.dot(normal_);
  if (!(std::abs(facing) > 1e-6)) return;  // the ray runs along the plane
  const double t = (planePoint_ - eye).dot(normal_) / facing;
  if (!(t > 0)) return;
  const Eigen::Vector3d target = eye + t * d;
  const Eigen::Vector3d velocity =
      seconds > 0 ? Eigen::Vector3d((target - target_) / seconds) : Eigen::Vector3d::Zero();
  target_ = target;
  simulation.MoveGrab(target_, velocity);
}

void Hand::Release(jelly::Simulation& simulation) {
  if (holding_) simulation.ReleaseGrab();
  holding_ = false;
}

}  // namespace viewer
