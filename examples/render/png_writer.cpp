// WritePng: libpng's simplified API, which reports errors by return value instead of longjmp
// (a longjmp across C++ frames would skip destructors).
#include <png.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "renderer.hpp"

namespace render {
namespace {

void Fail(const std::string& path, const std::string& why) {
  throw std::runtime_error("render::WritePng: cannot write " + path + ": " + why);
}

}  // namespace

void WritePng(const Image& image, const std::string& path) {
  const std::size_t expected =
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4u;
  if (image.width < 1 || image.height < 1 || image.rgba.size() != expected) {
    Fail(path, "the image is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                   " with " + std::to_string(image.rgba.size()) + " bytes, not 4 per pixel");
  }
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGBA;  // 8-bit, taken as sRGB: libpng writes the sRGB chunk.
  const std::string temporary = path + ".tmp";
  // On failure libpng closes the file; removing it here too leaves nothing behind on any path.
  if (!png_image_write_to_file(&png, temporary.c_str(), 0, image.rgba.data(), 0, nullptr)) {
    std::remove(temporary.c_str());
    Fail(path, png.message);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    Fail(path, "renaming " + temporary + " failed");
  }
}

}  // namespace render
