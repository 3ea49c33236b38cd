#pragma once
/// \file
/// Algorytm::NiejawnyEuler, the linearly implicit Euler step of Baraff and Witkin ("Large steps in
/// cloth simulation", SIGGRAPH 1998, eqs. 15-18): its settings and what its solve reports.
///
/// One step linearises the forces at the state (r, v) of its start, F(r + dr, v + dv) ~ F - K dr
/// - C dv, with K = -dF/dr and C = -dF/dv of every force (forces/force.hpp: the springs' K without
/// a compressed spring's transverse term, so that the system is positive definite), and takes
/// backward Euler's dr = dt (v + dv) in it:
///
///   (M + dt C + dt^2 K) dv = dt (F - dt K v),   v(t+dt) = v + dv,   r(t+dt) = r + v(t+dt) dt.
///
/// The matrix is symmetric positive definite; conjugate gradients solve it matrix-free
/// (detail/implicit_solver.hpp) with a block-Jacobi preconditioner (each point's D x D block of
/// the matrix), warm-started from the last step's dv scaled to the least A-norm error along it.
/// Pinned and path points are constraints of the solve: their dv is their path's, and the search
/// never moves them (Baraff and Witkin's filtered conjugate gradients). A user force has no
/// Jacobian: it enters F explicitly, so a stiff user force still limits dt. Planes act after the
/// step, as for the other algorithms.
///
/// Accuracy: stable at any dt on the linearised system, first order; an undamped mode of
/// frequency w loses the fraction (w dt)^2 / (1 + (w dt)^2) of its energy each step, so the stiff
/// modes a game cannot resolve at its frame rate are damped out, and slow motion (w dt << 1)
/// keeps its energy to first order. The energy ledger books the loss as its own term
/// (TSkladnikiBilansu::rozproszonaNumerycznie).

#include <algorithm>
#include <cstddef>
#include <limits>

#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "detail/validation.hpp"

namespace pointmass {

/// Settings of the implicit step's linear solve (TZbiorPunktowMaterialnych::UstawNiejawnyEuler).
template <typename T>
struct TUstawieniaNiejawnegoEulera {
  /// Relative residual at which the solve stops, in the preconditioned norm:
  /// sqrt(r^T P^-1 r / b^T P^-1 b) <= tolerancja, 0 < tolerancja <= 1. The energy gate (below),
  /// not the solve, keeps a step from gaining energy, so the solve need only be accurate to well
  /// below the step's own error: at the default, a 10^4-point cloth of k = 10^4 N/m is 0.017 m
  /// rms from the 1e-8 solve after 30 frames, where backward Euler itself is 0.082 m from the
  /// motion (velocity Verlet at half its stable step), in 21 iterations a step against 127 at
  /// 1e-5 (docs/benchmarks.md). On a set with colliders the solve goes to TolerancjaZderzen() at
  /// least. With iteracjeNewtona = 1 nothing gates the energy: a stiff body then wants 1e-5 (a
  /// 1,000-point cube of k = 10^6 N/m gained energy at 1e-3).
  T tolerancja = T(1e-2);
  /// The most conjugate-gradient iterations a step takes (>= 1); a step that needs more ends
  /// there and is reported in TStatus::krokNiezbiezny.
  std::size_t iteracjeNajwyzej = 200;
  /// The most Newton iterations on the nonlinear backward Euler step (>= 1). 1: Baraff and
  /// Witkin's one linearisation, whose drift stretches springs that turn: a spinning stiff cube
  /// gains many times its energy in one frame, then loses its spin. Above 1, after each iterate
  /// the step's energy is checked against the work put in (TZbiorPunktowMaterialnych::
  /// KrokBezZyskuEnergii: a force evaluation and a pass over the springs), and only an iterate
  /// that would gain energy, more than LuzEnergii() of its kinetic scale, is re-linearised at its
  /// end and solved again; one still gaining after the last is reported in
  /// TStatus::krokNiezbiezny (docs/physics.md).
  std::size_t iteracjeNewtona = 4;
  /// The preconditioner: from this many points on, an aggregation multigrid V-cycle
  /// (detail/implicit_multigrid.hpp), below it block Jacobi. Jacobi's iterations grow with a
  /// body's size in springs, the V-cycle's hardly, at three products an iteration to Jacobi's
  /// one: on a 10^4-point cloth at k = 10^4 N/m and dt = 1/60 s, 21 iterations a step against 136
  /// (85 steps a second against 62); on the spinning 1,000-point cube at 10^5 N/m, 6.3 against
  /// 19 but 1.45x the time (docs/benchmarks.md).
  /// 0: always; SIZE_MAX: never.
  std::size_t wielosiatkaOd = 4096;

  /// The energy gate's slack, a fraction of the iterate's kinetic scale K+ + dv^T M dv / 2: 1e-6,
  /// or 64 ulp where T is coarser (float); the rounding of the gate's sums stays below it. Apart
  /// from tolerancja, so that a loose solve never loosens the gate.
  static constexpr T LuzEnergii() {
    return (std::max)(T(1e-6), T(64) * std::numeric_limits<T>::epsilon());
  }

  /// The tolerance that a set with colliders solves to at least: 1e-5. Which contacts hold and
  /// which let go follows from the sign of their impulses, n . (A dv - b), and those of the lightly
  /// loaded ones are lost in a looser residual: points were let go, or left free, and sank into
  /// the floor, and pushing them out gained energy (a rope of k = 10^6 N/m landing, solved to
  /// 1e-2, gained 3 times its energy in a frame; solved to 1e-4, or under this rule, never).
  static constexpr T TolerancjaZderzen() { return T(1e-5); }

  /// Its fields, in the order of a snapshot (detail/snapshot.hpp).
  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.tolerancja);
    a(ja.iteracjeNajwyzej);
    a(ja.iteracjeNewtona);
    a(ja.wielosiatkaOd);
  }
  /// 0 < tolerancja <= 1, 1 <= iteracjeNajwyzej <= 10^9, 1 <= iteracjeNewtona <= 100: false
  /// after reporting.
  bool Sprawdz(const char* gdzie) const {
    return detail::WymagajDodatniej(gdzie, "tolerancja", tolerancja) &&
           detail::WymagajPrzedzialu(gdzie, "tolerancja", tolerancja, T(0), T(1)) &&
           detail::WymagajPrzedzialu(gdzie, "iteracjeNajwyzej", double(iteracjeNajwyzej), 1.0,
                                     1e9) &&
           detail::WymagajPrzedzialu(gdzie, "iteracjeNewtona", double(iteracjeNewtona), 1.0, 100.0);
  }
};

/// What one implicit step's solve did.
struct TRaportNiejawny {
  std::size_t iteracje = 0;  ///< Conjugate-gradient iterations.
  double residuum = 0;       ///< Final relative residual (TUstawieniaNiejawnegoEulera).
  bool zbiezny = true;       ///< It met the tolerance.
};

}  // namespace pointmass
