#pragma once
/// \file
/// What a collider's shape answers about a point: its signed distance from the surface and the
/// surface's normal there, the one query contact resolution needs (as a signed distance field).

#include "../types.hpp"

namespace pointmass {

/// The signed distance of a point from a shape's surface and the unit normal at the surface point
/// nearest to it, pointing out of the shape.
template <typename T, int D = 3>
struct TOdleglosc {
  T odleglosc = T(0);                                    ///< [m]; negative inside the shape.
  TWektor<T, D> normalna = TWektor<T, D>::Unit(D >= 2);  ///< Unit, outwards.
};

namespace detail {

/// The normal of a centre direction `odCentrum` (from a centre or an axis to the point) with its
/// length: along it, or "up" (+y, the first axis in 1-D) when the point sits on the centre.
template <typename T, int D>
TOdleglosc<T, D> OdlegloscOdKuli(const TWektor<T, D>& odCentrum, T promien) {
  const T dlugosc = odCentrum.norm();
  TOdleglosc<T, D> wynik;
  wynik.odleglosc = dlugosc - promien;
  if (dlugosc > T(0)) wynik.normalna = odCentrum / dlugosc;
  return wynik;
}

}  // namespace detail
}  // namespace pointmass
