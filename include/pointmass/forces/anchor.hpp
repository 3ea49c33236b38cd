#pragma once
/// \file
/// Harmonic anchors, the article's eq. (5): a point pulled towards a fixed position.

#include <cstddef>
#include <vector>

#include "force.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "../detail/validation.hpp"

namespace pointmass {

/// One anchor: point `indeks` pulled towards `polozenie` by F = -k (r - r0).
template <typename T, int D = 3>
struct TKotwica {
  std::size_t indeks = 0;                           ///< Anchored point.
  T sztywnosc = T(0);                               ///< k [N/m] >= 0.
  TWektor<T, D> polozenie = TWektor<T, D>::Zero();  ///< Anchor r0 [m].

  /// Its fields, in the order of a snapshot (detail/snapshot.hpp).
  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.indeks);
    a(ja.sztywnosc);
    a(ja.polozenie);
  }
};

/// The anchors of a set, eq. (5): F_i = -k (r_i - r0) [N], U = k |r_i - r0|^2 / 2 [J],
/// stiffness K = k I on the anchored point.
template <typename T, int D = 3>
struct TKotwice {
  std::vector<TKotwica<T, D>> kotwice;

  /// Its fields, in the order of a snapshot (detail/snapshot.hpp).
  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.kotwice);
  }

  static constexpr bool zewnetrzna = false;
  bool Aktywna() const { return !kotwice.empty(); }
  bool TylkoJedenWatek() const { return false; }
  bool Sprawdz(const char* gdzie, std::size_t liczbaPunktow) const {
    for (const TKotwica<T, D>& k : kotwice)
      if (!detail::WymagajIndeksu(gdzie, "indeks", k.indeks, liczbaPunktow) ||
          !detail::WymagajNieujemnej(gdzie, "sztywnosc", k.sztywnosc) ||
          !detail::WymagajSkonczonej(gdzie, "polozenieKotwicy", k.polozenie))
        return false;
    return true;
  }

  void DodajSily(const TChwila<T, D>& c, Eigen::Index q0, Eigen::Index n,
                 TMacierz<T, D>& sila) const {
    for (const TKotwica<T, D>& k : kotwice) {
      const Eigen::Index i = Eigen::Index(k.indeks);
      if (i >= q0 && i < q0 + n) sila.col(i) -= k.sztywnosc * (c.polozenie.col(i) - k.polozenie);
    }
  }

  template <typename S>
  S EnergiaPotencjalna(const TChwila<T, D>& c, TWyborPunktow wybor) const {
    S suma = S(0);
    for (const TKotwica<T, D>& k : kotwice)
      if (wybor(k.indeks))
        suma += S(k.sztywnosc *
                  (c.polozenie.col(Eigen::Index(k.indeks)) - k.polozenie).squaredNorm() / T(2));
    return suma;
  }

  void DodajSileZachowawcza(const TChwila<T, D>& c, TWyborPunktow wybor,
                            TMacierz<T, D>& sila) const {
    for (const TKotwica<T, D>& k : kotwice) {
      const Eigen::Index i = Eigen::Index(k.indeks);
      if (wybor(k.indeks)) sila.col(i) -= k.sztywnosc * (c.polozenie.col(i) - k.polozenie);
    }
  }

  template <typename S>
  TMoc<S> Moc(const TChwila<T, D>&, TWyborPunktow) const {
    return {};  // conservative
  }

  void DodajSztywnoscPunktow(TWiersz<T>& sztywnosc, TWiersz<T>&) const {
    for (const TKotwica<T, D>& k : kotwice) sztywnosc(Eigen::Index(k.indeks)) += k.sztywnosc;
  }
  void DodajIloczynSztywnosci(const TChwila<T, D>&, const TMacierz<T, D>& x,
                              TMacierz<T, D>& y) const {
    for (const TKotwica<T, D>& k : kotwice) {
      const Eigen::Index i = Eigen::Index(k.indeks);
      y.col(i) += k.sztywnosc * x.col(i);
    }
  }
  void DodajIloczynTlumienia(const TChwila<T, D>&, const TMacierz<T, D>&, TMacierz<T, D>&) const {}
};

}  // namespace pointmass
