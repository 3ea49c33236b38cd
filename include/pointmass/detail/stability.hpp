#pragma once
/// \file
/// The stability limit of each algorithm on the damped oscillator x'' = -w^2 x - gamma x', the
/// test equation of a spring network's stiffest, most damped mode.

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "../algorithm.hpp"

namespace pointmass::detail {

/// The linear map of one step of `algorytm` on (x, v, a) for x'' = -w2 x - gamma v, written with
/// the set's own formulas. The acceleration is state: the Verlets reuse the a(t + dt) of the
/// previous step, whose damping saw the predicted velocity v(t + dt/2) + a(t) dt/2 (and Verlet
/// follows velocity Verlet's trajectory); the Euler methods evaluate a afresh.
inline Eigen::Matrix3d MacierzKroku(Algorytm algorytm, double w2, double gamma, double dt) {
  Eigen::Matrix3d m;
  for (int kolumna = 0; kolumna < 3; ++kolumna) {
    const Eigen::Vector3d stan = Eigen::Vector3d::Unit(kolumna);
    const double x = stan(0), v = stan(1);
    double x1, v1, a1;
    if (CzyDrugiegoRzedu(algorytm)) {
      const double a = stan(2);
      const double vPol = v + a * dt / 2;
      x1 = x + vPol * dt;
      a1 = -w2 * x1 - gamma * (vPol + a * dt / 2);
      v1 = vPol + a1 * dt / 2;
    } else {
      const double a = -w2 * x - gamma * v;
      if (algorytm == Algorytm::Euler) {
        x1 = x + v * dt, v1 = v + a * dt;
      } else {
        v1 = v + a * dt, x1 = x + v1 * dt;
      }
      a1 = -w2 * x1 - gamma * v1;
    }
    m.col(kolumna) << x1, v1, a1;
  }
  return m;
}

/// Spectral radius by Gelfand's formula, rho = lim |M^k|^(1/k), with k = 2^48 reached by
/// normalised repeated squaring (no eigen-solver needed, exact in the limit for any 3 x 3).
inline double PromienSpektralny(Eigen::Matrix3d m) {
  double logarytm = 0, potega = 1;
  for (int i = 0; i < 48; ++i) {
    const double norma = m.cwiseAbs().maxCoeff();
    if (!(norma > 0)) return 0;
    m /= norma;
    logarytm += std::log(norma) / potega;
    m = (m * m).eval();
    potega *= 2;
  }
  return std::exp(logarytm);
}

/// Largest dt [s] at which `algorytm` does not amplify the oscillator w2 [1/s^2], gamma [1/s]:
/// bisection on the spectral radius of MacierzKroku. 0 when no step is stable (explicit Euler
/// without damping), infinite without stiffness and damping.
template <typename T>
T KrokStabilnyOscylatora(Algorytm algorytm, T w2, T gamma) {
  if (!(w2 > T(0)) && !(gamma > T(0))) return std::numeric_limits<T>::infinity();
  if (algorytm == Algorytm::Euler && !(gamma > T(0))) return T(0);
  // Undamped, the symplectic maps have |lambda| = 1 exactly inside their interval: allow rounding.
  const auto stabilny = [&](double dt) {
    return PromienSpektralny(MacierzKroku(algorytm, double(w2), double(gamma), dt)) <= 1 + 1e-9;
  };
  double gora = w2 > T(0) ? 2 / std::sqrt(double(w2)) : 2 / double(gamma);
  while (stabilny(gora)) gora *= 2;
  double dol = 0;
  for (int i = 0; i < 60; ++i) {
    const double srodek = (dol + gora) / 2;
    (stabilny(srodek) ? dol : gora) = srodek;
  }
  return T(dol);
}

}  // namespace pointmass::detail
