#pragma once
/// \file
/// Point-plane contact (a floor, a wall) with restitution and Coulomb friction, resolved on the
/// state a step has just produced, for any algorithm.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "types.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "detail/validation.hpp"

namespace pointmass {

/// A one-sided plane {x : (x - punkt) . normalna = 0}; points live on the side normalna points to.
template <typename T, int D = 3>
struct TPlaszczyzna {
  TWektor<T, D> punkt = TWektor<T, D>::Zero();      ///< Any point of the plane [m].
  TWektor<T, D> normalna = TWektor<T, D>::UnitY();  ///< Unit normal towards the free side.
  T restytucja = T(0.3);  ///< Coefficient of restitution e in [0, 1]: -v_n after / v_n before.
  T tarcie = T(0.5);      ///< Coulomb friction coefficient mu >= 0.

  /// Its fields, in the order of a snapshot (detail/snapshot.hpp).
  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.punkt);
    a(ja.normalna);
    a(ja.restytucja);
    a(ja.tarcie);
  }

  /// Its parameters at the boundary: false after reporting the bad one.
  bool Sprawdz(const char* gdzie) const {
    return detail::WymagajSkonczonej(gdzie, "punkt", punkt) &&
           detail::WymagajSkonczonej(gdzie, "normalna", normalna) &&
           detail::WymagajDodatniej(gdzie, "|normalna|", normalna.stableNorm()) &&
           detail::WymagajPrzedzialu(gdzie, "restytucja", restytucja, T(0), T(1)) &&
           detail::WymagajNieujemnej(gdzie, "tarcie", tarcie);
  }
};

/// What contact resolution did to one point in a step (recorded when the set is asked to, for the
/// energy ledger): position and velocity after minus before [m, m/s].
template <typename T, int D = 3>
struct TSkokKontaktu {
  std::size_t indeks = 0;
  TWektor<T, D> skokPolozenia = TWektor<T, D>::Zero();
  TWektor<T, D> skokPredkosci = TWektor<T, D>::Zero();
};

/// Resolves one point against the plane; returns true when it touched.
/// Position: a point below the plane is moved onto it along the normal, so no committed point lies
/// below it by more than rounding (a few ulps of |r|). Velocity: an approaching normal velocity
/// v_n < 0 becomes -e v_n (impulse dv_n = -(1 + e) v_n per unit mass), and the tangential velocity
/// loses at most mu dv_n (Coulomb's law for the impulse), stopping rather than reversing.
template <typename T, int D>
bool RozwiazKontakt(const TPlaszczyzna<T, D>& plaszczyzna, TWektor<T, D>& r, TWektor<T, D>& v) {
  const T glebokosc = (r - plaszczyzna.punkt).dot(plaszczyzna.normalna);
  if (glebokosc >= T(0)) return false;
  r -= glebokosc * plaszczyzna.normalna;
  const T vn = v.dot(plaszczyzna.normalna);
  if (vn >= T(0)) return true;
  const TWektor<T, D> vt = v - vn * plaszczyzna.normalna;
  const T impuls = -(T(1) + plaszczyzna.restytucja) * vn;
  const T vtDlugosc = vt.norm();
  const T zostaje =
      vtDlugosc > T(0) ? (std::max)(T(0), T(1) - plaszczyzna.tarcie * impuls / vtDlugosc) : T(0);
  v = vt * zostaje - plaszczyzna.restytucja * vn * plaszczyzna.normalna;
  return true;
}

/// Resolves every point not marked in `pomin` (the kinematic points, which their path moves)
/// against every plane: sets kontakt[i] for the points that touched and returns their number;
/// appends what it did to each to `zapis` when given.
template <typename T, int D>
std::size_t RozwiazKontakty(const std::vector<TPlaszczyzna<T, D>>& plaszczyzny,
                            const std::vector<unsigned char>& pomin, TMacierz<T, D>& r,
                            TMacierz<T, D>& v, std::vector<unsigned char>& kontakt,
                            std::vector<TSkokKontaktu<T, D>>* zapis) {
  if (zapis) zapis->clear();
  if (plaszczyzny.empty()) return 0;
  std::size_t liczba = 0;
  for (Eigen::Index i = 0; i < r.cols(); ++i) {
    kontakt[std::size_t(i)] = 0;
    if (pomin[std::size_t(i)]) continue;
    TWektor<T, D> ri = r.col(i), vi = v.col(i);
    bool dotyka = false;
    for (const TPlaszczyzna<T, D>& p : plaszczyzny) dotyka = RozwiazKontakt(p, ri, vi) || dotyka;
    if (!dotyka) continue;
    kontakt[std::size_t(i)] = 1;
    ++liczba;
    if (zapis) zapis->push_back({std::size_t(i), ri - r.col(i), vi - v.col(i)});
    r.col(i) = ri;
    v.col(i) = vi;
  }
  return liczba;
}

}  // namespace pointmass
