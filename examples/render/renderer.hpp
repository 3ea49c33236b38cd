#pragma once
/// \file
/// Off-screen renderer for the examples: scene in, image out. It knows nothing of physics; the
/// jelly cube, rope and cloth examples turn their points into spheres and their springs into lines.
/// Drawing runs on OSMesa (software OpenGL 3.3 core, llvmpipe), so it needs no display or GPU.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace render {

/// A lit, shadow-casting ball, e.g. one point mass.
struct Sphere {
  Eigen::Vector3f center{0.f, 0.f, 0.f};    ///< World position [m].
  float radius = 0.05f;                     ///< [m]; must be positive to be drawn.
  Eigen::Vector3f color{0.8f, 0.3f, 0.2f};  ///< Albedo, linear RGB in [0, 1].
};

/// An unlit segment of constant width on the image (Scene::lineWidthPixels), e.g. one spring;
/// its colour blends from colorA at end a to colorB at end b.
struct Line {
  Eigen::Vector3f a{0.f, 0.f, 0.f}, b{0.f, 0.f, 0.f};            ///< End points [m].
  Eigen::Vector3f colorA{1.f, 1.f, 1.f}, colorB{1.f, 1.f, 1.f};  ///< Linear RGB in [0, 1].
};

/// A perspective pin-hole camera; the image aspect ratio comes from the renderer's size.
struct Camera {
  Eigen::Vector3f eye{2.5f, 2.0f, 4.0f};   ///< Position of the eye [m].
  Eigen::Vector3f target{0.f, 0.5f, 0.f};  ///< Point shown at the image centre [m].
  Eigen::Vector3f up{0.f, 1.f, 0.f};       ///< Roughly "up" in the image; need not be unit.
  float fovYDegrees = 40.f;                ///< Vertical field of view, in (0, 180) degrees.
};

/// Everything one frame shows. The world is y-up.
struct Scene {
  std::vector<Sphere> spheres;
  std::vector<Line> lines;
  bool drawFloor = true;        ///< A checkered plane y = floorHeight that fades with distance.
  float floorHeight = 0.f;      ///< [m]
  float floorTileSize = 0.5f;   ///< Edge of one checker square [m].
  float lineWidthPixels = 2.f;  ///< Width of every line on the image [px].
  /// Direction towards the (directional) light; need not be unit, must point above the horizon
  /// for the floor to be lit and to receive shadows.
  Eigen::Vector3f lightDirection{-0.45f, 1.0f, 0.55f};
  Camera camera;
};

/// An 8-bit sRGB image with alpha, rows top-down, 4 bytes per pixel.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes; alpha is always 255.
};

/// A camera looking at the box [lo, hi] from azimuthDeg around the y axis (0 looks from +z,
/// 90 from +x) and elevationDeg above the horizon, at the distance that fits all eight corners
/// of the box in view with a 10 % margin, for an image of the given aspect ratio (width / height).
Camera FrameBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, float azimuthDeg,
                float elevationDeg, float aspect, float fovYDegrees = 40.f);

/// Owns one OSMesa context and its GL objects; renders scenes to images of one fixed size.
/// Several renderers may live in one thread (each makes its context current when it renders);
/// one renderer must not be used from two threads at once.
class Renderer {
 public:
  /// Creates the context and framebuffers; msaaSamples 0 or 1 turns anti-aliasing off.
  /// Throws std::runtime_error with a clear message on a bad size, on more samples than the
  /// driver offers (llvmpipe: 4), when no OpenGL 3.3 core context can be made, or on any GL or
  /// shader error.
  Renderer(int width, int height, int msaaSamples = 4);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  /// Draws one frame; may be called any number of times (e.g. for a PNG sequence).
  /// Throws std::invalid_argument for a degenerate camera, std::runtime_error on a GL error.
  Image Render(const Scene& scene);

  int Width() const;
  int Height() const;

 private:
  struct Impl;  // Hides every OSMesa and GL type from users of this header.
  std::unique_ptr<Impl> impl_;
};

/// Writes image as an 8-bit RGBA PNG tagged sRGB through a temporary created exclusively beside
/// path and renamed over it once complete (render::StagedPng, png_writer.hpp): a failure leaves
/// whatever was at path as it was, and no temporary. Refuses a path that is not a regular file
/// (a directory, device, FIFO, socket; a symbolic link is followed to a regular file only).
/// Throws std::runtime_error naming the path on any failure (or on an inconsistent image).
void WritePng(const Image& image, const std::string& path);

}  // namespace render
