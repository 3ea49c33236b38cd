// The human-readable outputs: tables.md, the tables of docs/benchmarks.md (plot_energy_drift.py
// splices it in), and the headline and verdict on stdout. The stability and checks tables come
// from their fields (fields.hpp); the others are views of the runs laid out for the docs.
#pragma once

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <ostream>
#include <string>

#include "analysis.hpp"
#include "checks.hpp"
#include "fields.hpp"
#include "format.hpp"
#include "plan.hpp"
#include "runner.hpp"
#include "theory.hpp"

namespace energy_drift {

inline void WriteHeadlineTable(std::ostream& out, const Results& runs) {
  out << "#### Oscillator, w dt = 0.01, 10^5 steps (t = 1000 s): max |dE/E0|\n\n"
         "| algorithm | theory | double | float | drift ratio (double) |\n|---|---|---|---|---|\n";
  for (Algorytm a : pm::AlgorytmyArtykulu) {
    const RunResult& d = Only(runs, "oscillator", "double", "headline", a);
    const RunResult& s = Only(runs, "oscillator", "float", "headline", a);
    const double theory = HeadlineTheory(a);
    out << "| " << Name(a) << " | " << Sci(theory, 3) << " | " << Sci(d.maxRel, 3) << " | "
        << Sci(s.maxRel, 3) << " | " << Fmt(d.driftRatio, 2) << " |\n";
  }
}

/// Double's fitted orders with float's beside them.
inline void WriteOrderTable(std::ostream& out, const std::vector<OrderRow>& orders) {
  out << "\n#### Fitted convergence order (slope of log error over log dt)\n\n"
         "| scene | error | algorithm | expected | double | float |\n|---|---|---|---|---|---|\n";
  const auto fit = [](const OrderRow& o) {
    return Fmt(o.order, 3) + " (" + std::to_string(o.points) + " pts)";
  };
  for (const OrderRow& o : orders) {
    if (o.scalar != "double") continue;
    const OrderRow* f = FindOrder(orders, o.scene, o.quantity, "float", o.algorithm);
    out << "| " << o.scene << " | " << o.quantity << " | " << Name(o.algorithm) << " | "
        << Fmt(o.expected) << " | " << fit(o) << " | "
        << (f && f->points >= 2 ? fit(*f) : std::string("n/a")) << " |\n";
  }
}

inline void WriteStabilityTable(std::ostream& out, const std::vector<StabilityRow>& stability) {
  out << "\n#### Stability limit: measured against predicted\n\n";
  WriteMarkdownTable(out, stability, StabilityFields());
}

inline void WriteFreeFallTable(std::ostream& out, const Results& runs) {
  out << "\n#### Free fall, dt = 0.01 s, t = 2 s (double)\n\n"
         "| algorithm | dE/E0 at t = 2 s | theory | max position error [m] |\n|---|---|---|---|\n";
  const double bias =
      pointmass_theory::FreeFallEnergyBias(kGravity, kFreeFallShownDt, kFreeFallTime, kFreeFallE0);
  for (Algorytm a : pm::AlgorytmyArtykulu) {
    const std::string sign = a == Algorytm::Euler ? "+" : a == Algorytm::EulerCromer ? "-" : "";
    const std::string theory = pm::CzyDrugiegoRzedu(a) ? "0 (exact)" : Sci(bias, 4);
    for (const RunResult* r : Find(runs, "free_fall", "double", "sweep", a))
      if (r->spec.dt == kFreeFallShownDt)
        out << "| " << Name(a) << " | " << Sci(r->finalRel, 4) << " | " << sign << theory << " | "
            << Sci(r->maxPosError, 3) << " |\n";
  }
}

inline void WriteKeplerTable(std::ostream& out, const Plan& plan, const Results& runs) {
  out << "\n#### Kepler orbit, e = 0.5, 1000 steps per orbit, " << plan.keplerOrbits
      << " orbits\n\n| algorithm | scalar | max abs dE/E0 | final dE/E0 | drift ratio | "
         "max abs dL/L0 | final position error [m] |\n|---|---|---|---|---|---|---|\n";
  for (Algorytm a : pm::AlgorytmyArtykulu)
    for (const std::string& scalar : plan.scalars) {
      const RunResult& k = Only(runs, "kepler", scalar, "long", a);
      out << "| " << Name(a) << " | " << scalar << " | " << Sci(k.maxRel, 3) << " | "
          << Sci(k.finalRel, 3) << " | " << Fmt(k.driftRatio, 2) << " | " << Sci(k.maxAngularRel, 2)
          << " | " << Sci(k.finalPosError, 3) << " |\n";
    }
}

/// One row per dt and scalar type, the algorithms side by side.
inline void WriteCubeSpinTable(std::ostream& out, const Plan& plan, const Results& runs) {
  out << "\n#### Undamped jelly cube, squashed and spinning: max |dE/E0| over "
      << Fmt(plan.cubeSpinTime) << " s (predicted dt limit " << Sci(plan.cubeDtPredicted, 4)
      << " s)\n\n| dt / dt_pred | scalar | euler | euler-cromer | verlet | velocity-verlet | "
         "max abs dL/L0 (verlet) |\n|---|---|---|---|---|---|---|\n";
  for (const std::string& scalar : plan.scalars)
    for (double fraction : plan.cubeSpinFractions) {
      out << "| " << fraction << " | " << scalar;
      double angular = NAN;
      for (Algorytm a : pm::AlgorytmyArtykulu)
        for (const RunResult* r : Find(runs, "cube_spin", scalar, "sweep", a))
          if (r->spec.dtLabel == fraction) {
            out << " | " << Sci(r->maxRel, 2);
            if (a == Algorytm::Verlet) angular = r->maxAngularRel;
          }
      out << " | " << Sci(angular, 2) << " |\n";
    }
}

inline void WriteLedgerTable(std::ostream& out, const Plan& plan, const Results& runs) {
  out << "\n#### Damped cube with grab, floor and kick: the energy ledger at t = 4 s [J] "
         "(E0 = "
      << Fmt(plan.dampedE0, 5)
      << " J)\n\n"
         "| algorithm | scalar | dt / dt_pred | K | U | springs | drag | contacts | grab | "
         "external | max abs residual / E0 (t < 2.9 s) | kick jump [J] | max abs residual / E0 |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (Algorytm a : pm::AlgorytmyArtykulu)
    for (const std::string& scalar : plan.scalars)
      for (const RunResult* r : Find(runs, "cube_damped", scalar, "sweep", a)) {
        const LedgerRow& l = r->ledger;
        out << "| " << Name(a) << " | " << scalar << " | " << r->spec.dtLabel;
        for (double term : {l.kinetic, l.potential, l.dissipatedSprings, l.dissipatedDrag,
                            l.dissipatedContacts, l.workGrab, l.workExternal})
          out << " | " << Fmt(term, 4);
        out << " | " << Sci(r->maxRelBeforeKick, 2) << " | " << Sci(r->kickJump, 3) << " | "
            << (r->finite ? Sci(r->maxRel, 2) : "diverged") << " |\n";
      }
}

inline void WriteChecksTable(std::ostream& out, const Plan& plan, const Checks& checks) {
  out << "\n#### Checks against theory (" << (plan.quick ? "--quick" : "full run") << ")\n\n";
  WriteMarkdownTable(out, checks, CheckFields());
}

/// tables.md: every table of docs/benchmarks.md's results.
inline void WriteTables(const std::filesystem::path& path, const Plan& plan, const Findings& f) {
  std::ofstream out(path);
  WriteHeadlineTable(out, f.runs);
  WriteOrderTable(out, f.orders);
  WriteStabilityTable(out, f.stability);
  WriteFreeFallTable(out, f.runs);
  WriteKeplerTable(out, plan, f.runs);
  WriteCubeSpinTable(out, plan, f.runs);
  WriteLedgerTable(out, plan, f.runs);
  WriteChecksTable(out, plan, f.checks);
}

/// stdout: what ran, the headline against theory, every failed check and the verdict.
inline void PrintReport(const Plan& plan, const Findings& f, double seconds,
                        const std::filesystem::path& dir) {
  std::cout << "energy_drift (" << (plan.quick ? "quick" : "full") << "): " << f.runs.size()
            << " runs, " << f.stability.size() << " stability searches in " << Fmt(seconds, 3)
            << " s; results in " << std::filesystem::absolute(dir).string() << "\n\n";
  std::cout << "oscillator, w dt = 0.01, 1e5 steps: max |dE/E0| (double / float / theory)\n";
  for (Algorytm a : pm::AlgorytmyArtykulu) {
    const RunResult& d = Only(f.runs, "oscillator", "double", "headline", a);
    const RunResult& s = Only(f.runs, "oscillator", "float", "headline", a);
    const double theory = HeadlineTheory(a);
    std::cout << "  " << std::left << std::setw(16) << Name(a) << std::right << Sci(d.maxRel, 3)
              << "  " << Sci(s.maxRel, 3) << "  " << Sci(theory, 3) << "\n";
  }
  std::size_t failed = 0;
  for (const Check& c : f.checks)
    if (!c.pass) {
      ++failed;
      std::cout << "FAILED: " << c.name << ": measured " << c.measured << ", bound " << c.bound
                << "\n";
    }
  std::cout << "\n"
            << f.checks.size() - failed << " of " << f.checks.size()
            << " checks against theory pass" << (failed ? "" : ".") << "\n";
}

}  // namespace energy_drift
