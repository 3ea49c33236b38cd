// The checks against theory, as one table: each row a name, the measured figure, the bound as
// text and whether it holds. Each kind of check is built from the results in one function.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "analysis.hpp"
#include "format.hpp"
#include "plan.hpp"
#include "runner.hpp"
#include "theory.hpp"

namespace energy_drift {

struct Check {
  std::string name, measured, bound;
  bool pass = false;
};

using Checks = std::vector<Check>;

/// Everything the benchmark measured and judged.
struct Findings {
  Results runs;
  std::vector<StabilityRow> stability;
  std::vector<OrderRow> orders;
  Checks checks;
};

inline Check MakeCheck(const std::string& name, double measured, const std::string& bound,
                       bool pass) {
  return {name, Sci(measured, 3), bound, pass};
}

inline bool AllPass(const Checks& checks) {
  for (const Check& c : checks)
    if (!c.pass) return false;
  return true;
}

/// The oscillator's headline run against TheoryOscillator, and whether its energy drifts.
inline void AddHeadlineChecks(const Plan& plan, const Results& runs, Checks* checks) {
  for (const std::string& scalar : plan.scalars) {
    for (Algorytm a : pm::AlgorytmyArtykulu) {
      const RunResult& h = Only(runs, "oscillator", scalar, "headline", a);
      const double theory = HeadlineTheory(a);
      // Rounding: a random walk of sqrt(n) eps, allowed twice over; position Verlet takes its
      // velocity from a difference of positions, so its rounding is 1/(w dt) times larger.
      const double eps = WithScalar(
          scalar, [](auto zero) { return double(std::numeric_limits<decltype(zero)>::epsilon()); });
      const double rounding = 2 * std::sqrt(double(kHeadlineSteps)) * eps /
                              (a == Algorytm::Verlet ? kHeadlineWdt : 1.0);
      const double tol = 0.005;
      checks->push_back(MakeCheck(
          "oscillator w dt = 0.01, 1e5 steps, " + scalar + ", " + Name(a) + ": max |dE/E0|",
          h.maxRel,
          "theory " + Sci(theory, 3) + " -" + Fmt(tol * 100, 2) + " % .. +" + Fmt(tol * 100, 2) +
              " % + rounding " + Sci(rounding, 1),
          h.maxRel >= theory * (1 - tol) && h.maxRel <= theory * (1 + tol) + rounding));
      if (a == Algorytm::Euler) {
        checks->push_back(MakeCheck("oscillator " + scalar + " euler: secular growth (drift ratio)",
                                    h.driftRatio, "> 0.3", h.driftRatio > 0.3));
      } else if (scalar == "double") {
        checks->push_back(
            MakeCheck("oscillator " + scalar + " " + Name(a) + ": bounded (drift ratio)",
                      h.driftRatio, "< 0.05", h.driftRatio < 0.05));
      }
    }
  }
}

/// The sweeps' fitted orders against ExpectedOrder, in double (Euler diverges on the cube).
inline void AddOrderChecks(const std::vector<OrderRow>& orders, Checks* checks) {
  for (const OrderRow& o : orders) {
    if (o.scene == kLedgerFit.scene || o.scalar != "double") continue;
    if (o.scene == "cube_spin" && o.algorithm == Algorytm::Euler) continue;
    // The linear oscillator reaches its asymptotic order more cleanly than the nonlinear scenes.
    const double tol = o.scene == "oscillator" ? 0.15 : 0.25;
    checks->push_back(MakeCheck(
        o.scene + " " + o.quantity + " error order, " + o.scalar + ", " + Name(o.algorithm),
        o.order, Fmt(o.expected) + " +/- " + Fmt(tol), std::abs(o.order - o.expected) <= tol));
  }
}

/// The order of the damped cube's ledger residual: contacts make it at best first order
/// (kLedgerFit), and at least 0.8 is asked of every algorithm but Euler, in double.
inline void AddLedgerOrderCheck(const OrderRow& o, Checks* checks) {
  if (o.scalar != "double" || o.algorithm == Algorytm::Euler) return;
  checks->push_back(
      MakeCheck("cube_damped ledger residual order (t < 2.9 s, before the kick), double, " +
                    Name(o.algorithm),
                o.order, ">= 0.8", o.order >= 0.8));
}

/// The jump of the ledger residual at the kick against KickLedgerJump, in double.
inline void AddKickCheck(const Plan& plan, const RunResult& r, Checks* checks) {
  if (r.spec.scalar != "double") return;
  const Algorytm a = r.spec.algorithm;
  const double jm = pointmass_theory::KickEnergy(kKickImpulse, plan.dampedMass);
  const double expected = pointmass_theory::KickLedgerJump(a, kKickImpulse, plan.dampedMass);
  const std::string bound = expected != 0 ? std::string(expected > 0 ? "+" : "-") +
                                                "J^2/2m = " + Sci(expected, 3) + " +/- 3 %"
                                          : "|jump| < 1 % of J^2/2m = " + Sci(0.01 * jm, 2);
  const bool pass =
      expected != 0 ? std::abs(r.kickJump / expected - 1) < 0.03 : std::abs(r.kickJump) < 0.01 * jm;
  checks->push_back(MakeCheck("cube_damped kick (J = 0.3 N s, m = 1/64 kg), double, " + Name(a) +
                                  ": jump of the ledger residual [J]",
                              r.kickJump, bound, pass));
}

/// The second-order ledger closes far below what the dampers took: residual < 2 % of D at the
/// finest dt (in double; float position Verlet is then all rounding, see the docs).
inline void AddLedgerShareCheck(const Plan& plan, const RunResult& r, Checks* checks) {
  const Algorytm a = r.spec.algorithm;
  if (!pm::CzyDrugiegoRzedu(a) || (r.spec.scalar != "double" && a != Algorytm::VelocityVerlet))
    return;
  const LedgerRow& l = r.ledger;
  const double dissipated = l.dissipatedSprings + l.dissipatedDrag + l.dissipatedContacts;
  const double share = r.maxRelBeforeKick * plan.dampedE0 / dissipated;
  checks->push_back(MakeCheck(
      "cube_damped ledger, " + r.spec.scalar + ", " + Name(a) +
          ": max |residual| (t < 2.9 s) / dissipated at dt = " + Fmt(r.spec.dtLabel) + " dt_pred",
      share, "< 0.02", share < 0.02));
}

/// The damped cube's ledger: the order of its residual, and at the finest dt the kick and the
/// residual next to what the dampers took.
inline void AddLedgerChecks(const Plan& plan, const Findings& f, Checks* checks) {
  for (const std::string& scalar : plan.scalars) {
    for (Algorytm a : pm::AlgorytmyArtykulu) {
      AddLedgerOrderCheck(*FindOrder(f.orders, kLedgerFit.scene, kLedgerFit.quantity, scalar, a),
                          checks);
      const RunResult& finest = *Find(f.runs, kLedgerFit.scene, scalar, "sweep", a).back();
      AddKickCheck(plan, finest, checks);
      AddLedgerShareCheck(plan, finest, checks);
    }
  }
}

/// Free fall at the shown dt against FreeFallEnergyBias; the Verlets are exact.
inline void AddFreeFallChecks(const Results& runs, Checks* checks) {
  for (Algorytm a : pm::AlgorytmyArtykulu) {
    for (const RunResult* r : Find(runs, "free_fall", "double", "sweep", a)) {
      if (r->spec.dt != kFreeFallShownDt) continue;
      const std::string name = "free fall dt = 0.01, double, " + Name(a);
      const double rel = std::abs(r->finalRel);
      if (pm::CzyDrugiegoRzedu(a)) {
        checks->push_back(
            MakeCheck(name + ": |dE/E0| at t = 2 s (exact method)", rel, "< 1e-12", rel < 1e-12));
        checks->push_back(MakeCheck(name + ": position error (exact method)", r->maxPosError,
                                    "< 1e-10 m", r->maxPosError < 1e-10));
      } else {
        const double theory =
            pointmass_theory::FreeFallEnergyBias(kGravity, r->spec.dt, r->duration, kFreeFallE0);
        checks->push_back(MakeCheck(name + ": |dE/E0| at t = 2 s", rel,
                                    "g^2 dt t / (2 E0/m) = " + Sci(theory, 4) + " +/- 1e-6 rel",
                                    std::abs(rel / theory - 1) < 1e-6));
      }
    }
  }
}

/// The long Kepler run: the symplectic algorithms keep energy bounded and, the force being
/// central, angular momentum exactly; Euler drifts.
inline void AddKeplerChecks(const Plan& plan, const Results& runs, Checks* checks) {
  for (const std::string& scalar : plan.scalars) {
    for (Algorytm a : pm::AlgorytmyArtykulu) {
      const RunResult& k = Only(runs, "kepler", scalar, "long", a);
      if (a == Algorytm::Euler) {
        checks->push_back(
            MakeCheck("kepler long, " + scalar + ", euler: secular energy growth (drift ratio)",
                      k.driftRatio, "> 0.3", k.driftRatio > 0.3));
      } else if (scalar == "double") {
        checks->push_back(
            MakeCheck("kepler long, double, " + Name(a) + ": bounded energy (drift ratio)",
                      k.driftRatio, "< 0.2", k.driftRatio < 0.2));
        checks->push_back(
            MakeCheck("kepler long, double, " + Name(a) + ": max |dL/L0| (central force: exact)",
                      k.maxAngularRel, "< 1e-10", k.maxAngularRel < 1e-10));
      }
    }
  }
}

/// A stability search against its predicted and exact limits.
inline void AddStabilityCheck(const StabilityRow& row, Checks* checks) {
  const StabilitySpec& s = row.spec;
  const std::string what = s.scene + ", " + s.scalar + ", " + Name(s.algorithm);
  if (s.algorithm == Algorytm::Euler) {
    if (s.scene == "oscillator" && s.scalar == "double")
      checks->push_back(
          MakeCheck("stability oscillator, double, euler: w dt where E passes 1e6 E0 in 1e4 steps",
                    row.measured, "theory " + Sci(s.exact, 3) + " +/- 2 %",
                    std::abs(row.measured / s.exact - 1) < 0.02));
    return;
  }
  if (s.scene == "oscillator") {
    checks->push_back(MakeCheck("stability " + what + ": largest bounded w dt", row.measured,
                                Fmt(pointmass_theory::kStableWdt) + " +/- 1e-3",
                                std::abs(row.measured - pointmass_theory::kStableWdt) < 1e-3));
    return;
  }
  checks->push_back(
      MakeCheck("stability " + what + ": measured / predicted (Gershgorin is conservative)",
                row.measured / s.predicted, ">= 1", row.measured >= s.predicted));
  // Euler-Cromer's first step, x1 = x0 - (w dt)^2 x0, starts a mode near w dt = 2 with an
  // amplitude 2 / sin(theta) times x0 (Verlet's: 1), so the nonlinear lattice gives out a little
  // below the linear limit over long horizons: allowed 5 % below, as measured (docs).
  if (s.scene == "cube_rest") {
    const double below = s.algorithm == Algorytm::EulerCromer ? 0.05 : 0.01;
    const double ratio = row.measured / s.exact;
    checks->push_back(MakeCheck("stability " + what + ": measured / exact linear limit 2 / w_max",
                                ratio, Fmt(1 - below, 3) + " .. 1.01",
                                ratio > 1 - below && ratio < 1.01));
  }
}

/// Every check, in the order of the tables: headline, orders, ledger, free fall, Kepler,
/// stability.
inline Checks CheckAgainstTheory(const Plan& plan, const Findings& f) {
  Checks checks;
  AddHeadlineChecks(plan, f.runs, &checks);
  AddOrderChecks(f.orders, &checks);
  AddLedgerChecks(plan, f, &checks);
  AddFreeFallChecks(f.runs, &checks);
  AddKeplerChecks(plan, f.runs, &checks);
  for (const StabilityRow& row : f.stability) AddStabilityCheck(row, &checks);
  return checks;
}

}  // namespace energy_drift
