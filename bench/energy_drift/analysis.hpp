// Convergence orders fitted over the sweeps: how each error scales with dt.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "runner.hpp"
#include "theory.hpp"

namespace energy_drift {

/// One fitted order: an error of one scene's sweep, for one scalar type and algorithm.
struct OrderRow {
  std::string scene, scalar, quantity;
  Algorytm algorithm = Algorytm::Euler;
  double order = NAN, expected = NAN;
  std::size_t points = 0;  ///< Sweep points the fit rests on.
};

/// An error of a sweep whose order is fitted, up to a ceiling: above it, dt is not yet in the
/// asymptotic range.
struct OrderFit {
  const char* scene;
  const char* quantity;
  double RunResult::*error;
  double ceiling;
};

/// Errors below these are rounding, in double and in float: left out of the fit.
struct RoundingFloors {
  double inDouble, inFloat;
};

/// The sweeps' errors, each of the order of its algorithm.
inline const std::vector<OrderFit>& SweepFits() {
  static const std::vector<OrderFit> fits = {
      {"oscillator", "energy", &RunResult::maxRel, 0.1},
      {"oscillator", "position", &RunResult::maxPosError, 0.1},
      {"kepler", "energy", &RunResult::maxRel, 0.1},
      {"kepler", "position", &RunResult::maxPosError, 0.5},
      {"cube_spin", "energy", &RunResult::maxRel, 0.5},
  };
  return fits;
}
constexpr RoundingFloors kSweepFloors = {1e-11, 3e-5};

/// The damped cube's ledger residual before the kick: contacts, impacts resolved at step
/// boundaries, make it at best first order for every algorithm.
constexpr OrderFit kLedgerFit = {"cube_damped", "ledger residual", &RunResult::maxRelBeforeKick,
                                 5.0};
constexpr RoundingFloors kLedgerFloors = {1e-12, 1e-5};

inline OrderRow FitOne(const Results& results, const OrderFit& fit, const RoundingFloors& floors,
                       double expected, const std::string& scalar, Algorytm a) {
  std::vector<double> dts, errors;
  for (const RunResult* r : Find(results, fit.scene, scalar, "sweep", a)) {
    dts.push_back(r->spec.dt);
    errors.push_back(r->*fit.error);
  }
  const double floorErr = scalar == "double" ? floors.inDouble : floors.inFloat;
  const pointmass_theory::FittedOrder f =
      pointmass_theory::FitOrder(dts, errors, floorErr, fit.ceiling);
  return {fit.scene, scalar, fit.quantity, a, f.order, expected, f.points};
}

/// Every fitted order: the sweeps' for each scalar type and algorithm, then the ledger's.
inline std::vector<OrderRow> FitOrders(const Results& results,
                                       const std::vector<std::string>& scalars) {
  std::vector<OrderRow> rows;
  for (const std::string& scalar : scalars)
    for (Algorytm a : pm::AlgorytmyArtykulu)
      for (const OrderFit& fit : SweepFits())
        rows.push_back(
            FitOne(results, fit, kSweepFloors, pointmass_theory::ExpectedOrder(a), scalar, a));
  for (const std::string& scalar : scalars)
    for (Algorytm a : pm::AlgorytmyArtykulu)
      rows.push_back(FitOne(results, kLedgerFit, kLedgerFloors, 1, scalar, a));
  return rows;
}

/// The row of one fit; nullptr when there is none.
inline const OrderRow* FindOrder(const std::vector<OrderRow>& orders, const std::string& scene,
                                 const std::string& quantity, const std::string& scalar,
                                 Algorytm a) {
  for (const OrderRow& o : orders)
    if (o.scene == scene && o.quantity == quantity && o.scalar == scalar && o.algorithm == a)
      return &o;
  return nullptr;
}

}  // namespace energy_drift
