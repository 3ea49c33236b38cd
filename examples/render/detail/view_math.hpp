#pragma once
// Internal: not for users of the renderer. OpenGL-convention view and projection matrices
// (right-handed eye space looking down -z, clip-space depth in [-1, 1]).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace render::detail {

constexpr float kDegrees = 3.14159265358979f / 180.f;  ///< Radians in a degree.

/// A unit vector perpendicular to unit v, chosen stably whatever v's direction.
Eigen::Vector3f AnyPerpendicular(const Eigen::Vector3f& v);

/// World to eye space. If up is parallel to the view direction another up is chosen, so a
/// camera looking straight down still gives a valid matrix.
Eigen::Matrix4f LookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                       const Eigen::Vector3f& up);

/// Eye to clip space for a vertical field of view fovY [rad], aspect = width / height.
Eigen::Matrix4f Perspective(float fovY, float aspect, float nearZ, float farZ);

}  // namespace render::detail
