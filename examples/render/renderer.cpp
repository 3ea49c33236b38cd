// Renderer: one frame is a shadow pass from the light, then spheres, floor, lines and background
// into a multisampled sRGB framebuffer, resolved and read back top-down.
#include "renderer.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "detail/frame_uniforms.hpp"
#include "detail/gl_functions.hpp"
#include "detail/light_frustum.hpp"
#include "detail/line_pass.hpp"
#include "detail/osmesa_context.hpp"
#include "detail/procedural_pass.hpp"
#include "detail/render_targets.hpp"
#include "detail/shader_program.hpp"
#include "detail/shadow_map.hpp"
#include "detail/sphere_pass.hpp"

namespace render {
namespace {

// 2048^2 texels resolve the shadow of a sphere of 1/100 of the scene's size.
constexpr int kShadowMapSize = 2048;
constexpr int kMaxImageSide = 16384;
constexpr int kMaxSamples = 64;

void RequireArguments(int width, int height, int msaaSamples) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide) {
    throw std::runtime_error("render::Renderer: image size " + std::to_string(width) + "x" +
                             std::to_string(height) + " is not in 1.." +
                             std::to_string(kMaxImageSide));
  }
  if (msaaSamples < 0 || msaaSamples > kMaxSamples) {
    throw std::runtime_error("render::Renderer: msaaSamples = " + std::to_string(msaaSamples) +
                             " is not in 0.." + std::to_string(kMaxSamples));
  }
}

void RequireGl33() {
  GLint major = 0, minor = 0;
  detail::gl::GetIntegerv(GL_MAJOR_VERSION, &major);
  detail::gl::GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33) {
    throw std::runtime_error("render: OpenGL 3.3 needed, OSMesa gives " + std::to_string(major) +
                             "." + std::to_string(minor));
  }
}

bool IsFinite(const Eigen::Vector3f& v) { return v.allFinite(); }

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
}

// GL keeps rows bottom-up; images are top-down. Alpha is set opaque: the framebuffer's alpha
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

// Every GL object lives here, destroyed before the context they belong to.
struct GpuResources {
  GpuResources(int width, int height, int msaaSamples)
      : targets(width, height, msaaSamples),
        shadowMap(kShadowMapSize),
        sky(detail::MakeSkyPass()),
        floor(detail::MakeFloorPass()),
        frameBlock(detail::MakeBuffer()) {}

  detail::RenderTargets targets;
  detail::ShadowMap shadowMap;
  detail::SpherePass spheres;
  detail::LinePass lines;
  detail::ProceduralPass sky, floor;
  detail::GlObject frameBlock;
  std::vector<std::uint8_t> pixels;  // Kept between frames to avoid reallocating.
};

}  // namespace

struct Renderer::Impl {
  Impl(int w, int h, int msaaSamples) : width(w), height(h), context(w, h) {
    detail::gl::Load(&detail::OsMesaContext::GetProcAddress);
    RequireGl33();
    gpu.emplace(w, h, msaaSamples);
  }

  Image Render(const Scene& scene);
  void UploadFrame(const Scene& scene, const detail::LightFrustum& light);
  void DrawShadowMap(bool anyCaster);
  void DrawView(const Scene& scene);

  int width, height;
  detail::OsMesaContext context;
  std::optional<GpuResources> gpu;
};

Image Renderer::Impl::Render(const Scene& scene) {
  context.MakeCurrent();
  const detail::LightFrustum light = detail::FitLightFrustum(scene, kShadowMapSize);
  UploadFrame(scene, light);
  DrawShadowMap(light.valid);
  DrawView(scene);
  gpu->targets.ResolveAndRead(gpu->pixels);
  detail::gl::ThrowOnError("rendering a frame");
  return FlipRows(gpu->pixels, width, height);
}

void Renderer::Impl::UploadFrame(const Scene& scene, const detail::LightFrustum& light) {
  namespace gl = detail::gl;
  const detail::FrameUniforms frame =
      detail::ComputeFrameUniforms(scene, width, height, light, kShadowMapSize);
  gl::BindBuffer(GL_UNIFORM_BUFFER, gpu->frameBlock.Get());
  gl::BufferData(GL_UNIFORM_BUFFER, sizeof frame, &frame, GL_STREAM_DRAW);
  gl::BindBufferBase(GL_UNIFORM_BUFFER, detail::kFrameBlockBinding, gpu->frameBlock.Get());
  gpu->spheres.Upload(scene.spheres);
  gpu->lines.Upload(scene.lines);
}

void Renderer::Impl::DrawShadowMap(bool anyCaster) {
  namespace gl = detail::gl;
  gpu->shadowMap.BeginDrawing();
  if (!anyCaster) return;
  gl::Enable(GL_DEPTH_TEST);
  gl::DepthFunc(GL_LESS);
  gl::DepthMask(GL_TRUE);
  gpu->spheres.DrawDepth();
}

// Spheres first, then floor and lines, background last: the floor and background then shade
// only pixels the spheres left uncovered (llvmpipe shades on the CPU, so that matters).
void Renderer::Impl::DrawView(const Scene& scene) {
  namespace gl = detail::gl;
  gpu->targets.BindForDrawing();
  gl::Enable(GL_FRAMEBUFFER_SRGB);  // Shaders write linear light; the target stores sRGB.
  gl::DepthMask(GL_TRUE);
  gl::ClearDepth(1.0);
  gl::Clear(GL_DEPTH_BUFFER_BIT);  // No colour clear: the background covers every pixel.
  gl::Enable(GL_DEPTH_TEST);
  gl::DepthFunc(GL_LESS);
  gpu->shadowMap.BindForSampling();
  // Face culling stays off (GL default): quads face either way, the floor is seen from both sides.
  gl::Enable(GL_SAMPLE_ALPHA_TO_COVERAGE);  // Spheres' alpha is their analytic edge coverage.
  gpu->spheres.DrawLit();
  gl::Disable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  if (scene.drawFloor) gpu->floor.Draw();
  gpu->lines.Draw();
  gl::DepthFunc(GL_LEQUAL);
  gl::DepthMask(GL_FALSE);
  gpu->sky.Draw();
}

Renderer::Renderer(int width, int height, int msaaSamples) {
  RequireArguments(width, height, msaaSamples);
  impl_ = std::make_unique<Impl>(width, height, msaaSamples);
}

Renderer::~Renderer() {
  if (!impl_) return;
  try {
    impl_->context.MakeCurrent();  // GL objects must be deleted in their own context.
  } catch (...) {
    // Nothing better to do in a destructor; the context itself is still destroyed below.
  }
}

Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&& other) noexcept {
  if (this != &other) {
    Renderer discarded(std::move(*this));  // Destroys our old context properly.
    impl_ = std::move(other.impl_);
  }
  return *this;
}

Image Renderer::Render(const Scene& scene) {
  if (!impl_) throw std::runtime_error("render::Render: this Renderer was moved from");
  RequireScene(scene);
  return impl_->Render(scene);
}

int Renderer::Width() const { return impl_ ? impl_->width : 0; }
int Renderer::Height() const { return impl_ ? impl_->height : 0; }

}  // namespace render
