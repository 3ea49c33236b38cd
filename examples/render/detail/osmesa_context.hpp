#pragma once
// Internal: not for users of the renderer. RAII over one OSMesa OpenGL 3.3 core context.

#include <cstdint>
#include <vector>

struct osmesa_context;  // OSMesa's opaque context type, declared here to keep <GL/osmesa.h> out.

namespace render::detail {

class OsMesaContext {
 public:
  /// Creates the context and makes it current; throws std::runtime_error on failure.
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  /// Binds this context to the calling thread; throws std::runtime_error on failure.
  void MakeCurrent();

  /// OSMesaGetProcAddress, in the shape gl::Load takes.
  static void (*GetProcAddress(const char* name))();

 private:
  osmesa_context* context_ = nullptr;
  int width_, height_;
  // OSMesa insists on a colour buffer for its default framebuffer, though we draw into FBOs.
  std::vector<std::uint8_t> buffer_;
};

}  // namespace render::detail
