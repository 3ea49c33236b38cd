#pragma once
// What the two speed benchmarks share: the jelly cube they time (sceny::Kostka, loaded by a
// velocity field), its time step, and a reporter that keeps each benchmark's median.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <map>
#include <pointmass/pointmass.hpp>
#include <string>
#include <vector>

namespace speed {

template <typename T>
using SetT = pointmass::TZbiorPunktowMaterialnych<T, 3>;

/// v = (20/n) A (r - centre) on every point: spin, shear and stretch, so that every spring is
/// loaded from the first step (about the same strain per 100 steps at every n).
template <typename T>
void LoadWithVelocityField(SetT<T>& set, std::size_t n, const pointmass::TWektor<T, 3>& centre) {
  Eigen::Matrix<T, 3, 3> a;
  a << T(0.6), T(1.0), T(0.2), T(-1.0), T(-0.3), T(0.5), T(0.1), T(-0.5), T(0.4);
  const T rate = T(20) / T(n);
  for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i)
    set.UstawPredkosc(i, rate * a * (set.Polozenie(i) - centre));
}

/// The jelly cube of sceny::Kostka, n^3 points, centred at (1, 2, 3), under gravity, loaded.
template <typename T>
SetT<T> Cube(std::size_t n) {
  pointmass::sceny::TUstawieniaKostki<T> settings;
  settings.liczbaNaKrawedz = n;
  settings.srodek = pointmass::TWektor<T, 3>(T(1), T(2), T(3));
  SetT<T> set = pointmass::sceny::Kostka(settings);
  set.UstawGrawitacje(pointmass::TWektor<T, 3>(T(0), T(-9.81), T(0)));
  LoadWithVelocityField(set, n, settings.srodek);
  return set;
}

/// A quarter of the cube's MaksymalnyStabilnyKrokBezTlumienia(): 2 / sqrt(2 * 26 k / m) / 4, m = 1
/// kg / n^3, k = 1000 N/m (written out, to avoid building the big cubes once more).
inline double TimeStep(std::size_t n) { return 0.5 / std::sqrt(52.0 * 1000.0 * double(n * n * n)); }

/// This process's resident memory [MiB] (VmRSS of /proc/self/status).
inline double ResidentMiB() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  return 0;
}

/// Keeps the median (or the single run) of each benchmark [s], printing as the console does.
class Capture : public benchmark::ConsoleReporter {
 public:
  explicit Capture(std::map<std::string, double>& seconds) : seconds_(seconds) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      const bool single = run.repetitions <= 1 && run.run_type == Run::RT_Iteration;
      if (single || (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median"))
        seconds_[run.run_name.function_name] =
            run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
    }
    ConsoleReporter::ReportRuns(runs);
  }

 private:
  std::map<std::string, double>& seconds_;
};

}  // namespace speed
