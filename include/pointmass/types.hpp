#pragma once
/// \file
/// The Eigen types every concept shares: TWektor (the article's vector template) for one point,
/// TMacierz (structure of arrays, one column per point) for a set.

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products of angular momentum
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace pointmass {

/// The article's TWektor<T>: a D-dimensional vector [SI unit of the quantity it holds].
/// DontAlign keeps 2-D double and 4-D members free of Eigen's alignment trap.
template <typename T, int D = 3>
using TWektor = Eigen::Matrix<T, D, 1, Eigen::DontAlign>;

/// One column per point, structure of arrays: row d holds coordinate d of every point, contiguous
/// in memory (row-major), so that a run of points loads as whole SIMD packets.
template <typename T, int D = 3>
using TMacierz = Eigen::Matrix<T, D, Eigen::Dynamic, Eigen::RowMajor>;

/// One value per point (masses, inverse masses).
template <typename T>
using TWiersz = Eigen::Array<T, 1, Eigen::Dynamic>;

/// In a renumbering of points (a removal: TZbiorPunktowMaterialnych::UsunPunkty), the new index
/// of a point that is removed.
inline constexpr std::uint32_t kUsuniety = (std::numeric_limits<std::uint32_t>::max)();

/// Angular momentum: a vector in 3-D, the z component (a scalar) in 2-D [kg m^2/s].
template <typename T, int D>
using TMomentPedu = Eigen::Matrix<T, D == 3 ? 3 : 1, 1, Eigen::DontAlign>;

/// r x v in 3-D, its z component in 2-D.
template <typename T, int D, typename A, typename B>
TMomentPedu<T, D> Iloczyn(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  static_assert(D == 2 || D == 3, "pointmass supports 2-D and 3-D");
  if constexpr (D == 3) {
    return a.cross(b);
  } else {
    return TMomentPedu<T, D>(a(0) * b(1) - a(1) * b(0));
  }
}

namespace detail {
/// The type that energies are summed in: at least double (a float set's terms differ by orders).
template <typename T>
using TSumaEnergii = std::conditional_t<(sizeof(T) < sizeof(double)), double, T>;
}  // namespace detail

}  // namespace pointmass
