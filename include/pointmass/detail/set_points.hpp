#pragma once
/// \file
/// TPunktyZbioru: everything a set keeps per point, one column (or entry) each, as
/// structure-of-arrays Eigen matrices.

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <cstddef>
#include <vector>

#include "../types.hpp"

namespace pointmass::detail {

template <typename T, int D>
struct TPunktyZbioru {
  using Macierz = TMacierz<T, D>;
  Macierz polozenie, predkosc, poprzedniePolozenie;  ///< The state: r, v, Verlet's r(t - dt).
  TWiersz<T> masa, odwrotnaMasa;  ///< m, and 1/m or 0 on kinematic points (nothing moves them).
  Macierz nastepnePolozenie, nastepnaPredkosc, predkoscPrzewidywana;  ///< Prepared; scratch.
  Macierz sila, nastepnaSila, silaKroku;  ///< F of the state (kept by the Verlets), the next F.
  Macierz przyrostPredkosci;  ///< dv of the last implicit Euler step (its next warm start), or 0.
  std::vector<unsigned char> kontakt;  ///< Touched a plane in the last step.

  Eigen::Index Liczba() const { return polozenie.cols(); }

  /// A copy with the points (masy, r, v) appended (a set adds points all or nothing through it).
  TPunktyZbioru Powiekszone(const TWiersz<T>& masy, const Macierz& r, const Macierz& v) const {
    const Eigen::Index n = Liczba(), k = masy.size();
    TPunktyZbioru p;
    const auto dolacz = [n, k](Macierz& wynik, const Macierz& stare, const Macierz& nowe) {
      wynik.resize(D, n + k);
      wynik.leftCols(n) = stare;
      wynik.rightCols(k) = nowe;
    };
    dolacz(p.polozenie, polozenie, r);
    dolacz(p.predkosc, predkosc, v);
    dolacz(p.poprzedniePolozenie, poprzedniePolozenie, r);
    dolacz(p.przyrostPredkosci, przyrostPredkosci, Macierz::Zero(D, k));
    p.masa.resize(n + k);
    p.masa.head(n) = masa;
    p.odwrotnaMasa.resize(n + k);
    p.odwrotnaMasa.head(n) = odwrotnaMasa;
    // The new ones element by element: GCC 12 at -O3 warns (falsely) of packet reads past the
    // end of DodajPunkt's one-point array.
    for (Eigen::Index i = 0; i < k; ++i) {
      p.masa(n + i) = masy(i);
      p.odwrotnaMasa(n + i) = T(1) / masy(i);
    }
    for (Macierz* m : {&p.nastepnePolozenie, &p.nastepnaPredkosc, &p.predkoscPrzewidywana, &p.sila,
                       &p.nastepnaSila, &p.silaKroku})
      m->resize(D, n + k);
    p.kontakt = kontakt;
    p.kontakt.resize(std::size_t(n + k), 0);
    return p;
  }
};

}  // namespace pointmass::detail
