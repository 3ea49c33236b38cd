#include "detail/view_math.hpp"

#include <cmath>

namespace render::detail {

Eigen::Vector3f AnyPerpendicular(const Eigen::Vector3f& v) {
  // Cross with the axis least aligned with v, so the product never nearly vanishes.
  const Eigen::Vector3f axis =
      std::abs(v.y()) < 0.9f ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitZ();
  return axis.cross(v).normalized();
}

Eigen::Matrix4f LookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                       const Eigen::Vector3f& up) {
  const Eigen::Vector3f forward = (target - eye).normalized();
  Eigen::Vector3f side = forward.cross(up);
  side = side.norm() > 1e-6f * up.norm() ? side.normalized() : AnyPerpendicular(forward);
  const Eigen::Vector3f trueUp = side.cross(forward);
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  view.block<1, 3>(0, 0) = side.transpose();
  view.block<1, 3>(1, 0) = trueUp.transpose();
  view.block<1, 3>(2, 0) = -forward.transpose();
  view(0, 3) = -side.dot(eye);
  view(1, 3) = -trueUp.dot(eye);
  view(2, 3) = forward.dot(eye);
  return view;
}

Eigen::Matrix4f Perspective(float fovY, float aspect, float nearZ, float farZ) {
  const float f = 1.f / std::tan(0.5f * fovY);
  Eigen::Matrix4f projection = Eigen::Matrix4f::Zero();
  projection(0, 0) = f / aspect;
  projection(1, 1) = f;
  projection(2, 2) = (farZ + nearZ) / (nearZ - farZ);
  projection(2, 3) = 2.f * farZ * nearZ / (nearZ - farZ);
  projection(3, 2) = -1.f;
  return projection;
}

}  // namespace render::detail
