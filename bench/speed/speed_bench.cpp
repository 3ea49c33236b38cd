// Speed of TZbiorPunktowMaterialnych against its peers (issue 5), in one Google Benchmark run.
//
//   pointmass_speed [--smoke] [--huge] [--csv=FILE] [--markdown=FILE] [benchmark flags]
//
// Scene: the jelly cube of sceny::Kostka (n^3 points, 26-neighbour springs), centred at (1, 2, 3),
// gravity, a sheared and spinning initial velocity field (so that every spring works from the
// first step), dt = MaksymalnyStabilnyKrokBezTlumienia() / 4, double precision unless said
// otherwise. Before anything is timed, every peer that uses the library's algorithm must reproduce
// the library's state after 100 steps to 1e-9 relative (checksums of the positions' centroid and of
// their spread about it; the largest point deviation is printed too), and two threads must give
// the same bits as one; otherwise the run fails (exit 1). --smoke: tiny sizes, the same checks,
// a token timing (what ctest runs). --huge: also builds and steps 216^3 > 10^7 points.

#include <benchmark/benchmark.h>
#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "bench_support.hpp"
#include "bullet_peer.hpp"
#include "counting_malloc.hpp"
#include "peers.hpp"

// Heap allocations are counted by tests/support/counting_malloc.cpp, linked in, for the "no
// allocation inside a step" check.

namespace {

using pointmass::Algorytm;
using speed::Cube;
using speed::Set;
using speed::SetT;
using speed::TimeStep;
using speed::Vec;

constexpr int kVerifySteps = 100;
constexpr double kVerifyTolerance = 1e-9;

// ---- Checksums -------------------------------------------------------------------------------

struct Checksum {
  Vec centroid = Vec::Zero();
  double spread = 0;
};

template <typename Get>
Checksum Sum(std::size_t n, Get position) {
  Checksum c;
  for (std::size_t i = 0; i < n; ++i) c.centroid += position(i);
  c.centroid /= double(n);
  for (std::size_t i = 0; i < n; ++i) c.spread += (position(i) - c.centroid).squaredNorm();
  c.spread = std::sqrt(c.spread / double(n));
  return c;
}

struct Verdict {
  std::string what;
  double centroidError, spreadError, pointError;
  bool ok;
};
std::vector<Verdict> g_verdicts;

template <typename Get>
void Compare(const std::string& what, const Set& library, Get peerPosition) {
  const std::size_t n = library.LiczbaPunktow();
  const Checksum a = Sum(n, [&](std::size_t i) { return Vec(library.Polozenie(i)); });
  const Checksum b = Sum(n, peerPosition);
  double point = 0;
  for (std::size_t i = 0; i < n; ++i)
    point = std::max(point, (Vec(library.Polozenie(i)) - peerPosition(i)).norm());
  Verdict v{what, (a.centroid - b.centroid).norm() / a.centroid.norm(),
            std::abs(a.spread - b.spread) / a.spread, point / a.spread, false};
  v.ok = v.centroidError <= kVerifyTolerance && v.spreadError <= kVerifyTolerance &&
         v.pointError <= kVerifyTolerance;
  std::printf("verify %-34s centroid %.2e  spread %.2e  max point %.2e  %s\n", what.c_str(),
              v.centroidError, v.spreadError, v.pointError, v.ok ? "ok" : "FAILED");
  g_verdicts.push_back(v);
}

void Verify(std::size_t n) {
  const double dt = TimeStep(n);
  // Every algorithm up to n = 46; at n = 100 (minutes per algorithm on this machine) the one that
  // the peers are timed with, Euler-Cromer.
  for (Algorytm algorithm : pointmass::AlgorytmyArtykulu) {
    if (n > 46 && algorithm != Algorytm::EulerCromer) continue;
    Set library = Cube<double>(n);
    speed::ArticlePeer article(library);
    Set twoThreads = library;
    twoThreads.UstawLiczbeWatkow(2);
    for (int s = 0; s < kVerifySteps; ++s) {
      library.Krok(dt, algorithm);
      article.Step(dt, algorithm);
      twoThreads.Krok(dt, algorithm);
    }
    const std::string tag = "n=" + std::to_string(n) + " " + std::string(NazwaAlgorytmu(algorithm));
    const std::vector<Vec> r = article.Positions();
    Compare(tag + " article", library, [&](std::size_t i) { return r[i]; });
    const bool same = std::memcmp(library.Polozenia().data(), twoThreads.Polozenia().data(),
                                  sizeof(double) * std::size_t(library.Polozenia().size())) == 0 &&
                      std::memcmp(library.Predkosci().data(), twoThreads.Predkosci().data(),
                                  sizeof(double) * std::size_t(library.Predkosci().size())) == 0;
    std::printf("verify %-34s %s\n", (tag + " 2 threads, same bits").c_str(),
                same ? "ok" : "FAILED");
    g_verdicts.push_back({tag + " 2 threads bits", 0, 0, 0, same});
    if (algorithm == Algorytm::EulerCromer) {
      Set reference = Cube<double>(n);
      speed::OdeintPeer odeint(reference);
      odeint.Start(dt);
      for (int s = 0; s < kVerifySteps; ++s) odeint.Step();
      Compare(tag + " odeint", library, [&](std::size_t i) { return odeint.Position(i); });
    }
  }
}

// ---- Memory and bandwidth --------------------------------------------------------------------

/// Bytes a Euler-Cromer step of the library's layout must move per point (each array once,
/// STREAM's counting: no write-allocate traffic): r, v read, m and 1/m read, F, r', v' written,
/// plus the spring layout as the set reports it (bands, gathered springs, per-point offsets).
template <typename T>
double BytesPerPointStep(const SetT<T>& set) {
  const double perPoint = double(2 * 3 * sizeof(T) + 2 * sizeof(T) + 3 * 3 * sizeof(T));
  return perPoint + double(set.UkladSprezyn().bajtySprezyn) / double(set.LiczbaPunktow());
}

/// STREAM's triad a = b + s c on three arrays far beyond cache, best of 5: bytes/s.
double Triad(int threads) {
  const std::size_t n = std::size_t(1) << 25;  // 3 x 256 MiB
  std::vector<double> a(n, 0), b(n, 1), c(n, 2);
  double best = 1e30;
  for (int rep = 0; rep < 6; ++rep) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::thread> workers;
    for (int t = 0; t < threads; ++t) {
      workers.emplace_back([&, t] {
        const std::size_t lo = n * std::size_t(t) / std::size_t(threads);
        const std::size_t hi = n * std::size_t(t + 1) / std::size_t(threads);
        for (std::size_t i = lo; i < hi; ++i) a[i] = b[i] + 3.0 * c[i];
      });
    }
    for (std::thread& w : workers) w.join();
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (rep > 0) best = std::min(best, s);  // the first pass faults the pages in
  }
  benchmark::DoNotOptimize(a.data());
  return 3.0 * sizeof(double) * double(n) / best;
}

// ---- Benchmarks ------------------------------------------------------------------------------

std::map<std::string, double> g_seconds;  // median seconds per step, by benchmark name
std::map<std::string, long> g_stepAllocations;

void Counters(benchmark::State& state, double points, double springs, double bytes) {
  state.counters["point_steps/s"] =
      benchmark::Counter(points, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["springs/s"] =
      benchmark::Counter(springs, benchmark::Counter::kIsIterationInvariantRate);
  if (bytes > 0) state.counters["bytes/point_step"] = bytes;
}

std::string Name(const std::string& who, std::size_t n) { return who + "/n:" + std::to_string(n); }

/// One set per size and precision, built on first use and shared by the library's benchmarks
/// (building the n = 100 cube takes seconds; the state just goes on from benchmark to benchmark).
template <typename T>
std::shared_ptr<SetT<T>> SharedCube(std::size_t n) {
  static std::map<std::size_t, std::shared_ptr<SetT<T>>> cubes;
  std::shared_ptr<SetT<T>>& cube = cubes[n];
  if (!cube) cube = std::make_shared<SetT<T>>(Cube<T>(n));
  return cube;
}

template <typename T>
void RegisterLibrary(std::size_t n, double dt, Algorytm algorithm, int threads) {
  const std::string who = std::string("pointmass_") + (sizeof(T) == 4 ? "float" : "double") + "_" +
                          std::string(NazwaAlgorytmu(algorithm)) + "_" + std::to_string(threads) +
                          "t";
  benchmark::RegisterBenchmark(Name(who, n).c_str(),
                               [=](benchmark::State& state) {
                                 SetT<T>& set = *SharedCube<T>(n);
                                 set.UstawLiczbeWatkow(std::size_t(threads));
                                 for (int i = 0; i < 2; ++i)
                                   set.Krok(T(dt), algorithm);  // layout built, force cached
                                 const long before = pointmass_test::AllocationCount().load();
                                 for (auto _ : state) set.Krok(T(dt), algorithm);
                                 g_stepAllocations[Name(who, n)] +=
                                     pointmass_test::AllocationCount().load() - before;
                                 Counters(state, double(set.LiczbaPunktow()),
                                          double(set.LiczbaSprezyn()), BytesPerPointStep(set));
                               })
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
}

/// A peer built on first use and kept for the repetitions of its benchmark.
template <typename Peer>
std::shared_ptr<Peer> SharedPeer(std::size_t n,
                                 const std::function<std::shared_ptr<Peer>()>& build) {
  static std::map<std::size_t, std::shared_ptr<Peer>> peers;
  std::shared_ptr<Peer>& peer = peers[n];
  if (!peer) peer = build();
  return peer;
}

void RegisterPeers(std::size_t n, double dt, bool bullet) {
  const double points = double(n * n * n);
  const double springs =
      double(3 * n * n * (n - 1) + 6 * n * (n - 1) * (n - 1) + 4 * (n - 1) * (n - 1) * (n - 1));
  benchmark::RegisterBenchmark(Name("article_euler-cromer", n).c_str(),
                               [=](benchmark::State& state) {
                                 speed::ArticlePeer& peer = *SharedPeer<speed::ArticlePeer>(n, [n] {
                                   return std::make_shared<speed::ArticlePeer>(Cube<double>(n));
                                 });
                                 for (auto _ : state) peer.Step(dt, Algorytm::EulerCromer);
                                 Counters(state, points, springs, 0);
                               })
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark(
      Name("odeint_symplectic_euler", n).c_str(),
      [=](benchmark::State& state) {
        speed::OdeintPeer& peer = *SharedPeer<speed::OdeintPeer>(n, [n, dt] {
          auto built = std::make_shared<speed::OdeintPeer>(Cube<double>(n));
          built->Start(dt);
          return built;
        });
        for (auto _ : state) peer.Step();
        Counters(state, points, springs, 0);
      })
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  if (!bullet) return;
  benchmark::RegisterBenchmark(Name("bullet_softbody", n).c_str(),
                               [=](benchmark::State& state) {
                                 speed::BulletPeer& peer = *SharedPeer<speed::BulletPeer>(n, [n] {
                                   return std::make_shared<speed::BulletPeer>(Cube<double>(n));
                                 });
                                 for (auto _ : state) peer.Step(dt);
                                 if (!std::isfinite(peer.CentreY()))
                                   state.SkipWithError("Bullet's body blew up");
                                 Counters(state, points, springs, 0);
                               })
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
}

// ---- Summary ---------------------------------------------------------------------------------

struct Target {
  std::string what;
  double figure, needed;
  bool met;
};

std::string Fixed(double x, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, x);
  return buffer;
}
std::string Sci(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3g", x);
  return buffer;
}

/// The 10^7-point check: build 216^3 points, step them on 1 and 2 threads.
struct HugeRun {
  double mib = 0, points = 0, springs = 0, step1 = 0, step2 = 0;  ///< [MiB], counts, [s/step]
  bool finite = false;
};

HugeRun RunHuge(int steps) {
  malloc_trim(0);
  const double before = speed::ResidentMiB();
  Set set = Cube<double>(216);
  HugeRun run;
  run.mib = speed::ResidentMiB() - before;
  run.points = double(set.LiczbaPunktow());
  run.springs = double(set.LiczbaSprezyn());
  const double dt = TimeStep(216);
  set.Krok(dt, Algorytm::EulerCromer);
  auto time = [&] {
    const auto start = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) set.Krok(dt, Algorytm::EulerCromer);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / steps;
  };
  run.step1 = time();
  set.UstawLiczbeWatkow(2);
  run.step2 = time();
  run.finite = set.Diagnoza().stanSkonczony;
  return run;
}

void PrintHuge(const HugeRun& run) {
  std::printf(
      "10^7 points: %.0f points, %.0f springs, %.0f MiB resident, %.2f s/step (1 thread), %.2f "
      "s/step (2), finite: %s\n",
      run.points, run.springs, run.mib, run.step1, run.step2, run.finite ? "yes" : "no");
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines appear as they happen, also in a log
  bool smoke = false, huge = false, hugeOnly = false;
  std::string csvPath, markdownPath;
  std::vector<char*> rest{argv[0]};
  static char repetitions[] = "--benchmark_repetitions=3",
              aggregates[] = "--benchmark_report_aggregates_only=true",
              minTime[] = "--benchmark_min_time=0.3";
  bool smokeFlag = false;
  for (int i = 1; i < argc; ++i) smokeFlag = smokeFlag || std::string(argv[i]) == "--smoke";
  if (!smokeFlag)
    rest.insert(rest.end(), {repetitions, aggregates, minTime});  // flags given later win
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--smoke") {
      smoke = true;
    } else if (a == "--huge") {
      huge = true;
    } else if (a == "--huge-only") {
      huge = hugeOnly = true;
    } else if (a.rfind("--csv=", 0) == 0) {
      csvPath = a.substr(6);
    } else if (a.rfind("--markdown=", 0) == 0) {
      markdownPath = a.substr(11);
    } else {
      rest.push_back(argv[i]);
    }
  }
  const std::vector<std::size_t> sizes =
      smoke ? std::vector<std::size_t>{4, 10, 22} : std::vector<std::size_t>{10, 22, 46, 100};

  if (hugeOnly) {
    const HugeRun run = RunHuge(3);
    PrintHuge(run);
    return run.finite ? 0 : 1;
  }

  // 1. Verification, before any timing.
  for (std::size_t n : sizes) Verify(n);
  const bool verified =
      std::all_of(g_verdicts.begin(), g_verdicts.end(), [](const Verdict& v) { return v.ok; });
  if (!verified) {
    std::printf(
        "VERIFICATION FAILED: a peer or the two-thread run does not reproduce the library; nothing "
        "timed.\n");
    return 1;
  }

  // 2. The bandwidth ceiling.
  const double triad1 = smoke ? 0 : Triad(1), triad2 = smoke ? 0 : Triad(2);
  if (!smoke)
    std::printf("STREAM-like triad: %.1f GB/s on 1 thread, %.1f GB/s on 2\n", triad1 / 1e9,
                triad2 / 1e9);

  // 3. Memory per size (resident growth while building the double set).
  std::map<std::size_t, double> mib;
  std::map<std::size_t, double> springsOf, bytesOf;
  for (std::size_t n : sizes) {
    malloc_trim(0);
    const double before = speed::ResidentMiB();
    {
      const Set set = Cube<double>(n);
      mib[n] = speed::ResidentMiB() - before;
      springsOf[n] = double(set.LiczbaSprezyn());
      bytesOf[n] = BytesPerPointStep(set);
    }
    malloc_trim(0);
  }

  // 4. Timing.
  std::vector<std::string> order;
  for (std::size_t n : sizes) {
    const double dt = TimeStep(n);
    for (Algorytm algorithm : pointmass::AlgorytmyArtykulu)
      RegisterLibrary<double>(n, dt, algorithm, 1);
    for (Algorytm algorithm : pointmass::AlgorytmyArtykulu)
      RegisterLibrary<double>(n, dt, algorithm, 2);
    RegisterLibrary<float>(n, dt, Algorytm::EulerCromer, 1);
    RegisterLibrary<float>(n, dt, Algorytm::EulerCromer, 2);
    RegisterPeers(n, dt, true);
  }
  if (smoke) rest.push_back(const_cast<char*>("--benchmark_min_time=0.001"));
  int restCount = int(rest.size());
  benchmark::Initialize(&restCount, rest.data());
  speed::Capture reporter(g_seconds);
  benchmark::RunSpecifiedBenchmarks(&reporter);

  // 5. 10^7 points.
  HugeRun hugeRun;
  if (huge) {
    hugeRun = RunHuge(5);
    PrintHuge(hugeRun);
  }
  const double hugeBuildMiB = hugeRun.mib, hugeStep = hugeRun.step1, hugeStep2 = hugeRun.step2;
  const double hugePoints = hugeRun.points, hugeSprings = hugeRun.springs;

  // 6. Summary: the table and every target.
  auto seconds = [&](const std::string& who, std::size_t n) {
    const auto it = g_seconds.find(Name(who, n));
    return it == g_seconds.end() ? std::nan("") : it->second;
  };
  std::string table =
      "| n | points | springs | MiB | B/point-step | springs/s EC 1t | pointmass EC 1t | EC 2t | "
      "float EC 1t | float EC 2t | Euler 1t | Verlet 1t | "
      "velocity Verlet 1t | article EC | odeint | Bullet | vs article | vs odeint | vs Bullet | "
      "2t/1t | float/double |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::string csv = "n,points,springs,implementation,seconds_per_step,point_steps_per_second\n";
  std::vector<Target> targets;
  for (std::size_t n : sizes) {
    const double points = double(n * n * n);
    const double lib1 = seconds("pointmass_double_euler-cromer_1t", n);
    const double lib2 = seconds("pointmass_double_euler-cromer_2t", n);
    const double f1 = seconds("pointmass_float_euler-cromer_1t", n);
    const double f2 = seconds("pointmass_float_euler-cromer_2t", n);
    const double article = seconds("article_euler-cromer", n);
    const double odeint = seconds("odeint_symplectic_euler", n);
    const double bullet = seconds("bullet_softbody", n);
    auto rate = [&](double s) { return Sci(points / s); };
    table += "| " + std::to_string(n) + " | " + std::to_string(std::size_t(points)) + " | " +
             std::to_string(std::size_t(springsOf[n])) + " | " + Fixed(mib[n], 0) + " | " +
             Fixed(bytesOf[n], 0) + " | " + Sci(springsOf[n] / lib1) + " | " + rate(lib1) + " | " +
             rate(lib2) + " | " + rate(f1) + " | " + rate(f2) + " | " +
             rate(seconds("pointmass_double_euler_1t", n)) + " | " +
             rate(seconds("pointmass_double_verlet_1t", n)) + " | " +
             rate(seconds("pointmass_double_velocity-verlet_1t", n)) + " | " + rate(article) +
             " | " + rate(odeint) + " | " + rate(bullet) + " | " + Fixed(article / lib1, 1) +
             "x | " + Fixed(odeint / lib1, 1) + "x | " + Fixed(bullet / lib1, 0) + "x | " +
             Fixed(lib1 / lib2, 2) + "x | " + Fixed(lib1 / f1, 2) + "x |\n";
    for (const auto& [name, s] : g_seconds) {
      const std::string suffix = "/n:" + std::to_string(n);
      if (name.size() > suffix.size() &&
          name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
        csv += std::to_string(n) + "," + std::to_string(std::size_t(points)) + "," +
               std::to_string(std::size_t(springsOf[n])) + "," +
               name.substr(0, name.size() - suffix.size()) + "," + Sci(s) + "," + Sci(points / s) +
               "\n";
    }
    const std::string at = " (n = " + std::to_string(n) + ")";
    const double need = n >= 46 ? 5.0 : 2.5;
    if (n == 10 || n >= 46) {
      targets.push_back({"1 thread vs article" + at, article / lib1, need, article / lib1 >= need});
      targets.push_back({"1 thread vs odeint" + at, odeint / lib1, need, odeint / lib1 >= need});
    }
    if (n >= 10)
      targets.push_back({"1 thread vs Bullet" + at, bullet / lib1, 10, bullet / lib1 >= 10});
    if (n >= 22) targets.push_back({"2 threads vs 1" + at, lib1 / lib2, 1.8, lib1 / lib2 >= 1.8});
    if (n == 10)
      targets.push_back({"2 threads no slower than 1 (3% noise band)" + at, lib1 / lib2, 0.97,
                         lib1 / lib2 >= 0.97});
    if (n == 100) {
      const double bytes = bytesOf[n] * points;
      const double ceiling1 = bytes / triad1, ceiling2 = bytes / triad2;
      std::printf(
          "n = 100: the layout moves %.1f MB a step (%.1f B per point-step): bandwidth-bound "
          "ceiling "
          "%.2f ms (1 thread), %.2f ms (2); measured %.2f ms, %.2f ms: %.0f%%, %.0f%% of the "
          "ceiling\n",
          bytes / 1e6, bytes / points, ceiling1 * 1e3, ceiling2 * 1e3, lib1 * 1e3, lib2 * 1e3,
          100 * ceiling1 / lib1, 100 * ceiling2 / lib2);
      targets.push_back({"fraction of the bandwidth ceiling, 1 thread" + at, ceiling1 / lib1, 0.9,
                         ceiling1 / lib1 >= 0.9});
      targets.push_back({"fraction of the bandwidth ceiling, 2 threads" + at, ceiling2 / lib2, 0.8,
                         ceiling2 / lib2 >= 0.8});
      targets.push_back({"float vs double, 1 thread" + at, lib1 / f1, 1.4, lib1 / f1 >= 1.4});
    }
  }
  long stepAllocations = 0;
  for (const auto& [name, count] : g_stepAllocations) stepAllocations += count;
  targets.push_back({"heap allocations inside the timed library steps (all sizes, 1 and 2 threads)",
                     double(stepAllocations), 0, stepAllocations == 0});
  if (huge)
    targets.push_back({"10^7 points fit and step (s/step, 1 thread)", hugeStep, 0,
                       hugeStep > 0 && std::isfinite(hugeStep)});
  targets.push_back({"every peer verified (1e-9) and 2 threads bit-identical", 1, 1, verified});

  std::string summary = "| target | needed | measured | |\n|---|---|---|---|\n";
  bool all = true;
  for (const Target& t : targets) {
    all = all && t.met;
    summary += "| " + t.what + " | " + (t.needed > 0 ? Fixed(t.needed, 2) : std::string("-")) +
               " | " + Fixed(t.figure, 3) + " | " + (t.met ? "met" : "NOT MET") + " |\n";
  }
  std::printf(
      "\nPoint-steps per second (median of the repetitions), Euler-Cromer unless named:\n%s\n",
      table.c_str());
  if (smoke) {
    std::printf("Smoke run: peers verified; token timings, targets not judged.\n");
    benchmark::Shutdown();
    return 0;
  }
  std::printf("Targets:\n%s\n", summary.c_str());
  if (!smoke) {
    std::printf("Bandwidth: triad %.1f GB/s (1 thread), %.1f GB/s (2 threads)\n", triad1 / 1e9,
                triad2 / 1e9);
    if (huge)
      std::printf(
          "10^7 points: %.0f points, %.0f springs, %.0f MiB, %.2f s/step (1 thread), %.2f s/step "
          "(2 threads)\n",
          hugePoints, hugeSprings, hugeBuildMiB, hugeStep, hugeStep2);
  }
  std::printf("%s\n", all ? "ALL TARGETS MET" : "SOME TARGETS NOT MET (see the table)");
  if (!csvPath.empty()) std::ofstream(csvPath) << csv;
  if (!markdownPath.empty()) {
    std::ofstream md(markdownPath);
    md << table << "\n" << summary << "\n";
    if (!smoke) {
      md << "Triad: " << Fixed(triad1 / 1e9, 1) << " GB/s on 1 thread, " << Fixed(triad2 / 1e9, 1)
         << " GB/s on 2.\n";
      if (huge)
        md << "\n10^7 points: " << std::size_t(hugePoints) << " points, "
           << std::size_t(hugeSprings) << " springs, " << Fixed(hugeBuildMiB, 0)
           << " MiB resident, " << Fixed(hugeStep, 2) << " s per step on 1 thread, "
           << Fixed(hugeStep2, 2) << " s on 2.\n";
    }
  }
  benchmark::Shutdown();
  return 0;  // targets are reported, not enforced: the run fails only when verification fails
}
