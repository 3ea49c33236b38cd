// ContextRenderer: the frame painter's passes in a context someone else made (a window's).
#include <optional>
#include <stdexcept>
#include <string>

#include "detail/frame_painter.hpp"
#include "detail/gl_functions.hpp"
#include "renderer.hpp"

namespace render {

struct ContextRenderer::Impl {
  int samples;
  std::optional<detail::FramePainter> painter;  // Of the last frame's size.
};

ContextRenderer::ContextRenderer(ProcLoader getProcAddress, int msaaSamples) {
  if (getProcAddress == nullptr)
    throw std::runtime_error("render::ContextRenderer: no getProcAddress given");
  if (msaaSamples < 0)
    throw std::runtime_error(
        "render::ContextRenderer: msaaSamples = " + std::to_string(msaaSamples) + " is negative");
  detail::gl::Load(getProcAddress);
  detail::RequireGl33();
  impl_ = std::make_unique<Impl>(Impl{msaaSamples, std::nullopt});
}

ContextRenderer::~ContextRenderer() = default;

void ContextRenderer::Draw(const Scene& scene, int width, int height) {
  if (width < 1 || height < 1)
    throw std::invalid_argument("render::ContextRenderer: frame size " + std::to_string(width) +
                                "x" + std::to_string(height) + " is empty");
  detail::RequireScene(scene);
  auto& painter = impl_->painter;
  if (!painter || painter->Width() != width || painter->Height() != height) {
    painter.reset();  // The old targets go before the new ones take their memory.
    painter.emplace(width, height, impl_->samples);
  }
  painter->Paint(scene);
  painter->Present();
}

Image ContextRenderer::ReadBackBuffer(int width, int height) const {
  namespace gl = detail::gl;
  const std::size_t bytes = static_cast<std::size_t>(width) * std::size_t(height) * 4u;
  std::vector<std::uint8_t> bottomUp(bytes);
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl::ReadBuffer(GL_BACK);
  gl::PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl::ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
  gl::ThrowOnError("reading the back buffer");
  return detail::FlipRows(bottomUp, width, height);
}

}  // namespace render
