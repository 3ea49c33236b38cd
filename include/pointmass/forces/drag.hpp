#pragma once
/// \file
/// Linear drag on every point, F = -gamma v: air resistance at low speed, and the damping that
/// ends a rigid swing, which no spring's dashpot can.

#include <cstddef>

#include "force.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "../detail/validation.hpp"

namespace pointmass {

/// Linear drag, F_i = -gamma v_i [N]; dissipates gamma |v_i|^2 [W]; damping C = gamma I.
template <typename T, int D = 3>
struct TOporLiniowy {
  T wspolczynnik = T(0);  ///< gamma [N s/m] >= 0.

  /// Its fields, in the order of a snapshot (detail/snapshot.hpp).
  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.wspolczynnik);
  }

  static constexpr bool zewnetrzna = false;
  bool Aktywna() const { return wspolczynnik > T(0); }
  bool TylkoJedenWatek() const { return false; }
  bool Sprawdz(const char* gdzie, std::size_t) const {
    return detail::WymagajNieujemnej(gdzie, "gamma", wspolczynnik);
  }

  void DodajSily(const TChwila<T, D>& c, Eigen::Index q0, Eigen::Index n,
                 TMacierz<T, D>& sila) const {
    sila.middleCols(q0, n) -= wspolczynnik * c.predkosc.middleCols(q0, n);
  }

  template <typename S>
  S EnergiaPotencjalna(const TChwila<T, D>&, TWyborPunktow) const {
    return S(0);
  }
  void DodajSileZachowawcza(const TChwila<T, D>&, TWyborPunktow, TMacierz<T, D>&) const {}

  template <typename S>
  TMoc<S> Moc(const TChwila<T, D>& c, TWyborPunktow wolne) const {
    TMoc<S> moc;
    for (Eigen::Index i = 0; i < c.predkosc.cols(); ++i)
      if (wolne(std::size_t(i)))
        moc.rozproszona += S(wspolczynnik * c.predkosc.col(i).squaredNorm());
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
