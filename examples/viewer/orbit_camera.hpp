#pragma once
/// \file
/// The viewer's camera and hand: a camera orbiting a target (right button, wheel), and the pick
/// and drag of a point through the scene's grab spring (left button), on the plane through the
/// grabbed point that faces the camera.

#include <Eigen/Core>
#include <optional>

#include "renderer.hpp"
#include "scene.hpp"

namespace viewer {

/// A camera at `distance` from `target`, azimuthDeg around +y (0 looks from +z, 90 from +x) and
/// elevationDeg above the horizon: render::FrameBox's convention.
struct OrbitCamera {
  Eigen::Vector3f target = Eigen::Vector3f::Zero();
  float azimuthDeg = 30.f, elevationDeg = 15.f, distance = 4.f, fovYDegrees = 40.f;

  /// The orbit that gives `camera` (e.g. one from render::FrameBox).
  static OrbitCamera Around(const render::Camera& camera);
  render::Camera ToCamera() const;
  /// Turns by a mouse move of (dx, dy) pixels: 0.3 degree a pixel, elevation kept in +-89.
  void Orbit(float dxPixels, float dyPixels);
  /// Moves in (steps > 0) or out by 10 % a wheel step, between 0.05 and 50 times `distance0`.
  void Zoom(float steps, float distance0);
};

/// The nearest point of the simulation whose sphere (grown by `slack`) the ray from eye along
/// unit `direction` hits, if any.
std::optional<std::size_t> PickPoint(const jelly::Simulation& simulation,
                                     const Eigen::Vector3f& eye, const Eigen::Vector3f& direction,
                                     float slack = 1.5f);

/// The mouse's hold on a point: press picks, drag moves the grab target on the plane through the
/// point facing the camera (with the target's velocity, so that Verlet and the damping see a
/// moving hand), release lets go.
class Hand {
 public:
  /// Grabs the point under the ray, if any; returns it.
  std::optional<std::size_t> Press(jelly::Simulation& simulation, const render::Camera& camera,
                                   const Eigen::Vector3f& direction);
  /// Moves the target to where the ray meets the drag plane; `seconds` since the last move.
  void Drag(jelly::Simulation& simulation, const render::Camera& camera,
            const Eigen::Vector3f& direction, double seconds);
  void Release(jelly::Simulation& simulation);
  bool Holding() const { return holding_; }

 private:
  bool holding_ = false;
  Eigen::Vector3d planePoint_ = Eigen::Vector3d::Zero(), normal_ = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
};

}  // namespace viewer
