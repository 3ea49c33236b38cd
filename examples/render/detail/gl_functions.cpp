#include "detail/gl_functions.hpp"

#include <mutex>
#include <stdexcept>
#include <string>

namespace render::detail::gl {

#define POINTMASS_RENDER_DEFINE_GL(type, name) type name = nullptr;
POINTMASS_RENDER_GL_FUNCTIONS(POINTMASS_RENDER_DEFINE_GL)
#undef POINTMASS_RENDER_DEFINE_GL

namespace {

template <typename Pointer>
void LoadOne(ProcLoader loader, const char* name, Pointer& pointer) {
  pointer = reinterpret_cast<Pointer>(loader(name));
  if (pointer == nullptr) {
    throw std::runtime_error(std::string("render: the OpenGL driver does not provide ") + name);
  }
}

void LoadAll(ProcLoader loader) {
#define POINTMASS_RENDER_LOAD_GL(type, name) LoadOne(loader, "gl" #name, name);
  POINTMASS_RENDER_GL_FUNCTIONS(POINTMASS_RENDER_LOAD_GL)
#undef POINTMASS_RENDER_LOAD_GL
}

const char* ErrorName(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown";
  }
}

}  // namespace

void Load(ProcLoader loader) {
  // A failed load must be retried by the next renderer, so the loader is kept only on success.
  // The pointers are global: a second loader (OSMesa's beside a window's) would swap them under
  // the first one's renderers, so it is refused.
  static std::mutex mutex;
  static ProcLoader loaded = nullptr;
  std::lock_guard<std::mutex> lock(mutex);
  if (loaded == loader) return;
  if (loaded != nullptr)
    throw std::runtime_error("render: this process already draws through another OpenGL loader");
  LoadAll(loader);
  loaded = loader;
}

void ThrowOnError(const char* where) {
  const GLenum error = GetError();
  if (error != GL_NO_ERROR) {
    while (GetError() != GL_NO_ERROR) {
    }  // Clear the rest so that the next frame starts clean.
    throw std::runtime_error(std::string("render: OpenGL error ") + ErrorName(error) + " after " +
                             where);
  }
}

}  // namespace render::detail::gl
