// The plan of the benchmark: every run and every stability search, in the order of the outputs,
// and the reference figures of the scenes they are scaled by.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "runner.hpp"
#include "scenes.hpp"
#include "theory.hpp"

namespace energy_drift {

constexpr double kHeadlineWdt = 0.01;           ///< The oscillator's headline run: w dt ...
constexpr std::size_t kHeadlineSteps = 100000;  ///< ... over 1e5 steps (t = 1000 s).
constexpr double kFreeFallTime = 2.0;           ///< Free fall: the sweeps' horizon [s] ...
constexpr double kFreeFallShownDt = 0.01;       ///< ... and the dt its table and checks show [s].

/// Max |dE/E0| of the headline run in theory.
inline double HeadlineTheory(Algorytm a) {
  return pointmass_theory::TheoryOscillator(a, kHeadlineWdt, double(kHeadlineSteps));
}

struct Plan {
  bool quick = false;  ///< CI mode: shorter cube and Kepler runs, coarser stability searches.
  std::vector<std::string> scalars = {"double", "float"};
  double cubeDtPredicted = 0;    ///< The library's stable step of the undamped cube [s].
  double cubeDtExact = 0;        ///< Its exact linear limit 2 / w_max [s].
  double dampedDtPredicted = 0;  ///< The library's stable step of the damped cube [s].
  double dampedE0 = 0;           ///< The damped cube's E0 [J] ...
  double dampedMass = 0;         ///< ... and the mass of each of its points [kg].
  double cubeSpinTime = 0;       ///< Horizon of the spinning cube's sweep [s].
  std::vector<double> cubeSpinFractions = {0.5, 0.25, 0.1, 0.05};  ///< Its dt / dt_predicted.
  std::size_t keplerOrbits = 0;  ///< Horizon of the long Kepler run.
  std::vector<RunSpec> runs;
  std::vector<StabilitySpec> searches;
};

/// The runs of one scalar type and algorithm: the oscillator's headline, then the sweeps of every
/// scene, then the long Kepler run.
inline void PlanRuns(const Plan& p, const std::string& scalar, Algorytm a,
                     std::vector<RunSpec>* runs) {
  const auto add = [&](const std::string& scene, const std::string& purpose, double dt,
                       double label, std::size_t steps, std::size_t samples) {
    runs->push_back({scene, scalar, purpose, a, dt, label, steps, samples});
  };
  add("oscillator", "headline", kHeadlineWdt, kHeadlineWdt, kHeadlineSteps, 500);
  // Convergence over one period.
  for (double wdt : {0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001})
    add("oscillator", "sweep", wdt, wdt, std::size_t(std::llround(2 * kPi / wdt)), 100);
  for (double dt : {0.02, 0.01, 0.005, 0.002, 0.001})
    add("free_fall", "sweep", dt, dt, std::size_t(std::llround(kFreeFallTime / dt)), 100);
  // Cubes: dt as a fraction of the predicted limit.
  for (double f : p.cubeSpinFractions)
    add("cube_spin", "sweep", f * p.cubeDtPredicted, f,
        std::size_t(std::llround(p.cubeSpinTime / (f * p.cubeDtPredicted))), 200);
  const double dampedTime = 4.0;
  const std::vector<double> dampedFractions =
      p.quick ? std::vector<double>{0.25, 0.125}
              : std::vector<double>{0.5, 0.25, 0.125, 0.0625, 0.03125};
  for (double f : dampedFractions)
    add("cube_damped", "sweep", f * p.dampedDtPredicted, f,
        std::size_t(std::llround(dampedTime / (f * p.dampedDtPredicted))), 400);
  // Kepler: convergence over one orbit, then the long run with a sample per orbit.
  for (double perOrbit : {100.0, 200.0, 500.0, 1000.0, 2000.0, 5000.0, 10000.0, 20000.0})
    add("kepler", "sweep", 2 * kPi / perOrbit, perOrbit, std::size_t(perOrbit), 100);
  add("kepler", "long", 2 * kPi / 1000, 1000, p.keplerOrbits * 1000, p.keplerOrbits);
}

/// The stability searches of one scalar type and algorithm: the oscillator in w dt, the spinning
/// and the resting cube in dt.
inline void PlanSearches(const Plan& p, const std::string& scalar, Algorytm a,
                         std::vector<StabilitySpec>* searches) {
  StabilitySpec o{"oscillator", scalar, "w dt", a};
  o.lo = 1e-3;
  o.hi = 4.0;
  o.steps = 10000;
  o.bound = 1e6;
  o.iterations = 40;
  if (a == Algorytm::Euler) {
    // No limit: the energy grows by 1 + (w dt)^2 a step at every dt; the measured value is where
    // it passes the bound within the horizon.
    o.exact = pointmass_theory::EulerHorizonWdt(o.bound, double(o.steps));
  } else {
    o.predicted = pointmass_theory::kStableWdt;
    o.exact = pointmass_theory::kStableWdt;
  }
  searches->push_back(o);
  StabilitySpec c{"cube_spin", scalar, "dt [s]", a};
  c.lo = 0.02 * p.cubeDtPredicted;
  c.hi = 10 * p.cubeDtPredicted;
  c.steps = p.quick ? 2000 : 5000;
  c.bound = 1e6;
  c.iterations = p.quick ? 14 : 24;
  c.predicted = p.cubeDtPredicted;
  c.exact = p.cubeDtExact;
  searches->push_back(c);
  c.scene = "cube_rest";
  searches->push_back(c);
}

inline Plan MakePlan(bool quick) {
  Plan p;
  p.quick = quick;
  p.cubeDtPredicted = double(CubeSpin<double>().set.MaksymalnyStabilnyKrokBezTlumienia());
  p.cubeDtExact = CubeExactLimit();
  const Scene<double> damped = CubeDamped<double>();
  p.dampedDtPredicted = double(damped.set.MaksymalnyStabilnyKrokBezTlumienia());
  p.dampedE0 = damped.energyScale;
  p.dampedMass = damped.set.Masa(0);
  p.cubeSpinTime = quick ? 0.25 : 1.0;
  p.keplerOrbits = quick ? 20 : 200;
  for (const std::string& scalar : p.scalars)
    for (Algorytm a : pm::AlgorytmyArtykulu) {
      PlanRuns(p, scalar, a, &p.runs);
      PlanSearches(p, scalar, a, &p.searches);
    }
  // An unknown scene fails here, not after minutes of runs.
  for (const RunSpec& run : p.runs) SceneBuilder<double>(run.scene);
  for (const StabilitySpec& search : p.searches) SceneBuilder<double>(search.scene);
  return p;
}

}  // namespace energy_drift
