#include "detail/osmesa_context.hpp"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace render::detail {

OsMesaContext::OsMesaContext(int width, int height)
    : width_(width),
      height_(height),
      buffer_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4u) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            8,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_ == nullptr) {
    throw std::runtime_error(
        "render: OSMesaCreateContextAttribs could not create an OpenGL 3.3 core context "
        "(is Mesa's libOSMesa with a gallium driver such as llvmpipe installed?)");
  }
  try {
    MakeCurrent();
  } catch (...) {
    OSMesaDestroyContext(context_);
    throw;
  }
}

OsMesaContext::~OsMesaContext() { OSMesaDestroyContext(context_); }

void OsMesaContext::MakeCurrent() {
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("render: OSMesaMakeCurrent failed for a " + std::to_string(width_) +
                             "x" + std::to_string(height_) + " buffer");
  }
}

void (*OsMesaContext::GetProcAddress(const char* name))() { return OSMesaGetProcAddress(name); }

}  // namespace render::detail
