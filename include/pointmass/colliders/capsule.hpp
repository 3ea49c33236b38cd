#pragma once
/// \file
/// A capsule (a limb, a pole, a rounded sword's blade): a collider's shape (collider.hpp).

#include <algorithm>

#include "../types.hpp"
#include "distance.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "../detail/validation.hpp"

namespace pointmass {

/// The points within promien of the segment from a to b (a sphere when a = b).
template <typename T, int D = 3>
struct TKapsula {
  TWektor<T, D> a = TWektor<T, D>::Zero();        ///< One end of the axis [m].
  TWektor<T, D> b = TWektor<T, D>::Unit(D >= 2);  ///< The other end [m].
  T promien = T(0.5);                             ///< Radius [m] >= 0.

  /// d = |r - q| - promien, q the point of the segment nearest to r.
  TOdleglosc<T, D> Odleglosc(const TWektor<T, D>& r) const {
    const TWektor<T, D> os = b - a;
    const T dlugosc2 = os.squaredNorm();
    const T t = dlugosc2 > T(0) ? std::clamp((r - a).dot(os) / dlugosc2, T(0), T(1)) : T(0);
    return detail::OdlegloscOdKuli<T, D>(r - (a + t * os), promien);
  }
  void Przesun(const TWektor<T, D>& o) {
    a += o;
    b += o;
  }
  TKapsula Znormalizowany() const { return *this; }

  template <typename A, typename Ja>
  static void Pola(A& ar, Ja& ja) {
    ar(ja.a);
    ar(ja.b);
    ar(ja.promien);
  }
  bool Sprawdz(const char* gdzie) const {
    return detail::WymagajSkonczonej(gdzie, "a", a) && detail::WymagajSkonczonej(gdzie, "b", b) &&
           detail::WymagajSkonczonej(gdzie, "promien", promien) &&
           detail::WymagajNieujemnej(gdzie, "promien", promien);
  }
};

}  // namespace pointmass
