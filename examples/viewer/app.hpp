#pragma once
/// \file
/// The viewer's state and one frame of it: the simulation stepped in real time, the mouse's
/// camera and hand, the panel (Dear ImGui), the frame handed to the renderer. Window and GL
/// context belong to main.cpp; this file sees only ImGui's input and the renderer's scene.

#include <deque>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "orbit_camera.hpp"
#include "picture.hpp"
#include "scene.hpp"

namespace viewer {

/// What the command line chooses before the window opens.
struct Options {
  jelly::Settings settings = jelly::DefaultSettings(jelly::SceneKind::Cube);
  jelly::Look look = jelly::Look::Points;
  bool paused = false;        ///< Starts paused (Space runs it).
  double settle = 0;          ///< Simulated time stepped before the first frame [s].
  std::string screenshot;     ///< PNG written on F2 and at exit; empty: viewer.png.
  long exitAfterFrames = -1;  ///< Closes after this many frames (tests); -1: never.
  /// Writes every frame as DIR/frame_00000.png, ... and steps 1/30 s of physics a frame
  /// whatever the wall time, so that the frames play back in real time at 30 fps.
  std::string record;
  std::vector<std::size_t> printPoints;  ///< Where they are on the first frame (tests).
};

/// One frame's input, in framebuffer pixels from the top left.
struct Input {
  Eigen::Vector2f mouse = Eigen::Vector2f::Zero(), mouseDelta = Eigen::Vector2f::Zero();
  bool leftPressed = false, leftDown = false, leftReleased = false, rightDown = false;
  float wheel = 0;
  bool uiWantsMouse = false;
  double seconds = 0;  ///< Wall time since the last frame.
};

class App {
 public:
  /// Builds the scene; throws std::invalid_argument naming a bad setting.
  App(const Options& options, std::ostream& log);

  /// Reacts to the mouse, steps the simulation by the frame's wall time (unless paused), and
  /// returns the frame to draw at width x height.
  render::Scene Frame(const Input& input, int width, int height);
  /// Draws the panel (between ImGui::NewFrame and ImGui::Render).
  void Panel();
  /// Keys: Space pause, S single step, R reset, P print the state, F2 screenshot, Esc quit.
  void Key(int glfwKey);

  bool WantsScreenshot() { return std::exchange(screenshotDue_, false); }
  const std::string& ScreenshotPath() const { return options_.screenshot; }
  bool WantsToQuit() const { return quit_; }
  /// One line on the state: time, the grabbed point and where it is, in the world and on the
  /// image (the drag test reads it).
  void PrintState(const char* when);
  void NoteRendering(double seconds) { renderSeconds_ = seconds; }

 private:
  void PanelSettings();
  void PanelLook();
  void PanelTime();
  void PanelEnergy();
  void PanelTiming();
  void Rebuild();
  void Reframe();
  void Record();
  render::Camera CurrentCamera() const { return orbit_.ToCamera(); }
  Eigen::Vector2f PixelOf(const Eigen::Vector3d& world) const;

  Options options_;
  jelly::Settings pending_;  // what the panel edits; applied by Rebuild
  std::ostream& log_;
  std::unique_ptr<jelly::Simulation> simulation_;
  std::string error_;
  OrbitCamera orbit_;
  float distance0_ = 4.f;
  Hand hand_;
  jelly::View view_;
  Eigen::Vector2f mouse_ = Eigen::Vector2f::Zero();
  int width_ = 1, height_ = 1;
  bool paused_ = false, stepOnce_ = false, screenshotDue_ = false, quit_ = false;
  double physicsSeconds_ = 0, renderSeconds_ = 0, frameSeconds_ = 0;
  std::size_t stepsLastFrame_ = 0;
  long frames_ = 0;
  std::deque<float> mechanical_, balance_;  // K + U and K + U + D - W, a frame each
};

}  // namespace viewer
