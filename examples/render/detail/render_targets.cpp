#include "detail/render_targets.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace render::detail {
namespace {

GlObject MakeStorage(GLenum format, int samples, int width, int height) {
  GlObject buffer = MakeRenderbuffer();
  gl::BindRenderbuffer(GL_RENDERBUFFER, buffer.Get());
  gl::RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  return buffer;
}

void RequireComplete(const char* what) {
  const GLenum status = gl::CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04X", status);
    throw std::runtime_error(std::string("render: the ") + what +
                             " framebuffer is incomplete (status " + hex +
                             "; too large for the memory available?)");
  }
}

// The driver's limits decide whether the requested size and sample count can be honoured.
void RequireWithinLimits(int width, int height, int samples) {
  GLint maxSize = 0, maxSamples = 0;
  gl::GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  gl::GetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  if (width > maxSize || height > maxSize) {
    throw std::runtime_error("render: image size " + std::to_string(width) + "x" +
                             std::to_string(height) + " exceeds this driver's limit of " +
                             std::to_string(maxSize));
  }
  if (samples > maxSamples) {
    throw std::runtime_error("render: msaaSamples = " + std::to_string(samples) +
                             " exceeds this driver's limit of " + std::to_string(maxSamples));
  }
}

}  // namespace

RenderTargets::RenderTargets(int width, int height, int samples) : width_(width), height_(height) {
  RequireWithinLimits(width, height, samples);
  const int drawSamples = samples > 1 ? samples : 0;
  drawColor_ = MakeStorage(GL_SRGB8_ALPHA8, drawSamples, width, height);
  drawDepth_ = MakeStorage(GL_DEPTH24_STENCIL8, drawSamples, width, height);
  drawFramebuffer_ = MakeFramebuffer();
  gl::BindFramebuffer(GL_FRAMEBUFFER, drawFramebuffer_.Get());
  gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              drawColor_.Get());
  gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              drawDepth_.Get());
  RequireComplete("multisampled drawing");
  readColor_ = MakeStorage(GL_SRGB8_ALPHA8, 0, width, height);
  readFramebuffer_ = MakeFramebuffer();
  gl::BindFramebuffer(GL_FRAMEBUFFER, readFramebuffer_.Get());
  gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              readColor_.Get());
  RequireComplete("resolved read-back");
  gl::BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl::ThrowOnError("creating the framebuffers");
}

void RenderTargets::BindForDrawing() const {
  gl::BindFramebuffer(GL_FRAMEBUFFER, drawFramebuffer_.Get());
  gl::Viewport(0, 0, width_, height_);
}

void RenderTargets::Resolve() const {
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, drawFramebuffer_.Get());
  gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, readFramebuffer_.Get());
  gl::BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
}

void RenderTargets::ResolveAndRead(std::vector<std::uint8_t>& rgba) const {
  Resolve();
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, readFramebuffer_.Get());
  gl::ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl::PixelStorei(GL_PACK_ALIGNMENT, 1);
  rgba.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4u);
  gl::ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  gl::BindFramebuffer(GL_FRAMEBUFFER, 0);
}

void RenderTargets::ResolveInto(GLuint framebuffer) const {
  Resolve();
  gl::Disable(GL_FRAMEBUFFER_SRGB);  // A plain copy of the encoded bytes.
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, readFramebuffer_.Get());
  gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  gl::BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  gl::BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

}  // namespace render::detail
