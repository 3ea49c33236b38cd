// The smallest use of pointmass: a ball thrown on a spring, printed as a trajectory.
#include <cstdio>
#include <pointmass/pointmass.hpp>

int main() {
  using namespace pointmass;
  using V = Eigen::Vector3d;

  TZbiorPunktowMaterialnych<double> set;
  const std::size_t hook = set.DodajPunkt(1.0, V(0, 2, 0));
  const std::size_t ball = set.DodajPunkt(0.5, V(0.5, 1.5, 0), V(1, 0, 0));
  set.PrzypnijPunkt(hook);
  set.DodajSprezyne(hook, ball, 40.0, 0.2);  // k [N/m], c [N s/m]; rest length as placed
  set.UstawGrawitacje(V(0, -9.81, 0));

  const double dt = 0.001;  // [s]
  std::printf("%6s %9s %9s %9s %11s\n", "t [s]", "x [m]", "y [m]", "z [m]", "E [J]");
  for (int step = 0; step <= 2000; ++step) {
    if (step % 200 == 0) {
      const V r = set.Polozenie(ball);
      std::printf("%6.2f %9.4f %9.4f %9.4f %11.6f\n", set.Czas(), r.x(), r.y(), r.z(),
                  set.EnergiaCalkowita());
    }
    set.Krok(dt, Algorytm::VelocityVerlet);
  }
}
