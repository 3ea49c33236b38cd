#pragma once
/// \file
/// Finiteness read off the bits: an IEEE 754 number is finite when its exponent is not all ones.
/// std::isfinite and Eigen's allFinite() fold to true under -ffast-math (-ffinite-math-only),
/// the flags many engines build with; these checks survive them.

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <Eigen/Core>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace pointmass::detail {

/// The bit pattern of an IEEE 754 float or double: its unsigned integer type, the masks of its
/// exponent and sign, and the pattern of x (read with memcpy, no aliasing).
template <typename T>
struct TBityLiczby {
  static_assert(std::numeric_limits<T>::is_iec559, "pointmass needs IEEE 754 floating point");
  using Bity = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  static_assert(sizeof(Bity) == sizeof(T), "float or double");
  static constexpr int kMantysa = std::numeric_limits<T>::digits - 1;
  static constexpr Bity kWykladnik = ((Bity(1) << (8 * sizeof(T) - 1 - kMantysa)) - 1) << kMantysa;
  static constexpr Bity kZnak = Bity(1) << (8 * sizeof(T) - 1);
  static Bity Z(T x) {
    Bity bity;
    std::memcpy(&bity, &x, sizeof x);
    return bity;
  }
};

template <typename T>
bool Skonczona(T x) {
  using B = TBityLiczby<T>;
  return (B::Z(x) & B::kWykladnik) != B::kWykladnik;
}

/// Every coefficient of m is finite.
template <typename M>
bool WszystkieSkonczone(const Eigen::DenseBase<M>& m) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!Skonczona(m(i, j))) return false;
  return true;
}

/// The first column of m in [q0, q0 + n) with a non-finite coefficient, or -1. NaN and infinity
/// propagate through a sum and finite numbers sum to a finite one unless they overflow: one
/// vectorised pass, cheap enough for every block of every step, and the exact search only when
/// the sum is not finite.
template <typename M>
Eigen::Index PierwszaNieskonczona(const Eigen::DenseBase<M>& m, Eigen::Index q0, Eigen::Index n) {
  if (n == 0 || Skonczona(m.middleCols(q0, n).sum())) return -1;
  for (Eigen::Index j = q0; j < q0 + n; ++j)
    if (!WszystkieSkonczone(m.col(j))) return j;
  return -1;
}

}  // namespace pointmass::detail
