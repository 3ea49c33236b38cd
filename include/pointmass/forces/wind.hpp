#pragma once
/// \file
/// Wind: linear drag relative to the moving air, the force that flutters a flag and blows a rope.

#include <cstddef>
#include <functional>

#include "force.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "../detail/validation.hpp"

namespace pointmass {

/// Wind: drag relative to the air's velocity w(r, t), F_i = -gamma (v_i - w(r_i, t)) [N]. A point
/// of mass m in a uniform wind w reaches the wind's velocity as v(t) = w + (v0 - w) exp(-gamma
/// t/m). Its power F . v = gamma w . v - gamma |v|^2 splits into the work the air does, gamma w .
/// v, and the energy the drag dissipates, gamma |v|^2. Damping C = gamma I; the air's field enters
/// no stiffness (its gradient is not known to the set).
template <typename T, int D = 3>
struct TWiatr {
  using Pole = std::function<TWektor<T, D>(const TWektor<T, D>& polozenie, T czas)>;
  T wspolczynnik = T(0);                           ///< gamma [N s/m] >= 0.
  TWektor<T, D> predkosc = TWektor<T, D>::Zero();  ///< Uniform wind w [m/s].
  Pole pole;  ///< When set, the field w(r, t) [m/s] instead of the uniform wind; finite values.

  /// Its fields, in the order of a snapshot (detail/snapshot.hpp); the field `pole` is code: a
  /// restored set keeps its own.
  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.wspolczynnik);
    a(ja.predkosc);
  }

  static constexpr bool zewnetrzna = true;
  bool Aktywna() const { return wspolczynnik > T(0); }
  bool TylkoJedenWatek() const { return bool(pole); }
  bool Sprawdz(const char* gdzie, std::size_t) const {
    return detail::WymagajNieujemnej(gdzie, "wspolczynnik", wspolczynnik) &&
           detail::WymagajSkonczonej(gdzie, "predkosc", predkosc);
  }

  /// The air's velocity at point r at time t [m/s].
  template <typename R>
  TWektor<T, D> PredkoscPowietrza(const Eigen::MatrixBase<R>& r, T czas) const {
    return pole ? pole(TWektor<T, D>(r), czas) : predkosc;
  }

  void DodajSily(const TChwila<T, D>& c, Eigen::Index q0, Eigen::Index n,
                 TMacierz<T, D>& sila) const {
    for (Eigen::Index i = q0; i < q0 + n; ++i)
      sila.col(i) -=
          wspolczynnik * (c.predkosc.col(i) - PredkoscPowietrza(c.polozenie.col(i), c.czas));
  }

  template <typename S>
  S EnergiaPotencjalna(const TChwila<T, D>&, TWyborPunktow) const {
    return S(0);
  }
  void DodajSileZachowawcza(const TChwila<T, D>&, TWyborPunktow, TMacierz<T, D>&) const {}

  template <typename S>
  TMoc<S> Moc(const TChwila<T, D>& c, TWyborPunktow wolne) const {
    TMoc<S> moc;
    for (Eigen::Index i = 0; i < c.predkosc.cols(); ++i) {
      if (!wolne(std::size_t(i))) continue;
      const TWektor<T, D> v = c.predkosc.col(i);
      moc.rozproszona += S(wspolczynnik * v.squaredNorm());
      moc.praca += S(wspolczynnik * PredkoscPowietrza(c.polozenie.col(i), c.czas).dot(v));
    }
    return moc;
  }

  void DodajSztywnoscPunktow(TWiersz<T>&, TWiersz<T>& tlumienie) const {
    tlumienie += wspolczynnik;
  }
  void DodajIloczynSztywnosci(const TChwila<T, D>&, const TMacierz<T, D>&, TMacierz<T, D>&) const {}
  void DodajIloczynTlumienia(const TChwila<T, D>&, const TMacierz<T, D>& x,
                             TMacierz<T, D>& y) const {
    y += wspolczynnik * x;
  }
};

}  // namespace pointmass
