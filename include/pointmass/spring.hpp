#pragma once
/// \file
/// The damped spring of the article (the bond between two Goo balls, an edge of the jelly cube):
/// Hooke's harmonic force, eq. (5), along the spring's axis plus a dashpot on the relative velocity.

#include <cmath>
#include <cstddef>
#include <limits>

#include <Eigen/Core>

namespace pointmass {

/// Parameters shared by many springs (the speed of the set comes from sharing them).
template <typename T>
struct TMaterialSprezyny {
  T sztywnosc = T(0);        ///< Stiffness k [N/m].
  T tlumienie = T(0);        ///< Damping coefficient c [N s/m]; independent of the time step.
  T dlugoscSwobodna = T(0);  ///< Rest length L [m].
};

/// Damped spring force on end i, Hooke plus dashpot along the axis:
/// F_i = (k (|d| - L) + c (v_j - v_i) . u) u,  d = r_j - r_i,  u = d/|d|  [N];  F_j = -F_i.
/// Coincident ends have no axis and get zero force, never NaN.
template <typename T, typename Dd, typename Dv>
Eigen::Matrix<T, Dd::RowsAtCompileTime, 1> SilaSprezyny(const Eigen::MatrixBase<Dd>& d,
                                                        const Eigen::MatrixBase<Dv>& dv,
                                                        const TMaterialSprezyny<T>& material) {
  using Wektor = Eigen::Matrix<T, Dd::RowsAtCompileTime, 1>;
  const T dlugosc = d.norm();
  if (!(dlugosc > T(0))) return Wektor::Zero(d.rows());
  const Wektor os = d / dlugosc;
  const T sila = material.sztywnosc * (dlugosc - material.dlugoscSwobodna) +
                 material.tlumienie * dv.dot(os);
  return sila * os;
}

/// The same force in the form a set evaluates on packets of springs (A: an Eigen array, one lane
/// a spring; d, dv: its D coordinates): F_i = s d with
/// s = k - k L/|d| + c (dv . d)/|d|^2  [N/m],
/// one reciprocal square root and no division. |d|^2 is clamped to the smallest normal number,
/// which keeps 1/|d| finite, so coincident ends get exactly zero force. k, kL = k L and c are
/// scalars or arrays of lanes.
template <typename A, std::size_t D, typename K, typename C>
EIGEN_ALWAYS_INLINE A MnoznikSilySprezyny(const A (&d)[D], const A (&dv)[D], const K& k,
                                          const K& kL, const C& c) {
  using T = typename A::Scalar;
  A kwadrat = d[0].square();
  A rzut = dv[0] * d[0];
  for (std::size_t w = 1; w < D; ++w) {
    kwadrat += d[w].square();
    rzut += dv[w] * d[w];
  }
  const A odwrotnosc = kwadrat.max(std::numeric_limits<T>::min()).rsqrt();
  return k - kL * odwrotnosc + c * rzut * odwrotnosc.square();
}

/// Elastic energy of a spring stretched to length |d|: U = k (|d| - L)^2 / 2 [J].
template <typename T, typename Dd>
T EnergiaSprezyny(const Eigen::MatrixBase<Dd>& d, const TMaterialSprezyny<T>& material) {
  const T wydluzenie = d.norm() - material.dlugoscSwobodna;
  return material.sztywnosc * wydluzenie * wydluzenie / T(2);
}

/// Reduced mass of two points, m1 m2 / (m1 + m2) [kg]: the mass that oscillates on their spring.
template <typename T>
T MasaZredukowana(T masa1, T masa2) {
  return masa1 * masa2 / (masa1 + masa2);
}

/// Damping coefficient for a fraction zeta of critical damping of a spring k between points of
/// reduced mass mRed: c = 2 zeta sqrt(k mRed) [N s/m]. zeta = 1 is critical, < 1 oscillates.
template <typename T>
T TlumienieWzgledne(T sztywnosc, T masaZredukowana, T zeta) {
  return T(2) * zeta * std::sqrt(sztywnosc * masaZredukowana);
}

}  // namespace pointmass
