// The picture, through the program's own code path (RunProgram, as `jelly_cube` runs it): the PNG
// decodes, has the asked size, shows the cube in its colour over a plausible share of the frame,
// and frames at different times differ. No pixel hashes: Mesa builds differ in their rounding.
#include <gtest/gtest.h>
#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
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

  std::set<std::string> Names() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_))
      names.insert(entry.path().filename().string());
    return names;
  }

  fs::path dir_;
  std::ostringstream out_, err_;
};

std::string Contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void Put(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A quick, small picture run: 0.1 s simulated, 64 x 36 pixels.
const std::vector<std::string> kQuick = {"-W", "64", "-H", "36", "--time", "0.1", "--at", "0.1"};

std::vector<std::string> Quick(std::vector<std::string> args) {
  args.insert(args.end(), kQuick.begin(), kQuick.end());
  return args;
}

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

// The skin fills the gaps between the points: more of the frame is jelly than with the points.
TEST_F(Picture, TheSkinLookShowsTheJellyWhereThePointsLeaveGaps) {
  const fs::path points = dir_ / "points.png", skin = dir_ / "skin.png";
  ASSERT_EQ(Run({"-W", "320", "-H", "180", "-o", points.string()}), 0) << err_.str();
  ASSERT_EQ(Run({"-W", "320", "-H", "180", "--look", "skin", "-o", skin.string()}), 0)
      << err_.str();
  const double pointsShare = CubeShare(ReadPng(points)), skinShare = CubeShare(ReadPng(skin));
  EXPECT_GT(skinShare, 1.3 * pointsShare) << pointsShare;
  EXPECT_LT(skinShare, 0.4);
}

// The viewer keeps drawing a run the user made blow up: what is left of it, in either look.
TEST(Frame, ABlownUpStateDrawsWhatIsLeftOfItInEitherLook) {
  Settings s = DefaultSettings(SceneKind::Cube);
  s.algorithm = pointmass::Algorytm::Euler, s.zeta = 0.05, s.timeStep = 0.004;
  Simulation simulation(s);
  EXPECT_FALSE(simulation.AdvanceTo(5.0));
  ASSERT_TRUE(simulation.BlownUpAt().has_value());
  render::Renderer renderer(64, 36, 0);
  for (Look look : {Look::Points, Look::Skin}) {
    View view;
    view.look = look, view.width = 64, view.height = 36;
    const render::Scene frame = MakeFrame(simulation, view);
    for (const render::Sphere& sphere : frame.spheres)
      EXPECT_TRUE(!(sphere.radius > 0.f) || sphere.center.allFinite());
    for (const render::Line& line : frame.lines)
      EXPECT_TRUE(line.a.allFinite() && line.b.allFinite());
    EXPECT_NO_THROW(renderer.Render(frame));
  }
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

// ---- Where the files go: never over anything but a regular file, never a file of the user's ---

TEST_F(Picture, AFifoAsOutputIsRefusedBeforeSimulating) {
  // The issue: -o /dev/full, run as root, replaced the device node with a PNG and said "wrote".
  // A FIFO stands for the device; the program must leave it be and say so before any work.
  const fs::path fifo = dir_ / "out.png";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(Run(Quick({"-o", fifo.string()})), 2);
  EXPECT_NE(err_.str().find("--output " + fifo.string() + ": it is a FIFO"), std::string::npos)
      << err_.str();
  EXPECT_EQ(out_.str(), "");  // nothing simulated
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
  EXPECT_EQ(Names(), std::set<std::string>{"out.png"});
  // The same for a frame of a sequence, and through a symbolic link.
  fs::create_symlink("out.png", dir_ / "seq_0001.png");
  EXPECT_EQ(Run({"--frames", "3", "--no-video", "--time", "0.1", "-W", "64", "-H", "36", "-o",
                 (dir_ / "seq.png").string()}),
            2);
  EXPECT_NE(err_.str().find("seq_0001.png: it is a symbolic link to"), std::string::npos)
      << err_.str();
  EXPECT_EQ(out_.str(), "");
  EXPECT_EQ(Names(), (std::set<std::string>{"out.png", "seq_0001.png"}));
  // And for the video of a sequence, refused before ffmpeg is looked for.
  ASSERT_EQ(mkfifo((dir_ / "clip.mp4").c_str(), 0600), 0);
  EXPECT_EQ(Run({"--frames", "3", "--time", "0.1", "-W", "64", "-H", "36", "-o",
                 (dir_ / "clip.png").string()}),
            2);
  EXPECT_NE(err_.str().find("clip.mp4: it is a FIFO"), std::string::npos) << err_.str();
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(dir_ / "clip.mp4")));
  EXPECT_EQ(Names(), (std::set<std::string>{"clip.mp4", "out.png", "seq_0001.png"}));
}

TEST_F(Picture, AnOutputLinkedToARegularFileIsWrittenThroughTheLink) {
  Put(dir_ / "real.png", "an older picture");
  fs::create_symlink("real.png", dir_ / "link.png");
  ASSERT_EQ(Run(Quick({"-o", (dir_ / "link.png").string()})), 0) << err_.str();
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.png"));
  EXPECT_EQ(ReadPng(dir_ / "real.png").width, 64);
  EXPECT_EQ(Names(), (std::set<std::string>{"link.png", "real.png"}));
}

TEST_F(Picture, AUsersOwnTmpFileBesideTheOutputIsLeftAlone) {
  Put(dir_ / "cube.png.tmp", "the user's own notes");
  ASSERT_EQ(Run(Quick({"-o", (dir_ / "cube.png").string()})), 0) << err_.str();
  EXPECT_EQ(Contents(dir_ / "cube.png.tmp"), "the user's own notes");
  EXPECT_EQ(ReadPng(dir_ / "cube.png").width, 64);
  EXPECT_EQ(Names(), (std::set<std::string>{"cube.png", "cube.png.tmp"}));
}

TEST_F(Picture, VideosLeaveAUsersOwnTmpFilesAlone) {
  // ffmpeg writes into a temporary of the program's own, not <output>.mp4.tmp.
  if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0) GTEST_SKIP() << "no ffmpeg on PATH";
  Put(dir_ / "clip.mp4.tmp", "the user's own mp4 notes");
  Put(dir_ / "clip.gif.tmp", "the user's own gif notes");
  ASSERT_EQ(Run({"--frames", "3", "--time", "0.1", "-W", "64", "-H", "36", "-o",
                 (dir_ / "clip.png").string()}),
            0)
      << err_.str();
  EXPECT_EQ(Contents(dir_ / "clip.mp4.tmp"), "the user's own mp4 notes");
  EXPECT_EQ(Contents(dir_ / "clip.gif.tmp"), "the user's own gif notes");
  EXPECT_GT(fs::file_size(dir_ / "clip.mp4"), 0u);
  EXPECT_GT(fs::file_size(dir_ / "clip.gif"), 0u);
  EXPECT_EQ(Names(), (std::set<std::string>{"clip.gif", "clip.gif.tmp", "clip.mp4", "clip.mp4.tmp",
                                            "clip_0000.png", "clip_0001.png", "clip_0002.png"}));
}

TEST_F(Picture, AFailedSequenceKeepsTheFramesThatWereThere) {
  // The issue: a failed --frames run deleted the frames it had written over, earlier runs' ones.
  // Here the run blows up after its first frames; every file that was there stays as it was.
  Put(dir_ / "seq_0000.png", "frame 0 of an earlier run");
  Put(dir_ / "seq_0003.png", "frame 3 of an earlier run");
  Put(dir_ / "seq.png.tmp", "the user's own notes");
  EXPECT_EQ(
      Run({"--frames", "5", "-a", "euler", "--zeta", "0.05", "--dt", "0.004", "--allow-unstable",
           "-W", "64", "-H", "36", "--no-video", "-o", (dir_ / "seq.png").string()}),
      1);
  EXPECT_NE(err_.str().find("blew up"), std::string::npos) << err_.str();
  EXPECT_EQ(Contents(dir_ / "seq_0000.png"), "frame 0 of an earlier run");
  EXPECT_EQ(Contents(dir_ / "seq_0003.png"), "frame 3 of an earlier run");
  EXPECT_EQ(Contents(dir_ / "seq.png.tmp"), "the user's own notes");
  EXPECT_EQ(Names(), (std::set<std::string>{"seq.png.tmp", "seq_0000.png", "seq_0003.png"}));
}

TEST_F(Picture, AnEmptyOutputIsRefused) {
  // -o "" once meant the default name in the current directory; run here, so that a regression
  // writes into this test's folder and the check below sees it.
  const fs::path previous = fs::current_path();
  fs::current_path(dir_);
  const int status = Run(Quick({"-o", ""}));
  fs::current_path(previous);
  EXPECT_EQ(status, 2);
  EXPECT_NE(err_.str().find("--output \"\" is empty"), std::string::npos) << err_.str();
  EXPECT_EQ(out_.str(), "");
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace jelly
