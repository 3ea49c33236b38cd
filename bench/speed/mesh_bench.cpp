// Speed on the meshes users bring (issue 11), in one Google Benchmark run.
//
//   pointmass_mesh_speed [--smoke] [--markdown=FILE] [benchmark flags]
//
// The meshes, each at n = 10, 22, 46 (n^3 points for the solids, about n^3 for the cloth), double
// precision, Euler-Cromer, dt = MaksymalnyStabilnyKrokBezTlumienia() / 8, loaded by the velocity
// field of the speed benchmark:
//   lattice   - sceny::Kostka, the library's own numbering and 3 materials;
//   coords    - the same points added with DodajPunkty and the springs with DodajSprezyne(a, b, k,
//   c):
//               rest lengths from the coordinates, as a mesh loader computes them;
//   shuffled  - coords with its points and springs in a random order;
//   tets      - a jittered grid split into 6 tetrahedra a cell (Kuhn), springs on the tets' edges;
//   cloth     - a jittered sheet from a triangle list, springs on the triangles' edges;
//   cloud     - n^3 random points kept apart, in no order, springs to every point within a radius
//               (about 26 neighbours each): an unstructured solid.
// Before timing, each mesh's fast sweep must reproduce the reference loop after 20 steps (1e-9 of
// the spread) and two threads the bits of one; otherwise the run fails (exit 1). Also timed:
// adding points one by one with DodajPunkt. --smoke: n = 4, 10, the same checks, token timings.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "bench_support.hpp"
#include "peers.hpp"

namespace {

using pointmass::Algorytm;
using speed::Set;
using speed::Vec;

constexpr double kStiffness = 1000;  // N/m, as sceny::Kostka's default

// ---- The meshes ------------------------------------------------------------------------------

/// The lattice's points and springs added as a loader adds a mesh: point i becomes order[i], the
/// springs come in the order `springOrder`, each with its rest length from the coordinates.
Set FromCoordinates(const Set& lattice, const std::vector<std::size_t>& order,
                    const std::vector<std::size_t>& springOrder) {
  const Eigen::Index n = Eigen::Index(lattice.LiczbaPunktow());
  pointmass::TWiersz<double> m(n);
  Set::Macierz r(3, n), v(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index j = Eigen::Index(order[std::size_t(i)]);
    m(j) = lattice.Masa(std::size_t(i));
    r.col(j) = lattice.Polozenie(std::size_t(i));
    v.col(j) = lattice.Predkosc(std::size_t(i));
  }
  Set set;
  set.DodajPunkty(m, r, v);
  for (std::size_t s : springOrder) {
    const pointmass::TOpisSprezyny<double> d = lattice.Sprezyna(s);
    set.DodajSprezyne(order[d.a], order[d.b], d.material.sztywnosc, d.material.tlumienie);
  }
  set.UstawGrawitacje(lattice.Grawitacja());
  return set;
}

std::vector<std::size_t> Identity(std::size_t n) {
  std::vector<std::size_t> v(n);
  std::iota(v.begin(), v.end(), std::size_t(0));
  return v;
}

std::vector<std::size_t> Shuffled(std::size_t n, unsigned seed) {
  std::vector<std::size_t> v = Identity(n);
  std::shuffle(v.begin(), v.end(), std::mt19937(seed));
  return v;
}

/// Points with jittered positions (a fifth of the spacing) and springs on `edges`, all of the
/// lattice's stiffness and damping, rest lengths from the coordinates; then gravity and the load.
Set FromEdges(const std::vector<Vec>& points, double mass,
              const std::vector<std::pair<std::size_t, std::size_t>>& edges, double damping,
              std::size_t n) {
  Set set;
  Set::Macierz r(3, Eigen::Index(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) r.col(Eigen::Index(i)) = points[i];
  set.DodajPunkty(pointmass::TWiersz<double>::Constant(r.cols(), mass), r,
                  Set::Macierz::Zero(3, r.cols()));
  for (const auto& [a, b] : edges) set.DodajSprezyne(a, b, kStiffness, damping);
  set.UstawGrawitacje(Vec(0, -9.81, 0));
  speed::LoadWithVelocityField<double>(set, n, Vec(1, 2, 3));
  return set;
}

/// A unit cube of n^3 jittered points around (1, 2, 3), 6 tetrahedra a cell sharing its main
/// diagonal (Kuhn's split): the edges from each point to +x, +y, +z, the three face diagonals
/// of +x+y, +x+z, +y+z and the body diagonal.
Set Tetrahedra(std::size_t n, double damping) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  const double h = 1.0 / double(n - 1);
  const auto index = [n](std::size_t i, std::size_t j, std::size_t k) {
    return (i * n + j) * n + k;
  };
  std::vector<Vec> points;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t k = 0; k < n; ++k)
        points.push_back(Vec(1, 2, 3) +
                         h * Vec(double(i) + jitter(random), double(j) + jitter(random),
                                 double(k) + jitter(random)) -
                         Vec::Constant(0.5));
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  const int offsets[7][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0},
                             {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t k = 0; k < n; ++k)
        for (const auto& o : offsets)
          if (i + std::size_t(o[0]) < n && j + std::size_t(o[1]) < n && k + std::size_t(o[2]) < n)
            edges.push_back({index(i, j, k), index(i + std::size_t(o[0]), j + std::size_t(o[1]),
                                                   k + std::size_t(o[2]))});
  return FromEdges(points, 1.0 / double(points.size()), edges, damping, n);
}

/// A jittered square sheet of m x m points (m^2 about n^3) from its triangle list: two triangles a
/// quad, the edges of every triangle once (sorted and made unique, as a loader does).
Set Cloth(std::size_t n, double damping) {
  const std::size_t m = std::size_t(std::lround(std::sqrt(double(n * n * n))));
  std::mt19937 random(11);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  const double h = 1.0 / double(m - 1);
  std::vector<Vec> points;
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = 0; j < m; ++j)
      points.push_back(Vec(1 - 0.5 + h * (double(i) + jitter(random)), 2,
                           3 - 0.5 + h * (double(j) + jitter(random))));
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  const auto edge = [&](std::size_t a, std::size_t b) { edges.push_back(std::minmax(a, b)); };
  for (std::size_t i = 0; i + 1 < m; ++i)
    for (std::size_t j = 0; j + 1 < m; ++j) {
      const std::size_t p00 = i * m + j, p10 = p00 + m, p01 = p00 + 1, p11 = p10 + 1;
      for (const auto& [a, b, c] : {std::array{p00, p10, p11}, std::array{p00, p11, p01}}) {
        edge(a, b);
        edge(b, c);
        edge(c, a);
      }
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return FromEdges(points, 1.0 / double(points.size()), edges, damping, n);
}

/// The cell of coordinate x in [0, 1] on a grid of `cells` a side.
std::size_t CellOf(double x, std::size_t cells) {
  return (std::min)(cells - 1, std::size_t((std::max)(0.0, x) * double(cells)));
}

/// f(j) for each point j listed in the 27 cells of `grid` (cells^3 of them over the unit cube,
/// row by row) around p: the candidates within one cell's size of p.
template <typename F>
void Near(const std::vector<std::vector<std::size_t>>& grid, std::size_t cells, const Vec& p,
          F&& f) {
  const std::size_t cx = CellOf(p.x(), cells), cy = CellOf(p.y(), cells), cz = CellOf(p.z(), cells);
  for (std::size_t x = cx ? cx - 1 : 0; x <= (std::min)(cells - 1, cx + 1); ++x)
    for (std::size_t y = cy ? cy - 1 : 0; y <= (std::min)(cells - 1, cy + 1); ++y)
      for (std::size_t z = cz ? cz - 1 : 0; z <= (std::min)(cells - 1, cz + 1); ++z)
        for (std::size_t j : grid[(x * cells + y) * cells + z]) f(j);
}

/// An unstructured solid: n^3 points at random in the unit cube around (1, 2, 3), none closer
/// than 0.6 of the mean spacing to another (random sequential addition, as a mesher's sampling
/// keeps points apart), in the order they were drawn (no spatial order at all), each joined to
/// every point within the radius that holds 26 neighbours on average: a point-cloud or
/// peridynamics loader's mesh.
Set Cloud(std::size_t n, double damping) {
  const std::size_t count = n * n * n;
  const double spacing = 1.0 / double(n), separation = 0.6 * spacing;
  const double radius = std::cbrt(26.0 * 3.0 / (4.0 * 3.14159265358979323846 * double(count)));
  const std::size_t cells = (std::max)(std::size_t(1), std::size_t(1.0 / radius));
  const auto index = [cells](const Vec& p) {
    return (CellOf(p.x(), cells) * cells + CellOf(p.y(), cells)) * cells + CellOf(p.z(), cells);
  };
  std::mt19937 random(13);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec> points;
  std::vector<std::vector<std::size_t>> grid(cells * cells * cells);
  while (points.size() < count) {
    const Vec p(unit(random), unit(random), unit(random));
    bool apart = true;
    Near(grid, cells, p,
         [&](std::size_t j) { apart = apart && (points[j] - p).norm() >= separation; });
    if (!apart) continue;
    grid[index(p)].push_back(points.size());
    points.push_back(p);
  }
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (std::size_t i = 0; i < count; ++i)
    Near(grid, cells, points[i], [&](std::size_t j) {
      if (j > i && (points[j] - points[i]).norm() < radius) edges.push_back({i, j});
    });
  for (Vec& p : points) p += Vec(1, 2, 3) - Vec::Constant(0.5);
  return FromEdges(points, 1.0 / double(count), edges, damping, n);
}

const std::vector<std::string> kMeshes = {"lattice", "coords", "shuffled",
                                          "tets",    "cloth",  "cloud"};

Set Build(const std::string& mesh, std::size_t n) {
  Set lattice = speed::Cube<double>(n);
  const double damping = lattice.Sprezyna(0).material.tlumienie;
  if (mesh == "lattice") return lattice;
  if (mesh == "coords")
    return FromCoordinates(lattice, Identity(lattice.LiczbaPunktow()),
                           Identity(lattice.LiczbaSprezyn()));
  if (mesh == "shuffled")
    return FromCoordinates(lattice, Shuffled(lattice.LiczbaPunktow(), 3),
                           Shuffled(lattice.LiczbaSprezyn(), 5));
  if (mesh == "tets") return Tetrahedra(n, damping);
  if (mesh == "cloud") return Cloud(n, damping);
  return Cloth(n, damping);
}

/// An eighth of the undamped bound: at a quarter the cloud at n = 46 turns to NaN within 400
/// steps under the velocity field (the reference loop too); the bound is the linearisation's,
/// and the field compresses some of its springs far (stability.hpp).
double TimeStepOf(const Set& set) { return set.MaksymalnyStabilnyKrokBezTlumienia() / 8; }

// ---- Verification ----------------------------------------------------------------------------

bool g_verified = true;

bool SameBits(const Set& a, const Set& b) {
  return std::memcmp(a.Polozenia().data(), b.Polozenia().data(),
                     sizeof(double) * std::size_t(a.Polozenia().size())) == 0 &&
         std::memcmp(a.Predkosci().data(), b.Predkosci().data(),
                     sizeof(double) * std::size_t(a.Predkosci().size())) == 0;
}

/// The fast sweep against the reference loop, two threads against one, after 20 steps.
void Verify(const std::string& mesh, std::size_t n, const Set& built) {
  Set fast = built, reference = built, two = built;
  reference.UstawPrzemiatanieReferencyjne(true);
  two.UstawLiczbeWatkow(2);
  const double dt = TimeStepOf(built);
  for (int s = 0; s < 20; ++s) {
    fast.Krok(dt, Algorytm::EulerCromer);
    reference.Krok(dt, Algorytm::EulerCromer);
    two.Krok(dt, Algorytm::EulerCromer);
  }
  const Set::Macierz centred = fast.Polozenia().colwise() - fast.Polozenia().rowwise().mean();
  const double spread = std::sqrt(centred.squaredNorm() / double(fast.LiczbaPunktow()));
  const double error = (fast.Polozenia() - reference.Polozenia()).cwiseAbs().maxCoeff() / spread;
  const bool ok = error <= 1e-9 && SameBits(fast, two) && fast.Diagnoza().stanSkonczony;
  std::printf("verify %-9s n=%-3zu reference loop %.1e of the spread, 2 threads %s  %s\n",
              mesh.c_str(), n, error, SameBits(fast, two) ? "same bits" : "DIFFERENT BITS",
              ok ? "ok" : "FAILED");
  g_verified = g_verified && ok;
}

// ---- Benchmarks ------------------------------------------------------------------------------

std::map<std::string, double> g_seconds;

struct MeshInfo {
  std::size_t points = 0, springs = 0, inBands = 0, layoutBytes = 0;
  double buildSeconds = 0, buildMiB = 0;
};
std::map<std::string, MeshInfo> g_info;

std::string Name(const std::string& who, const std::string& mesh, std::size_t n) {
  return who + "/" + mesh + "/n:" + std::to_string(n);
}

/// Each mesh once per size, built on first use and shared by its benchmarks.
std::shared_ptr<Set> Shared(const std::string& mesh, std::size_t n) {
  static std::map<std::string, std::shared_ptr<Set>> sets;
  std::shared_ptr<Set>& set = sets[Name("", mesh, n)];
  if (!set) set = std::make_shared<Set>(Build(mesh, n));
  return set;
}

void RegisterMesh(const std::string& mesh, std::size_t n, bool peers) {
  for (int threads : {1, 2})
    benchmark::RegisterBenchmark(
        Name("pointmass_" + std::to_string(threads) + "t", mesh, n).c_str(),
        [=](benchmark::State& state) {
          Set& set = *Shared(mesh, n);
          set.UstawLiczbeWatkow(std::size_t(threads));
          const double dt = TimeStepOf(set);
          set.Krok(dt, Algorytm::EulerCromer);  // the layout is built
          for (auto _ : state) set.Krok(dt, Algorytm::EulerCromer);
          state.counters["springs/s"] = benchmark::Counter(
              double(set.LiczbaSprezyn()), benchmark::Counter::kIsIterationInvariantRate);
        })
        ->Unit(benchmark::kMicrosecond)
        ->UseRealTime();
  if (!peers) return;
  benchmark::RegisterBenchmark(Name("article", mesh, n).c_str(),
                               [=](benchmark::State& state) {
                                 const Set& set = *Shared(mesh, n);
                                 speed::ArticlePeer peer(set);
                                 const double dt = TimeStepOf(set);
                                 for (auto _ : state) peer.Step(dt, Algorytm::EulerCromer);
                               })
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark(Name("odeint", mesh, n).c_str(),
                               [=](benchmark::State& state) {
                                 const Set& set = *Shared(mesh, n);
                                 speed::OdeintPeer peer(set);
                                 peer.Start(TimeStepOf(set));
                                 for (auto _ : state) peer.Step();
                               })
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
}

/// A velocity Verlet step alone, and after moving one point (a game's drag, every frame): the
/// edit keeps the step's force F(t) up to date at the cost of the point's springs, so the pair
/// should cost one step and a little.
void RegisterEdit(std::size_t n) {
  for (const bool edit : {false, true})
    benchmark::RegisterBenchmark(
        Name(edit ? "edit_and_step" : "step_velocity-verlet", "lattice", n).c_str(),
        [=](benchmark::State& state) {
          Set& set = *Shared("lattice", n);
          const double dt = TimeStepOf(set);
          set.UstawLiczbeWatkow(1);
          set.Krok(dt, Algorytm::VelocityVerlet);
          const std::size_t i = set.LiczbaPunktow() / 2;
          for (auto _ : state) {
            if (edit) set.UstawPolozenie(i, set.Polozenie(i) + Vec(1e-4, 0, 0));
            set.Krok(dt, Algorytm::VelocityVerlet);
          }
        })
        ->Unit(benchmark::kMicrosecond)
        ->UseRealTime();
}

/// Seconds to add `count` points one by one with DodajPunkt.
double PointsOneByOne(std::size_t count) {
  const auto start = std::chrono::steady_clock::now();
  Set set;
  for (std::size_t i = 0; i < count; ++i) set.DodajPunkt(1.0, Vec(double(i), 0, 0));
  benchmark::DoNotOptimize(set.Polozenia().data());  // the first read merges them: timed too
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string Fixed(double x, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, x);
  return buffer;
}

/// A peer's ratio, empty where the peer did not run (n = 46).
std::string Ratio(double x) { return std::isnan(x) ? "" : Fixed(x, 1) + "x"; }

/// Issue 11's targets, each met or not in this run: a mesh's ns a spring against the lattice's
/// (1.3x for the lattice from coordinates and the shuffled one, 1.5x for the irregular meshes)
/// on one thread and two at every size, against the article's design and Odeint (2.5x, one
/// thread, where they ran), two threads against one from n = 22 (1.85x), the edit (5 % of a
/// step) and 10^6 points added one by one (2 s). A row holds the worst case over the sizes.
template <typename Ns>
std::string Targets(const std::vector<std::size_t>& sizes, const Ns& ns,
                    const std::map<std::size_t, double>& editCost,
                    const std::vector<std::pair<std::size_t, double>>& building) {
  std::string out = "| target | needed | worst measured | at n | |\n|---|---|---|---|---|\n";
  const auto row = [&](const std::string& what, double needed, double worst, std::size_t at,
                       bool atMost) {
    const bool met = atMost ? worst <= needed : worst >= needed;
    out += "| " + what + " | " + (atMost ? "<= " : ">= ") + Fixed(needed, 2) + " | " +
           Fixed(worst, 2) + " | " + std::to_string(at) + " | " + (met ? "met" : "NOT MET") +
           " |\n";
  };
  for (const std::string& mesh : kMeshes) {
    if (mesh == "lattice") continue;
    const double needed = mesh == "coords" || mesh == "shuffled" ? 1.3 : 1.5;
    for (const std::string threads : {"1t", "2t"}) {
      double worst = 0;
      std::size_t at = 0;
      for (std::size_t n : sizes) {
        const double x =
            ns("pointmass_" + threads, mesh, n) / ns("pointmass_" + threads, "lattice", n);
        if (x > worst) std::tie(worst, at) = std::pair(x, n);
      }
      row(mesh + " / lattice, ns a spring, " + threads, needed, worst, at, true);
    }
  }
  for (const std::string& mesh : kMeshes) {
    if (mesh == "lattice") continue;
    double worst = INFINITY;
    std::size_t at = 0;
    for (std::size_t n : sizes)
      for (const std::string peer : {"article", "odeint"}) {
        const double x = ns(peer, mesh, n) / ns("pointmass_1t", mesh, n);
        if (!std::isnan(x) && x < worst) std::tie(worst, at) = std::pair(x, n);
      }
    if (at != 0) row(mesh + ": article's design and Odeint / pointmass, 1t", 2.5, worst, at, false);
  }
  for (const std::string& mesh : kMeshes) {
    double worst = INFINITY;
    std::size_t at = 0;
    for (std::size_t n : sizes) {
      const double x = ns("pointmass_1t", mesh, n) / ns("pointmass_2t", mesh, n);
      if (n >= 22 && x < worst) std::tie(worst, at) = std::pair(x, n);
    }
    if (at != 0) row(mesh + ": 2 threads / 1 thread", 1.85, worst, at, false);
  }
  double worstEdit = -INFINITY;
  std::size_t editAt = 0;
  for (const auto& [n, cost] : editCost)
    if (cost > worstEdit) std::tie(worstEdit, editAt) = std::pair(cost, n);
  row("a one-point edit, fraction of a velocity Verlet step", 0.05, worstEdit, editAt, true);
  const auto& [most, seconds] = building.back();
  if (most == 1000000) row("10^6 points added one by one, s", 2, seconds, 0, true);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  bool smoke = false;
  std::string markdownPath;
  std::vector<char*> rest{argv[0]};
  static char repetitions[] = "--benchmark_repetitions=3",
              aggregates[] = "--benchmark_report_aggregates_only=true",
              minTime[] = "--benchmark_min_time=0.3", tokenTime[] = "--benchmark_min_time=0.001";
  for (int i = 1; i < argc; ++i) smoke = smoke || std::string(argv[i]) == "--smoke";
  if (!smoke) rest.insert(rest.end(), {repetitions, aggregates, minTime});
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--markdown=", 0) == 0) {
      markdownPath = a.substr(11);
    } else if (a != "--smoke") {
      rest.push_back(argv[i]);
    }
  }
  if (smoke) rest.push_back(tokenTime);
  const std::vector<std::size_t> sizes =
      smoke ? std::vector<std::size_t>{4, 10} : std::vector<std::size_t>{10, 22, 46};

  // 1. Build each mesh (timed, with its resident memory) and verify it before any timing.
  for (std::size_t n : sizes)
    for (const std::string& mesh : kMeshes) {
      const double before = speed::ResidentMiB();
      const auto start = std::chrono::steady_clock::now();
      const Set& set = *Shared(mesh, n);
      MeshInfo& info = g_info[Name("", mesh, n)];
      info.buildSeconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      info.buildMiB = speed::ResidentMiB() - before;
      const pointmass::TUkladSprezyn layout = set.UkladSprezyn();
      info.points = set.LiczbaPunktow();
      info.springs = set.LiczbaSprezyn();
      info.inBands = layout.sprezynyWPasmach;
      info.layoutBytes = layout.bajtySprezyn;
      Verify(mesh, n, set);
    }
  if (!g_verified) {
    std::printf("VERIFICATION FAILED: a mesh's sweep does not reproduce the reference loop.\n");
    return 1;
  }

  // 2. Timing.
  for (std::size_t n : sizes) {
    for (const std::string& mesh : kMeshes) RegisterMesh(mesh, n, n <= 22);
    RegisterEdit(n);
  }
  int restCount = int(rest.size());
  benchmark::Initialize(&restCount, rest.data());
  speed::Capture reporter(g_seconds);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  bool finite = true;
  for (std::size_t n : sizes)
    for (const std::string& mesh : kMeshes)
      if (!Shared(mesh, n)->Diagnoza().stanSkonczony) {
        std::printf("NOT FINITE: %s at n = %zu after its timed steps\n", mesh.c_str(), n);
        finite = false;
      }
  std::vector<std::pair<std::size_t, double>> building;
  for (std::size_t count : smoke ? std::vector<std::size_t>{1000}
                                 : std::vector<std::size_t>{1000, 10000, 100000, 1000000})
    building.push_back({count, PointsOneByOne(count)});

  // 3. The table: ns per spring a step, and the ratios the issue sets targets on.
  const auto ns = [&](const std::string& who, const std::string& mesh, std::size_t n) {
    const auto it = g_seconds.find(Name(who, mesh, n));
    const auto info = g_info.find(Name("", mesh, n));
    return it == g_seconds.end() ? std::nan("") : it->second * 1e9 / double(info->second.springs);
  };
  std::string table =
      "| mesh | n | points | springs | in bands | layout B/spring | build s | build MiB | "
      "ns/spring "
      "1t | 2t | vs lattice 1t | vs lattice 2t | 2t/1t | vs article | vs odeint |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t n : sizes)
    for (const std::string& mesh : kMeshes) {
      const MeshInfo& info = g_info[Name("", mesh, n)];
      const double one = ns("pointmass_1t", mesh, n), two = ns("pointmass_2t", mesh, n);
      table += "| " + mesh + " | " + std::to_string(n) + " | " + std::to_string(info.points) +
               " | " + std::to_string(info.springs) + " | " +
               Fixed(100.0 * double(info.inBands) / double(info.springs), 0) + "% | " +
               Fixed(double(info.layoutBytes) / double(info.springs), 1) + " | " +
               Fixed(info.buildSeconds, 2) + " | " + Fixed(info.buildMiB, 0) + " | " +
               Fixed(one, 2) + " | " + Fixed(two, 2) + " | " +
               Fixed(one / ns("pointmass_1t", "lattice", n), 2) + "x | " +
               Fixed(two / ns("pointmass_2t", "lattice", n), 2) + "x | " + Fixed(one / two, 2) +
               "x | " + Ratio(ns("article", mesh, n) / one) + " | " +
               Ratio(ns("odeint", mesh, n) / one) + " |\n";
    }
  std::string edits =
      "| n | velocity Verlet step [us] | one-point edit and the step [us] | edit's cost |\n"
      "|---|---|---|---|\n";
  std::map<std::size_t, double> editCost;
  for (std::size_t n : sizes) {
    const double step = g_seconds[Name("step_velocity-verlet", "lattice", n)];
    const double both = g_seconds[Name("edit_and_step", "lattice", n)];
    editCost[n] = (both - step) / step;
    edits += "| " + std::to_string(n) + " | " + Fixed(step * 1e6, 1) + " | " +
             Fixed(both * 1e6, 1) + " | " + Fixed(100 * editCost[n], 1) + "% of a step |\n";
  }
  std::string build = "| points added one by one | seconds |\n|---|---|\n";
  for (const auto& [count, seconds] : building)
    build += "| " + std::to_string(count) + " | " + Fixed(seconds, 4) + " |\n";
  const std::string summary = Targets(sizes, ns, editCost, building);
  std::printf("\nEuler-Cromer, double, median of the repetitions:\n%s\n%s\n%s\n%s\n", table.c_str(),
              edits.c_str(), build.c_str(), summary.c_str());
  if (!markdownPath.empty())
    std::ofstream(markdownPath) << table << "\n" << edits << "\n" << build << "\n" << summary;
  benchmark::Shutdown();
  return finite ? 0 : 1;
}
