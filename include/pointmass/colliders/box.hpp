#pragma once
/// \file
/// An oriented box (a crate, a wall, a platform): a collider's shape (collider.hpp).

#include <Eigen/Core>
#include <cmath>

#include "../types.hpp"
#include "distance.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "../detail/validation.hpp"

namespace pointmass {

/// The box of half-extents `polowy` about `srodek`, its axes the columns of the rotation `obrot`:
/// {srodek + obrot x : |x_k| <= polowy_k}.
template <typename T, int D = 3>
struct TProstopadloscian {
  using Obrot = Eigen::Matrix<T, D, D, Eigen::DontAlign>;
  TWektor<T, D> srodek = TWektor<T, D>::Zero();            ///< Centre [m].
  TWektor<T, D> polowy = TWektor<T, D>::Constant(T(0.5));  ///< Half-extents [m] >= 0.
  Obrot obrot = Obrot::Identity();  ///< Proper rotation: orthonormal columns, determinant +1.

  /// Outside: the distance to the nearest point of the box. Inside (or on it): minus the
  /// distance to the nearest face, with that face's normal.
  TOdleglosc<T, D> Odleglosc(const TWektor<T, D>& r) const {
    const TWektor<T, D> x = obrot.transpose() * (r - srodek);
    const TWektor<T, D> poza = x - x.cwiseMax(-polowy).cwiseMin(polowy);
    const T d = poza.norm();
    if (d > T(0)) return {d, obrot * (poza / d)};  // (a gap whose square underflows is inside)
    Eigen::Index os = 0;
    const T zapas = (polowy - x.cwiseAbs()).minCoeff(&os);
    return {-zapas, x(os) < T(0) ? TWektor<T, D>(-obrot.col(os)) : TWektor<T, D>(obrot.col(os))};
  }
  void Przesun(const TWektor<T, D>& o) { srodek += o; }
  TProstopadloscian Znormalizowany() const { return *this; }

  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.srodek);
    a(ja.polowy);
    a(ja.obrot);
  }
  /// A rotation within 1e-4 of orthonormal passes (one built from a float quaternion does).
  bool Sprawdz(const char* gdzie) const {
    if (!detail::WymagajSkonczonej(gdzie, "srodek", srodek) ||
        !detail::WymagajSkonczonej(gdzie, "polowy", polowy) ||
        !detail::WymagajSkonczonej(gdzie, "obrot", obrot) ||
        !detail::WymagajNieujemnej(gdzie, "polowy.minCoeff()", polowy.minCoeff()))
      return false;
    const T odchylenie = (obrot.transpose() * obrot - Obrot::Identity()).cwiseAbs().maxCoeff();
    if (!(odchylenie <= T(1e-4)))
      return detail::Odrzucono(gdzie, "|obrot^T obrot - I|", odchylenie,
                               "must be at most 1e-4 (obrot must be a rotation)");
    return obrot.determinant() > T(0) ||
           detail::Odrzucono(gdzie, "obrot.determinant()", obrot.determinant(),
                             "must be positive (a rotation, not a reflection)");
  }
};

}  // namespace pointmass
