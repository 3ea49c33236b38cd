// The viewer's frame: input, physics in real time, panel, the frame to draw.
#include "app.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ostream>
#include <stdexcept>
#include <utility>

namespace viewer {
namespace {

constexpr std::size_t kHistory = 600;  // frames of the energy plot
const ImVec4 kRed(1.f, 0.35f, 0.3f, 1.f);

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// The viewer's hand replaces the scripts' grabs; the rope's head and the tear's crate keep
// theirs, they are the scene.
jelly::Settings ForTheViewer(jelly::Settings s) {
  s.script = s.scene == jelly::SceneKind::Rope || s.scene == jelly::SceneKind::Tear;
  s.duration = 100;  // a bound for the PNG program's checks only: real time runs on
  return s;
}

void Push(std::deque<float>& history, double value) {
  history.push_back(static_cast<float>(value));
  if (history.size() > kHistory) history.pop_front();
}

float At(void* data, int i) { return (*static_cast<std::deque<float>*>(data))[std::size_t(i)]; }

}  // namespace

App::App(const Options& options, std::ostream& log)
    : options_(options), pending_(ForTheViewer(options.settings)), log_(log) {
  if (options_.screenshot.empty()) options_.screenshot = "viewer.png";
  view_.frame = jelly::Framing::Stage;
  view_.look = options.look;
  Rebuild();
  if (!simulation_) throw std::invalid_argument(error_);
  if (options_.settle > 0) simulation_->AdvanceTo(options_.settle);
  paused_ = options_.paused;
  simulation_->KeepLedger();
}

void App::Rebuild() {
  try {
    auto built = std::make_unique<jelly::Simulation>(pending_);
    hand_ = Hand();
    simulation_ = std::move(built);
    simulation_->KeepLedger();
    error_.clear();
    mechanical_.clear(), balance_.clear();
    Reframe();
  } catch (const std::invalid_argument& e) {
    error_ = e.what();  // the old scene stays
  }
}

void App::Reframe() {
  jelly::Vec lo, hi;
  simulation_->StageBox(lo, hi);
  const render::Camera framed =
      render::FrameBox(lo.cast<float>(), hi.cast<float>(), view_.azimuthDeg, view_.elevationDeg,
                       static_cast<float>(width_) / static_cast<float>(height_));
  orbit_ = OrbitCamera::Around(framed);
  distance0_ = orbit_.distance;
}

Eigen::Vector2f App::PixelOf(const Eigen::Vector3d& world) const {
  Eigen::Vector2f pixel(-1.f, -1.f);
  render::ProjectToImage(CurrentCamera(), world.cast<float>(), width_, height_, pixel);
  return pixel;
}

render::Scene App::Frame(const Input& input, int width, int height) {
  if (width != width_ || height != height_) {
    const bool first = width_ == 1;
    width_ = width, height_ = height;
    if (first) Reframe();
  }
  frameSeconds_ = input.seconds;
  mouse_ = input.mouse;
  const render::Camera camera = CurrentCamera();
  const Eigen::Vector3f ray = render::ViewRay(camera, mouse_.x(), mouse_.y(), width_, height_);
  if (!input.uiWantsMouse) {
    if (input.leftPressed) {
      if (const auto point = hand_.Press(*simulation_, camera, ray)) {
        const Eigen::Vector2f p = PixelOf(simulation_->Points().Polozenie(*point));
        log_ << "grab point " << *point << " at pixel (" << std::lround(p.x()) << ", "
             << std::lround(p.y()) << ")" << std::endl;
      }
    }
    if (input.rightDown) orbit_.Orbit(input.mouseDelta.x(), input.mouseDelta.y());
    if (input.wheel != 0) orbit_.Zoom(input.wheel, distance0_);
  }
  if (input.leftDown) hand_.Drag(*simulation_, camera, ray, input.seconds);
  if (input.leftReleased && hand_.Holding()) {
    PrintState("release");
    hand_.Release(*simulation_);
  }
  const auto start = std::chrono::steady_clock::now();
  stepsLastFrame_ = 0;
  if (!paused_) stepsLastFrame_ = simulation_->AdvanceFrame(input.seconds);
  if (stepOnce_) stepsLastFrame_ = simulation_->AdvanceFrame(simulation_->TimeStep());
  stepOnce_ = false;
  physicsSeconds_ = Seconds(start);
  Record();
  view_.width = width_, view_.height = height_;
  if (frames_++ == 0)
    for (std::size_t i : options_.printPoints) {
      if (i >= simulation_->Points().LiczbaPunktow()) continue;
      const Eigen::Vector2f p = PixelOf(simulation_->Points().Polozenie(i));
      log_ << "point " << i << " at pixel (" << std::lround(p.x()) << ", " << std::lround(p.y())
           << ")" << std::endl;
    }
  render::Scene frame = jelly::MakeFrame(*simulation_, view_);
  frame.camera = CurrentCamera();
  return frame;
}

void App::Record() {
  if (const auto* ledger = simulation_->Ledger()) {
    const auto& terms = ledger->Skladniki();
    Push(mechanical_, terms.kinetyczna + terms.potencjalna);
    Push(balance_, terms.kinetyczna + terms.potencjalna + terms.Rozproszona() - terms.Praca());
  }
}

void App::Key(int key) {
  switch (key) {
    case GLFW_KEY_SPACE: paused_ = !paused_; break;
    case GLFW_KEY_S: stepOnce_ = true; break;
    case GLFW_KEY_R: Rebuild(); break;
    case GLFW_KEY_P: PrintState("key"); break;
    case GLFW_KEY_F2: screenshotDue_ = true; break;
    case GLFW_KEY_ESCAPE: quit_ = true; break;
    default: break;
  }
}

void App::PrintState(const char* when) {
  const jelly::Set& set = simulation_->Points();
  log_ << "state (" << when << "): t = " << set.Czas() << " s";
  if (const auto point = simulation_->GrabbedPoint()) {
    const Eigen::Vector3d r = set.Polozenie(*point);
    const Eigen::Vector2f p = PixelOf(r), target = PixelOf(*simulation_->GrabTarget());
    log_ << ", point " << *point << " at (" << r.x() << ", " << r.y() << ", " << r.z()
         << ") m, pixel (" << std::lround(p.x()) << ", " << std::lround(p.y())
         << "), target pixel (" << std::lround(target.x()) << ", " << std::lround(target.y())
         << ")";
  }
  log_ << ", mouse (" << std::lround(mouse_.x()) << ", " << std::lround(mouse_.y()) << ")"
       << (simulation_->BlownUpAt() ? ", blown up" : "") << std::endl;
}

void App::Panel() {
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSizeConstraints(ImVec2(340, 0), ImVec2(340, FLT_MAX));
  ImGui::Begin("pointmass", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  PanelSettings();
  PanelLook();
  PanelTime();
  ImGui::Separator();
  PanelEnergy();
  ImGui::Separator();
  PanelTiming();
  ImGui::End();
}

// Scene, algorithm and physics settings: each change rebuilds the scene.
void App::PanelSettings() {
  bool rebuild = false;
  const char* scenes[5];
  for (int k = 0; k < 5; ++k)  // literals: NUL-terminated
    scenes[k] = jelly::SceneName(static_cast<jelly::SceneKind>(k)).data();
  int scene = static_cast<int>(pending_.scene);
  if (ImGui::Combo("scene", &scene, scenes, IM_ARRAYSIZE(scenes))) {
    pending_ = ForTheViewer(jelly::DefaultSettings(static_cast<jelly::SceneKind>(scene)));
    rebuild = true;
  }
  int algorithm = static_cast<int>(pending_.algorithm);
  const char* algorithms[pointmass::WszystkieAlgorytmy.size()];
  for (pointmass::Algorytm a : pointmass::WszystkieAlgorytmy)  // literals: NUL-terminated
    algorithms[static_cast<int>(a)] = pointmass::NazwaAlgorytmu(a).data();
  if (ImGui::Combo("algorithm", &algorithm, algorithms, IM_ARRAYSIZE(algorithms))) {
    pending_.algorithm = static_cast<pointmass::Algorytm>(algorithm);
    pending_.timeStep = 0;  // the new algorithm's own automatic step
    rebuild = true;
  }
  double dtMs = simulation_->TimeStep() * 1e3;
  if (ImGui::InputDouble("dt [ms]", &dtMs, 0.1, 1.0, "%.4f",
                         ImGuiInputTextFlags_EnterReturnsTrue) &&
      dtMs > 0) {
    pending_.timeStep = dtMs * 1e-3;
    rebuild = true;
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("auto")) pending_.timeStep = 0, rebuild = true;
  const double perFrame = jelly::kGameFrame / simulation_->TimeStep();
  ImGui::Text("%.3g steps per 60 Hz frame", perFrame);
  float stiffness = static_cast<float>(pending_.stiffness);
  if (ImGui::SliderFloat("k [N/m]", &stiffness, 1.f, 1e6f, "%.4g", ImGuiSliderFlags_Logarithmic))
    pending_.stiffness = stiffness, pending_.timeStep = 0, rebuild = true;
  float zeta = static_cast<float>(pending_.zeta);
  if (ImGui::SliderFloat("zeta", &zeta, 0.f, 2.f, "%.3f")) pending_.zeta = zeta, rebuild = true;
  int points = static_cast<int>(pending_.points);
  if (ImGui::SliderInt("points", &points, static_cast<int>(jelly::MinPoints(pending_.scene)),
                       std::min(40, static_cast<int>(jelly::MaxPoints(pending_.scene)))))
    pending_.points = std::size_t(points), pending_.timeStep = 0, rebuild = true;
  if (ImGui::Checkbox("gravity", &pending_.gravity)) rebuild = true;
  ImGui::SameLine();
  if (ImGui::Checkbox("floor", &pending_.floor)) rebuild = true;
  if (rebuild) Rebuild();
  if (!error_.empty()) ImGui::TextColored(kRed, "%s", error_.c_str());
}

void App::PanelLook() {
  int look = static_cast<int>(view_.look), springs = static_cast<int>(view_.springs);
  const char* looks[] = {"points and springs", "skin"};
  if (ImGui::Combo("look", &look, looks, IM_ARRAYSIZE(looks)))
    view_.look = static_cast<jelly::Look>(look);
  const char* springSets[] = {"main", "all", "none"};
  if (view_.look == jelly::Look::Points &&
      ImGui::Combo("springs", &springs, springSets, IM_ARRAYSIZE(springSets)))
    view_.springs = static_cast<jelly::Springs>(springs);
}

// Pause, step, reset; the predicted stable step against the one in use.
void App::PanelTime() {
  ImGui::Checkbox("pause (space)", &paused_);
  ImGui::SameLine();
  if (ImGui::Button("step (S)")) stepOnce_ = true;
  ImGui::SameLine();
  if (ImGui::Button("reset (R)")) Rebuild();
  const jelly::StepLimit& limit = simulation_->Limit();
  const bool unstable = simulation_->TimeStep() > limit.seconds;
  if (std::isfinite(limit.seconds)) {
    ImGui::TextColored(unstable ? kRed : ImGui::GetStyleColorVec4(ImGuiCol_Text),
                       "stable dt %.4g ms, in use %.4g ms%s", limit.seconds * 1e3,
                       simulation_->TimeStep() * 1e3, unstable ? ": BEYOND" : "");
  } else {
    ImGui::Text("stable dt: no limit (implicit), in use %.4g ms", simulation_->TimeStep() * 1e3);
  }
  if (const auto t = simulation_->BlownUpAt())
    ImGui::TextColored(kRed, "blown up at t = %.3f s: reset (R)", *t);
}

void App::PanelEnergy() {
  const jelly::Set& set = simulation_->Points();
  ImGui::Text("t = %.2f s, %zu points, %zu springs", set.Czas(), set.LiczbaPunktow(),
              set.LiczbaSprezyn());
  if (const auto* ledger = simulation_->Ledger()) {
    const auto& e = ledger->Skladniki();
    ImGui::Text("K %.4f J   U %.4f J   K + U %.4f J", e.kinetyczna, e.potencjalna,
                e.kinetyczna + e.potencjalna);
    ImGui::Text("dissipated D %.4f J   work W %.4f J", e.Rozproszona(), e.Praca());
    ImGui::Text("K + U + D - W %.4f J, E0 %.4f J",
                e.kinetyczna + e.potencjalna + e.Rozproszona() - e.Praca(), e.energiaPoczatkowa);
    ImGui::Text("the integrator's error: %.3g J", e.Niedomkniecie());
    if (!mechanical_.empty()) {
      const int n = static_cast<int>(mechanical_.size());
      ImGui::PlotLines("K + U", At, &mechanical_, n, 0, nullptr, FLT_MAX, FLT_MAX, ImVec2(0, 60));
      ImGui::PlotLines("K+U+D-W", At, &balance_, n, 0, nullptr, FLT_MAX, FLT_MAX, ImVec2(0, 60));
    }
  }
}

void App::PanelTiming() {
  ImGui::Text("frame %.1f ms, drawing %.1f ms", frameSeconds_ * 1e3, renderSeconds_ * 1e3);
  ImGui::Text("physics %.2f ms: %zu steps", physicsSeconds_ * 1e3, stepsLastFrame_);
  if (simulation_->DroppedTime() > 0)
    ImGui::TextColored(kRed, "slow motion: %.2f s of simulated time dropped",
                       simulation_->DroppedTime());
  ImGui::TextDisabled("mouse: left grabs, right orbits, wheel zooms");
  ImGui::TextDisabled("keys: space, S, R, P print, F2 screenshot, Esc");
}

}  // namespace viewer
