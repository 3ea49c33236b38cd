#pragma once
/// \file
/// Renderer for the examples: scene in, image out. It knows nothing of physics; the jelly cube,
/// rope and cloth examples turn their points into spheres and their springs into lines.
/// Renderer draws off-screen on OSMesa (software OpenGL 3.3 core, llvmpipe), so it needs no
/// display or GPU; ContextRenderer draws the same passes into a window's context (the viewer).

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

/// A lit, shadow-casting surface of triangles: a jelly's skin, a cloth. Drawn from both sides.
/// Opaque ones with the spheres; translucent ones after everything opaque, their far side first,
/// which is exact for a convex body and close for a jelly.
struct Mesh {
  std::vector<Eigen::Vector3f> positions;  ///< [m]
  /// One a position, unit; empty: smooth normals from the triangles (area-weighted) each frame.
  std::vector<Eigen::Vector3f> normals;
  /// Three indices into positions a triangle, counter-clockwise seen from outside (for a closed
  /// translucent body: its far side is found by that winding).
  std::vector<std::uint32_t> triangles;
  Eigen::Vector3f color{0.8f, 0.3f, 0.2f};  ///< Albedo, linear RGB in [0, 1].
  float opacity = 1.f;  ///< In (0, 1]; below 1 translucent (grazing views see it more opaque).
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
  std::vector<Mesh> meshes;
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

/// A camera at `distance` [m] from `target`, azimuthDeg around the y axis (0 looks from +z, 90
/// from +x) and elevationDeg above the horizon; its image's right stays horizontal, also when
/// looking straight down. FrameBox's camera, and the viewer's orbit.
Camera OrbitCamera(const Eigen::Vector3f& target, float azimuthDeg, float elevationDeg,
                   float distance, float fovYDegrees = 40.f);

/// A camera looking at the box [lo, hi] from azimuthDeg around the y axis (0 looks from +z,
/// 90 from +x) and elevationDeg above the horizon, at the distance that fits all eight corners
/// of the box in view with a 10 % margin, for an image of the given aspect ratio (width / height).
Camera FrameBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, float azimuthDeg,
                float elevationDeg, float aspect, float fovYDegrees = 40.f);

/// The unit direction of the view ray through image point (x, y) [px, from the top left corner;
/// a pixel's centre is at +0.5] of a width x height image taken by camera: for picking.
Eigen::Vector3f ViewRay(const Camera& camera, float x, float y, int width, int height);

/// Where `point` [m] lands on a width x height image taken by camera [px, from the top left], and
/// false if it lies behind the eye (then `pixel` is left as it was).
bool ProjectToImage(const Camera& camera, const Eigen::Vector3f& point, int width, int height,
                    Eigen::Vector2f& pixel);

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

/// Draws scenes with the very passes of Renderer into an OpenGL 3.3 core context the caller made
/// current, such as a window's (GLFW's), and resolves them into its default framebuffer: the
/// interactive viewer's renderer. It owns no context; the one current at construction must be
/// current whenever it is used or destroyed. A process draws through one GL loader: this and
/// Renderer (OSMesa's) do not mix in one process.
class ContextRenderer {
 public:
  /// The context's glGetProcAddress (e.g. glfwGetProcAddress).
  using ProcLoader = void (*(*)(const char*))();

  /// Loads the GL entry points through getProcAddress and checks the context is OpenGL 3.3.
  /// Throws std::runtime_error naming what is missing (or a loader other than the first).
  explicit ContextRenderer(ProcLoader getProcAddress, int msaaSamples = 4);
  ~ContextRenderer();
  ContextRenderer(const ContextRenderer&) = delete;
  ContextRenderer& operator=(const ContextRenderer&) = delete;

  /// Draws one frame of width x height pixels into the lower left of the default framebuffer
  /// (which stays bound, for a user interface drawn over it). Its targets are made anew when
  /// the size changes. Throws as Renderer::Render does.
  void Draw(const Scene& scene, int width, int height);
  /// Reads width x height pixels of the default framebuffer's back buffer (after Draw and
  /// whatever was drawn over it, before the swap): a screenshot, top-down.
  Image ReadBackBuffer(int width, int height) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes image as an 8-bit RGBA PNG tagged sRGB through a temporary created exclusively beside
/// path and renamed over it once complete (render::StagedPng, png_writer.hpp): a failure leaves
/// whatever was at path as it was, and no temporary. Refuses a path that is not a regular file
/// (a directory, device, FIFO, socket; a symbolic link is followed to a regular file only).
/// Throws std::runtime_error naming the path on any failure (or on an inconsistent image).
void WritePng(const Image& image, const std::string& path);

}  // namespace render
