#pragma once
// Internal: not for users of the renderer. Move-only ownership of one OpenGL object name.

#include <utility>

#include "detail/gl_functions.hpp"

namespace render::detail {

/// Owns one GL name and deletes it on destruction. The owning renderer's context must be
/// current then; Renderer guarantees that by making it current in its destructor.
class GlObject {
 public:
  using Deleter = void (*)(GLuint);

  GlObject() = default;
  GlObject(GLuint name, Deleter deleter) : name_(name), deleter_(deleter) {}
  ~GlObject() { Reset(); }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;
  GlObject(GlObject&& other) noexcept
      : name_(std::exchange(other.name_, 0)), deleter_(other.deleter_) {}
  GlObject& operator=(GlObject&& other) noexcept {
    if (this != &other) {
      Reset();
      name_ = std::exchange(other.name_, 0);
      deleter_ = other.deleter_;
    }
    return *this;
  }

  GLuint Get() const { return name_; }

 private:
  void Reset() {
    if (name_ != 0 && deleter_ != nullptr) deleter_(name_);
    name_ = 0;
  }

  GLuint name_ = 0;
  Deleter deleter_ = nullptr;
};

inline GlObject MakeBuffer() {
  GLuint name = 0;
  gl::GenBuffers(1, &name);
  return {name, [](GLuint n) { gl::DeleteBuffers(1, &n); }};
}

inline GlObject MakeVertexArray() {
  GLuint name = 0;
  gl::GenVertexArrays(1, &name);
  return {name, [](GLuint n) { gl::DeleteVertexArrays(1, &n); }};
}

inline GlObject MakeFramebuffer() {
  GLuint name = 0;
  gl::GenFramebuffers(1, &name);
  return {name, [](GLuint n) { gl::DeleteFramebuffers(1, &n); }};
}

inline GlObject MakeRenderbuffer() {
  GLuint name = 0;
  gl::GenRenderbuffers(1, &name);
  return {name, [](GLuint n) { gl::DeleteRenderbuffers(1, &n); }};
}

inline GlObject MakeTexture() {
  GLuint name = 0;
  gl::GenTextures(1, &name);
  return {name, [](GLuint n) { gl::DeleteTextures(1, &n); }};
}

inline GlObject MakeSampler() {
  GLuint name = 0;
  gl::GenSamplers(1, &name);
  return {name, [](GLuint n) { gl::DeleteSamplers(1, &n); }};
}

}  // namespace render::detail
