// The scene of the determinism mode's promise (docs/determinism.md): the jelly cube falling onto a
// floor, spinning, grabbed by its top corner and under drag (big enough to step on two threads),
// a rope hanging from its pinned first point with its last point on a path, in a wind and
// anchored at its middle, and a pile of balls colliding in a box, in double and in float (implicit
// Euler's multigrid on the cube, block Jacobi on the rope). Each algorithm runs 1000 steps
// (implicit Euler, a linear solve a step, 100) from the built scene; the program prints the state's
// SkrotStanu() after building and after the steps, one line each. scripts/determinism.sh builds it
// with several flag sets and compares the lines. Exit 1 when two threads do not give one thread's
// hash, or a state is not finite (its hash would then say little).
#include <cinttypes>
#include <cstdio>
#include <pointmass/pointmass.hpp>
#include <string>
#include <utility>

namespace {

using pointmass::Algorytm;
template <typename T>
using Set = pointmass::TZbiorPunktowMaterialnych<T, 3>;
template <typename T>
using Vec = pointmass::TWektor<T, 3>;

constexpr int kSteps = 1000;

template <typename T>
Set<T> Cube() {
  pointmass::sceny::TUstawieniaKostkiNadPodloga<T> u;
  u.kostka.liczbaNaKrawedz = 14;  // 2744 points, 30 628 springs: stepped on every thread
  u.kostka.srodek = Vec<T>(T(0.1), T(0.5005), T(-0.2));  // its lowest layer 0.5 mm above the floor
  u.kostka.predkosc = Vec<T>(T(0.3), T(-1), T(0.2));
  u.oporLiniowy = T(0.01);
  u.sztywnoscChwytu = T(300);
  u.tlumienieChwytu = T(3);
  Set<T> set = pointmass::sceny::KostkaNadPodloga(u);
  // A spin on top, v += w x (r - centre), so that every spring works from the first step.
  const Vec<T> omega(T(2), T(-3), T(5));
  for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i)
    set.UstawPredkosc(i, Vec<T>(set.Predkosc(i) + omega.cross(set.Polozenie(i) - u.kostka.srodek)));
  // Implicit Euler preconditioned by the multigrid V-cycle here, by block Jacobi on the rope.
  pointmass::TUstawieniaNiejawnegoEulera<T> niejawny;
  niejawny.wielosiatkaOd = 0;
  set.UstawNiejawnyEuler(niejawny);
  return set;
}

template <typename T>
Set<T> Rope() {
  pointmass::sceny::TUstawieniaLiny<T, 3> u;
  u.liczbaPunktow = 40;
  u.poczatek = Vec<T>(T(0), T(1), T(0));
  Set<T> set = pointmass::sceny::Lina(u);
  set.UstawGrawitacje(Vec<T>(T(0), T(-9.81), T(0)));
  // A uniform wind and an anchor at the middle: the rest of the library's forces.
  pointmass::TWiatr<T, 3> wind;
  wind.wspolczynnik = T(0.002);
  wind.predkosc = Vec<T>(T(1), T(0), T(-2));
  set.UstawSile(wind);
  set.DodajKotwice(u.liczbaPunktow / 2, T(5), Vec<T>(T(0.5), T(0.8), T(0.1)));
  // The last point carried along a straight line at constant speed: +, * only (a path with
  // std::sin would bring in the C library, which the mode does not cover).
  const Vec<T> end = set.Polozenie(set.LiczbaPunktow() - 1);
  set.PrzypnijPunkt(set.LiczbaPunktow() - 1,
                    [end](T t) { return Vec<T>(end + t * Vec<T>(T(-0.4), T(0.1), T(0.3))); });
  return set;
}

/// 200 balls of 2 cm dropped in a box onto each other: collisions between points (their passes
/// and warm start) and the box's planes, with friction.
template <typename T>
Set<T> Pile() {
  Set<T> set;
  for (int i = 0; i < 200; ++i) {
    const int x = i % 5, z = (i / 5) % 5, y = i / 25;
    const Vec<T> r(T(0.0205) * T(2 * x + 1) + T(0.0001) * T(y % 3), T(0.021) * T(2 * y + 1),
                   T(0.0205) * T(2 * z + 1) - T(0.0001) * T(x % 2));
    set.UstawPromien(set.DodajPunkt(T(0.01), r, Vec<T>(T(0.01) * T(z - 2), T(0), T(0))), T(0.02));
  }
  const T width = T(0.21);
  for (const auto& [point, normal] :
       {std::pair{Vec<T>(0, 0, 0), Vec<T>(0, 1, 0)}, std::pair{Vec<T>(0, 0, 0), Vec<T>(1, 0, 0)},
        std::pair{Vec<T>(width, 0, 0), Vec<T>(-1, 0, 0)},
        std::pair{Vec<T>(0, 0, 0), Vec<T>(0, 0, 1)},
        std::pair{Vec<T>(0, 0, width), Vec<T>(0, 0, -1)}})
    set.DodajZderzacz({pointmass::TPlaszczyzna<T, 3>{point, normal}});
  set.UstawGrawitacje(Vec<T>(T(0), T(-9.81), T(0)));
  pointmass::TZderzeniaPunktow<T> collisions;
  collisions.wlaczone = true;
  set.UstawZderzeniaPunktow(collisions);
  return set;
}

/// Euler gains energy at every dt: it runs at a fiftieth of the Gershgorin limit (where the
/// springs' damping still wins), the others at a quarter.
template <typename T>
T TimeStep(const Set<T>& set, Algorytm algorithm) {
  if (set.LiczbaSprezyn() == 0) return T(5e-4);  // the pile: no spring, the collisions' step
  return set.MaksymalnyStabilnyKrokBezTlumienia() *
         (algorithm == Algorytm::Euler ? T(0.02) : T(0.25));
}

template <typename T>
bool Run(const char* name, const Set<T>& scene) {
  const char* scalar = sizeof(T) == 4 ? "float" : "double";
  std::printf("%-5s %-6s %-16s %-4s %016" PRIx64 "\n", name, scalar, "built", "0",
              scene.SkrotStanu());
  bool ok = true;
  for (Algorytm algorithm : pointmass::WszystkieAlgorytmy) {
    const T dt = TimeStep(scene, algorithm);
    // Implicit Euler solves a linear system a step: a tenth of the steps keeps the script short.
    const int steps = algorithm == Algorytm::NiejawnyEuler ? kSteps / 10 : kSteps;
    std::uint64_t hashes[2] = {0, 0};
    for (std::size_t threads : {1, 2}) {
      Set<T> set = scene;
      set.UstawLiczbeWatkow(threads);
      for (int s = 0; s < steps; ++s) set.Krok(dt, algorithm);
      hashes[threads - 1] = set.SkrotStanu();
      if (!set.Diagnoza().stanSkonczony) {
        std::printf("%s %s %s: the state is not finite after %d steps\n", name, scalar,
                    std::string(pointmass::NazwaAlgorytmu(algorithm)).c_str(), steps);
        ok = false;
      }
    }
    std::printf("%-5s %-6s %-16s %-4d %016" PRIx64 "\n", name, scalar,
                std::string(pointmass::NazwaAlgorytmu(algorithm)).c_str(), steps, hashes[0]);
    if (hashes[0] != hashes[1]) {
      std::printf("%s %s %s: 2 threads give %016" PRIx64 ", 1 thread %016" PRIx64 "\n", name,
                  scalar, std::string(pointmass::NazwaAlgorytmu(algorithm)).c_str(), hashes[1],
                  hashes[0]);
      ok = false;
    }
  }
  return ok;
}

}  // namespace

int main() {
#ifdef POINTMASS_DETERMINISTIC
  std::printf("# POINTMASS_DETERMINISTIC on\n");
#else
  std::printf("# POINTMASS_DETERMINISTIC off\n");
#endif
  bool ok = Run("cube", Cube<double>());
  ok = Run("cube", Cube<float>()) && ok;
  ok = Run("rope", Rope<double>()) && ok;
  ok = Run("rope", Rope<float>()) && ok;
  ok = Run("pile", Pile<double>()) && ok;
  ok = Run("pile", Pile<float>()) && ok;
  return ok ? 0 : 1;
}
