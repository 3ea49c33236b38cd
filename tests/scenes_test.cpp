// The shared scene builders: counts from combinatorics, masses, and rest states that are at rest.
#include <cmath>

#include "test_support.hpp"

namespace scenes_test {

using namespace pointmass;

std::size_t CubeSprings(std::size_t n) {
  // Edges 3 n^2 (n-1), face diagonals 2 * 3 n (n-1)^2, body diagonals 4 (n-1)^3.
  return 3 * n * n * (n - 1) + 6 * n * (n - 1) * (n - 1) + 4 * (n - 1) * (n - 1) * (n - 1);
}

TEST(Scenes, CubeHasEveryNeighbourPairOnce) {
  for (std::size_t n : {2u, 3u, 5u, 10u}) {
    sceny::TUstawieniaKostki<double> u;
    u.liczbaNaKrawedz = n;
    const auto cube = sceny::Kostka(u);
    EXPECT_EQ(cube.LiczbaPunktow(), n * n * n);
    EXPECT_EQ(cube.LiczbaSprezyn(), CubeSprings(n));
    EXPECT_NEAR(cube.Masy().sum(), u.masaCalkowita, 1e-12);
  }
  EXPECT_EQ(CubeSprings(10), 10476u);  // the figure the speed issue quotes
}

TEST(Scenes, CubeSpringsAreAtRestAndCritDampingMatchesZeta) {
  sceny::TUstawieniaKostki<double> u;
  u.liczbaNaKrawedz = 4;
  u.zeta = 0.3;
  const auto cube = sceny::Kostka(u);
  EXPECT_NEAR(cube.EnergiaPotencjalnaSprezyn(), 0.0, 1e-20);
  TMacierz<double, 3> forces(3, Eigen::Index(cube.LiczbaPunktow()));
  cube.ObliczSily(cube.Polozenia(), cube.Predkosci(), 0.0, forces);
  EXPECT_LT(forces.norm(), 1e-9);
  const auto spring = cube.Sprezyna(0);
  const double m = cube.Masa(0);
  EXPECT_NEAR(spring.material.tlumienie, 2 * 0.3 * std::sqrt(spring.material.sztywnosc * m / 2),
              1e-12);
  // Lengths: edge, face diagonal and body diagonal of a lattice of spacing 1/3.
  double longest = 0;
  for (std::size_t s = 0; s < cube.LiczbaSprezyn(); ++s)
    longest = std::max(longest, cube.DlugoscSprezyny(s));
  EXPECT_NEAR(longest, std::sqrt(3.0) / 3, 1e-12);
}

TEST(Scenes, RopeAndClothArePinnedAndCounted) {
  sceny::TUstawieniaLiny<double> rope;
  const auto lina = sceny::Lina(rope);
  EXPECT_EQ(lina.LiczbaPunktow(), rope.liczbaPunktow);
  EXPECT_EQ(lina.LiczbaSprezyn(), (rope.liczbaPunktow - 1) + (rope.liczbaPunktow - 2));
  sceny::TUstawieniaTkaniny<double> cloth;
  auto tkanina = sceny::Tkanina(cloth);
  const std::size_t nx = cloth.liczbaX, nz = cloth.liczbaZ;
  EXPECT_EQ(tkanina.LiczbaSprezyn(), nz * (nx - 1) + nx * (nz - 1) + 2 * (nx - 1) * (nz - 1) +
                                         nz * (nx - 2) + nx * (nz - 2));
  // Under gravity the two pinned corners stay put while the free far corner falls.
  tkanina.UstawGrawitacje(Eigen::Vector3d(0, -9.81, 0));
  const Eigen::Vector3d corner = tkanina.Polozenie(0), far = tkanina.Polozenie(nx * nz - 1);
  for (int i = 0; i < 200; ++i) tkanina.Krok(1e-3, Algorytm::VelocityVerlet);
  EXPECT_EQ(tkanina.Polozenie(0), corner);
  EXPECT_LT(tkanina.Polozenie(nx * nz - 1).y(), far.y() - 0.05);
}

TEST(Scenes, OscillatorPeriodIsTwoPiOverOmega) {
  // After one period 2 pi / w the oscillator is back at x0 (to Verlet's phase error).
  const double m = 0.5, k = 8, w = std::sqrt(k / m);
  auto set = sceny::Oscylator<double, 3>(m, k, Eigen::Vector3d(0.3, 0, 0));
  const int n = 10000;
  for (int i = 0; i < n; ++i) set.Krok(2 * M_PI / w / n, Algorytm::VelocityVerlet);
  EXPECT_NEAR(set.Polozenie(0).x(), 0.3, 1e-6);
}

}  // namespace scenes_test
