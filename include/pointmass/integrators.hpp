#pragma once
/// \file
/// The stepping formulas, written once over Eigen expressions. Each serves one point (a D-vector)
/// and a whole set (a D x N matrix, one column per point) alike, as Odeint keeps its steppers apart
/// from state and algebra. Units: r [m], v [m/s], a [m/s^2], dt [s]. steppers.hpp composes them
/// into the steps of each algorithm.
///
/// Outputs are taken by non-const reference to a plain Eigen object or a block of one; inputs may
/// be any expression (for a set, a = F .* (1/m) is passed unevaluated and fused into the loop).

#include <Eigen/Core>

namespace pointmass::calkowanie {

/// Explicit Euler, the article's eqs. (11) and (13):
/// v(t+dt) = v(t) + a(t) dt,  r(t+dt) = r(t) + v(t) dt.
/// Always divergent on oscillations: energy grows by (1 + w^2 dt^2) every step. Do not use it in a
/// game; it is here because the article teaches it.
template <typename R, typename V, typename A, typename RN, typename VN, typename T>
void Euler(const Eigen::MatrixBase<R>& r, const Eigen::MatrixBase<V>& v,
           const Eigen::MatrixBase<A>& a, T dt, Eigen::MatrixBase<RN>& rNastepne,
           Eigen::MatrixBase<VN>& vNastepne) {
  rNastepne = r + v * dt;
  vNastepne = v + a * dt;
}

/// Euler-Cromer, the article's eqs. (11) and (14): the position update takes the new velocity,
/// v(t+dt) = v(t) + a(t) dt,  r(t+dt) = r(t) + v(t+dt) dt.
template <typename R, typename V, typename A, typename RN, typename VN, typename T>
void EulerCromer(const Eigen::MatrixBase<R>& r, const Eigen::MatrixBase<V>& v,
                 const Eigen::MatrixBase<A>& a, T dt, Eigen::MatrixBase<RN>& rNastepne,
                 Eigen::MatrixBase<VN>& vNastepne) {
  vNastepne = v + a * dt;
  rNastepne = r + vNastepne * dt;
}

/// Stormer-Verlet, the article's eq. (15), time-corrected for a step dt that follows a step
/// dtPoprzedni: r(t+dt) = r(t) + (r(t) - r(t-dtPoprzedni)) dt/dtPoprzedni + a(t) dt (dt +
/// dtPoprzedni)/2. With equal steps it is exactly 2 r(t) - r(t-dt) + a(t) dt^2. The correction
/// follows from the Taylor expansions (16)-(17) taken with unequal steps; it keeps second order
/// when dt changes.
template <typename R, typename RP, typename A, typename RN, typename T>
void VerletPolozenie(const Eigen::MatrixBase<R>& r, const Eigen::MatrixBase<RP>& rPoprzednie,
                     const Eigen::MatrixBase<A>& a, T dt, T dtPoprzedni,
                     Eigen::MatrixBase<RN>& rNastepne) {
  rNastepne = r + (r - rPoprzednie) * (dt / dtPoprzedni) + a * (dt * (dt + dtPoprzedni) / T(2));
}

/// Second-order start of Verlet: the position one step dt back, from the Taylor expansion (17),
/// r(t-dt) = r(t) - v(t) dt + a(t) dt^2/2. The article starts with an Euler step instead, which
/// leaves Verlet off by g t dt/2 even in free fall; this start reproduces free fall exactly.
template <typename R, typename V, typename A, typename RP, typename T>
void VerletPoczatek(const Eigen::MatrixBase<R>& r, const Eigen::MatrixBase<V>& v,
                    const Eigen::MatrixBase<A>& a, T dt, Eigen::MatrixBase<RP>& rPoprzednie) {
  rPoprzednie = r - v * dt + a * (dt * dt / T(2));
}

/// Verlet's velocity over the step it takes, v(t + dt/2) = (r(t+dt) - r(t)) / dt, written with
/// eq. (15) substituted: (r(t) - r(t-dtPoprzedni)) / dtPoprzedni + a(t) (dt + dtPoprzedni)/2.
/// The same number without the difference of two positions, which keeps no bits of the motion
/// when dt is far below the positions' resolution (1e-17 s at 1 m: v would read 0).
template <typename R, typename RP, typename A, typename VP, typename T>
void VerletPredkoscPolKroku(const Eigen::MatrixBase<R>& r, const Eigen::MatrixBase<RP>& rPoprzednie,
                            const Eigen::MatrixBase<A>& a, T dt, T dtPoprzedni,
                            Eigen::MatrixBase<VP>& vPol) {
  vPol = (r - rPoprzednie) / dtPoprzedni + a * ((dt + dtPoprzedni) / T(2));
}

/// Half kick of velocity Verlet: v(t + dt/2) = v(t) + a(t) dt/2 (and the closing half kick
/// v(t+dt) = v(t + dt/2) + a(t+dt) dt/2).
/// It also gives Verlet's velocity at the instant of r: with v(t - dt/2) = (r(t) - r(t-dt))/dt,
/// v(t) = v(t - dt/2) + a(t) dt/2 is the article's central difference (r(t+dt) - r(t-dt))/(2 dt)
/// with r(t+dt) eliminated through eq. (15), known as soon as a(t) is, one step earlier.
template <typename V, typename A, typename VW, typename T>
void PolKopniecie(const Eigen::MatrixBase<V>& v, const Eigen::MatrixBase<A>& a, T dt,
                  Eigen::MatrixBase<VW>& vWynik) {
  vWynik = v + a * (dt / T(2));
}

/// Drift of velocity Verlet: r(t+dt) = r(t) + v(t + dt/2) dt.
template <typename R, typename V, typename RN, typename T>
void Dryf(const Eigen::MatrixBase<R>& r, const Eigen::MatrixBase<V>& vPol, T dt,
          Eigen::MatrixBase<RN>& rNastepne) {
  rNastepne = r + vPol * dt;
}

/// Linearly implicit Euler's update once its velocity change dv = v(t+dt) - v(t) is solved
/// (Baraff and Witkin 1998, eq. 16; implicit_euler.hpp): v(t+dt) = v(t) + dv,
/// r(t+dt) = r(t) + v(t+dt) dt, the velocity first, as in Euler-Cromer.
template <typename R, typename V, typename DV, typename RN, typename VN, typename T>
void NiejawnyEuler(const Eigen::MatrixBase<R>& r, const Eigen::MatrixBase<V>& v,
                   const Eigen::MatrixBase<DV>& dv, T dt, Eigen::MatrixBase<RN>& rNastepne,
                   Eigen::MatrixBase<VN>& vNastepne) {
  vNastepne = v + dv;
  rNastepne = r + vNastepne * dt;
}

}  // namespace pointmass::calkowanie
