// Renderer: the frame painter's passes in an OSMesa context, read back top-down.
#include "renderer.hpp"

#include <optional>
#include <stdexcept>
#include <string>

#include "detail/frame_painter.hpp"
#include "detail/gl_functions.hpp"
#include "detail/osmesa_context.hpp"

namespace render {
namespace {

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

}  // namespace

struct Renderer::Impl {
  Impl(int w, int h, int msaaSamples) : width(w), height(h), context(w, h) {
    detail::gl::Load(&detail::OsMesaContext::GetProcAddress);
    detail::RequireGl33();
    painter.emplace(w, h, msaaSamples);
  }

  int width, height;
  detail::OsMesaContext context;
  std::optional<detail::FramePainter> painter;  // Every GL object, destroyed before the context.
};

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
  detail::RequireScene(scene);
  impl_->context.MakeCurrent();
  impl_->painter->Paint(scene);
  return impl_->painter->Read();
}

int Renderer::Width() const { return impl_ ? impl_->width : 0; }
int Renderer::Height() const { return impl_ ? impl_->height : 0; }

}  // namespace render
