#pragma once
/// \file
/// The user's force function F(i, r, v, t): whatever the game needs that the library does not
/// have (a central force for an orbit, a magnet, a script).

#include <cstddef>
#include <functional>

#include "force.hpp"

namespace pointmass {

/// A force F(i, r_i, v_i, t) [N] added on every point at every force evaluation. The set knows
/// nothing of it but its value: it has no potential, no stiffness and no damping for the set, the
/// energy ledger books its power F . v as work, and the set steps on one thread while it is set
/// (the function may not be thread-safe). It must return finite values.
template <typename T, int D = 3>
struct TSilaUzytkownika {
  using Funkcja = std::function<TWektor<T, D>(std::size_t indeks, const TWektor<T, D>& polozenie,
                                              const TWektor<T, D>& predkosc, T czas)>;
  Funkcja funkcja;  ///< Empty: no user force.

  /// None in a snapshot: the function is code, and a restored set keeps its own.
  template <typename A, typename Ja>
  static void Pola(A&, Ja&) {}

  static constexpr bool zewnetrzna = true;
  bool Aktywna() const { return bool(funkcja); }
  bool TylkoJedenWatek() const { return bool(funkcja); }
  bool Sprawdz(const char*, std::size_t) const { return true; }

  void DodajSily(const TChwila<T, D>& c, Eigen::Index q0, Eigen::Index n,
                 TMacierz<T, D>& sila) const {
    for (Eigen::Index i = q0; i < q0 + n; ++i)
      sila.col(i) += funkcja(std::size_t(i), c.polozenie.col(i), c.predkosc.col(i), c.czas);
  }

  template <typename S>
  S EnergiaPotencjalna(const TChwila<T, D>&, TWyborPunktow) const {
    return S(0);
  }
  void DodajSileZachowawcza(const TChwila<T, D>&, TWyborPunktow, TMacierz<T, D>&) const {}

  template <typename S>
  TMoc<S> Moc(const TChwila<T, D>& c, TWyborPunktow wolne) const {
    TMoc<S> moc;
    for (Eigen::Index i = 0; funkcja && i < c.polozenie.cols(); ++i) {
      if (!wolne(std::size_t(i))) continue;
      const TWektor<T, D> v = c.predkosc.col(i);
      moc.praca += S(funkcja(std::size_t(i), TWektor<T, D>(c.polozenie.col(i)), v, c.czas).dot(v));
    }
    return moc;
  }

  void DodajSztywnoscPunktow(TWiersz<T>&, TWiersz<T>&) const {}
  void DodajIloczynSztywnosci(const TChwila<T, D>&, const TMacierz<T, D>&, TMacierz<T, D>&) const {}
  void DodajIloczynTlumienia(const TChwila<T, D>&, const TMacierz<T, D>&, TMacierz<T, D>&) const {}
};

}  // namespace pointmass
