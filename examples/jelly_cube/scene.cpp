// The cube, rope and cloth of the jelly_cube program, built with the library's shared scene
// builders (pointmass::sceny) and driven by a fixed script.
#include "scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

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

void Extend(Vec& lo, Vec& hi, const Vec& p, double margin) {
  lo = lo.cwiseMin(p - Vec::Constant(margin));
  hi = hi.cwiseMax(p + Vec::Constant(margin));
}

}  // namespace

std::string_view SceneName(SceneKind scene) {
  switch (scene) {
    case SceneKind::Cube: return "cube";
    case SceneKind::Rope: return "rope";
    case SceneKind::Cloth: return "cloth";
  }
  return "unknown";
}

std::optional<SceneKind> SceneFromName(std::string_view name) {
  for (SceneKind scene : {SceneKind::Cube, SceneKind::Rope, SceneKind::Cloth})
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
  }
  return s;
}

std::size_t MinPoints(SceneKind scene) { return scene == SceneKind::Cube ? 2 : 3; }
std::size_t MaxPoints(SceneKind scene) {
  switch (scene) {
    case SceneKind::Cube: return 30;  // 27 000 points, ~350 000 springs
    case SceneKind::Rope: return 2000;
    case SceneKind::Cloth: return 200;  // 40 000 points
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

double AutomaticTimeStep(double limitSeconds) {
  if (!(limitSeconds > 0)) return 0;
  if (std::isinf(limitSeconds)) return 1.0 / 60;  // no limit (implicit Euler): a game's frame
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
    settings_.timeStep = AutomaticTimeStep(limit_.seconds);
    Require(settings_.timeStep > 0, "no stable time step exists: " + limit_.reason +
                                        "; give --zeta > 0 or an explicit --dt");
  }
  Require(settings_.timeStep <= s.duration,
          "dt = " + Number(settings_.timeStep) + " s is longer than the simulated time");
  Require(
      s.duration / settings_.timeStep <= 5e7,
      "time / dt = " + Number(s.duration / settings_.timeStep) + " steps is more than 50 million");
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
      if (s.script) grab_ = g;
      stageLo_ = Vec(-0.6, 0, -0.6);
      stageHi_ = Vec(0.6, 1.5, 0.6);
      Extend(stageLo_, stageHi_, Vec(0.5, 0.4, -0.5) + g.offset, 0.1);
      break;
    }
  }
  for (std::size_t spring = 0; spring < set_.LiczbaSprezyn(); ++spring) {
    const pointmass::TOpisSprezyny<double> d = set_.Sprezyna(spring);
    bool main = true;
    if (s.scene == SceneKind::Cube) {
      // In a face: along some axis both ends lie on the same outer layer.
      const std::size_t n = s.points;
      main = false;
      for (std::size_t stride : {std::size_t(1), n, n * n}) {
        const std::size_t ca = d.a / stride % n, cb = d.b / stride % n;
        main = main || (ca == cb && (ca == 0 || ca == n - 1));
      }
    } else {
      // Bending springs span two segments; structural and shear ones at most a cell diagonal.
      const double cell = size_ / double(s.points - 1);
      main = d.material.dlugoscSwobodna < 1.5 * cell;
    }
    if (main) mainSprings_.push_back(spring);
  }
  if (s.scene != SceneKind::Cube) {
    if (s.gravity) set_.UstawGrawitacje(Vec(0, -kGravity, 0));
    if (const auto floor = Floor(s.floor)) set_.DodajZderzacz(*floor);
  }
}

void Simulation::ApplyScript(double t) {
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

void Simulation::Step() {
  if (blownUpAt_) return;
  ApplyScript(set_.Czas());
  set_.Krok(settings_.timeStep, settings_.algorithm);
  if (!set_.Polozenia().allFinite() || !set_.Predkosci().allFinite()) blownUpAt_ = set_.Czas();
}

bool Simulation::AdvanceTo(double t) {
  while (!blownUpAt_ && set_.Czas() + 0.5 * settings_.timeStep <= t) Step();
  return !blownUpAt_;
}

std::optional<std::size_t> Simulation::GrabbedPoint() const {
  if (!grabbed_) return std::nullopt;
  return grab_->point;
}

std::optional<Vec> Simulation::GrabTarget() const {
  if (!grabbed_) return std::nullopt;
  const Grab& g = *grab_;
  const double s = (set_.Czas() - g.grabAt) / (g.dragUntil - g.grabAt);
  return Vec(grabStart_ + g.offset * Ease(s));
}

std::string Simulation::Describe() const {
  const Settings& s = settings_;
  std::ostringstream out;
  const std::size_t n = s.points;
  switch (s.scene) {
    case SceneKind::Cube: out << "jelly cube " << n << "x" << n << "x" << n; break;
    case SceneKind::Rope: out << "rope (a braid) of " << n << " points"; break;
    case SceneKind::Cloth: out << "cloth " << n << "x" << n << " pinned at two corners"; break;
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
