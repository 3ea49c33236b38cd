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
};

/// Every algorithm, in the order above.
inline constexpr std::array<Algorytm, 4> WszystkieAlgorytmy = {
    Algorytm::Euler, Algorytm::EulerCromer, Algorytm::Verlet, Algorytm::VelocityVerlet};

/// Command-line name: "euler", "euler-cromer", "verlet", "velocity-verlet".
constexpr std::string_view NazwaAlgorytmu(Algorytm algorytm) {
  switch (algorytm) {
    case Algorytm::Euler: return "euler";
    case Algorytm::EulerCromer: return "euler-cromer";
    case Algorytm::Verlet: return "verlet";
    case Algorytm::VelocityVerlet: return "velocity-verlet";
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
