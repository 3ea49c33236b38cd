// The cube, rope and cloth of the jelly_cube program, built with the library's shared scene
// builders (pointmass::sceny) and driven by a fixed script.
#include "scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

POINTMASS_INSTANTIATE(double, 3);

namespace jelly {
namespace {

using pointmass::Algorytm;

constexpr double kGravity = 9.81;  // [m/s^2]
// Contact and large strains stiffen a set beyond its linearisation at rest (measured: runs blew
// up at 0.65-1.16 times the linear limit: 0.65 for Verlet at zeta = 0.05, about 1.0 at the default
// zeta = 0.3), so the reported limit keeps this fraction of it.
constexpr double kLinearMargin = 0.6;

// Smoothstep: the script's moves start and stop without a jerk.
double Ease(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}
double EaseRate(double s) { return (s <= 0.0 || s >= 1.0) ? 0.0 : 6.0 * s * (1.0 - s); }

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

std::string Number(double value) {
  std::ostringstream out;
  out.precision(4);
  out << value;
  return out.str();
}

// The floor y = 0 of every scene (when it has one), with its restitution and friction.
std::optional<pointmass::TZderzacz<double, 3>> Floor(bool wanted) {
  if (!wanted) return std::nullopt;
  pointmass::TZderzacz<double, 3> floor;  // the plane y = 0, normal +y
  floor.restytucja = 0.3;
  floor.tarcie = 0.6;
  return floor;
}

// The outer faces of the n^3 lattice of points first, first + 1, ... (sceny::IndeksKostki: i
// along x, j along y, k along z), two triangles a cell, counter-clockwise seen from outside.
void AddCubeSkin(std::size_t n, std::size_t first, std::vector<std::uint32_t>& triangles) {
  for (int axis = 0; axis < 3; ++axis) {
    // (u, v, axis) is right-handed, so a cell (u, v) counter-clockwise faces +axis.
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (std::size_t side : {std::size_t(0), n - 1})
      for (std::size_t a = 0; a + 1 < n; ++a)
        for (std::size_t b = 0; b + 1 < n; ++b) {
          const auto at = [&](std::size_t du, std::size_t dv) {
            std::size_t ijk[3];
            ijk[axis] = side, ijk[u] = a + du, ijk[v] = b + dv;
            return static_cast<std::uint32_t>(
                first + pointmass::sceny::IndeksKostki(n, ijk[0], ijk[1], ijk[2]));
          };
          const std::uint32_t p00 = at(0, 0), p10 = at(1, 0), p11 = at(1, 1), p01 = at(0, 1);
          if (side == 0)  // faces -axis: the other way round
            triangles.insert(triangles.end(), {p00, p11, p10, p00, p01, p11});
          else
            triangles.insert(triangles.end(), {p00, p10, p11, p00, p11, p01});
        }
  }
}

// A cloth's cells (sceny::IndeksTkaniny), two triangles a cell, split along (i, j)-(i+1, j+1).
void AddClothSkin(std::size_t nx, std::size_t nz, std::vector<std::uint32_t>& triangles) {
  for (std::size_t j = 0; j + 1 < nz; ++j)
    for (std::size_t i = 0; i + 1 < nx; ++i) {
      const auto at = [&](std::size_t di, std::size_t dj) {
        return static_cast<std::uint32_t>(pointmass::sceny::IndeksTkaniny(nx, i + di, j + dj));
      };
      triangles.insert(triangles.end(),
                       {at(0, 0), at(1, 0), at(1, 1), at(0, 0), at(1, 1), at(0, 1)});
    }
}

void Extend(Vec& lo, Vec& hi, const Vec& p, double margin) {
  lo = lo.cwiseMin(p - Vec::Constant(margin));
  hi = hi.cwiseMax(p + Vec::Constant(margin));
}

// The tear scene's crate: it hangs until kCrateDrop, then falls freely onto the floor [m, s].
constexpr double kCrateDrop = 1.6, kCrateHalf = 0.18, kCrateHeight = 1.4;
const Vec kCrateXZ(0.6, 0, 0.1);  // a cloth point's width clear of the ball, over the overhang
// Its centre's height at time t [m]: it lands on what it tore down, 7 cm above the floor (a
// kinematic crate would squeeze the cloth into the floor otherwise).
double CrateHeight(double t) {
  const double fall = t > kCrateDrop ? 0.5 * kGravity * (t - kCrateDrop) * (t - kCrateDrop) : 0.0;
  return std::max(kCrateHalf + 0.07, kCrateHeight - fall);
}
pointmass::TZderzacz<double, 3> Crate(double t) {
  pointmass::TProstopadloscian<double, 3> box{Vec(kCrateXZ.x(), CrateHeight(t), kCrateXZ.z()),
                                              Vec(kCrateHalf, kCrateHalf, 1.6 * kCrateHalf)};
  pointmass::TZderzacz<double, 3> crate{box};
  // Moved by the set over the frame at its mean velocity there; put back on its path each frame.
  crate.predkosc = Vec(0, (CrateHeight(t + kGameFrame) - CrateHeight(t)) / kGameFrame, 0);
  crate.tarcie = 0.8;
  return crate;
}

}  // namespace

bool IsGameScene(SceneKind scene) { return scene == SceneKind::Cubes || scene == SceneKind::Tear; }

std::string_view SceneName(SceneKind scene) {
  switch (scene) {
    case SceneKind::Cube: return "cube";
    case SceneKind::Rope: return "rope";
    case SceneKind::Cloth: return "cloth";
    case SceneKind::Cubes: return "cubes";
    case SceneKind::Tear: return "tear";
  }
  return "unknown";
}

std::optional<SceneKind> SceneFromName(std::string_view name) {
  for (SceneKind scene :
       {SceneKind::Cube, SceneKind::Rope, SceneKind::Cloth, SceneKind::Cubes, SceneKind::Tear})
    if (SceneName(scene) == name) return scene;
  return std::nullopt;
}

Settings DefaultSettings(SceneKind scene) {
  Settings s;
  s.scene = scene;
  switch (scene) {
    case SceneKind::Cube:
      // Soft enough for the drag to stretch the springs by 40 %, stiff enough to sag by 1.4 %
      // at rest and to settle on a face (softer cubes can come to rest propped on an edge).
      s.points = 5, s.stiffness = 40, s.zeta = 0.3, s.duration = 8;
      break;
    case SceneKind::Rope: {
      // The library's own rope and cloth materials, so that tests, benchmarks and this agree.
      const pointmass::sceny::TUstawieniaLiny<double, 3> rope;
      s.points = 24, s.stiffness = rope.sztywnosc, s.zeta = rope.zeta, s.duration = 5;
      break;
    }
    case SceneKind::Cloth: {
      const pointmass::sceny::TUstawieniaTkaniny<double> cloth;
      s.points = cloth.liczbaX, s.stiffness = cloth.sztywnosc, s.zeta = cloth.zeta, s.duration = 6;
      break;
    }
    case SceneKind::Cubes:
      // Stiff enough to keep their shape through the collision at 3 m/s each.
      s.points = 5, s.stiffness = 300, s.zeta = 0.3, s.duration = 2.5;
      break;
    case SceneKind::Tear: {
      // Implicit Euler: the cloth's springs at a game's step (velocity Verlet would need 60 steps
      // a frame for this 0.6 g a point cloth).
      const pointmass::sceny::TUstawieniaTkaniny<double> cloth;
      s.points = 30, s.stiffness = cloth.sztywnosc, s.zeta = cloth.zeta, s.duration = 3.5;
      s.algorithm = Algorytm::NiejawnyEuler;
      break;
    }
  }
  return s;
}

std::size_t MinPoints(SceneKind scene) {
  return scene == SceneKind::Cube || scene == SceneKind::Cubes ? 2 : 3;
}
std::size_t MaxPoints(SceneKind scene) {
  switch (scene) {
    case SceneKind::Cube: return 30;  // 27 000 points, ~350 000 springs
    case SceneKind::Rope: return 2000;
    case SceneKind::Cloth: return 200;  // 40 000 points
    case SceneKind::Cubes: return 12;   // 3 456 points
    case SceneKind::Tear: return 100;   // 10 000 points
  }
  return 0;
}

StepLimit StableStepLimit(const Set& set, Algorytm algorithm) {
  const pointmass::TGranicaStabilnosci<double> limit = set.GranicaStabilnosci(algorithm);
  if (algorithm == Algorytm::NiejawnyEuler)
    return {limit.krok, "implicit Euler: stable at any dt; modes up to w_max = " +
                            Number(limit.omegaMax) + " rad/s, damped out where w dt > 1"};
  if (!std::isfinite(limit.krok)) return {limit.krok, "no springs"};
  const std::string modes =
      "modes up to w_max = " + Number(limit.omegaMax) + " rad/s, damped " +
      Number(limit.tlumienieNajwyzszej) + " 1/s at the top" +
      (algorithm == Algorytm::Euler ? ", c/k >= " + Number(limit.stosunekTlumienia) + " s" : "");
  if (!(limit.krok > 0)) {
    return {0, algorithm == Algorytm::Euler
                   ? "explicit Euler gains energy at any dt on undamped springs (zeta = 0)"
                   : "no stable step for " + modes};
  }
  return {kLinearMargin * limit.krok,
          Number(100 * kLinearMargin) + " % of the linear limit of " + modes};
}

double AutomaticTimeStep(double limitSeconds, bool gameScene) {
  if (!(limitSeconds > 0)) return 0;
  // No limit (implicit Euler): a game's frame, or a quarter of one in a game scene, so that a
  // point moves less than its radius a step.
  if (std::isinf(limitSeconds)) return gameScene ? kGameFrame / 4 : kGameFrame;
  if (gameScene)  // 4 steps a frame at least: a collision's push resolves in a step
    return kGameFrame / std::max(4.0, std::ceil(kGameFrame / (0.4 * limitSeconds)));
  const double target = 0.4 * limitSeconds;
  if (target >= 1e-3) return 1e-3;
  return 1e-3 / std::ceil(1e-3 / target);
}

Energies EnergiesOf(const Set& set) {
  Energies e;
  e.kinetic = set.EnergiaKinetyczna();
  e.springs = set.EnergiaPotencjalnaSprezyn();
  e.gravity = set.EnergiaPotencjalnaGrawitacji();
  e.grab = set.EnergiaPotencjalnaChwytu();
  e.total = e.kinetic + e.springs + e.gravity + e.grab + set.EnergiaPotencjalnaKotwic();
  return e;
}

Simulation::Simulation(const Settings& settings) : settings_(settings) {
  const Settings& s = settings_;
  const std::string scene(SceneName(s.scene));
  Require(s.points >= MinPoints(s.scene) && s.points <= MaxPoints(s.scene),
          "points = " + std::to_string(s.points) + " is not in " +
              std::to_string(MinPoints(s.scene)) + ".." + std::to_string(MaxPoints(s.scene)) +
              " for the " + scene);
  Require(std::isfinite(s.stiffness) && s.stiffness > 0,
          "stiffness = " + Number(s.stiffness) + " N/m must be > 0");
  Require(std::isfinite(s.zeta) && s.zeta >= 0 && s.zeta <= 10,
          "zeta = " + Number(s.zeta) + " is not in 0..10");
  Require(std::isfinite(s.duration) && s.duration > 0 && s.duration <= 3600,
          "time = " + Number(s.duration) + " s is not in (0, 3600]");
  Require(std::isfinite(s.timeStep) && s.timeStep >= 0,
          "dt = " + Number(s.timeStep) + " s must be > 0");
  Build();

  // The limit holds for the worst moment of the script: with the grab spring attached.
  Set worst = set_;
  if (grab_)
    worst.ChwycPunkt(grab_->point, worst.Polozenie(grab_->point), grab_->stiffness, grab_->damping);
  limit_ = StableStepLimit(worst, s.algorithm);
  if (settings_.timeStep == 0) {
    settings_.timeStep = AutomaticTimeStep(limit_.seconds, IsGameScene(s.scene));
    Require(settings_.timeStep > 0, "no stable time step exists: " + limit_.reason +
                                        "; give --zeta > 0 or an explicit --dt");
  }
  Require(settings_.timeStep <= s.duration,
          "dt = " + Number(settings_.timeStep) + " s is longer than the simulated time");
  Require(
      s.duration / settings_.timeStep <= 5e7,
      "time / dt = " + Number(s.duration / settings_.timeStep) + " steps is more than 50 million");
  if (IsGameScene(s.scene))
    frameLoop_.emplace(settings_.timeStep, s.algorithm,
                       std::size_t(std::ceil(kGameFrame / settings_.timeStep)) + 1);
  springsAtStart_ = set_.LiczbaSprezyn();
  const std::size_t n = s.points;
  if (s.scene == SceneKind::Cube) AddCubeSkin(n, 0, skin_);
  if (s.scene == SceneKind::Cubes) AddCubeSkin(n, 0, skin_), AddCubeSkin(n, n * n * n, skin_);
  if (s.scene == SceneKind::Cloth || s.scene == SceneKind::Tear) AddClothSkin(n, n, skin_);
  // A scene without a scripted grab gets one as strong relative to its weight as the cloth's.
  if (grabStiffness_ == 0) grabStiffness_ = 10 * TotalMass() * kGravity / size_;
}

void Simulation::Build() {
  namespace sceny = pointmass::sceny;
  const Settings& s = settings_;
  switch (s.scene) {
    case SceneKind::Cube: {
      // The article's demo: the library's cube over a floor, grabbed later by the script.
      sceny::TUstawieniaKostkiNadPodloga<double> scenario;
      sceny::TUstawieniaKostki<double>& u = scenario.kostka;
      u.liczbaNaKrawedz = s.points;
      u.bok = 1.0;
      u.masaCalkowita = 1.0;
      u.sztywnosc = s.stiffness;
      u.zeta = s.zeta;
      u.srodek = Vec(0, 1.2, 0);  // bottom face 0.7 m above the floor
      scenario.grawitacja = s.gravity ? Vec(0, -kGravity, 0) : Vec::Zero();
      scenario.podloga = Floor(s.floor);
      set_ = sceny::KostkaNadPodloga(scenario);
      size_ = u.bok;
      pointRadius_ = 0.24 * u.bok / double(s.points - 1);
      pointRadius_ = std::min(pointRadius_, 0.07);
      const std::size_t n = s.points;
      // The top corner nearest the default camera, dragged up and to the right.
      Grab g;
      g.point = sceny::NaroznikGornyKostki(n);
      g.grabAt = 1.5, g.dragUntil = 2.4, g.releaseAt = 3.0;
      g.offset = Vec(0.5, 0.6, 0.3);
      // Stiff enough to hold the whole cube 0.08 m below the target; critically damped for the
      // grabbed point alone, the article's "strongly damped" spring.
      g.stiffness = 12 * u.masaCalkowita * kGravity / u.bok;
      g.damping = pointmass::TlumienieWzgledne(g.stiffness, set_.Masa(g.point), 1.0);
      grabStiffness_ = g.stiffness;
      if (s.script) grab_ = g;
      stageLo_ = Vec(-0.5, 0, -0.5);
      stageHi_ = Vec(0.5, 1.7, 0.5);
      Extend(stageLo_, stageHi_, Vec(0.5, 1.0, 0.5) + g.offset, 0.1);
      break;
    }
    case SceneKind::Rope: {
      sceny::TUstawieniaLiny<double, 3> u;
      const sceny::TUstawieniaLiny<double, 3> defaults;
      u.liczbaPunktow = s.points;
      u.dlugosc = 1.2;
      u.sztywnosc = s.stiffness;
      u.sztywnoscZginania = defaults.sztywnoscZginania * s.stiffness / defaults.sztywnosc;
      u.zeta = s.zeta;
      u.poczatek = Vec(0, 1.55, 0);  // hanging straight down from the head, at rest
      u.kierunek = -Vec::UnitY();
      set_ = sceny::Lina(u);
      size_ = u.dlugosc;
      pinned_ = {0};
      pointRadius_ = std::clamp(0.6 * u.dlugosc / double(s.points - 1), 0.004, 0.03);
      // Air drag, so that the swing (a rigid motion no spring damps) dies out in ~10 s.
      set_.UstawOporLiniowy(0.05 * u.masaCalkowita);
      if (s.script) {
        // The head (the pinned end) turns away and back, as Lara does: the braid whips after it.
        const Vec start = u.poczatek;
        set_.PrzypnijPunkt(0, [start](double t) {
          const double there = Ease((t - 0.5) / 0.45), back = Ease((t - 2.0) / 0.6);
          return Vec(start + Vec(-0.55, 0.05, 0.3) * (there - back));
        });
      }
      stageLo_ = Vec(-1.3, 0, -0.6);
      stageHi_ = Vec(0.8, 1.7, 0.7);
      break;
    }
    case SceneKind::Cloth: {
      sceny::TUstawieniaTkaniny<double> u;
      const sceny::TUstawieniaTkaniny<double> defaults;
      u.liczbaX = u.liczbaZ = s.points;
      u.sztywnosc = s.stiffness;
      u.sztywnoscZginania = defaults.sztywnoscZginania * s.stiffness / defaults.sztywnosc;
      u.zeta = s.zeta;
      u.naroznik = Vec(-0.5, 1.45, -0.5);  // horizontal at first: it falls and hangs
      set_ = sceny::Tkanina(u);
      size_ = u.szerokosc;
      pinned_ = {sceny::IndeksTkaniny(s.points, 0, 0),
                 sceny::IndeksTkaniny(s.points, s.points - 1, 0)};
      pointRadius_ = std::clamp(0.28 * u.szerokosc / double(s.points - 1), 0.004, 0.03);
      set_.UstawOporLiniowy(0.02 * u.masaCalkowita);
      Grab g;
      g.point = sceny::IndeksTkaniny(s.points, s.points - 1, s.points - 1);  // a free corner
      g.grabAt = 2.0, g.dragUntil = 3.0, g.releaseAt = 4.0;
      g.offset = Vec(0.35, 0.55, 0.75);
      g.stiffness = 10 * u.masaCalkowita * kGravity / u.szerokosc;
      g.damping = pointmass::TlumienieWzgledne(g.stiffness, set_.Masa(g.point), 1.0);
      grabStiffness_ = g.stiffness;
      if (s.script) grab_ = g;
      stageLo_ = Vec(-0.6, 0, -0.6);
      stageHi_ = Vec(0.6, 1.5, 0.6);
      Extend(stageLo_, stageHi_, Vec(0.5, 0.4, -0.5) + g.offset, 0.1);
      break;
    }
    case SceneKind::Cubes: BuildCubes(); break;
    case SceneKind::Tear: BuildTear(); break;
  }
  if (s.scene != SceneKind::Cube && s.scene != SceneKind::Cubes) {
    if (s.gravity) set_.UstawGrawitacje(Vec(0, -kGravity, 0));
    if (const auto floor = Floor(s.floor)) set_.DodajZderzacz(*floor);
  }
}

// Two jelly cubes of one set, bodies 0 and 1, thrown at each other: their points' spheres
// collide with the other cube's (not their own: the springs keep those apart).
void Simulation::BuildCubes() {
  namespace sceny = pointmass::sceny;
  const Settings& s = settings_;
  sceny::TUstawieniaKostki<double> u;
  u.liczbaNaKrawedz = s.points;
  u.bok = 0.5;
  u.masaCalkowita = 1.0;
  u.sztywnosc = s.stiffness;
  u.zeta = s.zeta;
  u.srodek = Vec(-0.9, 0.9, 0);
  u.predkosc = Vec(2.6, 2.2, 0);
  set_ = sceny::Kostka(u);
  u.srodek = Vec(0.9, 1.05, 0.12);
  u.predkosc = Vec(-2.6, 1.9, 0);
  const Set other = sceny::Kostka(u);
  const std::size_t first = set_.DodajPunkty(other.Masy(), other.Polozenia(), other.Predkosci());
  for (std::size_t k = 0; k < other.LiczbaSprezyn(); ++k) {
    const pointmass::TOpisSprezyny<double> d = other.Sprezyna(k);
    set_.DodajSprezyne(first + d.a, first + d.b, d.material.sztywnosc, d.material.tlumienie,
                       d.material.dlugoscSwobodna);
  }
  pointRadius_ = 0.45 * u.bok / double(s.points - 1);  // neighbours nearly touch
  for (std::size_t i = 0; i < set_.LiczbaPunktow(); ++i) {
    set_.UstawPromien(i, pointRadius_);
    set_.UstawCialo(i, i < first ? 0 : 1);
  }
  pointmass::TZderzeniaPunktow<double> collisions;
  collisions.wlaczone = true;
  collisions.restytucja = 0.4;
  collisions.tarcie = 0.3;
  collisions.wCiele = false;
  set_.UstawZderzeniaPunktow(collisions);
  if (s.gravity) set_.UstawGrawitacje(Vec(0, -kGravity, 0));
  if (const auto floor = Floor(s.floor)) set_.DodajZderzacz(*floor);
  size_ = u.bok;
  stageLo_ = Vec(-1.2, 0, -0.4);
  stageHi_ = Vec(1.2, 1.7, 0.5);
}

// A cloth dropped onto a ball, over a floor; a crate falls on its overhanging edge and tears it.
// The cloth's points collide with each other (it folds onto itself without passing through).
void Simulation::BuildTear() {
  namespace sceny = pointmass::sceny;
  const Settings& s = settings_;
  sceny::TUstawieniaTkaniny<double> u;
  const sceny::TUstawieniaTkaniny<double> defaults;
  u.liczbaX = u.liczbaZ = s.points;
  u.szerokosc = u.glebokosc = 1.4;
  u.sztywnosc = s.stiffness;
  u.sztywnoscZginania = defaults.sztywnoscZginania * s.stiffness / defaults.sztywnosc;
  u.zeta = s.zeta;
  u.naroznik = Vec(-0.7, 1.05, -0.7);
  set_ = sceny::Tkanina(u);
  for (const std::size_t pin : set_.PunktyPrzypiete()) set_.OdepnijPunkt(pin);
  size_ = u.szerokosc;
  const double cell = u.szerokosc / double(s.points - 1);
  pointRadius_ = 0.4 * cell;
  for (std::size_t i = 0; i < set_.LiczbaPunktow(); ++i) set_.UstawPromien(i, pointRadius_);
  pointmass::TZderzeniaPunktow<double> collisions;
  collisions.wlaczone = true;
  collisions.restytucja = 0.0;
  collisions.tarcie = 0.3;
  set_.UstawZderzeniaPunktow(collisions);
  pointmass::TZderzacz<double, 3> ball{pointmass::TKula<double, 3>{Vec(0, 0.45, 0), 0.35}};
  ball.tarcie = 0.6;
  set_.DodajZderzacz(ball);
  set_.DodajZderzacz(Crate(0));
  pointmass::TRozrywanie<double> tearing;
  tearing.wydluzenie = 0.12;  // a spring breaks at 1.12 times its rest length
  set_.UstawRozrywanie(tearing);
  set_.UstawOporLiniowy(0.02 * u.masaCalkowita);
  stageLo_ = Vec(-0.8, 0, -0.8);
  stageHi_ = Vec(0.8, 1.3, 0.8);
  Extend(stageLo_, stageHi_, Vec(kCrateXZ.x(), kCrateHeight, kCrateXZ.z()), kCrateHalf);
}

std::vector<std::size_t> Simulation::MainSprings() const {
  const Settings& s = settings_;
  std::vector<std::size_t> main;
  for (std::size_t spring = 0; spring < set_.LiczbaSprezyn(); ++spring) {
    const pointmass::TOpisSprezyny<double> d = set_.Sprezyna(spring);
    bool shown = true;
    if (s.scene == SceneKind::Cube || s.scene == SceneKind::Cubes) {
      // In a face: along some axis both ends lie on the same outer layer (of their own cube).
      const std::size_t n = s.points, a = d.a % (n * n * n), b = d.b % (n * n * n);
      shown = false;
      for (std::size_t stride : {std::size_t(1), n, n * n}) {
        const std::size_t ca = a / stride % n, cb = b / stride % n;
        shown = shown || (ca == cb && (ca == 0 || ca == n - 1));
      }
    } else {
      // Bending springs span two segments; structural and shear ones at most a cell diagonal.
      const double cell = size_ / double(s.points - 1);
      shown = d.material.dlugoscSwobodna < 1.5 * cell;
    }
    if (shown) main.push_back(spring);
  }
  return main;
}

void Simulation::ApplyScript(double t) {
  if (settings_.scene == SceneKind::Tear && settings_.script) set_.UstawZderzacz(1, Crate(t));
  if (!grab_) return;
  const Grab& g = *grab_;
  if (!grabbed_ && !released_ && t >= g.grabAt) {
    grabStart_ = set_.Polozenie(g.point);
    set_.ChwycPunkt(g.point, grabStart_, g.stiffness, g.damping);
    grabbed_ = true;
  }
  if (!grabbed_) return;
  if (t >= g.releaseAt) {
    set_.PuscPunkt();
    grabbed_ = false, released_ = true;
    return;
  }
  // The target moves only during the drag; left alone, it keeps Verlet's history intact.
  if (dragDone_) return;
  const double span = g.dragUntil - g.grabAt, s = (t - g.grabAt) / span;
  set_.PrzesunCelChwytu(grabStart_ + g.offset * Ease(s), g.offset * (EaseRate(s) / span));
  dragDone_ = s >= 1.0;
}

void Simulation::AfterStep() {
  if (ledger_) ledger_->Aktualizuj(set_);
  ApplyScript(set_.Czas());
}

void Simulation::Step() {
  if (blownUpAt_) return;
  ApplyScript(set_.Czas());
  if (frameLoop_) {
    frameLoop_->Klatka(set_, kGameFrame, [this](const Set&) { AfterStep(); });
  } else {
    set_.Krok(settings_.timeStep, settings_.algorithm);
    AfterStep();
  }
  if (!set_.Polozenia().allFinite() || !set_.Predkosci().allFinite()) blownUpAt_ = set_.Czas();
}

std::size_t Simulation::AdvanceFrame(double seconds) {
  if (blownUpAt_) return 0;
  if (!realTime_) {
    const auto cap = std::size_t(std::max(1.0, std::floor(kMaxFrame / settings_.timeStep)));
    realTime_.emplace(settings_.timeStep, settings_.algorithm, cap);
  }
  ApplyScript(set_.Czas());
  const std::size_t steps = realTime_->Klatka(set_, seconds, [this](const Set&) { AfterStep(); });
  if (!set_.Polozenia().allFinite() || !set_.Predkosci().allFinite()) blownUpAt_ = set_.Czas();
  return steps;
}

void Simulation::GrabPoint(std::size_t point, const Vec& target) {
  Require(point < set_.LiczbaPunktow(), "grab: point " + std::to_string(point) +
                                            " is out of range (the scene has " +
                                            std::to_string(set_.LiczbaPunktow()) + " points)");
  Require(target.allFinite(), "grab: the target is not finite");
  grabbed_ = false, released_ = true;  // the script's grab never comes (back)
  const double damping = pointmass::TlumienieWzgledne(grabStiffness_, set_.Masa(point), 1.0);
  set_.ChwycPunkt(point, target, grabStiffness_, damping);
  handPoint_ = point;
  handTarget_ = target;
}

void Simulation::MoveGrab(const Vec& target, const Vec& velocity) {
  if (!handPoint_) return;
  Require(target.allFinite() && velocity.allFinite(), "grab: the target is not finite");
  set_.PrzesunCelChwytu(target, velocity);
  handTarget_ = target;
}

void Simulation::ReleaseGrab() {
  if (!handPoint_) return;
  set_.PuscPunkt();
  handPoint_.reset();
}

void Simulation::KeepLedger() { ledger_.emplace(set_); }

bool Simulation::AdvanceTo(double t) {
  const double step = frameLoop_ ? kGameFrame : settings_.timeStep;
  while (!blownUpAt_ && set_.Czas() + 0.5 * step <= t) Step();
  return !blownUpAt_;
}

std::optional<std::size_t> Simulation::GrabbedPoint() const {
  if (handPoint_) return handPoint_;
  if (!grabbed_) return std::nullopt;
  return grab_->point;
}

std::optional<Vec> Simulation::GrabTarget() const {
  if (handPoint_) return handTarget_;
  if (!grabbed_) return std::nullopt;
  const Grab& g = *grab_;
  const double s = (set_.Czas() - g.grabAt) / (g.dragUntil - g.grabAt);
  return Vec(grabStart_ + g.offset * Ease(s));
}

std::vector<std::uint32_t> Simulation::SkinTriangles() const {
  if (BrokenSprings() == 0) return skin_;
  // Torn: a triangle stays while the springs along its three edges all hold.
  std::unordered_set<std::uint64_t> joined;
  const auto key = [](std::size_t a, std::size_t b) {
    return (std::uint64_t(std::min(a, b)) << 32) | std::uint64_t(std::max(a, b));
  };
  for (std::size_t k = 0; k < set_.LiczbaSprezyn(); ++k) {
    const pointmass::TOpisSprezyny<double> spring = set_.Sprezyna(k);
    joined.insert(key(spring.a, spring.b));
  }
  std::vector<std::uint32_t> kept;
  for (std::size_t t = 0; t + 2 < skin_.size(); t += 3) {
    const std::uint32_t a = skin_[t], b = skin_[t + 1], c = skin_[t + 2];
    if (joined.count(key(a, b)) && joined.count(key(b, c)) && joined.count(key(c, a)))
      kept.insert(kept.end(), {a, b, c});
  }
  return kept;
}

std::string Simulation::Describe() const {
  const Settings& s = settings_;
  std::ostringstream out;
  const std::size_t n = s.points;
  switch (s.scene) {
    case SceneKind::Cube: out << "jelly cube " << n << "x" << n << "x" << n; break;
    case SceneKind::Rope: out << "rope (a braid) of " << n << " points"; break;
    case SceneKind::Cloth: out << "cloth " << n << "x" << n << " pinned at two corners"; break;
    case SceneKind::Cubes: out << "two jelly cubes " << n << "x" << n << "x" << n; break;
    case SceneKind::Tear: out << "cloth " << n << "x" << n << " over a ball"; break;
  }
  out << ": " << set_.LiczbaPunktow() << " points, " << set_.LiczbaSprezyn()
      << " springs (k = " << Number(s.stiffness) << " N/m, zeta = " << Number(s.zeta) << "), mass "
      << Number(TotalMass()) << " kg";
  return out.str();
}

std::string Simulation::DescribeScript() const {
  std::ostringstream out;
  const Settings& s = settings_;
  if (s.scene == SceneKind::Cube) out << "falls 0.7 m onto the floor";
  if (s.scene == SceneKind::Rope) out << "hangs from its pinned head";
  if (s.scene == SceneKind::Cloth) out << "falls from horizontal and hangs";
  if (s.scene == SceneKind::Cubes)
    out << "thrown at each other at 2.6 m/s each, collide in the air and fall to the floor "
           "(collisions between points, 60 Hz frames of "
        << std::lround(kGameFrame / s.timeStep) << " fixed steps)";
  if (s.scene == SceneKind::Tear)
    out << "falls onto the ball and drapes over it; a crate falls onto its edge at "
        << Number(kCrateDrop) << " s and tears it (springs break at 1.12 times their rest "
        << "length; self-collisions; 60 Hz frames of " << std::lround(kGameFrame / s.timeStep)
        << " fixed steps)";
  if (s.scene == SceneKind::Rope && s.script)
    out << "; the head moves 0.6 m at 0.5-0.95 s and back at 2-2.6 s";
  if (grab_) {
    const Grab& g = *grab_;
    out << "; point " << g.point << " grabbed at " << Number(g.grabAt)
        << " s (k = " << Number(g.stiffness) << " N/m, c = " << Number(g.damping)
        << " N s/m), dragged by (" << Number(g.offset.x()) << ", " << Number(g.offset.y()) << ", "
        << Number(g.offset.z()) << ") m until " << Number(g.dragUntil) << " s, released at "
        << Number(g.releaseAt) << " s";
  }
  if (!s.gravity) out << "; no gravity";
  if (!s.floor) out << "; no floor";
  return out.str();
}

}  // namespace jelly
