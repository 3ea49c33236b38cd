// The picture, through the program's own code path (RunProgram, as `jelly_cube` runs it): the PNG
// decodes, has the asked size, shows the cube in its colour over a plausible share of the frame,
// and frames at different times differ. No pixel hashes: Mesa builds differ in their rounding.
#include <gtest/gtest.h>
#include <png.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "picture.hpp"
#include "program.hpp"

namespace jelly {
namespace {

namespace fs = std::filesystem;

struct Decoded {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

Decoded ReadPng(const fs::path& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Decoded out;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    ADD_FAILURE() << path << ": " << image.message;
    return out;
  }
  image.format = PNG_FORMAT_RGBA;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgba.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr)) {
    ADD_FAILURE() << path << ": " << image.message;
    out = {};
  }
  return out;
}

// Pixels of the cube's lime: green well above red and blue (the floor, sky and springs are
// grey, red or blue; the grab is orange).
double CubeShare(const Decoded& image) {
  std::size_t lime = 0;
  for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
    const int r = image.rgba[i], g = image.rgba[i + 1], b = image.rgba[i + 2];
    lime += g > r + 40 && g > b + 60;
  }
  return double(lime) / (double(image.width) * image.height);
}

// Share of pixels whose colour differs by more than 48 levels in some channel.
double Difference(const Decoded& a, const Decoded& b) {
  std::size_t differ = 0;
  for (std::size_t i = 0; i + 3 < a.rgba.size(); i += 4) {
    bool d = false;
    for (int c = 0; c < 3; ++c) d = d || std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])) > 48;
    differ += d;
  }
  return double(differ) / (double(a.width) * a.height);
}

class Picture : public testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() / ("jelly_cube_image_test_" + std::to_string(::getpid()) + "_" +
                                     testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  int Run(std::vector<std::string> args) {
    args.insert(args.begin(), "jelly_cube");
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    out_.str(""), err_.str("");
    return RunProgram(static_cast<int>(argv.size()), argv.data(), out_, err_);
  }

  fs::path dir_;
  std::ostringstream out_, err_;
};

TEST_F(Picture, SmallFrameShowsTheCube) {
  const fs::path png = dir_ / "cube.png";
  ASSERT_EQ(Run({"--width", "320", "--height", "180", "-o", png.string()}), 0) << err_.str();
  const Decoded image = ReadPng(png);
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 180);
  // Framed by its bounding box, the cube fills a good part of the frame, though not all of it.
  const double share = CubeShare(image);
  EXPECT_GT(share, 0.015);  // measured 0.036 at 320x180
  EXPECT_LT(share, 0.4);
  EXPECT_NE(out_.str().find("1036 springs"), std::string::npos) << out_.str();
  EXPECT_FALSE(fs::exists(png.string() + ".tmp"));
}

TEST_F(Picture, FramesAtDifferentTimesDiffer) {
  ASSERT_EQ(Run({"-W", "160", "-H", "90", "--time", "3", "--frames", "3", "--no-video", "-o",
                 (dir_ / "seq.png").string()}),
            0)
      << err_.str();
  const Decoded first = ReadPng(dir_ / "seq_0000.png"), middle = ReadPng(dir_ / "seq_0001.png"),
                last = ReadPng(dir_ / "seq_0002.png");
  ASSERT_EQ(first.rgba.size(), middle.rgba.size());
  ASSERT_EQ(first.rgba.size(), last.rgba.size());
  EXPECT_GT(Difference(first, middle), 0.005);  // falling, then sitting on the floor
  EXPECT_GT(Difference(middle, last), 0.005);   // held up by the grab
  EXPECT_GT(CubeShare(first), 0.005);           // the cube is in every frame of the stage
  EXPECT_GT(CubeShare(last), 0.005);
  EXPECT_FALSE(fs::exists(dir_ / "seq_0003.png"));
}

TEST_F(Picture, RopeAndClothRender) {
  for (const char* scene : {"rope", "cloth"}) {
    const fs::path png = dir_ / (std::string(scene) + ".png");
    ASSERT_EQ(Run({"--scene", scene, "-W", "160", "-H", "90", "-o", png.string()}), 0)
        << err_.str();
    const Decoded image = ReadPng(png);
    EXPECT_EQ(image.width, 160);
    EXPECT_EQ(CubeShare(image), 0.0) << scene;  // no lime: their points have colours of their own
  }
}

TEST_F(Picture, BlownUpRunWritesNothing) {
  const fs::path png = dir_ / "euler.png";
  EXPECT_EQ(Run({"-a", "euler", "--zeta", "0.05", "--dt", "0.004", "--allow-unstable", "-W", "64",
                 "-H", "36", "-o", png.string()}),
            1);
  EXPECT_NE(err_.str().find("blew up"), std::string::npos) << err_.str();
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace jelly
