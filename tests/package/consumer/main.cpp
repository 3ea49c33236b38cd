// The snippet of the core issue and README, compiled unchanged, plus checks of what it computes.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <pointmass/pointmass.hpp>
using namespace pointmass;
using V = Eigen::Vector3d;

int main() {
  // one point mass, the article's TPunktMaterialny
  TPunktMaterialny<double> p(2.0 /*masa [kg]*/, V(0, 10, 0) /*polozenie [m]*/,
                             V(1, 0, 0) /*predkosc [m/s]*/);
  p.PrzygotujRuch(V(0, -2.0 * 9.81, 0) /*sila [N]*/, 0.01 /*krokCzasowy [s]*/, Algorytm::Verlet);
  p.WykonajRuch();
  V r = p.Polozenie();
  V v = p.Predkosc();
  double m = p.Masa();
  std::size_t k = p.NumerKroku();

  // a set joined by damped springs, the article's TZbiorPunktowMaterialnych
  TZbiorPunktowMaterialnych<double> z;
  std::size_t a = z.DodajPunkt(1.0, V(0, 0, 0));  // returns the point's index
  std::size_t b = z.DodajPunkt(1.0, V(1, 0, 0), V(0, 0.5, 0));
  z.DodajSprezyne(a, b, 100.0 /*sztywnosc [N/m]*/,
                  0.5 /*tlumienie [N s/m]*/);  // rest length = current distance
  z.DodajSprezyne(a, b, 100.0, 0.5, 0.8 /*dlugoscSwobodna [m]*/);
  z.UstawGrawitacje(V(0, -9.81, 0));
  z.PrzygotujRuch(
      0.001, Algorytm::EulerCromer);  // forces from one consistent state, next state of every point
  z.WykonajRuch();                    // commit every point
  z.Krok(0.001, Algorytm::VelocityVerlet);  // both phases at once
  z.LiczbaPunktow();
  z.LiczbaSprezyn();
  z.Polozenie(a);
  z.Predkosc(b);
  z.EnergiaKinetyczna();
  z.EnergiaPotencjalna();
  z.EnergiaCalkowita();
  z.Ped();  // Ped = momentum

  TZbiorPunktowMaterialnych<float, 2> goo;  // a 2-D game
  goo.DodajPunkt(1.0f, Eigen::Vector2f(0, 0));

  // Free fall by Verlet is exact: y = 10 - g dt^2 / 2 after one step.
  const bool ok = std::abs(r.y() - (10 - 9.81 * 0.0001 / 2)) < 1e-12 &&
                  std::abs(r.x() - 0.01) < 1e-12 && m == 2.0 && k == 1 && v.x() == 1.0 &&
                  z.NumerKroku() == 2 && z.LiczbaSprezyn() == 2;
  std::printf("consumer: r = (%g, %g, %g), E = %g J: %s\n", r.x(), r.y(), r.z(),
              z.EnergiaCalkowita(), ok ? "ok" : "WRONG");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
