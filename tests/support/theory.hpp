// What theory says the integrators do on the article's simple scenes, and the fits that measure
// convergence orders: closed forms and bounds for bench/energy_drift and for the tests.
// docs/benchmarks.md ("Where the theory figures come from") and docs/physics.md derive them.
#pragma once

#include <cmath>
#include <cstddef>
#include <pointmass/algorithm.hpp>
#include <vector>

namespace pointmass_theory {

/// Largest stable h = w dt of Euler-Cromer and of the Verlets on an oscillator: their step has
/// the characteristic equation l^2 - (2 - h^2) l + 1 = 0, whose roots stay on the unit circle for
/// h <= 2 and leave it above. A spring network is stable for dt < 2 / w_max.
inline constexpr double kStableWdt = 2;

/// Max |dE/E0| after n steps of h = w dt on an oscillator started from rest.
/// Euler: its step maps (x, v/w) by [[1, h], [-h, 1]], whose rows are orthogonal with length
/// sqrt(1 + h^2), so E is multiplied by exactly 1 + h^2 a step: (1 + h^2)^n - 1.
/// Euler-Cromer conserves 2H = v^2 + w^2 x^2 - w^2 dt x v, whose eigenvalues relative to 2E are
/// 1 +/- h/2: E/E0 stays in [1/(1 + h/2), 1/(1 - h/2)], peak error 1/(1 - h/2) - 1 ~ h/2.
/// Verlet and velocity Verlet conserve the shadow energy v^2 + w^2 x^2 (1 - h^2/4): E/E0 stays in
/// [1 - h^2/4, 1], peak error h^2/4.
inline double TheoryOscillator(pointmass::Algorytm a, double wdt, double n) {
  switch (a) {
    case pointmass::Algorytm::Euler: return std::pow(1 + wdt * wdt, n) - 1;
    case pointmass::Algorytm::EulerCromer: return 1 / (1 - wdt / 2) - 1;
    default: return wdt * wdt / 4;
  }
}

/// Euler has no stable step: its energy grows by 1 + h^2 a step at every h. Within a horizon of n
/// steps it passes bound * E0 at h = sqrt((1 + bound)^(1/n) - 1), the limit a search measures.
inline double EulerHorizonWdt(double bound, double n) {
  return std::sqrt(std::exp(std::log1p(bound) / n) - 1);
}

/// |dE/E0| of Euler and Euler-Cromer in free fall at time t: both give r_n = exact -/+ g dt t / 2
/// (the sum of n velocities taken one step early or late), so dE = +/- m g^2 dt t / 2, relative
/// g^2 dt t / (2 E0/m). e0PerMass = E0 / m. Verlet with the second-order start and velocity Verlet
/// are exact.
inline double FreeFallEnergyBias(double g, double dt, double t, double e0PerMass) {
  return g * g * dt * t / 2 / e0PerMass;
}

/// J^2 / 2m: the kinetic energy a one-step kick of impulse J gives a point of mass m beyond J.v.
inline double KickEnergy(double impulse, double mass) { return impulse * impulse / (2 * mass); }

/// Jump of the energy ledger's residual at a one-step kick of impulse J on a point of mass m.
/// K gains J.v + J^2/2m, but the force works F.dr: the kicked point moves v dt plus (J/m) dt/2 in
/// velocity Verlet (work J.v + J^2/2m: exact, no jump), plus (J/m) dt in Euler-Cromer, which moves
/// it with the new velocity (J^2/2m too much work: -J^2/2m), and plus nothing in Euler, which
/// moves it with the old one (J^2/2m too little: +J^2/2m).
inline double KickLedgerJump(pointmass::Algorytm a, double impulse, double mass) {
  const double jm = KickEnergy(impulse, mass);
  return a == pointmass::Algorytm::Euler ? jm : a == pointmass::Algorytm::EulerCromer ? -jm : 0.0;
}

/// A point of an orbit's plane [m].
struct OrbitPosition {
  double x = 0, y = 0;
};

/// Exact position at time t on the Kepler orbit of eccentricity e with mu = G M = 1 m^3/s^2 and
/// a = 1 m (mean motion 1 rad/s, period 2 pi s), started at the perihelion (1 - e, 0): the
/// eccentric anomaly E solves Kepler's equation E - e sin E = t (Newton's method from E = t), and
/// r = (cos E - e, sqrt(1 - e^2) sin E).
inline OrbitPosition KeplerPosition(double e, double t) {
  double anomaly = t;
  for (int k = 0; k < 50; ++k) {
    const double step = (anomaly - e * std::sin(anomaly) - t) / (1 - e * std::cos(anomaly));
    anomaly -= step;
    if (std::abs(step) < 1e-15) break;
  }
  return {std::cos(anomaly) - e, std::sqrt(1 - e * e) * std::sin(anomaly)};
}

/// Global order p of the error over a fixed time, error ~ dt^p: 1 for Euler and Euler-Cromer, 2
/// for Verlet and velocity Verlet.
inline int ExpectedOrder(pointmass::Algorytm a) { return pointmass::CzyDrugiegoRzedu(a) ? 2 : 1; }

/// Slope of the least-squares line through (x, y); 0 with fewer than two points.
inline double FitSlope(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 2) return 0;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
  mx /= double(n), my /= double(n);
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < n; ++i)
    sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxx > 0 ? sxy / sxx : 0;
}

/// The least-squares slope of a series too long to keep, from running sums (one pass, so less
/// accurate than FitSlope when x is far from 0; enough for a drift over [0, T]).
class StreamingSlope {
 public:
  void Add(double x, double y) { n_ += 1, sx_ += x, sy_ += y, sxx_ += x * x, sxy_ += x * y; }
  double Slope() const {
    const double denominator = n_ * sxx_ - sx_ * sx_;
    return denominator > 0 ? (n_ * sxy_ - sx_ * sy_) / denominator : 0;
  }

 private:
  double n_ = 0, sx_ = 0, sy_ = 0, sxx_ = 0, sxy_ = 0;
};

/// A fitted convergence order and the number of points it rests on.
struct FittedOrder {
  double order = NAN;  ///< NaN with fewer than two points.
  std::size_t points = 0;
};

/// Convergence order: slope of log(error) over log(dt), least squares over the points whose error
/// lies in (floorErr, ceilingErr): below the floor is rounding, above the ceiling dt is not yet
/// in the asymptotic range.
inline FittedOrder FitOrder(const std::vector<double>& dt, const std::vector<double>& err,
                            double floorErr, double ceilingErr) {
  std::vector<double> x, y;
  for (std::size_t i = 0; i < dt.size(); ++i) {
    if (std::isfinite(err[i]) && err[i] > floorErr && err[i] < ceilingErr) {
      x.push_back(std::log(dt[i]));
      y.push_back(std::log(err[i]));
    }
  }
  FittedOrder fit;
  fit.points = x.size();
  if (fit.points >= 2) fit.order = FitSlope(x, y);
  return fit;
}

}  // namespace pointmass_theory
