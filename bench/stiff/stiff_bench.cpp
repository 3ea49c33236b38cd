// Stiff springs at a game's frame rate (issue 12): for the jelly cube (1,000 points) and a cloth
// (10^4 points) as k goes from 10^2 to 10^6 N/m, the wall time per simulated second of velocity
// Verlet at 90 % of its stable step against implicit Euler at 1/60 s and 1/120 s, and the energy
// each loses over the simulated time. Google Benchmark times one simulated second per iteration
// (velocity Verlet: at most kNajwiecejKrokow steps of it, scaled), three repetitions, the median.
//
//   pointmass_stiff [--smoke] [--benchmark_out=stiff.json --benchmark_out_format=json]
//   /usr/bin/python3 bench/stiff/plot.py stiff.json docs/benchmarks.md docs/images/stiff.png

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <pointmass/pointmass.hpp>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace pm = pointmass;
using pm::Algorytm;
using Set = pm::TZbiorPunktowMaterialnych<double>;
using Vec = pm::TWektor<double, 3>;

constexpr long kNajwiecejKrokow = 20000;  // of velocity Verlet per timed run

bool g_smoke = false;

/// The jelly cube spinning at 2 rad/s in free space: a rigid rotation, which the dashpots do not
/// damp, so that the energy lost is the algorithm's own.
Set Cube(double k) {
  pm::sceny::TUstawieniaKostki<double> u;
  u.liczbaNaKrawedz = g_smoke ? 4 : 10;
  u.sztywnosc = k;
  Set set = pm::sceny::Kostka(u);
  for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i) {
    const Vec r = set.Polozenie(i);
    set.UstawPredkosc(i, Vec(-2 * r.y(), 2 * r.x(), 0));
  }
  return set;
}

/// The cloth, horizontal at t = 0, swinging down under gravity from two corners.
Set Cloth(double k) {
  pm::sceny::TUstawieniaTkaniny<double> u;
  u.liczbaX = u.liczbaZ = g_smoke ? 8 : 100;
  u.sztywnosc = k;
  Set set = pm::sceny::Tkanina(u);
  set.UstawGrawitacje(Vec(0, -9.81, 0));
  set.PrzypnijPunkt(0);
  set.PrzypnijPunkt(u.liczbaX - 1);
  return set;
}

struct Przebieg {
  double sciana = 0;    ///< Wall time of the steps alone [s].
  double czas = 0;      ///< Simulated [s].
  double strata = 0;    ///< E0 - E over it [J].
  double iteracje = 0;  ///< CG iterations a step (implicit).
  bool zbiezny = true, skonczony = true;
};

Przebieg Symuluj(Set set, Algorytm algorithm, double dt, long kroki) {
  Przebieg p;
  const double e0 = set.EnergiaCalkowita();
  double iteracje = 0;
  // The steps alone are timed: Diagnoza below runs Lanczos for the stability limit, which took a
  // third of the cube's implicit run when it was timed with it (66 ms against 44 at 10^5 N/m).
  const auto start = std::chrono::steady_clock::now();
  for (long s = 0; s < kroki; ++s) {
    set.Krok(dt, algorithm);
    iteracje += double(set.Status().iteracjeNiejawne);
  }
  p.sciana = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  p.czas = set.Czas();
  p.strata = e0 - set.EnergiaCalkowita();
  p.iteracje = iteracje / double(kroki);
  p.zbiezny = set.Status().krokNiezbiezny == 0;
  p.skonczony = set.Diagnoza().stanSkonczony;
  return p;
}

void Zarejestruj(const std::string& scena, Set (*buduj)(double), double k, Algorytm algorithm,
                 double dt) {
  const std::string name =
      scena + "/k:" + std::to_string(int(std::log10(k) + 0.5)) + "/" +
      std::string(pm::NazwaAlgorytmu(algorithm)) +
      (algorithm == Algorytm::NiejawnyEuler ? "/dt:1_" + std::to_string(int(1 / dt + 0.5))
                                            : "/dt:0.9_limit");
  benchmark::RegisterBenchmark(
      name.c_str(),
      [=](benchmark::State& state) {
        const Set set = buduj(k);
        const double krok =
            algorithm == Algorytm::NiejawnyEuler ? dt : 0.9 * set.MaksymalnyStabilnyKrok(algorithm);
        const long kroki = std::min(kNajwiecejKrokow, long(std::ceil(1 / krok)));
        Przebieg p;
        for (auto _ : state) {
          p = Symuluj(set, algorithm, krok, g_smoke ? std::min(kroki, 5L) : kroki);
          state.SetIterationTime(p.sciana / p.czas);
        }
        state.counters["points"] = double(set.LiczbaPunktow());
        state.counters["k_N_per_m"] = k;
        state.counters["dt_s"] = krok;
        state.counters["simulated_s"] = p.czas;
        state.counters["energy_lost_J"] = p.strata;
        state.counters["energy_start_J"] = set.EnergiaCalkowita();
        state.counters["cg_iterations_per_step"] = p.iteracje;
        state.counters["converged"] = p.zbiezny;
        state.counters["finite"] = p.skonczony;
      })
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond)
      ->Iterations(1)
      ->Repetitions(g_smoke ? 1 : 3)
      ->ReportAggregatesOnly(!g_smoke);
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--smoke") == 0) g_smoke = true;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i)
    if (std::strcmp(argv[i], "--smoke") != 0) rest.push_back(argv[i]);
  int n = int(rest.size());
  benchmark::Initialize(&n, rest.data());
  const std::vector<double> ks =
      g_smoke ? std::vector<double>{1e3, 1e5} : std::vector<double>{1e2, 1e3, 1e4, 1e5, 1e6};
  for (const auto& [scena, buduj] :
       {std::pair<std::string, Set (*)(double)>{"cube", &Cube}, {"cloth", &Cloth}})
    for (double k : ks) {
      Zarejestruj(scena, buduj, k, Algorytm::VelocityVerlet, 0);
      Zarejestruj(scena, buduj, k, Algorytm::NiejawnyEuler, 1.0 / 60);
      Zarejestruj(scena, buduj, k, Algorytm::NiejawnyEuler, 1.0 / 120);
    }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
