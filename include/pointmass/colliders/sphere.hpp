#pragma once
/// \file
/// A solid sphere (a ball, a boulder): a collider's shape (collider.hpp).

#include "../types.hpp"
#include "distance.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "../detail/validation.hpp"

namespace pointmass {

/// The ball {x : |x - srodek| <= promien}.
template <typename T, int D = 3>
struct TKula {
  TWektor<T, D> srodek = TWektor<T, D>::Zero();  ///< Centre [m].
  T promien = T(1);                              ///< Radius [m] >= 0.

  /// d = |r - srodek| - promien.
  TOdleglosc<T, D> Odleglosc(const TWektor<T, D>& r) const {
    return detail::OdlegloscOdKuli<T, D>(r - srodek, promien);
  }
  void Przesun(const TWektor<T, D>& o) { srodek += o; }
  TKula Znormalizowany() const { return *this; }

  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.srodek);
    a(ja.promien);
  }
  bool Sprawdz(const char* gdzie) const {
    return detail::WymagajSkonczonej(gdzie, "srodek", srodek) &&
           detail::WymagajSkonczonej(gdzie, "promien", promien) &&
           detail::WymagajNieujemnej(gdzie, "promien", promien);
  }
};

}  // namespace pointmass
