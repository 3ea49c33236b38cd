#pragma once
/// \file
/// Turns a simulated scene into a render::Scene: points as lit spheres, springs as lines coloured
/// by strain, the grab spring and its target, a camera that frames the scene's stage.

#include <Eigen/Core>
#include <string_view>
#include <vector>

#include "renderer.hpp"
#include "scene.hpp"

namespace jelly {

/// What the camera keeps in view: the stage of the script, the box View::lo..hi (steady, for a
/// sequence: the box the points sweep), or the points as they are now (a still picture).
enum class Framing { Stage, Box, Points };

/// Which springs a frame draws: Simulation::MainSprings(), every spring, or none.
enum class Springs { Main, All, None };

/// What a frame draws of the bodies: the article's points and springs, or their skin (a cube's
/// outer faces as translucent jelly, a cloth as a shaded sheet, the rope as a tube), with only
/// the pinned and grabbed points shown.
enum class Look { Points, Skin };

/// How a frame is looked at and coloured.
struct View {
  Framing frame = Framing::Points;
  Vec lo = Vec::Zero(), hi = Vec::Ones();  ///< The box of Framing::Box [m].
  float azimuthDeg = 30;                   ///< Around +y; 0 looks from +z, 90 from +x.
  float elevationDeg = 15;                 ///< Above the horizon, in [-90, 90].
  Look look = Look::Points;
  Springs springs = Springs::All;  ///< Of Look::Points.
  double strainScale = 0.15;       ///< Strain (|d| - L)/L drawn fully red (+) or fully blue (-).
  int width = 1280, height = 720;  ///< Of the image, for the aspect ratio and line width [px].
};

/// A named camera direction for --camera.
struct CameraPreset {
  std::string_view name;
  float azimuthDeg, elevationDeg;
};
const std::vector<CameraPreset>& CameraPresets();

/// Linear RGB of a spring at the given strain: neutral grey at rest, towards red when
/// stretched and blue when compressed, saturated at |strain| = scale.
Eigen::Vector3f StrainColor(double strain, double scale);

/// Albedo of the points of a scene (linear RGB); the image test looks for it.
Eigen::Vector3f PointColor(SceneKind scene);

/// The frame of the simulation's current state.
render::Scene MakeFrame(const Simulation& simulation, const View& view);

}  // namespace jelly
