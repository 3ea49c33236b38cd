#pragma once
/// \file
/// Tearing: a spring stretched beyond a strain, or pulled beyond a tension, breaks at the end of
/// the step that took it there (a cloth torn by a falling box, a rope that snaps). The set checks
/// the prepared state (TZbiorPunktowMaterialnych::UstawRozrywanie) and removes the broken springs
/// as it commits the step; their elastic energy leaves with them, which the energy ledger books.

#include <cstddef>
#include <limits>

#include "forces/spring.hpp"
#include "types.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "detail/validation.hpp"

namespace pointmass {

/// When springs break (TZbiorPunktowMaterialnych::UstawRozrywanie). Infinite limits (the
/// default): no spring ever breaks and a step does no extra work.
template <typename T>
struct TRozrywanie {
  /// Strain (|d| - L) / L above which a spring breaks (0.5: at 1.5 times its rest length). A
  /// spring of rest length 0 has no strain: only the tension limit breaks it.
  T wydluzenie = std::numeric_limits<T>::infinity();
  /// Tension k (|d| - L) + c (v_b - v_a) . u [N] above which a spring breaks: its axial force,
  /// dashpot included (a jerk tears sooner than a slow pull). Compression never breaks one.
  T sila = std::numeric_limits<T>::infinity();

  /// Either limit is finite.
  bool Aktywne() const {
    return wydluzenie < std::numeric_limits<T>::infinity() ||
           sila < std::numeric_limits<T>::infinity();
  }
  /// Whether a spring of material m, axis d = r_b - r_a [m] and relative velocity
  /// dv = v_b - v_a [m/s], breaks; its tension [N] goes to `napiecie`.
  template <typename Dd, typename Dv>
  bool Zrywa(const Eigen::MatrixBase<Dd>& d, const Eigen::MatrixBase<Dv>& dv,
             const TMaterialSprezyny<T>& m, T& napiecie) const {
    const T dlugosc = Dlugosc(d);
    napiecie = dlugosc > T(0)
                   ? m.sztywnosc * (dlugosc - m.dlugoscSwobodna) + m.tlumienie * dv.dot(d) / dlugosc
                   : T(0);
    return napiecie > sila || (m.dlugoscSwobodna > T(0) &&
                               dlugosc - m.dlugoscSwobodna > wydluzenie * m.dlugoscSwobodna);
  }

  /// False only when a spring of material m and axis d cannot break: without a tension limit,
  /// when |d|^2 stays below (1 + wydluzenie)^2 L^2 with room for rounding. No square root, so
  /// that the check costs little on the springs far from breaking.
  template <typename Dd>
  bool MozeZerwac(const Eigen::MatrixBase<Dd>& d, const TMaterialSprezyny<T>& m) const {
    if (sila < std::numeric_limits<T>::infinity()) return true;
    if (!(m.dlugoscSwobodna > T(0))) return false;
    const T granica = m.dlugoscSwobodna * (T(1) + wydluzenie);
    return !(d.squaredNorm() <= granica * granica * T(0.999));
  }

  /// Its fields, in the order of a snapshot (detail/snapshot.hpp).
  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.wydluzenie);
    a(ja.sila);
  }
  /// Both limits > 0 (infinity allowed): false after reporting.
  bool Sprawdz(const char* gdzie) const {
    return (wydluzenie == std::numeric_limits<T>::infinity() ||
            detail::WymagajDodatniej(gdzie, "wydluzenie", wydluzenie)) &&
           (sila == std::numeric_limits<T>::infinity() ||
            detail::WymagajDodatniej(gdzie, "sila", sila));
  }
};

/// A spring that broke at the end of the last step (TZbiorPunktowMaterialnych::Zerwane).
template <typename T>
struct TZerwanaSprezyna {
  std::size_t indeks = 0;  ///< Its index before the step removed it.
  TOpisSprezyny<T> opis;   ///< Its ends (point indices) and material.
  T napiecie = T(0);       ///< Its tension when it broke [N].
  T energia = T(0);        ///< Its elastic energy k (|d| - L)^2 / 2, gone with it [J].
};

}  // namespace pointmass
