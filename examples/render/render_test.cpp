// Tests of the off-screen renderer. No pixel hashes (Mesa builds differ): each check compares
// the image with an independent oracle, mostly where the camera's projection puts the spheres.
#include <gtest/gtest.h>
#include <png.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "detail/mesh_pass.hpp"
#include "png_writer.hpp"
#include "renderer.hpp"

namespace {

constexpr int kWidth = 320, kHeight = 180;
constexpr float kAspect = static_cast<float>(kWidth) / kHeight;
const Eigen::Vector3f kSphereRed(0.9f, 0.04f, 0.04f);

std::string TempPath(const std::string& name) {
  return testing::TempDir() + "pointmass_render_test_" + name;
}

// A 3x3x3 grid of red spheres, the lowest layer resting on the floor, seen from above the
// horizon; green lines join neighbours along x (lines never count as sphere pixels).
render::Scene GridScene(float radius = 0.08f, Eigen::Vector3f offset = Eigen::Vector3f::Zero()) {
  render::Scene scene;
  const float spacing = 0.3f;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3f p =
            offset + Eigen::Vector3f((i - 1) * spacing, radius + j * spacing, (k - 1) * spacing);
        scene.spheres.push_back({p, radius, kSphereRed});
        if (i > 0) {
          const Eigen::Vector3f q = p - Eigen::Vector3f(spacing, 0.f, 0.f);
          scene.lines.push_back({q, p, {0.1f, 0.8f, 0.1f}, {0.1f, 0.3f, 0.9f}});
        }
      }
  scene.camera = render::FrameBox({-0.5f, 0.f, -0.5f}, {0.5f, 0.8f, 0.5f}, 30.f, 25.f, kAspect);
  return scene;
}

render::Renderer& SharedRenderer() {
  static render::Renderer renderer(kWidth, kHeight, 4);
  return renderer;
}

const std::uint8_t* Pixel(const render::Image& image, int x, int y) {
  return &image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4];
}

// A lit or shaded sphere pixel: clearly red, whatever the lighting does to its brightness.
bool IsSphereRed(const std::uint8_t* p) {
  return p[0] > 90 && p[0] > p[1] + 40 && p[0] > p[2] + 40;
}

std::vector<bool> RedMask(const render::Image& image) {
  std::vector<bool> mask(static_cast<std::size_t>(image.width) * image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      mask[y * image.width + x] = IsSphereRed(Pixel(image, x, y));
  return mask;
}

// The oracle's pin-hole camera, from the camera alone (rows top-down), not with renderer code:
// a point's pixel (x, y) and its depth along the view direction.
struct Pinhole {
  Pinhole(const render::Camera& c, int width, int height)
      : eye(c.eye),
        forward((c.target - c.eye).normalized()),
        side(forward.cross(c.up).normalized()),
        up(side.cross(forward)),
        focal(0.5f * height / std::tan(0.5f * c.fovYDegrees * 3.14159265f / 180.f)),
        w(width),
        h(height) {}
  Eigen::Vector3f Project(const Eigen::Vector3f& p) const {
    const Eigen::Vector3f d = p - eye;
    const float depth = d.dot(forward);
    return {0.5f * w + focal * d.dot(side) / depth, 0.5f * h - focal * d.dot(up) / depth, depth};
  }
  Eigen::Vector3f eye, forward, side, up;
  float focal;
  int w, h;
};

// The oracle: each sphere projected as a disc of radius r f / depth around its projected centre.
std::vector<bool> ProjectedDiscMask(const render::Scene& scene, int width, int height) {
  const Pinhole pinhole(scene.camera, width, height);
  std::vector<bool> mask(static_cast<std::size_t>(width) * height, false);
  for (const render::Sphere& s : scene.spheres) {
    const Eigen::Vector3f c = pinhole.Project(s.center);
    const float cx = c.x(), cy = c.y(), depth = c.z();
    const float r = pinhole.focal * s.radius / depth;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const float dx = x + 0.5f - cx, dy = y + 0.5f - cy;
        if (dx * dx + dy * dy <= r * r) mask[y * width + x] = true;
      }
  }
  return mask;
}

double Share(const std::vector<bool>& mask) {
  double count = 0;
  for (bool b : mask) count += b;
  return count / static_cast<double>(mask.size());
}

double IntersectionOverUnion(const std::vector<bool>& a, const std::vector<bool>& b) {
  double both = 0, either = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    both += a[i] && b[i];
    either += a[i] || b[i];
  }
  return either > 0 ? both / either : 0.0;
}

// Fraction of pixels whose colour differs by more than `tolerance` in any channel.
double DifferingShare(const render::Image& a, const render::Image& b, int tolerance = 8) {
  double count = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c)
      if (std::abs(a.rgba[i + c] - b.rgba[i + c]) > tolerance) {
        ++count;
        break;
      }
  return count / (a.rgba.size() / 4);
}

// Mean over rows of the standard deviation of luminance along each row.
double RowVariation(const render::Image& image, int firstRow, int lastRow) {
  double sum = 0;
  for (int y = firstRow; y < lastRow; ++y) {
    double mean = 0, square = 0;
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = Pixel(image, x, y);
      const double l = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      mean += l;
      square += l * l;
    }
    mean /= image.width;
    sum += std::sqrt(std::max(0.0, square / image.width - mean * mean));
  }
  return sum / (lastRow - firstRow);
}

render::Image ReadPng(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) throw std::runtime_error(png.message);
  png.format = PNG_FORMAT_RGBA;
  render::Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgba.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
    throw std::runtime_error(png.message);
  }
  return image;
}

TEST(Render, PngRoundTripKeepsSizeAndPixels) {
  const render::Image image = SharedRenderer().Render(GridScene());
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  ASSERT_EQ(image.rgba.size(), static_cast<std::size_t>(kWidth) * kHeight * 4);
  const std::string path = TempPath("roundtrip.png");
  render::WritePng(image, path);
  const render::Image decoded = ReadPng(path);
  std::remove(path.c_str());
  EXPECT_EQ(decoded.width, kWidth);
  EXPECT_EQ(decoded.height, kHeight);
  EXPECT_TRUE(decoded.rgba == image.rgba) << "PNG is lossless: the bytes must come back";
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) ASSERT_EQ(image.rgba[i], 255);
}

TEST(Render, SpheresCoverWhereTheProjectionPutsThem) {
  const render::Scene scene = GridScene();
  const std::vector<bool> red = RedMask(SharedRenderer().Render(scene));
  const std::vector<bool> oracle = ProjectedDiscMask(scene, kWidth, kHeight);
  EXPECT_GT(Share(red), 0.02);
  EXPECT_LT(Share(red), 0.60);
  // Discs stand in for the slightly larger off-axis ellipses, and lit rims and highlights are
  // not "red", so agreement is close but not exact; an upside-down image would score ~0.2.
  EXPECT_NEAR(Share(red) / Share(oracle), 1.0, 0.15);
  EXPECT_GT(IntersectionOverUnion(red, oracle), 0.8);
}

TEST(Render, CoverageFollowsTheSpheresSize) {
  const render::Scene big = GridScene(0.08f), small = GridScene(0.04f);
  const double measured =
      Share(RedMask(SharedRenderer().Render(small))) / Share(RedMask(SharedRenderer().Render(big)));
  const double expected = Share(ProjectedDiscMask(small, kWidth, kHeight)) /
                          Share(ProjectedDiscMask(big, kWidth, kHeight));
  EXPECT_NEAR(measured, expected, 0.2 * expected);  // About 1/4, less the occlusion of big ones.
}

TEST(Render, MovedSpheresGiveADifferentImageAtTheirNewPlace) {
  const render::Scene moved = GridScene(0.08f, {0.25f, 0.f, -0.1f});
  const render::Image before = SharedRenderer().Render(GridScene());
  const render::Image after = SharedRenderer().Render(moved);
  EXPECT_GT(DifferingShare(before, after), 0.02);
  EXPECT_GT(IntersectionOverUnion(RedMask(after), ProjectedDiscMask(moved, kWidth, kHeight)), 0.8);
}

TEST(Render, FloorFillsTheBottomRowsAndSkyTheTop) {
  render::Scene scene = GridScene();
  scene.camera = render::FrameBox({-0.5f, 0.f, -0.5f}, {0.5f, 0.8f, 0.5f}, 30.f, 8.f, kAspect);
  const render::Image withFloor = SharedRenderer().Render(scene);
  scene.drawFloor = false;
  const render::Image withoutFloor = SharedRenderer().Render(scene);
  const int band = kHeight / 10;
  // The top rows look above the horizon: sky only, the floor cannot change them.
  render::Image topWith = withFloor, topWithout = withoutFloor;
  topWith.rgba.resize(static_cast<std::size_t>(band) * kWidth * 4);
  topWithout.rgba.resize(topWith.rgba.size());
  EXPECT_EQ(DifferingShare(topWith, topWithout, 2), 0.0);
  // The bottom rows look down at the floor, whose checker makes them vary along each row,
  // where the background's gradient is smooth across.
  const double floorVariation = RowVariation(withFloor, kHeight - band, kHeight);
  EXPECT_GT(floorVariation, 4.0);
  EXPECT_GT(floorVariation, 4.0 * RowVariation(withoutFloor, kHeight - band, kHeight));
  EXPECT_GT(DifferingShare(withFloor, withoutFloor, 2), 0.3);
}

TEST(Render, SpheresShadowTheFloor) {
  render::Scene scene = GridScene();
  scene.lines.clear();
  const render::Image lit = SharedRenderer().Render(scene);
  const std::vector<bool> red = RedMask(lit);
  scene.spheres.clear();
  const render::Image bare = SharedRenderer().Render(scene);
  // Outside the spheres themselves, every pixel that changed is floor in their shadow.
  double darker = 0, brighter = 0;
  for (int i = 0; i < kWidth * kHeight; ++i) {
    if (red[i]) continue;
    const int delta = lit.rgba[i * 4 + 1] - bare.rgba[i * 4 + 1];
    darker += delta < -20;
    brighter += delta > 20;
  }
  EXPECT_GT(darker / (kWidth * kHeight), 0.01);
  EXPECT_LT(brighter, 0.25 * darker);  // Only the spheres' anti-aliased rims may brighten.
}

// Where the pin-hole camera puts world point p on a width x height image, rows top-down.
Eigen::Vector2f Project(const render::Camera& c, const Eigen::Vector3f& p, int width, int height) {
  const Eigen::Vector3f forward = (c.target - c.eye).normalized();
  const Eigen::Vector3f side = forward.cross(c.up).normalized();
  const Eigen::Vector3f up = side.cross(forward);
  const float focal = 0.5f * height / std::tan(0.5f * c.fovYDegrees * 3.14159265f / 180.f);
  const Eigen::Vector3f d = p - c.eye;
  return {0.5f * width + focal * d.dot(side) / d.dot(forward),
          0.5f * height - focal * d.dot(up) / d.dot(forward)};
}

TEST(Render, LinesCoverTheirLengthTimesTheirWidth) {
  render::Scene scene;
  scene.drawFloor = false;
  scene.lineWidthPixels = 3.f;
  scene.camera = render::FrameBox({-1.f, 0.f, -1.f}, {1.f, 1.f, 1.f}, 20.f, 20.f, kAspect);
  const Eigen::Vector3f a(-0.8f, 0.5f, 0.2f), b(0.8f, 0.7f, -0.2f), green(0.05f, 0.9f, 0.05f);
  scene.lines.push_back({a, b, green, green});
  const render::Image image = SharedRenderer().Render(scene);
  double covered = 0;  // Anti-aliased edge pixels count by how green they are.
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    const double excess = image.rgba[i + 1] - 0.5 * (image.rgba[i] + image.rgba[i + 2]);
    covered += std::clamp(excess / 150.0, 0.0, 1.0);
  }
  const float length =
      (Project(scene.camera, b, kWidth, kHeight) - Project(scene.camera, a, kWidth, kHeight))
          .norm();
  EXPECT_NEAR(covered / (length * scene.lineWidthPixels), 1.0, 0.3);
}

TEST(Render, MultisamplingSmoothsOnlyTheSpheresEdges) {
  render::Renderer aliased(kWidth, kHeight, 0);
  render::Scene scene = GridScene();
  scene.lines.clear();
  const double changed = DifferingShare(aliased.Render(scene), SharedRenderer().Render(scene), 12);
  // The spheres' outlines are ~2 % of the pixels here; interiors, floor and sky stay the same.
  EXPECT_GT(changed, 0.005);
  EXPECT_LT(changed, 0.08);
}

TEST(Render, RepeatedAndInterleavedRendersAreIdentical) {
  const render::Scene scene = GridScene();
  const render::Image first = SharedRenderer().Render(scene);
  render::Renderer other(64, 48, 4);  // A second context, made current in between.
  const render::Image small = other.Render(scene);
  EXPECT_EQ(small.width, 64);
  EXPECT_EQ(small.height, 48);
  const render::Image second = SharedRenderer().Render(scene);
  EXPECT_TRUE(first.rgba == second.rgba);
}

TEST(Render, FrameBoxFitsAllCornersWithAMargin) {
  const Eigen::Vector3f lo(-1.f, 0.f, -0.5f), hi(2.f, 1.f, 0.5f);
  for (float azimuth : {0.f, 45.f, 120.f}) {
    for (float elevation : {0.f, 30.f, 90.f}) {
      const render::Camera c = render::FrameBox(lo, hi, azimuth, elevation, kAspect);
      // Project the corners: all inside, and the outermost at the 1/1.1 margin.
      float extent = 0.f;
      const Eigen::Vector3f f = (c.target - c.eye).normalized();
      const Eigen::Vector3f s = f.cross(c.up).normalized(), u = s.cross(f);
      const float t = std::tan(0.5f * c.fovYDegrees * 3.14159265f / 180.f);
      for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3f corner((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                                     (i & 4) ? hi.z() : lo.z());
        const Eigen::Vector3f d = corner - c.eye;
        extent = std::max({extent, std::abs(d.dot(s) / d.dot(f)) / (t * kAspect),
                           std::abs(d.dot(u) / d.dot(f)) / t});
      }
      EXPECT_LE(extent, 1.f / 1.1f + 1e-4f) << azimuth << " " << elevation;
      EXPECT_GT(extent, 0.85f) << azimuth << " " << elevation;
    }
  }
}

TEST(Render, WritePngToAnUnwritablePathThrowsAndLeavesNoFile) {
  const render::Image image = SharedRenderer().Render(GridScene());
  const std::string missingDir = TempPath("no_such_dir") + "/frame.png";
  try {
    render::WritePng(image, missingDir);
    FAIL() << "WritePng into a missing directory must throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missingDir), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(missingDir));
  // A directory in the way: refused before anything is written, and no temporary beside it.
  const std::string directory = TempPath("a_directory.png");
  std::filesystem::create_directories(directory);
  EXPECT_THROW(render::WritePng(image, directory), std::runtime_error);
  EXPECT_TRUE(std::filesystem::is_directory(directory));
  const std::string stem = std::filesystem::path(directory).filename().string();
  for (const auto& entry : std::filesystem::directory_iterator(testing::TempDir())) {
    const std::string name = entry.path().filename().string();
    EXPECT_FALSE(name != stem && name.rfind(stem, 0) == 0) << "left behind: " << name;
  }
  std::filesystem::remove(directory);
}

// ViewRay and ProjectToImage against the oracle's pin-hole camera: the pixel of each sphere's
// centre, and the ray through that pixel passing through the centre.
TEST(Render, ViewRayAndProjectToImageAgreeWithThePinholeModel) {
  const render::Scene scene = GridScene();
  const Pinhole pinhole(scene.camera, kWidth, kHeight);
  for (const render::Sphere& s : scene.spheres) {
    Eigen::Vector2f pixel;
    ASSERT_TRUE(render::ProjectToImage(scene.camera, s.center, kWidth, kHeight, pixel));
    const Eigen::Vector3f expected = pinhole.Project(s.center);
    EXPECT_LT((pixel - expected.head<2>()).norm(), 1e-3f);
    const Eigen::Vector3f ray =
        render::ViewRay(scene.camera, pixel.x(), pixel.y(), kWidth, kHeight);
    EXPECT_NEAR(ray.norm(), 1.f, 1e-5f);
    const Eigen::Vector3f toCenter = s.center - scene.camera.eye;
    EXPECT_LT((toCenter - toCenter.dot(ray) * ray).norm(), 1e-5f * toCenter.norm());
  }
  Eigen::Vector2f untouched(-7.f, -7.f);
  const Eigen::Vector3f behind = 2.f * scene.camera.eye - scene.camera.target;
  EXPECT_FALSE(render::ProjectToImage(scene.camera, behind, kWidth, kHeight, untouched));
  EXPECT_EQ(untouched, Eigen::Vector2f(-7.f, -7.f));
}

// A red quad of two triangles, opaque: it covers the polygon its corners project to.
render::Scene QuadScene(float opacity) {
  render::Scene scene = GridScene();
  scene.spheres.clear(), scene.lines.clear();
  render::Mesh quad;
  quad.positions = {
      {-0.4f, 0.1f, 0.3f}, {0.4f, 0.1f, 0.3f}, {0.4f, 0.6f, 0.3f}, {-0.4f, 0.6f, 0.3f}};
  quad.triangles = {0, 1, 2, 0, 2, 3};
  quad.color = kSphereRed;
  quad.opacity = opacity;
  scene.meshes.push_back(quad);
  return scene;
}

TEST(Render, AMeshCoversWhereItsTrianglesProject) {
  const render::Scene scene = QuadScene(1.f);
  const Pinhole pinhole(scene.camera, kWidth, kHeight);
  std::vector<Eigen::Vector2f> corner;
  for (const Eigen::Vector3f& p : scene.meshes[0].positions)
    corner.push_back(pinhole.Project(p).head<2>());
  // Inside the convex projected quad: on the same side of each of its four edges.
  std::vector<bool> oracle(static_cast<std::size_t>(kWidth) * kHeight);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const Eigen::Vector2f q(x + 0.5f, y + 0.5f);
      int positive = 0;
      for (int e = 0; e < 4; ++e) {
        const Eigen::Vector2f a = corner[e], b = corner[(e + 1) % 4];
        positive += (b - a).x() * (q - a).y() - (b - a).y() * (q - a).x() > 0;
      }
      oracle[y * kWidth + x] = positive == 0 || positive == 4;
    }
  const std::vector<bool> red = RedMask(SharedRenderer().Render(scene));
  EXPECT_GT(Share(oracle), 0.05);
  EXPECT_GT(IntersectionOverUnion(red, oracle), 0.95);
}

// Half translucent over the floor and sky: redder than the floor, less red than the opaque quad,
// and what is behind it still shows (the floor's checker varies across the quad).
TEST(Render, ATranslucentMeshLetsWhatIsBehindItShow) {
  const render::Image opaque = SharedRenderer().Render(QuadScene(1.f));
  const render::Image translucent = SharedRenderer().Render(QuadScene(0.4f));
  render::Scene none = QuadScene(1.f);
  none.meshes.clear();
  const render::Image bare = SharedRenderer().Render(none);
  Eigen::Vector2f center;
  ASSERT_TRUE(render::ProjectToImage(none.camera, {0.f, 0.35f, 0.3f}, kWidth, kHeight, center));
  const int x = static_cast<int>(center.x()), y = static_cast<int>(center.y());
  const auto redness = [&](const render::Image& image) {
    const std::uint8_t* p = Pixel(image, x, y);
    return int(p[0]) - (int(p[1]) + int(p[2])) / 2;
  };
  EXPECT_GT(redness(translucent), redness(bare) + 30);
  EXPECT_LT(redness(translucent), redness(opaque) - 30);
}

// Smooth normals of an octahedron: by symmetry each is its vertex's own direction.
TEST(Render, SmoothNormalsOfAnOctahedronPointAwayFromItsCentre) {
  render::Mesh octahedron;
  octahedron.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (std::uint32_t x : {0u, 1u})
    for (std::uint32_t y : {2u, 3u})
      for (std::uint32_t z : {4u, 5u}) {
        // Counter-clockwise seen from outside: the sign of the octant decides the order.
        const bool flip = ((x == 1) + (y == 3) + (z == 5)) % 2 == 1;
        octahedron.triangles.insert(octahedron.triangles.end(), {x, flip ? z : y, flip ? y : z});
      }
  const std::vector<Eigen::Vector3f> normals = render::detail::SmoothNormals(octahedron);
  for (std::size_t i = 0; i < normals.size(); ++i)
    EXPECT_LT((normals[i] - octahedron.positions[i]).norm(), 1e-6f) << "vertex " << i;
}

TEST(Render, BadMeshesAreRefusedByName) {
  const auto refused = [](const std::function<void(render::Mesh&)>& spoil, const char* what) {
    render::Scene scene = QuadScene(1.f);
    spoil(scene.meshes[0]);
    try {
      SharedRenderer().Render(scene);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("meshes[0]"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refused([](render::Mesh& m) { m.triangles.push_back(0); }, "multiple of 3");
  refused([](render::Mesh& m) { m.triangles[4] = 9; }, "triangle index 9");
  refused([](render::Mesh& m) { m.normals.resize(3); }, "3 normals for 4 positions");
  refused([](render::Mesh& m) { m.opacity = 0.f; }, "opacity");
  refused([](render::Mesh& m) { m.opacity = std::nanf(""); }, "opacity");
  refused([](render::Mesh& m) { m.positions[1].x() = std::nanf(""); }, "not finite");
}

TEST(Render, RejectsBadArguments) {
  EXPECT_THROW(render::Renderer(0, 180), std::runtime_error);
  EXPECT_THROW(render::Renderer(320, -1), std::runtime_error);
  EXPECT_THROW(render::Renderer(320, 180, 1000), std::runtime_error);
  render::Scene scene = GridScene();
  scene.camera.target = scene.camera.eye;
  EXPECT_THROW(SharedRenderer().Render(scene), std::invalid_argument);
  render::Image broken{4, 4, std::vector<std::uint8_t>(10)};
  const std::string path = TempPath("broken.png");
  EXPECT_THROW(render::WritePng(broken, path), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(path));
}

// ---- WritePng's files: whole, beside the target, never over anything but a regular file ------

namespace fs = std::filesystem;

// Pixels from a fixed linear congruential sequence: incompressible, so that the PNG is about as
// large as the raw pixels (what the file size limit below needs).
render::Image Noise(int width, int height) {
  render::Image image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4)};
  std::uint32_t x = 12345;
  for (std::uint8_t& byte : image.rgba) byte = std::uint8_t((x = x * 1664525u + 1013904223u) >> 24);
  return image;
}

std::string Contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void Put(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

bool IsPng(const fs::path& path, int width, int height) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) return false;
  const bool size = int(png.width) == width && int(png.height) == height;
  png_image_free(&png);
  return size;
}

// Each test in a folder of its own, so that "nothing else is left" is a listing of it.
class PngFiles : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) /
           ("pointmass_png_files_" + std::to_string(::getpid()) + "_" +
            testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::set<std::string> Names() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_))
      names.insert(entry.path().filename().string());
    return names;
  }
  // WritePng must throw a message naming the path and saying `why`.
  void ExpectRefused(const fs::path& path, const std::string& why) {
    try {
      render::WritePng(image_, path.string());
      ADD_FAILURE() << "WritePng(" << path << ") was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  }

  fs::path dir_;
  const render::Image image_ = Noise(32, 16);
};

TEST_F(PngFiles, AFifoIsRefusedNeverOpenedNorReplaced) {
  // A FIFO stands for a device here (the issue: -o /dev/full replaced the device node as root);
  // opening it would block, so passing at all shows the writer never opens the target.
  const fs::path fifo = dir_ / "out.png";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  ExpectRefused(fifo, "a FIFO");
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
  EXPECT_EQ(Names(), std::set<std::string>{"out.png"});
}

TEST_F(PngFiles, ASymlinkToARegularFileIsFollowedAndStays) {
  Put(dir_ / "real.png", "an older picture");
  fs::create_symlink("real.png", dir_ / "link.png");
  render::WritePng(image_, (dir_ / "link.png").string());
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.png"));
  EXPECT_EQ(fs::read_symlink(dir_ / "link.png"), fs::path("real.png"));
  EXPECT_TRUE(IsPng(dir_ / "real.png", 32, 16));
  EXPECT_EQ(Names(), (std::set<std::string>{"link.png", "real.png"}));
}

TEST_F(PngFiles, SymlinksToAnythingElseAreRefusedAndStay) {
  ASSERT_EQ(mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  fs::create_directory(dir_ / "folder");
  fs::create_symlink("fifo", dir_ / "to_fifo.png");
  fs::create_symlink("folder", dir_ / "to_folder.png");
  fs::create_symlink("missing.png", dir_ / "dangling.png");
  fs::create_symlink("loop.png", dir_ / "loop.png");
  const std::set<std::string> before = Names();
  ExpectRefused(dir_ / "to_fifo.png", "a FIFO");
  ExpectRefused(dir_ / "to_folder.png", "a directory");
  ExpectRefused(dir_ / "dangling.png", "dangling");
  ExpectRefused(dir_ / "loop.png", "symbolic link");
  EXPECT_EQ(Names(), before);
  for (const char* link : {"to_fifo.png", "to_folder.png", "dangling.png", "loop.png"})
    EXPECT_TRUE(fs::is_symlink(dir_ / link)) << link;
  EXPECT_FALSE(fs::exists(dir_ / "missing.png"));
  EXPECT_TRUE(fs::is_empty(dir_ / "folder"));
}

TEST_F(PngFiles, AUsersOwnTmpFileIsLeftAlone) {
  // The old writer wrote out.png.tmp and renamed it: the user's file of that name was lost.
  Put(dir_ / "out.png.tmp", "the user's own notes");
  render::WritePng(image_, (dir_ / "out.png").string());
  EXPECT_EQ(Contents(dir_ / "out.png.tmp"), "the user's own notes");
  EXPECT_TRUE(IsPng(dir_ / "out.png", 32, 16));
  EXPECT_EQ(Names(), (std::set<std::string>{"out.png", "out.png.tmp"}));
}

TEST_F(PngFiles, AFailedWriteKeepsTheOldFileAndRemovesOnlyItsOwnTemporary) {
  // The write fails part way (a file size limit, as a full disk would): the earlier out.png and
  // the user's out.png.tmp stay as they were, and the writer's own temporary is gone.
  Put(dir_ / "out.png", "the earlier picture");
  Put(dir_ / "out.png.tmp", "the user's own notes");
  const render::Image big = Noise(128, 128);  // ~64 KiB of incompressible pixels
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit small = saved;
  small.rlim_cur = 4096;
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of the signal
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    render::WritePng(big, (dir_ / "out.png").string());
  } catch (const std::runtime_error& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("out.png"), std::string::npos) << e.what();
  }
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous);
  EXPECT_TRUE(threw);
  EXPECT_EQ(Contents(dir_ / "out.png"), "the earlier picture");
  EXPECT_EQ(Contents(dir_ / "out.png.tmp"), "the user's own notes");
  EXPECT_EQ(Names(), (std::set<std::string>{"out.png", "out.png.tmp"}));
}

TEST_F(PngFiles, StagedFramesReplaceNothingUntilCommitted) {
  // A sequence stages every frame before it commits any: dropping the staged frames (a failure
  // part way) leaves the frames that were there as they were.
  Put(dir_ / "seq_0000.png", "frame 0 of an earlier run");
  {
    std::vector<render::StagedPng> staged;
    staged.emplace_back(image_, (dir_ / "seq_0000.png").string());
    staged.emplace_back(image_, (dir_ / "seq_0001.png").string());
    EXPECT_EQ(Names().size(), 3u);  // the earlier frame and two temporaries
    EXPECT_EQ(Contents(dir_ / "seq_0000.png"), "frame 0 of an earlier run");
  }
  EXPECT_EQ(Names(), std::set<std::string>{"seq_0000.png"});
  EXPECT_EQ(Contents(dir_ / "seq_0000.png"), "frame 0 of an earlier run");
  std::vector<render::StagedPng> staged;
  for (const char* name : {"seq_0000.png", "seq_0001.png"})
    staged.emplace_back(image_, (dir_ / name).string());
  for (render::StagedPng& frame : staged) frame.Commit();
  EXPECT_TRUE(IsPng(dir_ / "seq_0000.png", 32, 16));
  EXPECT_TRUE(IsPng(dir_ / "seq_0001.png", 32, 16));
  EXPECT_EQ(Names(), (std::set<std::string>{"seq_0000.png", "seq_0001.png"}));
}

TEST_F(PngFiles, TemporariesAreCreatedExclusivelyBesideTheTarget) {
  // Two staged files for one target get two names, each new, in the target's folder.
  render::StagedFile a((dir_ / "out.png").string()), b((dir_ / "out.png").string());
  EXPECT_NE(a.Temporary(), b.Temporary());
  EXPECT_EQ(fs::path(a.Temporary()).parent_path(), dir_);
  EXPECT_EQ(fs::path(a.Temporary()).filename().string().rfind("out.png.", 0), 0u);
  EXPECT_EQ(Names().size(), 2u);
  a.Commit();
  EXPECT_EQ(Names().size(), 2u);  // out.png and b's temporary
  EXPECT_TRUE(fs::exists(dir_ / "out.png"));
}

}  // namespace
