#pragma once
/// \file
/// The integration algorithms of the article (Algorytm), with their names for command lines.

#include <array>
#include <optional>
#include <string_view>

namespace pointmass {

/// Which formula advances the state by one time step. docs/physics.md gives order, stability and
/// energy behaviour of each.
enum class Algorytm {
  /// Explicit Euler, eqs. (11) and (13): first order, energy grows as (1 + w^2 dt^2)^n on an
  /// oscillator for every dt. The article: "do not use it". Kept because the article teaches it.
  Euler,
  /// Euler-Cromer (semi-implicit, symplectic Euler), eq. (14): first order, energy error bounded
  /// (about w dt / 2 relative), stable for w dt < 2. The article's recommended Euler.
  EulerCromer,
  /// Stormer-Verlet, eq. (15), position form with the previous position; time-corrected for a
  /// changing dt; second order, energy error about (w dt)^2 / 4, stable for w dt < 2.
  Verlet,
  /// Velocity Verlet (kick-drift-kick): the same trajectory as Verlet in exact arithmetic,
  /// self-starting, velocity and position at one instant.
  VelocityVerlet,
  /// Linearly implicit (backward) Euler of Baraff and Witkin ("Large steps in cloth simulation",
  /// SIGGRAPH 1998, eq. 16): (M + dt C + dt^2 K) dv = dt (F - dt K v), then v += dv, r += v dt,
  /// with K = -dF/dr and C = -dF/dv (implicit_euler.hpp). First order; stable at any dt on the
  /// linearised system, so a game steps it at its frame rate; it pays in energy: an oscillator's
  /// is multiplied by 1 / (1 + (w dt)^2) a step. Sets only (a point has no Jacobian of its force).
  NiejawnyEuler,
};

/// Every algorithm, in the order above.
inline constexpr std::array<Algorytm, 5> WszystkieAlgorytmy = {
    Algorytm::Euler, Algorytm::EulerCromer, Algorytm::Verlet, Algorytm::VelocityVerlet,
    Algorytm::NiejawnyEuler};

/// The article's four, all explicit: those its design, and the benchmarks' peers, can step.
inline constexpr std::array<Algorytm, 4> AlgorytmyArtykulu = {
    Algorytm::Euler, Algorytm::EulerCromer, Algorytm::Verlet, Algorytm::VelocityVerlet};

/// Command-line name: "euler", "euler-cromer", "verlet", "velocity-verlet", "implicit-euler".
constexpr std::string_view NazwaAlgorytmu(Algorytm algorytm) {
  switch (algorytm) {
    case Algorytm::Euler: return "euler";
    case Algorytm::EulerCromer: return "euler-cromer";
    case Algorytm::Verlet: return "verlet";
    case Algorytm::VelocityVerlet: return "velocity-verlet";
    case Algorytm::NiejawnyEuler: return "implicit-euler";
  }
  return "unknown";
}

/// Inverse of NazwaAlgorytmu; nullopt for an unknown name.
inline std::optional<Algorytm> AlgorytmZNazwy(std::string_view nazwa) {
  for (Algorytm algorytm : WszystkieAlgorytmy) {
    if (NazwaAlgorytmu(algorytm) == nazwa) return algorytm;
  }
  return std::nullopt;
}

/// Second-order algorithms carry the force of the current state from the previous step.
constexpr bool CzyDrugiegoRzedu(Algorytm algorytm) {
  return algorytm == Algorytm::Verlet || algorytm == Algorytm::VelocityVerlet;
}

}  // namespace pointmass
