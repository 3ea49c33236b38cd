// energy_drift: how well each algorithm keeps energy, how its error scales with the time step,
// and where it stops being stable, on the article's scenes (issue 4, docs/benchmarks.md).
//
// Writes into --out: samples.csv (one row per sample of every run), runs.csv (one row per run),
// stability.csv, orders.csv, summary.json (every figure and every check against theory) and
// tables.md (the tables of docs/benchmarks.md). Exits with 1 when a check against theory fails,
// with 2 on an error.
//
// The parts: scenes.hpp (the scenes), plan.hpp (what runs), runner.hpp (runs and stability
// searches), analysis.hpp (fitted orders), checks.hpp (the checks against theory, whose closed
// forms are in tests/support/theory.hpp), fields.hpp (the columns of the data files) and
// tables.hpp (tables.md and stdout).

#include <CLI/CLI.hpp>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "analysis.hpp"
#include "checks.hpp"
#include "field_table.hpp"
#include "fields.hpp"
#include "plan.hpp"
#include "progress.hpp"
#include "runner.hpp"
#include "tables.hpp"

namespace {

struct Options {
  bool quick = false;
  std::string out = "energy_drift_results";
  bool allowFailures = false;
};

/// Reads the command line into options; an exit code when the program must stop there (--help,
/// a bad option).
std::optional<int> ParseOptions(int argc, char** argv, Options* options) {
  CLI::App app{"pointmass energy drift, convergence and stability benchmark (docs/benchmarks.md)"};
  app.add_flag("--quick", options->quick, "CI mode: smaller sweeps, under a minute, same checks");
  app.add_option("--out", options->out,
                 "Directory for samples.csv, runs.csv, stability.csv, summary.json, tables.md");
  app.add_flag("--allow-failures", options->allowFailures,
               "Exit 0 even when a check fails (for the report: the tables mark it)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  namespace ed = energy_drift;
  Options options;
  if (const std::optional<int> exitCode = ParseOptions(argc, argv, &options)) return *exitCode;
  try {
    const ed::Plan plan = ed::MakePlan(options.quick);
    const std::filesystem::path out(options.out);
    std::filesystem::create_directories(out);
    ed::Progress progress(plan.runs.size() + plan.searches.size());
    ed::Findings findings;
    ed::CsvWriter<ed::Sample> samples(out / "samples.csv", ed::SampleFields(), 10);
    findings.runs = ed::RunAll(
        plan.runs, [&samples](const ed::Sample& s) { samples.Write(s); }, &progress);
    findings.stability = ed::SearchStability(plan.searches, &progress);
    progress.Finish();
    findings.orders = ed::FitOrders(findings.runs, plan.scalars);
    findings.checks = ed::CheckAgainstTheory(plan, findings);
    ed::WriteDataFiles(out, plan, findings);
    ed::WriteTables(out / "tables.md", plan, findings);
    ed::PrintReport(plan, findings, progress.Seconds(), out);
    return ed::AllPass(findings.checks) || options.allowFailures ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "energy_drift: " << e.what() << "\n";
    return 2;
  }
}
