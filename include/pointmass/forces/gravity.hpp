#pragma once
/// \file
/// Uniform gravity, the article's eq. (4): F = m g on every point.

#include <cstddef>

#include "force.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "../detail/validation.hpp"

namespace pointmass {

/// Uniform gravity, eq. (4): F_i = m_i g [N], potential U = -sum m_i g . r_i [J] (zero at the
/// origin). No stiffness, no damping.
template <typename T, int D = 3>
struct TGrawitacja {
  TWektor<T, D> przyspieszenie = TWektor<T, D>::Zero();  ///< g [m/s^2].

  /// Its fields, in the order of a snapshot (detail/snapshot.hpp).
  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.przyspieszenie);
  }

  static constexpr bool zewnetrzna = false;
  bool Aktywna() const { return !przyspieszenie.isZero(T(0)); }
  bool TylkoJedenWatek() const { return false; }
  bool Sprawdz(const char* gdzie, std::size_t) const {
    return detail::WymagajSkonczonej(gdzie, "grawitacja", przyspieszenie);
  }

  void DodajSily(const TChwila<T, D>& c, Eigen::Index q0, Eigen::Index n,
                 TMacierz<T, D>& sila) const {
    for (int d = 0; d < D; ++d)  // row by row: each row of the row-major state is contiguous
      sila.row(d).segment(q0, n).array() += przyspieszenie(d) * c.masa.segment(q0, n);
  }

  template <typename S>
  S EnergiaPotencjalna(const TChwila<T, D>& c, TWyborPunktow wybor) const {
    if (!wybor.zaznaczone)
      return S(-(przyspieszenie.transpose() * c.polozenie * c.masa.matrix().transpose())(0));
    S suma = S(0);
    for (Eigen::Index i = 0; i < c.polozenie.cols(); ++i)
      if (wybor(std::size_t(i))) suma -= S(c.masa(i) * przyspieszenie.dot(c.polozenie.col(i)));
    return suma;
  }

  void DodajSileZachowawcza(const TChwila<T, D>& c, TWyborPunktow wybor,
                            TMacierz<T, D>& sila) const {
    for (Eigen::Index i = 0; i < c.polozenie.cols(); ++i)
      if (wybor(std::size_t(i))) sila.col(i) += c.masa(i) * przyspieszenie;
  }

  template <typename S>
  TMoc<S> Moc(const TChwila<T, D>&, TWyborPunktow) const {
    return {};  // conservative: its work is -dU
  }

  void DodajSztywnoscPunktow(TWiersz<T>&, TWiersz<T>&) const {}
  void DodajIloczynSztywnosci(const TChwila<T, D>&, const TMacierz<T, D>&, TMacierz<T, D>&) const {}
  void DodajIloczynTlumienia(const TChwila<T, D>&, const TMacierz<T, D>&, TMacierz<T, D>&) const {}
};

}  // namespace pointmass
