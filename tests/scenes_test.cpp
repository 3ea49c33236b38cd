// The shared scene builders: counts from combinatorics, masses, and rest states that are at rest;
// every bad setting rejected once, by name, before anything is built.
#include <cmath>
#include <limits>
#include <string>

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

// ---- Settings checked up front -------------------------------------------------------------

/// What building with a bad setting did: how often it reported, its first message, and whether
/// the returned set was empty. With exceptions the first report throws (so it is one by
/// construction); under -fno-exceptions a counting handler returns and the builder must neither
/// call it again nor return a part-built set.
struct Rejection {
  int reports = 0;
  std::string message;
  bool empty = false;
};

inline Rejection*& CurrentRejection() {
  static Rejection* current = nullptr;
  return current;
}

template <typename Build>
Rejection Reject(Build build) {
  Rejection r;
#if POINTMASS_HAS_EXCEPTIONS
  try {
    const auto set = build();
    r.empty = set.LiczbaPunktow() == 0 && set.LiczbaSprezyn() == 0;
  } catch (const std::invalid_argument& e) {
    r.reports = 1;
    r.message = e.what();
    r.empty = true;
  }
#else
  CurrentRejection() = &r;
  const ObslugaBledu previous = UstawObslugeBledu([](const char* message) {
    if (CurrentRejection()->reports++ == 0) CurrentRejection()->message = message;
  });
  const auto set = build();
  UstawObslugeBledu(previous);
  CurrentRejection() = nullptr;
  r.empty = set.LiczbaPunktow() == 0 && set.LiczbaSprezyn() == 0;
#endif
  return r;
}

/// EXPECT that building `build` reports once, with a message holding every fragment, and builds
/// nothing.
#define EXPECT_BUILD_REJECTED(build, ...)                                                  \
  do {                                                                                     \
    const Rejection r_ = Reject([&] { return build; });                                    \
    EXPECT_EQ(r_.reports, 1) << #build << " reported " << r_.reports                       \
                             << " times; first: " << r_.message;                           \
    EXPECT_TRUE(r_.empty) << #build << " returned a part-built set";                       \
    for (const char* fragment_ : {__VA_ARGS__})                                            \
      EXPECT_NE(r_.message.find(fragment_), std::string::npos)                             \
          << #build << ": message \"" << r_.message << "\" lacks \"" << fragment_ << "\""; \
  } while (0)

const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

template <typename Change>
sceny::TUstawieniaKostki<double> Cube(Change change) {
  sceny::TUstawieniaKostki<double> u;
  change(u);
  return u;
}
template <typename Change>
sceny::TUstawieniaLiny<double> Rope(Change change) {
  sceny::TUstawieniaLiny<double> u;
  change(u);
  return u;
}
template <typename Change>
sceny::TUstawieniaTkaniny<double> Cloth(Change change) {
  sceny::TUstawieniaTkaniny<double> u;
  change(u);
  return u;
}
template <typename Change>
sceny::TUstawieniaKostkiNadPodloga<double> OverFloor(Change change) {
  sceny::TUstawieniaKostkiNadPodloga<double> u;
  u.kostka.srodek = Eigen::Vector3d(0, 1, 0);
  change(u);
  return u;
}

TEST(Scenes, CubeRejectsEachBadSettingOnceByName) {
  using U = sceny::TUstawieniaKostki<double>;
  // The case: an internal parameter (dlugoscSwobodna) named, 468 reports, half a cube.
  EXPECT_BUILD_REJECTED(sceny::Kostka(Cube([](U& u) { u.bok = -1; })),
                        "pointmass: sceny::Kostka: bok = -1 must be finite and > 0");
  EXPECT_BUILD_REJECTED(sceny::Kostka(Cube([](U& u) { u.bok = 0; })), "sceny::Kostka: bok = 0");
  EXPECT_BUILD_REJECTED(sceny::Kostka(Cube([](U& u) { u.bok = kNan; })),
                        "sceny::Kostka: bok = nan");
  EXPECT_BUILD_REJECTED(sceny::Kostka(Cube([](U& u) { u.bok = kInf; })),
                        "sceny::Kostka: bok = inf");
  // A spacing that does not resolve at the centre's magnitude: all points in one place.
  EXPECT_BUILD_REJECTED(sceny::Kostka(Cube([](U& u) {
                          u.bok = 1e-10;
                          u.srodek = Eigen::Vector3d(1e10, 0, 0);
                        })),
                        "sceny::Kostka: bok = 1e-10", "coinciding", "srodek = (10000000000, 0, 0)");
  EXPECT_BUILD_REJECTED(sceny::Kostka(Cube([](U& u) { u.liczbaNaKrawedz = 1; })),
                        "sceny::Kostka: liczbaNaKrawedz = 1 must be >= 2");
  EXPECT_BUILD_REJECTED(sceny::Kostka(Cube([](U& u) { u.liczbaNaKrawedz = std::size_t(1) << 22; })),
                        "sceny::Kostka: liczbaNaKrawedz = 4194304", "index");
  EXPECT_BUILD_REJECTED(sceny::Kostka(Cube([](U& u) { u.masaCalkowita = 0; })),
                        "sceny::Kostka: masaCalkowita = 0 must be finite and > 0");
  EXPECT_BUILD_REJECTED(sceny::Kostka(Cube([](U& u) { u.masaCalkowita = -1; })),
                        "sceny::Kostka: masaCalkowita = -1");
  EXPECT_BUILD_REJECTED(sceny::Kostka(Cube([](U& u) { u.masaCalkowita = 1e-310; })),
                        "sceny::Kostka: masaCalkowita = ", "shared by 64 points", "1/m");
  EXPECT_BUILD_REJECTED(sceny::Kostka(Cube([](U& u) { u.sztywnosc = -1; })),
                        "sceny::Kostka: sztywnosc = -1 must be finite and >= 0");
  EXPECT_BUILD_REJECTED(sceny::Kostka(Cube([](U& u) { u.sztywnosc = kNan; })),
                        "sceny::Kostka: sztywnosc = nan");
  EXPECT_BUILD_REJECTED(sceny::Kostka(Cube([](U& u) {
                          u.sztywnosc = 1e308;
                          u.bok = 10;
                        })),
                        "sceny::Kostka: sztywnosc = 1e+308", "longest rest length");
  EXPECT_BUILD_REJECTED(sceny::Kostka(Cube([](U& u) { u.zeta = -0.1; })),
                        "sceny::Kostka: zeta = -0.1");
  EXPECT_BUILD_REJECTED(sceny::Kostka(Cube([](U& u) { u.zeta = 1e308; })),
                        "sceny::Kostka: zeta = 1e+308", "damping");
  EXPECT_BUILD_REJECTED(sceny::Kostka(Cube([](U& u) { u.srodek.x() = kNan; })),
                        "sceny::Kostka: srodek = (nan, 0, 0) must be finite");
  EXPECT_BUILD_REJECTED(sceny::Kostka(Cube([](U& u) { u.predkosc.y() = -kInf; })),
                        "sceny::Kostka: predkosc = (0, -inf, 0) must be finite");
  // The scenarios built on the cube name their own call and the cube's setting.
  using F = sceny::TUstawieniaKostkiNadPodloga<double>;
  EXPECT_BUILD_REJECTED(sceny::KostkaNadPodloga(OverFloor([](F& u) { u.kostka.bok = 0; })),
                        "pointmass: sceny::KostkaNadPodloga: kostka: bok = 0");
  EXPECT_BUILD_REJECTED(sceny::KostkaNadPodloga(OverFloor([](F& u) { u.grawitacja.y() = kNan; })),
                        "sceny::KostkaNadPodloga: grawitacja = (0, nan, 0)");
  EXPECT_BUILD_REJECTED(sceny::KostkaNadPodloga(OverFloor([](F& u) { u.oporLiniowy = -1; })),
                        "sceny::KostkaNadPodloga: oporLiniowy = -1");
  EXPECT_BUILD_REJECTED(sceny::KostkaNadPodloga(OverFloor([](F& u) { u.sztywnoscChwytu = -5; })),
                        "sceny::KostkaNadPodloga: sztywnoscChwytu = -5");
  EXPECT_BUILD_REJECTED(sceny::KostkaNadPodloga(OverFloor([](F& u) {
                          u.sztywnoscChwytu = 5;
                          u.tlumienieChwytu = kNan;
                        })),
                        "sceny::KostkaNadPodloga: tlumienieChwytu = nan");
  EXPECT_BUILD_REJECTED(
      sceny::KostkaNadPodloga(OverFloor([](F& u) {
        u.podloga->ksztalt = TPlaszczyzna<double>{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
      })),
      "sceny::KostkaNadPodloga: podloga: |normalna| = 0");
  EXPECT_BUILD_REJECTED(sceny::KostkaNadPodloga(OverFloor([](F& u) { u.podloga->restytucja = 2; })),
                        "sceny::KostkaNadPodloga: podloga: restytucja = 2");
  const U cube;
  EXPECT_BUILD_REJECTED(sceny::WirujacaKostka(Cube([](U& u) { u.bok = 0; }),
                                              Eigen::Vector3d(1, 1, 1), Eigen::Vector3d::Zero()),
                        "pointmass: sceny::WirujacaKostka: bok = 0");
  EXPECT_BUILD_REJECTED(
      sceny::WirujacaKostka(cube, Eigen::Vector3d(1, 0, 1), Eigen::Vector3d::Zero()),
      "sceny::WirujacaKostka: skala = (1, 0, 1) must be finite and > 0");
  EXPECT_BUILD_REJECTED(
      sceny::WirujacaKostka(cube, Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(kNan, 0, 0)),
      "sceny::WirujacaKostka: omega = (nan, 0, 0) must be finite");
  EXPECT_BUILD_REJECTED(
      sceny::WirujacaKostka(Cube([](U& u) { u.bok = 10; }), Eigen::Vector3d(1e308, 1, 1),
                            Eigen::Vector3d::Zero()),
      "sceny::WirujacaKostka: skala = (1e+308, 1, 1)", "finite range");
  EXPECT_BUILD_REJECTED(
      sceny::WirujacaKostka(Cube([](U& u) { u.bok = 10; }), Eigen::Vector3d(1, 1, 1),
                            Eigen::Vector3d(0, 1e308, 0)),
      "sceny::WirujacaKostka: omega = (0, 1e+308, 0)", "velocities");
}

TEST(Scenes, RopeClothAndOscillatorRejectEachBadSettingOnceByName) {
  using R = sceny::TUstawieniaLiny<double>;
  // The case: a zero direction normalised to NaN, then 20 points refused one by one.
  EXPECT_BUILD_REJECTED(sceny::Lina(Rope([](R& u) { u.kierunek = Eigen::Vector3d::Zero(); })),
                        "pointmass: sceny::Lina: kierunek = (0, 0, 0) must be non-zero");
  EXPECT_BUILD_REJECTED(sceny::Lina(Rope([](R& u) { u.kierunek.z() = kInf; })),
                        "sceny::Lina: kierunek = (1, 0, inf) must be finite");
  EXPECT_BUILD_REJECTED(sceny::Lina(Rope([](R& u) { u.liczbaPunktow = 1; })),
                        "sceny::Lina: liczbaPunktow = 1 must be >= 2");
  EXPECT_BUILD_REJECTED(sceny::Lina(Rope([](R& u) { u.dlugosc = 0; })), "sceny::Lina: dlugosc = 0");
  EXPECT_BUILD_REJECTED(sceny::Lina(Rope([](R& u) { u.dlugosc = -2; })),
                        "sceny::Lina: dlugosc = -2");
  EXPECT_BUILD_REJECTED(sceny::Lina(Rope([](R& u) {
                          u.dlugosc = 1e-300;
                          u.poczatek = Eigen::Vector3d(1, 0, 0);
                        })),
                        "sceny::Lina: dlugosc = ", "coinciding", "poczatek = (1, 0, 0)");
  EXPECT_BUILD_REJECTED(sceny::Lina(Rope([](R& u) { u.masaCalkowita = kNan; })),
                        "sceny::Lina: masaCalkowita = nan");
  EXPECT_BUILD_REJECTED(sceny::Lina(Rope([](R& u) { u.sztywnosc = -1; })),
                        "sceny::Lina: sztywnosc = -1");
  EXPECT_BUILD_REJECTED(sceny::Lina(Rope([](R& u) { u.sztywnoscZginania = -1; })),
                        "sceny::Lina: sztywnoscZginania = -1");
  EXPECT_BUILD_REJECTED(sceny::Lina(Rope([](R& u) { u.sztywnoscZginania = kNan; })),
                        "sceny::Lina: sztywnoscZginania = nan");
  EXPECT_BUILD_REJECTED(sceny::Lina(Rope([](R& u) { u.zeta = kInf; })), "sceny::Lina: zeta = inf");
  EXPECT_BUILD_REJECTED(sceny::Lina(Rope([](R& u) { u.poczatek.y() = kNan; })),
                        "sceny::Lina: poczatek = (0, nan, 0)");

  using C = sceny::TUstawieniaTkaniny<double>;
  EXPECT_BUILD_REJECTED(sceny::Tkanina(Cloth([](C& u) { u.liczbaX = 1; })),
                        "pointmass: sceny::Tkanina: liczbaX = 1 must be >= 2");
  EXPECT_BUILD_REJECTED(sceny::Tkanina(Cloth([](C& u) { u.liczbaZ = 0; })),
                        "sceny::Tkanina: liczbaZ = 0 must be >= 2");
  EXPECT_BUILD_REJECTED(sceny::Tkanina(Cloth([](C& u) { u.szerokosc = 0; })),
                        "sceny::Tkanina: szerokosc = 0");
  EXPECT_BUILD_REJECTED(sceny::Tkanina(Cloth([](C& u) { u.glebokosc = -1; })),
                        "sceny::Tkanina: glebokosc = -1");
  EXPECT_BUILD_REJECTED(sceny::Tkanina(Cloth([](C& u) { u.masaCalkowita = -1; })),
                        "sceny::Tkanina: masaCalkowita = -1");
  EXPECT_BUILD_REJECTED(sceny::Tkanina(Cloth([](C& u) { u.sztywnosc = kNan; })),
                        "sceny::Tkanina: sztywnosc = nan");
  EXPECT_BUILD_REJECTED(sceny::Tkanina(Cloth([](C& u) { u.sztywnoscZginania = -kInf; })),
                        "sceny::Tkanina: sztywnoscZginania = -inf");
  EXPECT_BUILD_REJECTED(sceny::Tkanina(Cloth([](C& u) { u.zeta = -1; })),
                        "sceny::Tkanina: zeta = -1");
  EXPECT_BUILD_REJECTED(sceny::Tkanina(Cloth([](C& u) { u.naroznik.z() = kInf; })),
                        "sceny::Tkanina: naroznik = (-0.5, 1, inf)");

  EXPECT_BUILD_REJECTED((sceny::Oscylator<double, 3>(0, 1, Eigen::Vector3d::Zero())),
                        "pointmass: sceny::Oscylator: masa = 0");
  EXPECT_BUILD_REJECTED((sceny::Oscylator<double, 3>(1, -1, Eigen::Vector3d::Zero())),
                        "sceny::Oscylator: sztywnosc = -1");
  EXPECT_BUILD_REJECTED((sceny::Oscylator<double, 3>(1, 1, Eigen::Vector3d(kNan, 0, 0))),
                        "sceny::Oscylator: polozenie = (nan, 0, 0)");
  EXPECT_BUILD_REJECTED(
      (sceny::Oscylator<double, 3>(1, 1, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, kInf))),
      "sceny::Oscylator: predkosc = (0, 0, inf)");
}

TEST(Scenes, EdgeSettingsThatAreValidStillBuild) {
  // Zero stiffness and zero damping are valid materials; so are directions far from unit length,
  // normalised without overflow or underflow.
  sceny::TUstawieniaKostki<double> cube;
  cube.sztywnosc = 0;
  cube.zeta = 0;
  EXPECT_EQ(sceny::Kostka(cube).LiczbaSprezyn(), CubeSprings(4));
  for (const Eigen::Vector3d& direction :
       {Eigen::Vector3d(0, 1e-170, 0), Eigen::Vector3d(0, 1e200, 0), Eigen::Vector3d(0, 3e-320, 0),
        Eigen::Vector3d(1e300, 1e300, 0)}) {
    sceny::TUstawieniaLiny<double> rope;
    rope.kierunek = direction;
    rope.dlugosc = 2;
    const auto lina = sceny::Lina(rope);
    ASSERT_EQ(lina.LiczbaPunktow(), rope.liczbaPunktow) << direction.transpose();
    const Eigen::Vector3d end = 2 * direction.stableNormalized();
    EXPECT_LT((lina.Polozenie(rope.liczbaPunktow - 1) - end).norm(), 1e-14)
        << direction.transpose();
  }
  // In 2-D, in float, a rope along a tiny direction.
  sceny::TUstawieniaLiny<float, 2> flat;
  flat.kierunek = Eigen::Vector2f(0, 1e-30f);
  EXPECT_EQ(sceny::Lina(flat).LiczbaPunktow(), flat.liczbaPunktow);
}

}  // namespace scenes_test
