// viewer_probe IMAGE X Y RADIUS: counts the pixels of a disc of a screenshot by colour, as the
// drag test's independent look at the image (it decodes the PNG itself, with libpng).
// Prints "grab N cube M of T": N pixels of the grab's orange, M of the jelly's green, T in all.
#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: viewer_probe IMAGE X Y RADIUS\n");
    return 2;
  }
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, argv[1])) {
    std::fprintf(stderr, "viewer_probe: %s: %s\n", argv[1], image.message);
    return 2;
  }
  image.format = PNG_FORMAT_RGB;
  std::vector<png_byte> rgb(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, rgb.data(), 0, nullptr)) {
    std::fprintf(stderr, "viewer_probe: %s: %s\n", argv[1], image.message);
    return 2;
  }
  const long cx = std::atol(argv[2]), cy = std::atol(argv[3]), radius = std::atol(argv[4]);
  long grab = 0, cube = 0, total = 0;
  for (long y = cy - radius; y <= cy + radius; ++y)
    for (long x = cx - radius; x <= cx + radius; ++x) {
      if (x < 0 || y < 0 || x >= long(image.width) || y >= long(image.height)) continue;
      if ((x - cx) * (x - cx) + (y - cy) * (y - cy) > radius * radius) continue;
      const png_byte* p = &rgb[3 * (std::size_t(y) * image.width + std::size_t(x))];
      const int r = p[0], g = p[1], b = p[2];
      ++total;
      // The grab's albedo (1, 0.62, 0.05) and the jelly's (0.22, 0.62, 0.05), lit and shaded.
      if (r > 120 && r > g + 15 && g > b + 40) ++grab;
      if (g > r + 25 && g > b + 40) ++cube;
    }
  std::printf("grab %ld cube %ld of %ld\n", grab, cube, total);
  return 0;
}
