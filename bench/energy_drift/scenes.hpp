// The benchmark's scenes: the article's oscillator, free fall, the jelly cube (spinning, at rest,
// damped over a floor) and a Kepler orbit, each with its energy, its exact solution where one
// exists and what happens before each step. Table "The scenes" of docs/benchmarks.md.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <pointmass/pointmass.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

#include "theory.hpp"

namespace energy_drift {

namespace pm = pointmass;

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity = 9.81;     ///< g [m/s^2] of the free fall and of the damped cube.
constexpr double kKickTime = 3.0;     ///< Damped cube: the kick's instant [s].
constexpr double kKickImpulse = 0.3;  ///< Damped cube: the kick's impulse [N s] on a 1/64 kg point.
/// Damped cube: the end of the ledger's window before the kick [s].
constexpr double kBeforeKick = kKickTime - 0.1;
constexpr double kFreeFallE0 = 50.5;  ///< Free fall: E0 = K0 [J] of 1 kg at (1, 10, 0) m/s.
constexpr double kKeplerE = 0.5;      ///< Kepler: the orbit's eccentricity.

/// The step at whose start the damped cube is kicked.
inline std::size_t KickStep(double dt) { return std::size_t(std::llround(kKickTime / dt)); }

/// A scene ready to run with one scalar type: the set, how to measure it, what happens per step.
template <typename T>
struct Scene {
  using Set = pm::TZbiorPunktowMaterialnych<T, 3>;
  Set set;
  /// Mechanical energy of the state [J] (the set's own; Kepler adds its central potential).
  std::function<double(const Set&)> energy = [](const Set& s) {
    return double(s.EnergiaCalkowita());
  };
  /// |r - r_exact| [m] where an analytic solution exists; empty otherwise.
  std::function<double(const Set&)> positionError = {};
  /// Called before every step (moves the grab target, gives kicks); may be empty.
  std::function<void(Set&, std::size_t step, double dt)> beforeStep = {};
  /// Divides energy errors: E0, or the scene's energy scale when E0 is not one.
  double energyScale = 1;
  bool ledger = false;           ///< Energy is accounted by TBilansEnergii, not conserved.
  bool angularMomentum = false;  ///< Angular momentum is conserved and worth reporting.
};

/// Position of point 0 at the set's time [m], in double.
template <typename T>
Eigen::Vector3d Position(const pm::TZbiorPunktowMaterialnych<T, 3>& set) {
  return set.Polozenie(0).template cast<double>();
}

/// The article's oscillator, m = 1 kg, k = 1 N/m (w = 1 rad/s), x(0) = 1 m, v(0) = 0:
/// x(t) = cos t, E0 = 0.5 J.
template <typename T>
Scene<T> Oscillator() {
  using Vec = pm::TWektor<T, 3>;
  Scene<T> s{pm::sceny::Oscylator<T, 3>(T(1), T(1), Vec(T(1), T(0), T(0)))};
  s.positionError = [](const typename Scene<T>::Set& set) {
    return (Position(set) - Eigen::Vector3d(std::cos(double(set.Czas())), 0, 0)).norm();
  };
  s.energyScale = 0.5;
  return s;
}

/// Free fall (eqs. 7-8): m = 1 kg from the origin at v0 = (1, 10, 0) m/s under g = 9.81 m/s^2.
/// Energy zero at the origin, so E0 = K0 = 50.5 J.
template <typename T>
Scene<T> FreeFall() {
  using Vec = pm::TWektor<T, 3>;
  Scene<T> s;
  s.set.DodajPunkt(T(1), Vec::Zero(), Vec(T(1), T(10), T(0)));
  s.set.UstawGrawitacje(Vec(T(0), T(-kGravity), T(0)));
  s.positionError = [](const typename Scene<T>::Set& set) {
    const double t = double(set.Czas());
    return (Position(set) - Eigen::Vector3d(t, 10 * t - kGravity * t * t / 2, 0)).norm();
  };
  s.energyScale = kFreeFallE0;
  return s;
}

/// The undamped jelly cube of cube_spin and cube_rest: 4 x 4 x 4 points, 1 kg, k = 1000 N/m, no
/// gravity.
template <typename T>
pm::sceny::TUstawieniaKostki<T> UndampedCube() {
  pm::sceny::TUstawieniaKostki<T> u;
  u.zeta = T(0);
  return u;
}

/// The undamped cube started squashed (height x 0.75, width and depth x 1.12) and spinning at
/// 4 rad/s about the vertical axis.
template <typename T>
Scene<T> CubeSpin() {
  using Vec = pm::TWektor<T, 3>;
  Scene<T> s{pm::sceny::WirujacaKostka(UndampedCube<T>(), Vec(T(1.12), T(0.75), T(1.12)),
                                       Vec(T(0), T(4), T(0)))};
  s.energyScale = s.energy(s.set);
  s.angularMomentum = true;
  return s;
}

/// The undamped cube at rest, every point nudged by a fixed pseudo-random displacement of at most
/// 1 mm: small oscillations of all modes, where the linearised stability limit holds exactly.
template <typename T>
Scene<T> CubeRest() {
  using Vec = pm::TWektor<T, 3>;
  Scene<T> s{pm::sceny::Kostka(UndampedCube<T>())};
  std::uint32_t state = 12345u;
  const auto next = [&state]() {  // LCG in [-1, 1]
    state = state * 1664525u + 1013904223u;
    return double(state >> 8) / double(1u << 23) - 1.0;
  };
  for (std::size_t i = 0; i < s.set.LiczbaPunktow(); ++i) {
    const Vec nudge(T(1e-3 * next()), T(1e-3 * next()), T(1e-3 * next()));
    s.set.UstawPolozenie(i, Vec(s.set.Polozenie(i) + nudge));
  }
  s.energyScale = s.energy(s.set);
  return s;
}

/// What the damped cube's mouse does before a step: moves the grab target from `start` 0.4 m up
/// and sideways along half a cosine (at rest at both ends) for 1.5 s, then releases the corner;
/// and the kick of point `kicked` at kKickTime.
template <typename T>
void DampedCubeScript(typename Scene<T>::Set& set, const pm::TWektor<T, 3>& start,
                      std::size_t kicked, std::size_t step, double dt) {
  using Vec = pm::TWektor<T, 3>;
  const double t = double(step) * dt;  // the instant this step starts from
  if (t < 1.5) {
    const double w = kPi / 1.5;
    const double x = 0.4 * (1 - std::cos(w * t)), vx = 0.4 * w * std::sin(w * t);
    set.PrzesunCelChwytu(Vec(start + Vec(T(x), T(x), T(0))), Vec(T(vx), T(vx), T(0)));
  } else if (set.CzyChwycony()) {
    set.PuscPunkt();
  }
  if (step == KickStep(dt)) set.DodajSileZewnetrzna(kicked, Vec(T(kKickImpulse / dt), T(0), T(0)));
}

/// The damped jelly cube (zeta = 0.05) under gravity, with drag, over a floor (restitution 0.3,
/// friction 0.5): grabbed by its top corner (k = 300 N/m, c = 3 N s/m) and carried by the mouse
/// for 1.5 s, released, it falls and bounces; at t = 3 s a one-step kick of 0.3 N s hits a bottom
/// corner. Energy is accounted by the ledger: E0 = m g h = 11.77 J (zero at the floor).
template <typename T>
Scene<T> CubeDamped() {
  using Vec = pm::TWektor<T, 3>;
  pm::sceny::TUstawieniaKostkiNadPodloga<T> u;
  u.kostka.srodek = Vec(T(0), T(1.2), T(0));
  u.grawitacja = Vec(T(0), T(-kGravity), T(0));
  u.oporLiniowy = T(0.01);
  u.podloga->restytucja = T(0.3);
  u.podloga->tarcie = T(0.5);
  u.sztywnoscChwytu = T(300);
  u.tlumienieChwytu = T(3);
  Scene<T> s{pm::sceny::KostkaNadPodloga(u)};
  const std::size_t n = u.kostka.liczbaNaKrawedz;
  const Vec start = s.set.Polozenie(pm::sceny::NaroznikGornyKostki(n));
  const std::size_t bottomCorner = pm::sceny::IndeksKostki(n, 0, 0, 0);
  s.beforeStep = [start, bottomCorner](typename Scene<T>::Set& set, std::size_t step, double dt) {
    DampedCubeScript<T>(set, start, bottomCorner, step, dt);
  };
  s.energyScale = s.energy(s.set);
  s.ledger = true;
  return s;
}

/// Kepler orbit, mu = G M = 1 m^3/s^2, m = 1 kg, a = 1 m, e = 0.5 (period 2 pi s), from the
/// perihelion; the central force -mu m r/|r|^3 comes through the user force function.
/// E = K - mu m/|r| = -0.5 J; the exact position solves Kepler's equation.
template <typename T>
Scene<T> Kepler() {
  using Vec = pm::TWektor<T, 3>;
  Scene<T> s;
  const double rp = 1 - kKeplerE, vp = std::sqrt((1 + kKeplerE) / (1 - kKeplerE));
  s.set.DodajPunkt(T(1), Vec(T(rp), T(0), T(0)), Vec(T(0), T(vp), T(0)));
  s.set.UstawSileUzytkownika([](std::size_t, const Vec& r, const Vec&, T) -> Vec {
    const T d = r.norm();
    return -r / (d * d * d);
  });
  s.energy = [](const typename Scene<T>::Set& set) {
    return double(set.EnergiaKinetyczna()) - 1.0 / Position(set).norm();
  };
  s.positionError = [](const typename Scene<T>::Set& set) {
    const auto exact = pointmass_theory::KeplerPosition(kKeplerE, double(set.Czas()));
    return (Position(set) - Eigen::Vector3d(exact.x, exact.y, 0)).norm();
  };
  s.energyScale = 0.5;
  s.angularMomentum = true;
  return s;
}

/// A scene's name, as the outputs spell it, and its builder.
template <typename T>
struct NamedScene {
  using Builder = Scene<T> (*)();
  std::string_view name;
  Builder make;
};

template <typename T>
constexpr NamedScene<T> kScenes[] = {{"oscillator", Oscillator<T>},  {"free_fall", FreeFall<T>},
                                     {"cube_spin", CubeSpin<T>},     {"cube_rest", CubeRest<T>},
                                     {"cube_damped", CubeDamped<T>}, {"kepler", Kepler<T>}};

/// The builder of the scene of that name; throws std::invalid_argument, naming the known ones,
/// for another.
template <typename T>
typename NamedScene<T>::Builder SceneBuilder(const std::string& name) {
  std::string known;
  for (const NamedScene<T>& scene : kScenes<T>) {
    if (scene.name == name) return scene.make;
    known += (known.empty() ? "" : ", ") + std::string(scene.name);
  }
  throw std::invalid_argument("unknown scene \"" + name + "\" (known: " + known + ")");
}

template <typename T>
Scene<T> MakeScene(const std::string& name) {
  return SceneBuilder<T>(name)();
}

}  // namespace energy_drift
