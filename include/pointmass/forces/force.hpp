#pragma once
/// \file
/// What every force of a set states about itself: the force concept, and the view of one instant
/// that it reads. A force is a small value type (a settings struct with defaults in SI units, as
/// Box2D's and Jolt's settings are) whose members give, once, everything the rest of the library
/// needs of it; forces.hpp registers the types a set holds. For a force type S<T, D>:
///
///   bool Aktywna() const
///       It adds anything at all; the set skips it otherwise.
///   bool Sprawdz(const char* gdzie, std::size_t liczbaPunktow) const
///       Its parameters at the boundary (UstawSile): false after reporting the bad one.
///   void DodajSily(const TChwila<T, D>&, Eigen::Index q0, Eigen::Index n, TMacierz<T, D>& sila)
///   const
///       Adds its force [N] on points q0 .. q0 + n - 1. For the springs this is the plain loop;
///       the set's sweep evaluates them faster (detail/spring_sweep.hpp).
///   template <typename S> S EnergiaPotencjalna(const TChwila<T, D>&, TWyborPunktow) const
///       Its potential energy U [J] over the elements touching the chosen points; 0 if none.
///   void DodajSileZachowawcza(const TChwila<T, D>&, TWyborPunktow, TMacierz<T, D>& sila) const
///       -grad U [N] on the chosen points (the energy ledger's work of the pins); nothing if no U.
///   template <typename S> TMoc<S> Moc(const TChwila<T, D>&, TWyborPunktow wolne) const
///       Its power on the chosen points [W] that U does not account for, (F + grad U) . v (all of
///       F . v for an outside agent), split into dissipated and supplied (the ledger).
///   void DodajSztywnoscPunktow(TWiersz<T>& k, TWiersz<T>& c) const
///       Per point, the Gershgorin row sums of its stiffness K = -dF/dr [N/m] and damping
///       C = -dF/dv [N s/m] (the cheap stability bound). Every force but the springs acts point
///       by point and isotropically (K = k I, C = c I on each point), so these sums are its K and
///       C exactly: implicit Euler's solve multiplies by them as a diagonal
///       (detail/implicit_solver.hpp). A force that couples points or directions must go through
///       the solve's products as the springs do.
///   void DodajIloczynSztywnosci(const TChwila<T, D>&, const TMacierz<T, D>& x,
///                               TMacierz<T, D>& y) const
///   void DodajIloczynTlumienia(const TChwila<T, D>&, const TMacierz<T, D>& x,
///                              TMacierz<T, D>& y) const
///       y += K x and y += C x at the instant (the sharp stability estimate). K is taken at zero
///       velocity: a dashpot's force turning with its axis is left out, as Baraff and Witkin do;
///       and positive semi-definite: a part that pushes away (a compressed spring's transverse
///       stiffness, forces/spring.hpp) is a buckling, not an oscillation, and is left out.
///   bool TylkoJedenWatek() const
///       It calls the user's code, which may not be thread-safe: the set steps on one thread.
///   static constexpr bool zewnetrzna
///       An outside agent (the mouse, the user's function): the ledger books its power as work
///       done on the set and leaves its potential, if any, out of the set's U.

#include <cstddef>

#include "../types.hpp"

namespace pointmass {

/// The state of a set at one instant, as its forces read it.
template <typename T, int D = 3>
struct TChwila {
  const TMacierz<T, D>& polozenie;  ///< r of every point [m].
  const TMacierz<T, D>& predkosc;   ///< v of every point [m/s].
  T czas;                           ///< t [s].
  const TWiersz<T>& masa;           ///< m of every point [kg].
};

/// Which points a sum counts: every point, those marked non-zero, or (dopelnienie) the others.
struct TWyborPunktow {
  const unsigned char* zaznaczone = nullptr;  ///< One flag a point; nullptr: every point.
  bool dopelnienie = false;                   ///< Count the unmarked points instead.
  bool operator()(std::size_t i) const {
    return !zaznaczone || ((zaznaczone[i] != 0) != dopelnienie);
  }
};

/// The power of a force on a set [W]: F . v = praca - rozproszona.
template <typename S>
struct TMoc {
  S rozproszona = S(0);  ///< Taken by dampers (>= 0 for a passive damper) [W].
  S praca = S(0);        ///< Supplied from outside (the mouse, the user, the wind) [W].
};

}  // namespace pointmass
