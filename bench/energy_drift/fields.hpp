// The columns of every output, each defined once, and the files written from them: samples.csv,
// runs.csv, stability.csv, orders.csv and summary.json (plot_energy_drift.py reads the CSVs).
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "analysis.hpp"
#include "checks.hpp"
#include "field_table.hpp"
#include "format.hpp"
#include "plan.hpp"
#include "runner.hpp"

namespace energy_drift {

/// What identifies a run, first in samples.csv and runs.csv.
inline const Fields<RunSpec>& SpecFields() {
  static const Fields<RunSpec> fields = {
      {"scene", [](const RunSpec& s) { return s.scene; }},
      {"scalar", [](const RunSpec& s) { return s.scalar; }},
      {"algorithm", [](const RunSpec& s) { return Name(s.algorithm); }},
      {"purpose", [](const RunSpec& s) { return s.purpose; }},
      {"dt", [](const RunSpec& s) { return s.dt; }},
      {"dt_label", [](const RunSpec& s) { return s.dtLabel; }},
  };
  return fields;
}

inline const Fields<LedgerRow>& LedgerFields() {
  static const Fields<LedgerRow> fields = {
      {"kinetic", [](const LedgerRow& l) { return l.kinetic; }},
      {"potential", [](const LedgerRow& l) { return l.potential; }},
      {"dissipated_springs", [](const LedgerRow& l) { return l.dissipatedSprings; }},
      {"dissipated_drag", [](const LedgerRow& l) { return l.dissipatedDrag; }},
      {"dissipated_contacts", [](const LedgerRow& l) { return l.dissipatedContacts; }},
      {"work_external", [](const LedgerRow& l) { return l.workExternal; }},
      {"work_grab", [](const LedgerRow& l) { return l.workGrab; }},
      {"work_user", [](const LedgerRow& l) { return l.workUser; }},
      {"work_kinematic", [](const LedgerRow& l) { return l.workKinematic; }},
      {"ledger_residual", [](const LedgerRow& l) { return l.residual; }},
  };
  return fields;
}

/// samples.csv: one row per sample of every run; the ledger's cells are empty in other scenes.
inline const Fields<Sample>& SampleFields() {
  static const Fields<Sample> fields =
      Join(Join(Through<Sample>([](const Sample& s) { return s.spec; }, SpecFields()),
                Fields<Sample>{
                    {"step", [](const Sample& s) { return s.step; }},
                    {"t", [](const Sample& s) { return s.t; }},
                    {"energy", [](const Sample& s) { return s.energy; }},
                    {"rel_error", [](const Sample& s) { return s.rel; }},
                    {"window_max_abs_rel_error", [](const Sample& s) { return s.windowMax; }},
                    {"position_error",
                     [](const Sample& s) {
                       return std::isfinite(s.positionError) ? Value(s.positionError) : Value();
                     }},
                }),
           Through<Sample>([](const Sample& s) { return s.ledger ? &*s.ledger : nullptr; },
                           LedgerFields()));
  return fields;
}

/// runs.csv and the runs of summary.json, which leaves out the ledger's figures and wall time.
inline const Fields<RunResult>& RunFields() {
  static const Fields<RunResult> fields = Join(
      Through<RunResult>([](const RunResult& r) { return &r.spec; }, SpecFields()),
      Fields<RunResult>{
          {"steps", [](const RunResult& r) { return r.spec.steps; }},
          {"duration", [](const RunResult& r) { return r.duration; }, kCsv},
          {"max_abs_rel_error", [](const RunResult& r) { return r.maxRel; }},
          {"final_rel_error", [](const RunResult& r) { return r.finalRel; }},
          {"drift_slope_per_s", [](const RunResult& r) { return r.driftSlope; }},
          {"drift_ratio", [](const RunResult& r) { return r.driftRatio; }},
          {"max_position_error", [](const RunResult& r) { return r.maxPosError; }},
          {"final_position_error", [](const RunResult& r) { return r.finalPosError; }},
          {"max_angular_momentum_rel_error", [](const RunResult& r) { return r.maxAngularRel; }},
          {"max_abs_rel_error_before_kick", [](const RunResult& r) { return r.maxRelBeforeKick; },
           kCsv},
          {"kick_jump", [](const RunResult& r) { return r.kickJump; }, kCsv},
          {"finite", [](const RunResult& r) { return r.finite; }, kCsv},
          {"seconds", [](const RunResult& r) { return r.seconds; }, kCsv},
      });
  return fields;
}

/// stability.csv, the stability of summary.json and its table in tables.md.
inline const Fields<StabilityRow>& StabilityFields() {
  const auto horizon = [](const Value& steps) {
    return std::to_string(std::get<std::size_t>(steps)) + " steps";
  };
  static const Fields<StabilityRow> fields = {
      {"scene", [](const StabilityRow& s) { return s.spec.scene; }},
      {"scalar", [](const StabilityRow& s) { return s.spec.scalar; }},
      {"algorithm", [](const StabilityRow& s) { return Name(s.spec.algorithm); }},
      {"unit", [](const StabilityRow& s) { return s.spec.unit; }},
      {"predicted", [](const StabilityRow& s) { return s.spec.predicted; }, kEveryOutput,
       "predicted (library)"},
      {"exact", [](const StabilityRow& s) { return s.spec.exact; }, kEveryOutput, "exact linear"},
      {"measured", [](const StabilityRow& s) { return s.measured; }},
      {"steps", [](const StabilityRow& s) { return s.spec.steps; }, kEveryOutput, "horizon",
       horizon},
      {"bound", [](const StabilityRow& s) { return s.spec.bound; }, kCsv | kJson},
  };
  return fields;
}

/// orders.csv and the orders of summary.json.
inline const Fields<OrderRow>& OrderFields() {
  static const Fields<OrderRow> fields = {
      {"scene", [](const OrderRow& o) { return o.scene; }},
      {"scalar", [](const OrderRow& o) { return o.scalar; }},
      {"algorithm", [](const OrderRow& o) { return Name(o.algorithm); }},
      {"quantity", [](const OrderRow& o) { return o.quantity; }},
      {"order", [](const OrderRow& o) { return o.order; }},
      {"expected", [](const OrderRow& o) { return o.expected; }},
      {"points", [](const OrderRow& o) { return o.points; }},
  };
  return fields;
}

/// The checks of summary.json and their table in tables.md.
inline const Fields<Check>& CheckFields() {
  static const Fields<Check> fields = {
      {"name", [](const Check& c) { return c.name; }, kEveryOutput, "check"},
      {"measured", [](const Check& c) { return c.measured; }},
      {"bound", [](const Check& c) { return c.bound; }},
      {"pass", [](const Check& c) { return c.pass; }},
  };
  return fields;
}

/// What summary.json says about the whole run.
struct Summary {
  const Plan& plan;
  const Findings& findings;
};

inline const Fields<Summary>& SummaryFields() {
  static const Fields<Summary> fields = {
      {"mode", [](const Summary& s) { return std::string(s.plan.quick ? "quick" : "full"); }},
      {"all_checks_pass", [](const Summary& s) { return AllPass(s.findings.checks); }},
      {"cube_dt_predicted", [](const Summary& s) { return s.plan.cubeDtPredicted; }},
      {"cube_dt_exact_linear", [](const Summary& s) { return s.plan.cubeDtExact; }},
      {"cube_damped_dt_predicted", [](const Summary& s) { return s.plan.dampedDtPredicted; }},
  };
  return fields;
}

/// summary.json: the whole run's figures, then every run, order, stability search and check.
inline void WriteSummary(const std::filesystem::path& path, const Plan& plan, const Findings& f) {
  std::ofstream out(path);
  const Summary summary{plan, f};
  out << "{\n";
  for (const Field<Summary>& field : SummaryFields())
    out << "  " << JsonMember(field, summary) << ",\n";
  WriteJsonArray(out, "runs", f.runs, RunFields());
  out << ",\n";
  WriteJsonArray(out, "orders", f.orders, OrderFields());
  out << ",\n";
  WriteJsonArray(out, "stability", f.stability, StabilityFields());
  out << ",\n";
  WriteJsonArray(out, "checks", f.checks, CheckFields());
  out << "\n}\n";
}

/// The data files: runs.csv, stability.csv, orders.csv and summary.json.
inline void WriteDataFiles(const std::filesystem::path& dir, const Plan& plan, const Findings& f) {
  WriteCsv(dir / "runs.csv", f.runs, RunFields(), 10);
  WriteCsv(dir / "stability.csv", f.stability, StabilityFields(), 10);
  WriteCsv(dir / "orders.csv", f.orders, OrderFields(), 6);
  WriteSummary(dir / "summary.json", plan, f);
}

}  // namespace energy_drift
