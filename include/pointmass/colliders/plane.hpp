#pragma once
/// \file
/// A one-sided infinite plane (a floor, a wall): a collider's shape (collider.hpp).

#include "../types.hpp"
#include "distance.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "../detail/validation.hpp"

namespace pointmass {

/// The half-space behind the plane {x : (x - punkt) . normalna = 0}; points live on the side
/// normalna points to. The normal is normalised when the collider is added.
template <typename T, int D = 3>
struct TPlaszczyzna {
  TWektor<T, D> punkt = TWektor<T, D>::Zero();           ///< Any point of the plane [m].
  TWektor<T, D> normalna = TWektor<T, D>::Unit(D >= 2);  ///< Towards the free side.

  /// d = (r - punkt) . n.
  TOdleglosc<T, D> Odleglosc(const TWektor<T, D>& r) const {
    return {(r - punkt).dot(normalna), normalna};
  }
  void Przesun(const TWektor<T, D>& o) { punkt += o; }
  /// The same plane with a unit normal.
  TPlaszczyzna Znormalizowany() const { return {punkt, normalna / normalna.stableNorm()}; }

  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.punkt);
    a(ja.normalna);
  }
  bool Sprawdz(const char* gdzie) const {
    return detail::WymagajSkonczonej(gdzie, "punkt", punkt) &&
           detail::WymagajSkonczonej(gdzie, "normalna", normalna) &&
           detail::WymagajDodatniej(gdzie, "|normalna|", normalna.stableNorm());
  }
};

}  // namespace pointmass
