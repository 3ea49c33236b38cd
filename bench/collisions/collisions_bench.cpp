// Collisions between points (issue 13): a granular pile of N balls in a box, one Google
// Benchmark run.
//
//   pointmass_collisions [--smoke] [benchmark flags]
//
// N = 10^3, 10^4, 10^5, 10^6 balls of radius 5 mm, 1 g each, dropped from a jittered grid of
// spacing 2.05 radii into a box of planes under gravity, settled for 0.05 s, then timed: a velocity
// Verlet step of 0.5 ms with point-point collisions (e = 0.1, mu = 0.3, the default 8 relaxation
// passes) and the box's planes; 10^4 also with one pass, for what the passes cost.
// Before timing, every size must keep the balls inside the box and finite, and each time counts
// the contacts of the step (the pile really collides). Printed after the table: ns a point-step,
// and a point in contact, the ratio of the largest to the smallest, and the 10^5 step time
// against the 10 ms.
// Then 10^4 of them with a ball of 10 radii lying on top (the grid's levels of radius): printed,
// its step against the pile's alone.
// Then the cost of tearing's check (tearing.hpp): a 100 x 100 cloth hanging from its corners,
// a velocity Verlet step of half its stability limit without limits and with a strain limit it
// never reaches; printed: the check's ns a spring.
// --smoke: N = 1000 and 10^4 (the boulder's box), token timings.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <pointmass/pointmass.hpp>
#include <random>
#include <string>
#include <vector>

namespace {

using pointmass::Algorytm;
using Set = pointmass::TZbiorPunktowMaterialnych<double, 3>;
using Vec = Eigen::Vector3d;

constexpr double kRadius = 0.005, kStep = 5e-4;
constexpr std::size_t kPasses = pointmass::TZderzeniaPunktow<double>{}.iteracje;

/// N balls on a jittered grid, in a box whose floor is y = 0 and whose walls hold a square
/// column of the balls.
Set Pile(std::size_t count, std::size_t passes) {
  const std::size_t side = std::size_t(std::ceil(std::cbrt(double(count) / 4)));  // 4 x as tall
  const double spacing = 2.05 * kRadius, width = double(side) * spacing;
  std::mt19937 random(11);
  std::uniform_real_distribution<double> jitter(-0.02 * kRadius, 0.02 * kRadius);
  pointmass::TWiersz<double> mass = pointmass::TWiersz<double>::Constant(Eigen::Index(count), 1e-3);
  Set::Macierz r(3, Eigen::Index(count)), v = Set::Macierz::Zero(3, Eigen::Index(count));
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t x = i % side, z = (i / side) % side, y = i / (side * side);
    r.col(Eigen::Index(i)) = Vec((double(x) + 0.5) * spacing + jitter(random),
                                 (double(y) + 0.5) * spacing + jitter(random),
                                 (double(z) + 0.5) * spacing + jitter(random));
  }
  Set set;
  set.DodajPunkty(mass, r, v);
  for (std::size_t i = 0; i < count; ++i) set.UstawPromien(i, kRadius);
  set.UstawGrawitacje(Vec(0, -9.81, 0));
  for (const auto& [point, normal] :
       {std::pair{Vec(0, 0, 0), Vec(0, 1, 0)}, std::pair{Vec(0, 0, 0), Vec(1, 0, 0)},
        std::pair{Vec(width, 0, 0), Vec(-1, 0, 0)}, std::pair{Vec(0, 0, 0), Vec(0, 0, 1)},
        std::pair{Vec(0, 0, width), Vec(0, 0, -1)}}) {
    pointmass::TZderzacz<double> wall{pointmass::TPlaszczyzna<double>{point, normal}};
    wall.restytucja = 0.1;
    wall.tarcie = 0.3;
    set.DodajZderzacz(wall);
  }
  pointmass::TZderzeniaPunktow<double> collisions;
  collisions.wlaczone = true;
  collisions.restytucja = 0.1;
  collisions.tarcie = 0.3;
  collisions.iteracje = passes;
  set.UstawZderzeniaPunktow(collisions);
  for (int i = 0; i < 100; ++i) set.Krok(kStep, Algorytm::VelocityVerlet);
  return set;
}

/// Inside the box (to a tenth of a radius) and finite.
bool Contained(const Set& set) {
  const Set::Macierz& r = set.Polozenia();
  return set.Diagnoza().stanSkonczony && r.row(1).minCoeff() > 0.9 * kRadius &&
         r.row(0).minCoeff() > 0.9 * kRadius && r.row(2).minCoeff() > 0.9 * kRadius;
}

std::map<std::size_t, double>& NanosecondsAPointStep() {
  static std::map<std::size_t, double> ns;
  return ns;
}
/// Of each size: the points in contact a step, on average.
std::map<std::size_t, double>& ContactsAStep() {
  static std::map<std::size_t, double> contacts;
  return contacts;
}

/// Times the set's steps, after and before checking it stays in its box and finite; counts its
/// contacts a step.
void TimeSteps(benchmark::State& state, Set& set) {
  if (!Contained(set)) {
    state.SkipWithError("the pile left its box or went non-finite");
    return;
  }
  std::size_t contacts = 0;
  for (auto _ : state) {
    set.Krok(kStep, Algorytm::VelocityVerlet);
    contacts += set.LiczbaKontaktow();
  }
  if (!Contained(set)) state.SkipWithError("the pile left its box or went non-finite");
  state.counters["contacts a step"] = double(contacts) / double(state.iterations());
}

void BM_Pile(benchmark::State& state) {
  const std::size_t count = std::size_t(state.range(0));
  Set set = Pile(count, std::size_t(state.range(1)));
  TimeSteps(state, set);
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(count));
}

/// The pile with a ball of 10 radii (and 1000 times the mass) dropped on its top from a radius
/// above at 0.5 m/s, timed from 0.01 s later: the grid must not grow every cell to the big
/// ball's size (levels of radius, detail/point_collision_grid.hpp).
void BM_PileAndBoulder(benchmark::State& state) {
  Set set = Pile(std::size_t(state.range(0)), kPasses);
  double top = 0, width = 0;
  for (Eigen::Index i = 0; i < set.Polozenia().cols(); ++i) {
    top = std::max(top, set.Polozenia()(1, i));
    width = std::max(width, set.Polozenia()(0, i));
  }
  const double radius = 10 * kRadius;
  const std::size_t boulder =
      set.DodajPunkt(1.0, Vec(width / 2, top + radius + kRadius, width / 2), Vec(0, -0.5, 0));
  set.UstawPromien(boulder, radius);
  for (int i = 0; i < 20; ++i) set.Krok(kStep, Algorytm::VelocityVerlet);
  TimeSteps(state, set);
}

std::map<std::string, double>& Milliseconds() {
  static std::map<std::string, double> ms;
  return ms;
}

/// The cloth of the tearing runs, hung for 100 steps; with a strain limit of 10 when tearing is on.
void BM_ClothTearingCheck(benchmark::State& state) {
  pointmass::sceny::TUstawieniaTkaniny<double> cloth;
  cloth.liczbaX = cloth.liczbaZ = 100;
  Set set = pointmass::sceny::Tkanina(cloth);
  set.UstawGrawitacje(Vec(0, -9.81, 0));
  if (state.range(0) == 1) {
    pointmass::TRozrywanie<double> tearing;
    tearing.wydluzenie = 10;
    set.UstawRozrywanie(tearing);
  }
  // Half velocity Verlet's stability limit.
  const double step = set.MaksymalnyStabilnyKrok(Algorytm::VelocityVerlet) / 2;
  for (int i = 0; i < 100; ++i) set.Krok(step, Algorytm::VelocityVerlet);
  const std::size_t springs = set.LiczbaSprezyn();
  for (auto _ : state) set.Krok(step, Algorytm::VelocityVerlet);
  if (set.LiczbaSprezyn() != springs || !set.Diagnoza().stanSkonczony)
    state.SkipWithError("the cloth tore or went non-finite");
  state.counters["springs"] = double(springs);
}

std::map<int, double>& ClothStepNanoseconds() {
  static std::map<int, double> ns;
  return ns;
}

/// Keeps each run's ns a point-step for the summary.
class Summary : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred || run.iterations == 0) continue;
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") continue;
      const double ns =
          run.GetAdjustedRealTime() * 1e9 / benchmark::GetTimeUnitMultiplier(run.time_unit);
      Milliseconds()[run.run_name.str()] = ns * 1e-6;
      if (run.run_name.function_name == "cloth tearing check") {
        ClothStepNanoseconds()[std::stoi(run.run_name.args)] = ns;
        continue;
      }
      if (run.run_name.function_name == "pile and boulder") continue;
      const std::size_t slash = run.run_name.args.find('/');
      const std::size_t count = std::size_t(std::stoull(run.run_name.args.substr(0, slash)));
      if (std::stoull(run.run_name.args.substr(slash + 1)) != kPasses) continue;
      NanosecondsAPointStep()[count] = ns / double(count);
      ContactsAStep()[count] = run.counters.at("contacts a step");
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  bool smoke = false;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--smoke") {
      smoke = true;
    } else {
      rest.push_back(argv[i]);
    }
  }
  static char tokenTime[] = "--benchmark_min_time=0.01";
  if (smoke) rest.push_back(tokenTime);
  auto* bench = benchmark::RegisterBenchmark("pile", BM_Pile)->Unit(benchmark::kMillisecond);
  for (const std::size_t count : smoke ? std::vector<std::size_t>{1000, 10000}
                                       : std::vector<std::size_t>{1000, 10000, 100000, 1000000})
    bench->Args({std::int64_t(count), std::int64_t(kPasses)});
  if (!smoke) bench->Args({10000, 1});
  benchmark::RegisterBenchmark("pile and boulder", BM_PileAndBoulder)
      ->Unit(benchmark::kMillisecond)
      ->Arg(10000);
  benchmark::RegisterBenchmark("cloth tearing check", BM_ClothTearingCheck)
      ->Unit(benchmark::kMillisecond)
      ->Arg(0)
      ->Arg(1);
  int restCount = int(rest.size());
  benchmark::Initialize(&restCount, rest.data());
  Summary summary;
  const std::size_t ran = benchmark::RunSpecifiedBenchmarks(&summary);
  const auto& ns = NanosecondsAPointStep();
  if (ran == 0 || ns.empty()) return 1;
  double lowest = 1e300, highest = 0;
  for (const auto& [count, value] : ns) {
    lowest = std::min(lowest, value);
    highest = std::max(highest, value);
    // The piles settle differently (the taller, the smaller the part in contact): the cost a
    // point in contact tells the method's scaling apart from that.
    const double contacts = ContactsAStep().at(count);
    std::printf(
        "N = %8zu: %7.1f ns a point-step, %7.1f ns a point in contact (%.0f %% in contact)\n",
        count, value, value * double(count) / contacts, 100 * contacts / double(count));
  }
  std::printf("largest / smallest: %.2fx (the issue's bound: 1.5x)\n", highest / lowest);
  if (ns.count(100000))
    std::printf("10^5 points: %.2f ms a step (the issue's bound: 10 ms)\n",
                ns.at(100000) * 1e5 * 1e-6);
  const std::string alone = "pile/10000/8", boulder = "pile and boulder/10000";
  if (Milliseconds().count(alone) && Milliseconds().count(boulder))
    std::printf("with a ball of 10 radii on it: %.2f ms a step, %.2fx the pile alone\n",
                Milliseconds().at(boulder), Milliseconds().at(boulder) / Milliseconds().at(alone));
  const auto& cloth = ClothStepNanoseconds();
  if (cloth.count(0) && cloth.count(1)) {
    Set springs = pointmass::sceny::Tkanina([] {
      pointmass::sceny::TUstawieniaTkaniny<double> c;
      c.liczbaX = c.liczbaZ = 100;
      return c;
    }());
    std::printf("tearing's check: %.2f ns a spring (a step of %.3f ms becomes %.3f ms)\n",
                (cloth.at(1) - cloth.at(0)) / double(springs.LiczbaSprezyn()), cloth.at(0) * 1e-6,
                cloth.at(1) * 1e-6);
  }
  return 0;
}
