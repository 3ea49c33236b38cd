// Frames of the jelly_cube program: the simulation's state as spheres and strain-coloured lines.
#include "picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <variant>

namespace jelly {
namespace {

const Eigen::Vector3f kNeutral(0.30f, 0.30f, 0.30f);  // a spring at rest
const Eigen::Vector3f kStretched(0.90f, 0.04f, 0.02f);
const Eigen::Vector3f kCompressed(0.03f, 0.16f, 0.95f);
const Eigen::Vector3f kPinned(0.10f, 0.10f, 0.11f);
const Eigen::Vector3f kGrab(1.00f, 0.62f, 0.05f);  // the hand and its spring
const Eigen::Vector3f kBall(0.55f, 0.58f, 0.62f);  // a collider
const Eigen::Vector3f kCrate(0.45f, 0.26f, 0.08f);
const Eigen::Vector3f kCherry(0.65f, 0.06f, 0.12f);  // the second of the two cubes

Eigen::Vector3f ToFloat(const Vec& v) { return v.cast<float>(); }

// The box the camera frames: the stage, or the points as they are now (with some floor below
// them, and the grab target), unless they have left the stage far behind (a blown-up cube).
void FramedBox(const Simulation& simulation, const View& view, Vec& lo, Vec& hi) {
  if (view.frame == Framing::Box) {
    lo = view.lo, hi = view.hi;
    return;
  }
  const Framing framing = view.frame;
  Vec stageLo, stageHi;
  simulation.StageBox(stageLo, stageHi);
  lo = stageLo, hi = stageHi;
  if (framing == Framing::Stage) return;
  const Set& set = simulation.Points();
  const double r = simulation.PointRadius();
  Vec pointsLo = set.Polozenia().rowwise().minCoeff() - Vec::Constant(r);
  Vec pointsHi = set.Polozenia().rowwise().maxCoeff() + Vec::Constant(r);
  if (const auto target = simulation.GrabTarget()) {
    pointsLo = pointsLo.cwiseMin(*target);
    pointsHi = pointsHi.cwiseMax(*target);
  }
  // Some floor below the points, for their shadow and contact; all of it when they are near.
  if (simulation.Used().floor)
    pointsLo.y() = std::max(0.0, pointsLo.y() - 0.5 * (pointsHi.y() - pointsLo.y()));
  const Vec slack = 2.0 * (stageHi - stageLo);
  const bool nearStage = (pointsLo.array() >= (stageLo - slack).array()).all() &&
                         (pointsHi.array() <= (stageHi + slack).array()).all();
  if (nearStage && pointsLo.allFinite() && pointsHi.allFinite()) lo = pointsLo, hi = pointsHi;
  // A game scene's colliders stay in view with its points.
  if (IsGameScene(simulation.Used().scene)) lo = lo.cwiseMin(stageLo), hi = hi.cwiseMax(stageHi);
}

// The colliders but the floor (drawn as such): a ball as a sphere, a box by its twelve edges.
void AddColliders(const Set& set, render::Scene& frame) {
  for (const pointmass::TZderzacz<double, 3>& collider : set.Zderzacze()) {
    if (const auto* ball = std::get_if<pointmass::TKula<double, 3>>(&collider.ksztalt))
      frame.spheres.push_back({ToFloat(ball->srodek), static_cast<float>(ball->promien), kBall});
    const auto* box = std::get_if<pointmass::TProstopadloscian<double, 3>>(&collider.ksztalt);
    if (!box) continue;
    const auto corner = [&](int k) {
      const Vec sign((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
      return ToFloat(Vec(box->srodek + box->obrot * box->polowy.cwiseProduct(sign)));
    };
    for (int k = 0; k < 8; ++k)
      for (int bit : {1, 2, 4})
        if (!(k & bit)) frame.lines.push_back({corner(k), corner(k | bit), kCrate, kCrate});
  }
}

// The rope as a tube of radius r along its points (0, 1, ... in order): a ring of kSides
// vertices at each point, turned by parallel transport so that the tube does not twist.
render::Mesh Tube(const Set& set, float r, const Eigen::Vector3f& color) {
  constexpr std::uint32_t kSides = 12;
  render::Mesh tube;
  tube.color = color;
  const std::size_t n = set.LiczbaPunktow();
  if (n < 2) return tube;
  Eigen::Vector3f normal = Eigen::Vector3f::UnitX();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f p = ToFloat(set.Polozenie(i));
    const Eigen::Vector3f tangent = (ToFloat(set.Polozenie(std::min(i + 1, n - 1))) -
                                     ToFloat(set.Polozenie(i == 0 ? 0 : i - 1)))
                                        .normalized();
    normal = (normal - normal.dot(tangent) * tangent);
    normal = normal.norm() > 1e-6f ? normal.normalized() : tangent.unitOrthogonal();
    const Eigen::Vector3f binormal = tangent.cross(normal);
    for (std::uint32_t k = 0; k < kSides; ++k) {
      const float angle = 6.2831853f * static_cast<float>(k) / kSides;
      tube.positions.push_back(p + r * (std::cos(angle) * normal + std::sin(angle) * binormal));
    }
  }
  for (std::uint32_t i = 0; i + 1 < n; ++i)
    for (std::uint32_t k = 0; k < kSides; ++k) {
      const std::uint32_t a = i * kSides + k, b = i * kSides + (k + 1) % kSides;
      tube.triangles.insert(tube.triangles.end(), {a, b + kSides, b, a, a + kSides, b + kSides});
    }
  return tube;
}

// Look::Skin: the skin of each body, a mesh a body (the two cubes have two colours).
void AddSkin(const Simulation& simulation, render::Scene& frame) {
  const Set& set = simulation.Points();
  const SceneKind scene = simulation.Used().scene;
  if (scene == SceneKind::Rope) {
    frame.meshes.push_back(
        Tube(set, 0.8f * static_cast<float>(simulation.PointRadius()), PointColor(scene)));
    return;
  }
  std::vector<Eigen::Vector3f> positions(set.LiczbaPunktow());
  for (std::size_t i = 0; i < positions.size(); ++i) positions[i] = ToFloat(set.Polozenie(i));
  const std::vector<std::uint32_t> triangles = simulation.SkinTriangles();
  for (std::size_t body : {0, 1}) {
    render::Mesh mesh;
    mesh.color = body == 0 ? PointColor(scene) : kCherry;
    mesh.opacity = simulation.SkinIsClosed() ? 0.55f : 1.f;
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
      if (set.Cialo(triangles[t]) == body)
        mesh.triangles.insert(mesh.triangles.end(), triangles.begin() + std::ptrdiff_t(t),
                              triangles.begin() + std::ptrdiff_t(t + 3));
    if (mesh.triangles.empty()) continue;
    mesh.positions = positions;
    frame.meshes.push_back(std::move(mesh));
  }
}

}  // namespace

const std::vector<CameraPreset>& CameraPresets() {
  static const std::vector<CameraPreset> presets = {
      {"corner", 30.f, 15.f}, {"front", 0.f, 10.f}, {"side", 90.f, 10.f}, {"top", 0.f, 90.f}};
  return presets;
}

Eigen::Vector3f StrainColor(double strain, double scale) {
  const float s = static_cast<float>(std::clamp(strain / scale, -1.0, 1.0));
  // Square root: small strains already show, large ones saturate.
  const float w = std::sqrt(std::abs(s));
  return (1.f - w) * kNeutral + w * (s > 0 ? kStretched : kCompressed);
}

Eigen::Vector3f PointColor(SceneKind scene) {
  switch (scene) {
    case SceneKind::Cube: return {0.22f, 0.62f, 0.05f};   // lime jelly
    case SceneKind::Rope: return {0.30f, 0.10f, 0.03f};   // auburn braid
    case SceneKind::Cloth: return {0.80f, 0.45f, 0.06f};  // ochre linen
    case SceneKind::Cubes: return {0.22f, 0.62f, 0.05f};  // lime jelly (and cherry, below)
    case SceneKind::Tear: return {0.70f, 0.12f, 0.10f};   // red linen
  }
  return {0.5f, 0.5f, 0.5f};
}

render::Scene MakeFrame(const Simulation& simulation, const View& view) {
  const Set& set = simulation.Points();
  render::Scene frame;
  const float radius = static_cast<float>(simulation.PointRadius());
  const Eigen::Vector3f color = PointColor(simulation.Used().scene);
  frame.spheres.reserve(set.LiczbaPunktow() + 1);
  for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i)
    frame.spheres.push_back({ToFloat(set.Polozenie(i)), radius, color});
  for (std::size_t i : simulation.PinnedPoints()) frame.spheres[i].color = kPinned;
  if (simulation.Used().scene == SceneKind::Cubes)
    for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i)
      if (set.Cialo(i) == 1) frame.spheres[i].color = kCherry;

  // A state that stopped being finite (an unstable step the user chose) shows what is left
  // (in float: a double of 1e300 is finite, its float is not).
  const bool finite = set.Polozenia().cast<float>().allFinite();
  for (render::Sphere& sphere : frame.spheres)
    if (!sphere.center.allFinite()) sphere.radius = 0.f;
  std::vector<std::size_t> springs;
  if (view.look == Look::Skin) {
    if (finite) AddSkin(simulation, frame);
    // Of the points only those held: pinned here, grabbed below (a radius of 0 is not drawn).
    for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i) frame.spheres[i].radius = 0.f;
    for (std::size_t i : simulation.PinnedPoints())
      if (frame.spheres[i].center.allFinite()) frame.spheres[i].radius = radius;
  } else if (view.springs == Springs::Main) {
    springs = simulation.MainSprings();
  } else if (view.springs == Springs::All) {
    for (std::size_t s = 0; s < set.LiczbaSprezyn(); ++s) springs.push_back(s);
  }
  frame.lines.reserve(springs.size() + 1);
  for (std::size_t s : springs) {
    const pointmass::TOpisSprezyny<double> spring = set.Sprezyna(s);
    const double rest = spring.material.dlugoscSwobodna;
    const double strain = rest > 0 ? set.DlugoscSprezyny(s) / rest - 1.0 : 0.0;
    const Eigen::Vector3f c = StrainColor(strain, view.strainScale);
    const Eigen::Vector3f a = ToFloat(set.Polozenie(spring.a)),
                          b = ToFloat(set.Polozenie(spring.b));
    if (a.allFinite() && b.allFinite()) frame.lines.push_back({a, b, c, c});
  }
  const auto grabbed = simulation.GrabbedPoint();
  if (grabbed && frame.spheres[*grabbed].center.allFinite()) {
    const Eigen::Vector3f target = ToFloat(*simulation.GrabTarget());
    frame.spheres[*grabbed].color = kGrab;
    frame.spheres[*grabbed].radius = radius;
    frame.spheres.push_back({target, 0.6f * radius, kGrab});
    frame.lines.push_back({ToFloat(set.Polozenie(*grabbed)), target, kGrab, kGrab});
  }

  AddColliders(set, frame);
  frame.drawFloor = simulation.Used().floor;
  frame.floorHeight = 0.f;
  frame.floorTileSize = static_cast<float>(0.5 * simulation.Size());
  // 2 px at 720 lines, thinner on small images but never below one pixel.
  frame.lineWidthPixels = std::max(1.f, 2.f * static_cast<float>(view.height) / 720.f);
  Vec lo, hi;
  FramedBox(simulation, view, lo, hi);
  frame.camera = render::FrameBox(ToFloat(lo), ToFloat(hi), view.azimuthDeg, view.elevationDeg,
                                  static_cast<float>(view.width) / static_cast<float>(view.height));
  return frame;
}

}  // namespace jelly
