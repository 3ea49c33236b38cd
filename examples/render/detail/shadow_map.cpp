#include "detail/shadow_map.hpp"

#include <stdexcept>

#include "detail/shader_program.hpp"

namespace render::detail {

ShadowMap::ShadowMap(int size)
    : size_(size),
      texture_(MakeTexture()),
      framebuffer_(MakeFramebuffer()),
      rawDepthSampler_(MakeSampler()) {
  gl::BindTexture(GL_TEXTURE_2D, texture_.Get());
  gl::TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, size, size, 0, GL_DEPTH_COMPONENT,
                 GL_UNSIGNED_INT, nullptr);
  // LINEAR with a compare mode makes each lookup a 2x2 percentage-closer filter for free.
  gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  gl::SamplerParameteri(rawDepthSampler_.Get(), GL_TEXTURE_COMPARE_MODE, GL_NONE);
  gl::SamplerParameteri(rawDepthSampler_.Get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl::SamplerParameteri(rawDepthSampler_.Get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl::SamplerParameteri(rawDepthSampler_.Get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl::SamplerParameteri(rawDepthSampler_.Get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl::BindFramebuffer(GL_FRAMEBUFFER, framebuffer_.Get());
  gl::FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, texture_.Get(), 0);
  gl::DrawBuffer(GL_NONE);
  gl::ReadBuffer(GL_NONE);
  if (gl::CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("render: the shadow-map framebuffer is incomplete");
  }
  gl::BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl::ThrowOnError("creating the shadow map");
}

void ShadowMap::BeginDrawing() const {
  gl::BindFramebuffer(GL_FRAMEBUFFER, framebuffer_.Get());
  gl::Viewport(0, 0, size_, size_);
  gl::ClearDepth(1.0);
  gl::Clear(GL_DEPTH_BUFFER_BIT);
}

void ShadowMap::BindForSampling() const {
  gl::ActiveTexture(GL_TEXTURE0 + kShadowMapUnit);
  gl::BindTexture(GL_TEXTURE_2D, texture_.Get());
  gl::ActiveTexture(GL_TEXTURE0 + kShadowDepthUnit);
  gl::BindTexture(GL_TEXTURE_2D, texture_.Get());
  gl::BindSampler(kShadowDepthUnit, rawDepthSampler_.Get());
  gl::ActiveTexture(GL_TEXTURE0);
}

}  // namespace render::detail
