// One frame: a shadow pass from the light, then spheres, floor, lines and background into a
// multisampled sRGB framebuffer, resolved for reading back or onto the screen.
#include "detail/frame_painter.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "detail/frame_uniforms.hpp"
#include "detail/shader_program.hpp"

namespace render::detail {
namespace {

// 2048^2 texels resolve the shadow of a sphere of 1/100 of the scene's size.
constexpr int kShadowMapSize = 2048;

bool IsFinite(const Eigen::Vector3f& v) { return v.allFinite(); }

void RequireMesh(const Mesh& mesh, std::size_t m) {
  const std::string name = "render::Render: meshes[" + std::to_string(m) + "]";
  const std::size_t n = mesh.positions.size();
  if (mesh.triangles.size() % 3 != 0)
    throw std::invalid_argument(name + ": " + std::to_string(mesh.triangles.size()) +
                                " triangle indices are not a multiple of 3");
  for (std::uint32_t index : mesh.triangles)
    if (index >= n)
      throw std::invalid_argument(name + ": triangle index " + std::to_string(index) +
                                  " is out of range (" + std::to_string(n) + " positions)");
  if (!mesh.normals.empty() && mesh.normals.size() != n)
    throw std::invalid_argument(name + ": " + std::to_string(mesh.normals.size()) +
                                " normals for " + std::to_string(n) + " positions");
  if (!(mesh.opacity > 0.f && mesh.opacity <= 1.f))
    throw std::invalid_argument(name + ": opacity = " + std::to_string(mesh.opacity) +
                                " is not in (0, 1]");
  for (const Eigen::Vector3f& p : mesh.positions)
    if (!IsFinite(p)) throw std::invalid_argument(name + ": a position is not finite");
}

}  // namespace

// Alpha is set opaque: the framebuffer's alpha
// holds the spheres' edge coverage, which is no business of the image.
Image FlipRows(const std::vector<std::uint8_t>& bottomUp, int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(bottomUp.size());
  const std::size_t row = static_cast<std::size_t>(width) * 4u;
  for (int y = 0; y < height; ++y) {
    const auto source = bottomUp.begin() + static_cast<std::ptrdiff_t>(row * (height - 1 - y));
    std::copy(source, source + static_cast<std::ptrdiff_t>(row),
              image.rgba.begin() + static_cast<std::ptrdiff_t>(row * y));
  }
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

void RequireGl33() {
  GLint major = 0, minor = 0;
  gl::GetIntegerv(GL_MAJOR_VERSION, &major);
  gl::GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33) {
    throw std::runtime_error("render: OpenGL 3.3 needed, the context gives " +
                             std::to_string(major) + "." + std::to_string(minor));
  }
}

void RequireScene(const Scene& scene) {
  const Camera& camera = scene.camera;
  if (!IsFinite(camera.eye) || !IsFinite(camera.target) || !IsFinite(camera.up) ||
      !((camera.target - camera.eye).norm() > 0.f)) {
    throw std::invalid_argument(
        "render::Render: camera.eye and camera.target must be finite and distinct");
  }
  if (!(camera.fovYDegrees > 0.f && camera.fovYDegrees < 180.f)) {
    throw std::invalid_argument("render::Render: camera.fovYDegrees = " +
                                std::to_string(camera.fovYDegrees) + " is not in (0, 180)");
  }
  if (!IsFinite(scene.lightDirection) || !(scene.lightDirection.norm() > 0.f)) {
    throw std::invalid_argument("render::Render: lightDirection must be finite and non-zero");
  }
  if (!(scene.floorTileSize > 0.f) || !(scene.lineWidthPixels > 0.f)) {
    throw std::invalid_argument("render::Render: floorTileSize and lineWidthPixels must be > 0");
  }
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) RequireMesh(scene.meshes[m], m);
}

FramePainter::FramePainter(int width, int height, int msaaSamples)
    : width_(width),
      height_(height),
      samples_(msaaSamples),
      targets_(width, height, msaaSamples),
      shadowMap_(kShadowMapSize),
      sky_(MakeSkyPass()),
      floor_(MakeFloorPass()),
      frameBlock_(MakeBuffer()) {}

void FramePainter::Paint(const Scene& scene) {
  const LightFrustum light = FitLightFrustum(scene, kShadowMapSize);
  Upload(scene, light);
  DrawShadowMap(light.valid);
  DrawView(scene);
}

Image FramePainter::Read() {
  targets_.ResolveAndRead(pixels_);
  gl::ThrowOnError("rendering a frame");
  return FlipRows(pixels_, width_, height_);
}

void FramePainter::Present() const {
  targets_.ResolveInto(0);
  gl::ThrowOnError("presenting a frame");
}

void FramePainter::Upload(const Scene& scene, const LightFrustum& light) {
  const FrameUniforms frame = ComputeFrameUniforms(scene, width_, height_, light, kShadowMapSize);
  gl::BindBuffer(GL_UNIFORM_BUFFER, frameBlock_.Get());
  gl::BufferData(GL_UNIFORM_BUFFER, sizeof frame, &frame, GL_STREAM_DRAW);
  gl::BindBufferBase(GL_UNIFORM_BUFFER, kFrameBlockBinding, frameBlock_.Get());
  spheres_.Upload(scene.spheres);
  lines_.Upload(scene.lines);
  meshes_.Upload(scene.meshes);
}

void FramePainter::DrawShadowMap(bool anyCaster) {
  shadowMap_.BeginDrawing();
  if (!anyCaster) return;
  gl::Enable(GL_DEPTH_TEST);
  gl::DepthFunc(GL_LESS);
  gl::DepthMask(GL_TRUE);
  spheres_.DrawDepth();
  meshes_.DrawDepth();
}

// Spheres and opaque meshes first, then floor and lines, background, translucent meshes last: the
// floor and background then shade only pixels the spheres left uncovered (llvmpipe shades on the
// CPU, so that matters).
void FramePainter::DrawView(const Scene& scene) {
  targets_.BindForDrawing();
  gl::Enable(GL_FRAMEBUFFER_SRGB);  // Shaders write linear light; the target stores sRGB.
  gl::DepthMask(GL_TRUE);
  gl::ClearDepth(1.0);
  gl::Clear(GL_DEPTH_BUFFER_BIT);  // No colour clear: the background covers every pixel.
  gl::Enable(GL_DEPTH_TEST);
  gl::DepthFunc(GL_LESS);
  shadowMap_.BindForSampling();
  // Face culling stays off (GL default): quads face either way, the floor is seen from both sides.
  gl::Enable(GL_SAMPLE_ALPHA_TO_COVERAGE);  // Spheres' alpha is their analytic edge coverage.
  spheres_.DrawLit();
  gl::Disable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  meshes_.DrawOpaque();
  if (scene.drawFloor) floor_.Draw();
  lines_.Draw();
  gl::DepthFunc(GL_LEQUAL);
  gl::DepthMask(GL_FALSE);
  sky_.Draw();
  meshes_.DrawTranslucent();  // over everything opaque, without writing depth
}

}  // namespace render::detail
