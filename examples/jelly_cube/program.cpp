// The jelly_cube command line (CLI11): options, report, PNG, PNG sequence, MP4 and GIF.
#include "program.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "picture.hpp"
#include "png_writer.hpp"
#include "renderer.hpp"
#include "scene.hpp"

extern char** environ;

namespace jelly {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A bad option or setting: reported with exit code 2, before anything is simulated or written.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Format(const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return buffer;
}

// Seconds as the report prints them: "1 ms", "0.25 ms", "2.2 s".
std::string Duration(double seconds) {
  return seconds < 0.1 ? Format("%.4g ms", seconds * 1e3) : Format("%.4g s", seconds);
}

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The picture time of each scene's default run: the cube hanging from the grab, most strained;
// the braid mid-whip; the cloth's corner pulled out.
double DefaultPictureTime(SceneKind scene) {
  switch (scene) {
    case SceneKind::Cube: return 2.5;
    case SceneKind::Rope: return 1.15;
    case SceneKind::Cloth: return 3.0;
    case SceneKind::Cubes: return 0.27;  // as they meet
    case SceneKind::Tear: return 2.2;    // the crate through the cloth
  }
  return 0;
}

std::string DefaultOutput(SceneKind scene) {
  return scene == SceneKind::Cube ? "jelly_cube.png" : std::string(SceneName(scene)) + ".png";
}

// The file name of frame i of a sequence: <stem>_0007.png.
std::string FramePath(const fs::path& output, int i) {
  fs::path p = output;
  p.replace_extension();
  return p.string() + Format("_%04d.png", i);
}

std::string WithExtension(const fs::path& output, const char* extension) {
  fs::path p = output;
  p.replace_extension(extension);
  return p.string();
}

// Every file the run will write (files, named after --output) can be put in place, checked before
// anything is simulated: its directory exists and is writable, and nothing but a regular file (or
// a symbolic link to one) is there; the writer refuses a device, FIFO, socket or directory again
// (render::StagedFile), this only says so before the work.
void RequireWritable(const fs::path& output, const std::vector<std::string>& files) {
  const std::string option = "--output " + output.string();
  std::error_code ec;
  const fs::path dir = output.has_parent_path() ? output.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec))
    throw UsageError(option + ": directory " + dir.string() + " does not exist");
  std::string checked;  // the last directory found writable: a sequence has one for all frames
  for (const std::string& file : files) {
    const render::WriteTarget target = render::ResolveWriteTarget(file);
    const std::string what = file == output.string() ? option : option + ": " + file;
    if (!target.refusal.empty()) throw UsageError(what + ": " + target.refusal);
    const fs::path p(target.file);
    const std::string where = p.has_parent_path() ? p.parent_path().string() : std::string(".");
    if (where == checked) continue;
    if (access(where.c_str(), W_OK) != 0)
      throw UsageError(what + ": directory " + where + " is not writable");
    checked = where;
  }
}

// The first executable `name` on PATH, or empty.
std::string FindOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::string all = path;
  std::size_t begin = 0;
  while (begin <= all.size()) {
    const std::size_t end = std::min(all.find(':', begin), all.size());
    const std::string dir = all.substr(begin, end - begin);
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate;
    begin = end + 1;
  }
  return {};
}

// Runs a program without a shell (no quoting of paths), waits, returns its exit status.
int RunCommand(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, args[0].c_str(), nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Encodes the PNG sequence with ffmpeg into `path` via a temporary of our own beside it
// (render::StagedFile: created exclusively, renamed over path only when ffmpeg succeeded).
bool Encode(const std::string& ffmpeg, const std::string& pattern, double fps,
            const std::string& format, const std::string& path, std::ostream& err) {
  std::optional<render::StagedFile> staged;
  try {
    staged.emplace(path);
    staged->Close();  // empty: ffmpeg -y writes it by name
  } catch (const std::exception& e) {
    err << "jelly_cube: warning: " << e.what() << "\n";
    return false;
  }
  const std::string temporary = staged->Temporary();
  std::vector<std::string> args = {ffmpeg,       "-hide_banner",      "-loglevel", "error", "-y",
                                   "-framerate", Format("%.6g", fps), "-i",        pattern};
  if (format == "mp4") {
    // yuv420p for players that know nothing else; it needs even sides.
    for (const char* a : {"-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2", "-c:v", "libx264", "-pix_fmt",
                          "yuv420p", "-crf", "20", "-movflags", "+faststart"})
      args.push_back(a);
  } else {
    // One palette for the whole clip; at most 640 px wide to keep the file small.
    args.push_back("-filter_complex");
    args.push_back(
        "scale='min(640,iw)':-2:flags=lanczos,split[a][b];[a]palettegen[p];[b][p]paletteuse");
  }
  for (const std::string& a : {std::string("-f"), format, temporary}) args.push_back(a);
  const int status = RunCommand(args);
  if (status != 0) {  // the staged temporary is removed on return
    err << "jelly_cube: warning: ffmpeg failed (status " << status << ") making " << path << "\n";
    return false;
  }
  try {
    staged->Commit();
  } catch (const std::exception& e) {
    err << "jelly_cube: warning: " << e.what() << "\n";
    return false;
  }
  return true;
}

// Fixed point while it fits the column, exponent once a blown-up run leaves it behind.
std::string Energy(double joules, int width) {
  return std::abs(joules) < 1e4 ? Format("%*.5f", width, joules) : Format("%*.3e", width, joules);
}

void PrintEnergies(std::ostream& out, const char* label, double t, const Energies& e) {
  out << Format("  %-16s", (Format("t = %.4g s", t) + label).c_str()) << " "
      << Energy(e.kinetic, 10) << " " << Energy(e.springs, 10) << " " << Energy(e.gravity, 10)
      << " " << Energy(e.grab, 10) << " " << Energy(e.total, 11) << "\n";
}

std::string BlownUp(const Simulation& simulation) {
  return Format("the simulation blew up at t = %.4g s (the state is no longer finite): ",
                *simulation.BlownUpAt()) +
         std::string(pointmass::NazwaAlgorytmu(simulation.Used().algorithm)) +
         " at dt = " + Duration(simulation.TimeStep()) + " (stability limit " +
         Duration(simulation.Limit().seconds) + "); nothing was written";
}

// Everything the command line asked for.
struct Request {
  Settings settings;
  bool dtGiven = false, allowUnstable = false, video = true;
  double pictureTime = 0;
  int frames = 0, msaa = 4;
  View view;
  fs::path output;
};

// A check of a number option's text: `ok` decides; text that is no number at all passes on to
// CLI11's conversion, which says so.
template <typename Ok>
CLI::Validator NumberCheck(const char* name, const char* requirement, Ok ok) {
  return CLI::Validator(
      [requirement, ok](std::string& input) {
        char* end = nullptr;
        const double value = std::strtod(input.c_str(), &end);
        if (end == input.c_str() || *end != '\0') return std::string();
        return ok(value) ? std::string() : input + " " + requirement;
      },
      name, name);
}

// On every floating-point option, before its range: CLI11 reads "nan", "inf" and "1e999" (as inf)
// as numbers, and its ranges let NaN through (every comparison with NaN is false).
const CLI::Validator kFinite =
    NumberCheck("FINITE", "is not a finite number", [](double x) { return std::isfinite(x); });
// CLI11's PositiveNumber and NonNegativeNumber say "not in range 0.000000 to <DBL_MAX's 309
// digits>"; these say what is wanted. On --points, "-1" would otherwise wrap to 2^64 - 1.
const CLI::Validator kPositive =
    NumberCheck("POSITIVE", "must be > 0", [](double x) { return x > 0; });
const CLI::Validator kNonNegative =
    NumberCheck("NONNEGATIVE", "must be >= 0", [](double x) { return x >= 0; });

Request Parse(CLI::App& app, int argc, const char* const* argv) {
  std::string sceneName = "cube", algorithmName = "velocity-verlet", camera = "corner";
  std::size_t points = 0;
  double dt = 0, stiffness = 0, zeta = 0, duration = 0, at = 0, strainScale = 0.15;
  float azimuth = 0, elevation = 0;
  int width = 1280, height = 720, frames = 0, msaa = 4;
  bool allowUnstable = false, noVideo = false;
  std::string output;

  std::vector<std::string> cameraNames;
  for (const CameraPreset& p : CameraPresets()) cameraNames.emplace_back(p.name);
  app.add_option("--scene", sceneName,
                 "What to simulate: cube (the jelly cube), rope (a braid "
                 "on a moving head), cloth (pinned at two corners), or the game scenes "
                 "(60 Hz frames of fixed steps): cubes (two jelly cubes thrown at each "
                 "other) and tear (a cloth over a ball, torn by a falling crate)")
      ->check(CLI::IsMember({"cube", "rope", "cloth", "cubes", "tear"}))
      ->capture_default_str();
  const Settings cube = DefaultSettings(SceneKind::Cube), rope = DefaultSettings(SceneKind::Rope),
                 cloth = DefaultSettings(SceneKind::Cloth);
  auto* pointsOption =
      app.add_option(
             "-n,--points", points,
             Format(
                 "Points per cube edge (default %zu), along the rope (%zu) or per cloth side (%zu)",
                 cube.points, rope.points, cloth.points))
          ->check(kNonNegative);
  auto* algorithmOption =
      app.add_option(
             "-a,--algorithm", algorithmName,
             "Integrator: euler, euler-cromer, verlet, velocity-verlet, implicit-euler (default: "
             "velocity-verlet; tear: implicit-euler)")
          ->check(CLI::IsMember(
              {"euler", "euler-cromer", "verlet", "velocity-verlet", "implicit-euler"}));
  auto* dtOption = app.add_option("--dt", dt,
                                  "Time step [s] (default: automatic, at most 1 ms "
                                  "and below 40 % of the stability limit; implicit-euler, "
                                  "which has none: 1/60 s)")
                       ->check(kFinite)
                       ->check(kPositive);
  app.add_flag("--allow-unstable", allowUnstable,
               "Run a --dt above the algorithm's stability limit (to watch it blow up)");
  auto* stiffnessOption =
      app.add_option("-k,--stiffness", stiffness,
                     Format("Spring stiffness k [N/m] (default: cube %g, rope %g, cloth %g)",
                            cube.stiffness, rope.stiffness, cloth.stiffness))
          ->check(kFinite)
          ->check(kPositive);
  auto* zetaOption =
      app.add_option(
             "-z,--zeta", zeta,
             Format(
                 "Spring damping as a fraction of critical (default: cube %g, rope %g, cloth %g)",
                 cube.zeta, rope.zeta, cloth.zeta))
          ->check(kFinite)
          ->check(CLI::Range(0.0, 10.0));
  auto* timeOption =
      app.add_option("-t,--time", duration,
                     Format("Simulated time [s] (default: cube %g, rope %g, cloth %g)",
                            cube.duration, rope.duration, cloth.duration))
          ->check(kFinite)
          ->check(CLI::Range(1e-6, 3600.0));
  auto* atOption =
      app.add_option("--at", at,
                     "Simulated time of the picture [s] (default: cube "
                     "2.5, hanging from the grab; rope 1.15; cloth 3; cubes 0.27; tear 2.2)")
          ->check(kFinite)
          ->check(kNonNegative);
  app.add_option("-W,--width", width, "Image width [px]")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  app.add_option("-H,--height", height, "Image height [px]")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  app.add_option("--msaa", msaa, "Anti-aliasing samples per pixel (0 or 1: off)")
      ->check(CLI::IsMember({0, 1, 2, 4, 8}))
      ->capture_default_str();
  auto* outputOption = app.add_option("-o,--output", output,
                                      "PNG to write (default: jelly_cube.png, rope.png or "
                                      "cloth.png in the current directory)");
  auto* framesOption = app.add_option("--frames", frames,
                                      "Write a sequence of N frames evenly "
                                      "over the simulated time, <output>_0000.png ..., and with "
                                      "ffmpeg on PATH <output>.mp4 and "
                                      "<output>.gif, played in real time")
                           ->check(CLI::Range(2, 100000));
  app.add_flag("--no-video", noVideo, "With --frames: do not run ffmpeg");
  app.add_option("--camera", camera, "Camera direction: corner, front, side, top")
      ->check(CLI::IsMember(cameraNames))
      ->capture_default_str();
  auto* azimuthOption = app.add_option("--azimuth", azimuth,
                                       "Camera azimuth [deg] around the vertical, 0 from the front "
                                       "(+z), 90 from the right (+x); "
                                       "overrides --camera")
                            ->check(kFinite)
                            ->check(CLI::Range(-360.0, 360.0));
  auto* elevationOption =
      app.add_option("--elevation", elevation,
                     "Camera elevation [deg] above the horizon; overrides --camera")
          ->check(kFinite)
          ->check(CLI::Range(-90.0, 90.0));
  std::string springs = "all", look = "points";
  app.add_option("--springs", springs,
                 "Springs drawn: main (the cube's faces, the rope's and "
                 "cloth's structural springs), all, none")
      ->check(CLI::IsMember({"main", "all", "none"}))
      ->capture_default_str();
  app.add_option("--look", look,
                 "points: the article's points and springs; skin: the bodies' surfaces (the "
                 "cube as translucent jelly, the cloth as a shaded sheet, the rope as a tube)")
      ->check(CLI::IsMember({"points", "skin"}))
      ->capture_default_str();
  app.add_option("--strain-scale", strainScale,
                 "Spring strain drawn fully red (stretched) or "
                 "blue (compressed)")
      ->check(kFinite)
      ->check(CLI::Range(1e-4, 10.0))
      ->capture_default_str();
  atOption->excludes(framesOption);
  framesOption->excludes(atOption);
  app.parse(argc, argv);

  Request r;
  const SceneKind scene = *SceneFromName(sceneName);
  r.settings = DefaultSettings(scene);
  Settings& s = r.settings;
  if (algorithmOption->count()) s.algorithm = *pointmass::AlgorytmZNazwy(algorithmName);
  if (pointsOption->count()) s.points = points;
  if (stiffnessOption->count()) s.stiffness = stiffness;
  if (zetaOption->count()) s.zeta = zeta;
  if (timeOption->count()) s.duration = duration;
  if (dtOption->count()) s.timeStep = dt;
  r.dtGiven = dtOption->count() > 0;
  r.allowUnstable = allowUnstable;
  r.video = !noVideo;
  r.frames = frames;
  r.msaa = msaa;
  r.pictureTime = atOption->count() ? at : std::min(DefaultPictureTime(scene), s.duration);
  if (r.pictureTime > s.duration)
    throw UsageError(Format("--at %g s is after the end of the simulated time (--time %g s)",
                            r.pictureTime, s.duration));
  for (const CameraPreset& p : CameraPresets())
    if (p.name == camera) r.view.azimuthDeg = p.azimuthDeg, r.view.elevationDeg = p.elevationDeg;
  if (azimuthOption->count()) r.view.azimuthDeg = azimuth;
  if (elevationOption->count()) r.view.elevationDeg = elevation;
  r.view.strainScale = strainScale;
  r.view.look = look == "skin" ? Look::Skin : Look::Points;
  r.view.springs = springs == "all"    ? Springs::All
                   : springs == "none" ? Springs::None
                                       : Springs::Main;
  r.view.width = width;
  r.view.height = height;
  if (outputOption->count() && output.empty())
    throw UsageError("--output \"\" is empty: give the file name of the PNG to write");
  r.output = output.empty() ? fs::path(DefaultOutput(scene)) : fs::path(output);
  std::vector<std::string> files;
  if (r.frames == 0) files.push_back(r.output.string());
  for (int i = 0; i < r.frames; ++i) files.push_back(FramePath(r.output, i));
  if (r.frames > 0 && r.video)
    for (const char* extension : {".mp4", ".gif"})
      files.push_back(WithExtension(r.output, extension));
  RequireWritable(r.output, files);
  return r;
}

// Checks the time step against the algorithm's limit; refuses it unless --allow-unstable.
void CheckTimeStep(const Request& r, const Simulation& simulation, std::ostream& err) {
  const StepLimit& limit = simulation.Limit();
  const std::string name(pointmass::NazwaAlgorytmu(r.settings.algorithm));
  if (r.dtGiven && simulation.TimeStep() > limit.seconds) {
    const std::string why = "--dt " + Duration(simulation.TimeStep()) +
                            " is above the stability limit of " + name + " for this scene, " +
                            Duration(limit.seconds) + " (" + limit.reason + ")";
    if (!r.allowUnstable)
      throw UsageError(why + "; use a smaller --dt, or --allow-unstable to watch it blow up");
    err << "jelly_cube: warning: " << why << "; expect it to blow up\n";
  }
  if (r.settings.algorithm == pointmass::Algorytm::Euler)
    err << "jelly_cube: note: explicit Euler adds energy to every oscillation at any dt; only "
           "the springs' damping (zeta = "
        << r.settings.zeta << ") holds it back here\n";
}

// The scene, with the settings it refuses reported as bad options.
Simulation MakeSimulation(const Settings& settings) {
  try {
    return Simulation(settings);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

int Run(const Request& r, std::ostream& out, std::ostream& err) {
  const Clock::time_point start = Clock::now();
  Simulation simulation = MakeSimulation(r.settings);
  CheckTimeStep(r, simulation, err);
  render::Renderer renderer(r.view.width, r.view.height, r.msaa);

  const Settings& s = simulation.Used();
  const auto steps = static_cast<long long>(std::llround(s.duration / s.timeStep));
  out << "jelly_cube: " << simulation.Describe() << "\n"
      << "  script: " << simulation.DescribeScript() << "\n"
      << "  algorithm " << pointmass::NazwaAlgorytmu(s.algorithm)
      << ", dt = " << Duration(s.timeStep) << (r.dtGiven ? "" : " (automatic)")
      << ", stability limit " << Duration(simulation.Limit().seconds) << " ("
      << simulation.Limit().reason << "), " << steps << " steps over " << Duration(s.duration)
      << "\n"
      << Format("  %-16s %10s %10s %10s %10s %11s\n", "energy [J]", "kinetic", "springs", "gravity",
                "grab", "total");
  PrintEnergies(out, "", simulation.Points().Czas(), EnergiesOf(simulation.Points()));

  double simulating = 0, rendering = 0;
  auto advance = [&](double t) {
    const Clock::time_point t0 = Clock::now();
    const bool ok = simulation.AdvanceTo(t);
    simulating += SecondsSince(t0);
    if (!ok) throw std::runtime_error(BlownUp(simulation));
  };
  auto draw = [&](const View& view) {
    const Clock::time_point t0 = Clock::now();
    render::Image image = renderer.Render(MakeFrame(simulation, view));
    rendering += SecondsSince(t0);
    return image;
  };

  if (r.frames == 0) {
    advance(r.pictureTime);
    const double pictureAt = simulation.Points().Czas();
    const render::Image image = draw(r.view);
    PrintEnergies(out, " (image)", pictureAt, EnergiesOf(simulation.Points()));
    advance(s.duration);
    PrintEnergies(out, "", simulation.Points().Czas(), EnergiesOf(simulation.Points()));
    render::WritePng(image, r.output.string());
    out << "  wrote " << r.output.string() << " (" << image.width << "x" << image.height
        << ", t = " << Format("%.4g", pictureAt) << " s)"
        << Format(" in %.2f s: simulation %.2f s, rendering %.2f s\n", SecondsSince(start),
                  simulating, rendering);
    return 0;
  }

  // A camera that moved with the points would shake the clip: a first, unrendered pass finds
  // the box the points sweep over the frame times (the simulation is deterministic).
  View view = r.view;
  view.frame = Framing::Box;
  {
    Simulation dry = simulation;
    dry.StageBox(view.lo, view.hi);
    const Clock::time_point t0 = Clock::now();
    Vec stageLo, stageHi;
    dry.StageBox(stageLo, stageHi);
    const Vec slack = 2.0 * (stageHi - stageLo);
    for (int i = 0; i < r.frames && dry.AdvanceTo(s.duration * i / (r.frames - 1)); ++i) {
      const Set::Macierz& p = dry.Points().Polozenia();
      const Vec reach = Vec::Constant(dry.PointRadius());
      const Vec lo = p.rowwise().minCoeff() - reach, hi = p.rowwise().maxCoeff() + reach;
      // A cube that is blowing up leaves the stage: the camera stays with the stage then.
      if ((lo.array() < (stageLo - slack).array()).any() ||
          (hi.array() > (stageHi + slack).array()).any())
        break;
      view.lo = view.lo.cwiseMin(lo);
      view.hi = view.hi.cwiseMax(hi);
    }
    simulating += SecondsSince(t0);
    view.lo.y() = std::max(0.0, view.lo.y());
  }
  // Every frame is staged (written whole into a temporary of its own) before any is put in place:
  // a run that fails part way removes only its temporaries, and frames that were there before
  // stay as they were.
  std::vector<render::StagedPng> staged;
  staged.reserve(static_cast<std::size_t>(r.frames));
  for (int i = 0; i < r.frames; ++i) {
    advance(s.duration * i / (r.frames - 1));
    staged.emplace_back(draw(view), FramePath(r.output, i));
  }
  std::vector<std::string> written;
  for (render::StagedPng& frame : staged) {
    frame.Commit();
    written.push_back(frame.Path());
  }
  PrintEnergies(out, "", simulation.Points().Czas(), EnergiesOf(simulation.Points()));
  out << "  wrote " << r.frames << " frames " << written.front() << " .. " << written.back()
      << Format(" in %.2f s: simulation %.2f s, rendering %.2f s\n", SecondsSince(start),
                simulating, rendering);
  if (!r.video) return 0;
  const std::string ffmpeg = FindOnPath("ffmpeg");
  if (ffmpeg.empty()) {
    out << "  ffmpeg is not on PATH: no MP4 or GIF\n";
    return 0;
  }
  fs::path pattern = r.output;
  pattern.replace_extension();
  const double fps = (r.frames - 1) / s.duration;
  bool ok = true;
  for (const char* format : {"mp4", "gif"}) {
    const std::string path = WithExtension(r.output, (std::string(".") + format).c_str());
    if (Encode(ffmpeg, pattern.string() + "_%04d.png", fps, format, path, err)) {
      out << "  wrote " << path << Format(" (%.3g frames/s)\n", fps);
    } else {
      ok = false;
    }
  }
  return ok ? 0 : 1;
}

}  // namespace

int RunProgram(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{
      "jelly_cube: the article's elastic cube of point masses, grabbed and dragged "
      "through a damped spring, simulated with pointmass and rendered off-screen "
      "(OSMesa) to PNG.",
      "jelly_cube"};
  app.footer(
      "Examples:\n"
      "  jelly_cube                                  writes jelly_cube.png\n"
      "  jelly_cube -a euler --zeta 0.05 --dt 0.002 --allow-unstable --time 0.6 --at 0.6\n"
      "  jelly_cube --frames 161 --width 640 --height 360   PNGs, MP4, GIF at 20 frames/s\n"
      "  jelly_cube --scene cloth --camera side");
  Request request;
  try {
    request = Parse(app, argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e, out, err);
    return code == 0 ? 0 : 2;
  } catch (const UsageError& e) {
    err << "jelly_cube: error: " << e.what() << "\n";
    return 2;
  }
  try {
    return Run(request, out, err);
  } catch (const UsageError& e) {
    err << "jelly_cube: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "jelly_cube: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace jelly
