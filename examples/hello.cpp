// The smallest use of pointmass: a ball thrown on a spring, printed as a trajectory.
#include <cstdio>
#include <pointmass/pointmass.hpp>

int main() {
  using namespace pointmass;
  using V = Eigen::Vector3d;

  TZbiorPunktowMaterialnych<double> zbior;
  const std::size_t hak = zbior.DodajPunkt(1.0, V(0, 2, 0));
  const std::size_t kulka = zbior.DodajPunkt(0.5, V(0.5, 1.5, 0), V(1, 0, 0));
  zbior.PrzypnijPunkt(hak);
  zbior.DodajSprezyne(hak, kulka, 40.0, 0.2);  // k [N/m], c [N s/m]; rest length as placed
  zbior.UstawGrawitacje(V(0, -9.81, 0));

  const double krokCzasowy = 0.001;  // [s]
  std::printf("%6s %9s %9s %9s %11s\n", "t [s]", "x [m]", "y [m]", "z [m]", "E [J]");
  for (int krok = 0; krok <= 2000; ++krok) {
    if (krok % 200 == 0) {
      const V r = zbior.Polozenie(kulka);
      std::printf("%6.2f %9.4f %9.4f %9.4f %11.6f\n", zbior.Czas(), r.x(), r.y(), r.z(),
                  zbior.EnergiaCalkowita());
    }
    zbior.Krok(krokCzasowy, Algorytm::VelocityVerlet);
  }
}
