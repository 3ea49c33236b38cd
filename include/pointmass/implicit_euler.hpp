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

#include <cstddef>

#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "detail/validation.hpp"

namespace pointmass {

/// Settings of the implicit step's linear solve (TZbiorPunktowMaterialnych::UstawNiejawnyEuler).
template <typename T>
struct TUstawieniaNiejawnegoEulera {
  /// Relative residual at which the solve stops, in the preconditioned norm:
  /// sqrt(r^T P^-1 r / b^T P^-1 b) <= tolerancja, 0 < tolerancja <= 1. The default holds a
  /// 1,000-point cube of k = 10^6 N/m at dt = 1/60 s; 1e-3 let it gain energy.
  T tolerancja = T(1e-5);
  /// The most conjugate-gradient iterations a step takes (>= 1); a step that needs more ends
  /// there and is reported in TStatus::krokNiezbiezny.
  std::size_t iteracjeNajwyzej = 200;
  /// The most Newton iterations on the nonlinear backward Euler step (>= 1). 1: Baraff and
  /// Witkin's one linearisation, whose drift stretches springs that turn: a spinning stiff cube
  /// gains many times its energy in one frame, then loses its spin. Above 1, after each iterate
  /// the step's energy is checked against the work put in (TZbiorPunktowMaterialnych::
  /// KrokBezZyskuEnergii: a force evaluation and a pass over the springs), and only an iterate
  /// that would gain energy is re-linearised at its end and solved again; one still gaining after
  /// the last is reported in TStatus::krokNiezbiezny (docs/physics.md).
  std::size_t iteracjeNewtona = 4;
  /// The preconditioner: from this many points on, an aggregation multigrid V-cycle
  /// (detail/implicit_multigrid.hpp), below it block Jacobi. Jacobi's iterations grow with a
  /// body's size in springs, the V-cycle's hardly, at three products an iteration to Jacobi's
  /// one: on a 10^4-point cloth at k = 10^4 N/m and dt = 1/60 s, 82 iterations against 923 and a
  /// fifth of the time; on the 1,000-point cube, 6.4 against 14 but 1.3x the time
  /// (docs/benchmarks.md).
  /// 0: always; SIZE_MAX: never.
  std::size_t wielosiatkaOd = 4096;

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
