#pragma once
/// \file
/// Collisions between points: each point with a radius (UstawPromien) is a sphere, and two that
/// overlap at the end of a step are pushed apart and given equal and opposite impulses, with
/// restitution and Coulomb friction, relaxed over several passes so that a pile stands; points
/// joined by a spring never collide, and points of one body (UstawCialo) collide only when asked (a
/// cloth with itself). The broadphase is a sorted uniform grid a level of radius
/// (detail/point_collision_grid.hpp): linear in the points, allocation-free once sized, as fast in
/// any numbering of the points, and as fast with a few balls far larger than the rest.

#include "types.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "detail/validation.hpp"

namespace pointmass {

/// The settings of collisions between points (TZbiorPunktowMaterialnych::UstawZderzeniaPunktow).
template <typename T>
struct TZderzeniaPunktow {
  bool wlaczone = false;  ///< Off by default: points pass through each other.
  T restytucja = T(0.2);  ///< e in [0, 1]: relative normal velocity after = -e before.
  T tarcie = T(0.3);      ///< Coulomb friction mu >= 0 on the relative tangential velocity.
  bool wCiele = true;     ///< Points of one body collide too (false: only different bodies').
  /// Relaxation passes a step, 1 to 1000: each pushes the overlapping pairs apart and brings
  /// their impulses (warm-started from the last step's) nearer the bounce and friction they
  /// need, and is followed by the colliders on the points it moved. A pass carries a push one
  /// point further, so fewer passes let a tall stack sink a little into itself; more cost more
  /// (docs/physics.md, docs/performance.md).
  std::size_t iteracje = 8;

  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.wlaczone);
    a(ja.restytucja);
    a(ja.tarcie);
    a(ja.wCiele);
    a(ja.iteracje);
  }
  bool Sprawdz(const char* gdzie) const {
    return detail::WymagajPrzedzialu(gdzie, "restytucja", restytucja, T(0), T(1)) &&
           detail::WymagajNieujemnej(gdzie, "tarcie", tarcie) &&
           detail::WymagajPrzedzialu(gdzie, "iteracje", double(iteracje), 1.0, 1000.0);
  }
};

}  // namespace pointmass
