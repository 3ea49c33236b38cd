#pragma once
/// \file
/// The grab spring of the article's demo: the mouse holds a point not directly but through a
/// strongly damped zero-length spring to a target that the mouse moves.

#include <cstddef>
#include <optional>

#include "force.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "../detail/validation.hpp"

namespace pointmass {

/// What is grabbed, and how (TZbiorPunktowMaterialnych::OpisChwytu).
template <typename T, int D = 3>
struct TOpisChwytu {
  std::size_t indeks = 0;                              ///< Grabbed point.
  TWektor<T, D> cel = TWektor<T, D>::Zero();           ///< Target [m].
  TWektor<T, D> predkoscCelu = TWektor<T, D>::Zero();  ///< Target velocity [m/s].
  T sztywnosc = T(0);                                  ///< k [N/m].
  T tlumienie = T(0);                                  ///< c [N s/m].

  /// Its fields, in the order of a snapshot (detail/snapshot.hpp).
  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.indeks);
    a(ja.cel);
    a(ja.predkoscCelu);
    a(ja.sztywnosc);
    a(ja.tlumienie);
  }
};

/// The grab spring: F_i = -k (r_i - cel) - c (v_i - v_cel) [N] on the grabbed point. The mouse is
/// an outside agent: the energy ledger books the power F . v as its work; k |r_i - cel|^2 / 2 is
/// reported by the set's EnergiaPotencjalnaChwytu but is not part of the ledger's U.
template <typename T, int D = 3>
struct TChwyt {
  std::optional<TOpisChwytu<T, D>> opis;  ///< Empty: nothing is grabbed.

  /// Its fields, in the order of a snapshot (detail/snapshot.hpp).
  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.opis);
  }

  static constexpr bool zewnetrzna = true;
  bool Aktywna() const { return opis.has_value(); }
  bool TylkoJedenWatek() const { return false; }
  bool Sprawdz(const char* gdzie, std::size_t liczbaPunktow) const {
    return !opis || (detail::WymagajIndeksu(gdzie, "indeks", opis->indeks, liczbaPunktow) &&
                     detail::WymagajSkonczonej(gdzie, "cel", opis->cel) &&
                     detail::WymagajSkonczonej(gdzie, "predkoscCelu", opis->predkoscCelu) &&
                     detail::WymagajNieujemnej(gdzie, "sztywnosc", opis->sztywnosc) &&
                     detail::WymagajNieujemnej(gdzie, "tlumienie", opis->tlumienie));
  }

  /// The force on the grabbed point at (r, v) [N].
  template <typename R, typename V>
  TWektor<T, D> Sila(const Eigen::MatrixBase<R>& r, const Eigen::MatrixBase<V>& v) const {
    return -(opis->sztywnosc * (r - opis->cel) + opis->tlumienie * (v - opis->predkoscCelu));
  }

  void DodajSily(const TChwila<T, D>& c, Eigen::Index q0, Eigen::Index n,
                 TMacierz<T, D>& sila) const {
    const Eigen::Index i = Eigen::Index(opis->indeks);
    if (i >= q0 && i < q0 + n)
      sila.col(i) -= opis->sztywnosc * (c.polozenie.col(i) - opis->cel) +
                     opis->tlumienie * (c.predkosc.col(i) - opis->predkoscCelu);
  }

  template <typename S>
  S EnergiaPotencjalna(const TChwila<T, D>& c, TWyborPunktow wybor) const {
    if (!opis || !wybor(opis->indeks)) return S(0);
    return S(opis->sztywnosc *
             (c.polozenie.col(Eigen::Index(opis->indeks)) - opis->cel).squaredNorm() / T(2));
  }
  void DodajSileZachowawcza(const TChwila<T, D>& c, TWyborPunktow wybor,
                            TMacierz<T, D>& sila) const {
    if (!opis || !wybor(opis->indeks)) return;
    const Eigen::Index i = Eigen::Index(opis->indeks);
    sila.col(i) -= opis->sztywnosc * (c.polozenie.col(i) - opis->cel);
  }

  template <typename S>
  TMoc<S> Moc(const TChwila<T, D>& c, TWyborPunktow wolne) const {
    TMoc<S> moc;
    if (!opis || !wolne(opis->indeks)) return moc;
    const Eigen::Index i = Eigen::Index(opis->indeks);
    const TWektor<T, D> v = c.predkosc.col(i);
    moc.praca = S(Sila(c.polozenie.col(i), v).dot(v));
    return moc;
  }

  void DodajSztywnoscPunktow(TWiersz<T>& sztywnosc, TWiersz<T>& tlumienie) const {
    if (!opis) return;
    sztywnosc(Eigen::Index(opis->indeks)) += opis->sztywnosc;
    tlumienie(Eigen::Index(opis->indeks)) += opis->tlumienie;
  }
  void DodajIloczynSztywnosci(const TChwila<T, D>&, const TMacierz<T, D>& x,
                              TMacierz<T, D>& y) const {
    if (opis)
      y.col(Eigen::Index(opis->indeks)) += opis->sztywnosc * x.col(Eigen::Index(opis->indeks));
  }
  void DodajIloczynTlumienia(const TChwila<T, D>&, const TMacierz<T, D>& x,
                             TMacierz<T, D>& y) const {
    if (opis)
      y.col(Eigen::Index(opis->indeks)) += opis->tlumienie * x.col(Eigen::Index(opis->indeks));
  }
};

}  // namespace pointmass
