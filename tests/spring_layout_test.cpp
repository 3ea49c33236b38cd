// The sweep's spring layout (detail/spring_layout.hpp: bands of SIMD packets plus a gathered
// list) and its kernel (detail/spring_sweep.hpp) compute the forces of the obvious loop over the
// springs, for lattices, irregular networks, duplicate springs and more than 256 materials.
// Their bit-identity on any number of threads is in determinism_test.cpp.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <random>
#include <string>

#include "test_support.hpp"

namespace spring_layout_test {

using pointmass_test::Set;
using pointmass_test::Vector;

template <typename T>
class SpringLayoutTest : public ::testing::Test {};
TYPED_TEST_SUITE(SpringLayoutTest, pointmass_test::Scalars);

template <typename T>
Set<T> Cube(std::size_t n) {
  pointmass::sceny::TUstawieniaKostki<T> settings;
  settings.liczbaNaKrawedz = n;
  Set<T> set = pointmass::sceny::Kostka(settings);
  set.UstawGrawitacje(Vector<T>(T(0), T(-9.81), T(0)));
  return set;
}

/// Points scattered in a unit box, each joined to `springsPerPoint` random others: no structure
/// for bands to find.
template <typename T>
Set<T> RandomNetwork(std::size_t points, std::size_t springsPerPoint, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Set<T> set;
  for (std::size_t i = 0; i < points; ++i)
    set.DodajPunkt(T(0.01), Vector<T>(T(unit(random)), T(unit(random)), T(unit(random))));
  std::uniform_int_distribution<std::size_t> pick(0, points - 1);
  for (std::size_t i = 0; i < points; ++i)
    for (std::size_t s = 0; s < springsPerPoint; ++s) {
      std::size_t j = pick(random);
      if (j == i) j = (i + 1) % points;
      set.DodajSprezyne(i, j, T(100 + 10 * unit(random)), T(0.1));
    }
  set.UstawGrawitacje(Vector<T>(T(0), T(-9.81), T(0)));
  return set;
}

/// Gravity plus every spring through spring.hpp's SilaSprezyny, compared with ObliczSily at a
/// stretched and spinning state, to the rounding of k L on a point.
template <typename T>
void ExpectPlainForces(const Set<T>& original) {
  Set<T> set = original;
  set.UlozSprezyny();  // the fast sweep from here on (the reference loop before a layout exists)
  typename Set<T>::Macierz r = set.Polozenia() * T(1.05), v = set.Polozenia();
  v.row(0).swap(v.row(1));
  typename Set<T>::Macierz sila, plain;
  set.ObliczSily(r, v, T(0), sila);
  plain = set.Grawitacja() * set.Masy().matrix();
  T rounding = T(0);
  for (std::size_t s = 0; s < set.LiczbaSprezyn(); ++s) {
    const pointmass::TOpisSprezyny<T> d = set.Sprezyna(s);
    const Vector<T> f = pointmass::SilaSprezyny(Vector<T>(r.col(d.b) - r.col(d.a)),
                                                Vector<T>(v.col(d.b) - v.col(d.a)), d.material);
    plain.col(d.a) += f;
    plain.col(d.b) -= f;
    rounding = std::max(rounding, d.material.sztywnosc * d.material.dlugoscSwobodna);
  }
  const T tolerance = T(26 * 16) * std::numeric_limits<T>::epsilon() * rounding;
  EXPECT_LE((sila - plain).cwiseAbs().maxCoeff(), tolerance);
  EXPECT_GT(plain.cwiseAbs().maxCoeff(), T(1000) * tolerance);  // the forces are far above it
}

TYPED_TEST(SpringLayoutTest, ALatticeIsAlmostAllBands) {
  const Set<TypeParam> cube = Cube<TypeParam>(10);
  const pointmass::TUkladSprezyn layout = cube.UkladSprezyn();
  EXPECT_EQ(layout.sprezynyWPasmach + layout.sprezynyPozostale, cube.LiczbaSprezyn());
  // Only packets that would read past the last point leave the bands: within n^2 + n + 1 + 8 of it.
  EXPECT_GE(double(layout.sprezynyWPasmach), 0.9 * double(cube.LiczbaSprezyn()));
  EXPECT_LE(layout.pasma, 13 * ((cube.LiczbaPunktow() + 63) / 64));  // 13 offsets, 1 material
  ExpectPlainForces(cube);
}

/// The cube of sceny::Kostka rebuilt as a mesh loader would: its points at their coordinates, its
/// springs with the rest length of their ends' distance (DodajSprezyne(a, b, k, c)), which
/// rounding makes differ in the last bit from spring to spring.
template <typename T>
Set<T> CubeFromCoordinates(std::size_t n) {
  const Set<T> lattice = Cube<T>(n);
  Set<T> set;
  set.DodajPunkty(lattice.Masy(), lattice.Polozenia() * T(1.37) + lattice.Polozenia().cwiseAbs2(),
                  lattice.Predkosci());
  for (std::size_t s = 0; s < lattice.LiczbaSprezyn(); ++s) {
    const pointmass::TOpisSprezyny<T> d = lattice.Sprezyna(s);
    set.DodajSprezyne(d.a, d.b, d.material.sztywnosc, d.material.tlumienie);
  }
  set.UstawGrawitacje(lattice.Grawitacja());
  return set;
}

TYPED_TEST(SpringLayoutTest, ALatticeWithItsOwnRestLengthsIsAlmostAllBands) {
  // Rest lengths from warped coordinates: over 200 materials, one (k, c) for all. The
  // bands read each lane's k L (the issue: half the springs fell out of the bands at 2.5x the
  // cost per spring).
  const Set<TypeParam> cube = CubeFromCoordinates<TypeParam>(10);
  const auto& springs = cube.Sily().template Pobierz<pointmass::TSprezyny<TypeParam, 3>>();
  ASSERT_GT(springs.Materialy().size(), 200u);  // sceny::Kostka has 3
  const pointmass::TUkladSprezyn layout = cube.UkladSprezyn();
  EXPECT_EQ(layout.sprezynyWPasmach + layout.sprezynyPozostale, cube.LiczbaSprezyn());
  EXPECT_GE(double(layout.sprezynyWPasmach), 0.9 * double(cube.LiczbaSprezyn()));
  EXPECT_LE(layout.pasma, 13 * ((cube.LiczbaPunktow() + 63) / 64));
  ExpectPlainForces(cube);
}

TYPED_TEST(SpringLayoutTest, AnIrregularNetworkIsGatheredAndAgrees) {
  const Set<TypeParam> network = RandomNetwork<TypeParam>(500, 4, 7);
  const pointmass::TUkladSprezyn layout = network.UkladSprezyn();
  EXPECT_EQ(layout.sprezynyWPasmach + layout.sprezynyPozostale, network.LiczbaSprezyn());
  EXPECT_GT(layout.sprezynyPozostale, network.LiczbaSprezyn() / 2);
  EXPECT_FALSE(layout.przenumerowany);  // a grid brings no bands, and it is small
  ExpectPlainForces(network);
}

TYPED_TEST(SpringLayoutTest, AHubsSpringsAreSplitIntoRunsAndAgree) {
  // Point 3 is the lower end of 70 springs more: runs of at most 16 (detail/spring_columns.hpp),
  // several of them in one packet of columns.
  Set<TypeParam> network = RandomNetwork<TypeParam>(500, 4, 7);
  for (std::size_t j = 0; j < 70; ++j)
    network.DodajSprezyne(3, 100 + 5 * j, TypeParam(50 + j), TypeParam(0.2));
  ExpectPlainForces(network);
}

TYPED_TEST(SpringLayoutTest, AShuffledLatticeIsNumberedRowByRowAndMovesAsTheLattice) {
  using T = TypeParam;
  Set<T> lattice = Cube<T>(10);
  for (std::size_t i = 0; i < lattice.LiczbaPunktow(); ++i) {
    const Vector<T> p = lattice.Polozenie(i);
    lattice.UstawPredkosc(i, Vector<T>(p.y() - T(2), T(0.5) * p.z(), T(1) - p.x()));
  }
  const pointmass_test::Shuffled<T, 3> shuffled = pointmass_test::ShuffledCopy(lattice, 5);
  const pointmass::TUkladSprezyn layout = shuffled.set.UkladSprezyn();
  EXPECT_FALSE(lattice.UkladSprezyn().przenumerowany);
  EXPECT_TRUE(layout.przenumerowany);
  EXPECT_GE(double(layout.sprezynyWPasmach), 0.9 * double(shuffled.set.LiczbaSprezyn()));
  EXPECT_LE(layout.pasma, 13 * ((lattice.LiczbaPunktow() + 63) / 64));
  ExpectPlainForces(shuffled.set);
  // The user's numbering stays: point order[i] moves as the lattice's point i, to the rounding
  // of the springs' sums taken in another order.
  const T dt = lattice.MaksymalnyStabilnyKrokBezTlumienia() / T(4);
  for (pointmass::Algorytm algorithm :
       {pointmass::Algorytm::EulerCromer, pointmass::Algorytm::Verlet,
        pointmass::Algorytm::VelocityVerlet}) {
    SCOPED_TRACE(std::string(pointmass::NazwaAlgorytmu(algorithm)));
    Set<T> plain = lattice, renumbered = shuffled.set;
    for (int s = 0; s < 30; ++s) {
      plain.Krok(dt, algorithm);
      renumbered.Krok(dt, algorithm);
    }
    EXPECT_TRUE(renumbered.UkladSprezyn().przenumerowany);
    T worst = T(0);
    for (std::size_t i = 0; i < lattice.LiczbaPunktow(); ++i)
      worst = std::max(
          worst,
          (renumbered.Polozenie(shuffled.order[i]) - plain.Polozenie(i)).cwiseAbs().maxCoeff());
    const T moved = (plain.Polozenia() - lattice.Polozenia()).cwiseAbs().maxCoeff();
    EXPECT_GT(moved, T(0.001));
    EXPECT_LE(worst, T(30 * 26 * 16) * std::numeric_limits<T>::epsilon() * moved);
  }
}

TYPED_TEST(SpringLayoutTest, DuplicatesAndManyMaterialsAgree) {
  using T = TypeParam;
  Set<T> set = Cube<T>(7);
  // Every spring of the cube once more, on its own material (over 256 of them: wide indices),
  // and the first 300 a third time with the cube's material.
  const std::size_t springs = set.LiczbaSprezyn();
  for (std::size_t s = 0; s < springs; ++s) {
    const pointmass::TOpisSprezyny<T> d = set.Sprezyna(s);
    set.DodajSprezyne(d.b, d.a, T(1) + T(s % 400), T(0.01), d.material.dlugoscSwobodna);
    if (s < 300)
      set.DodajSprezyne(d.a, d.b, d.material.sztywnosc, d.material.tlumienie,
                        d.material.dlugoscSwobodna);
  }
  const pointmass::TUkladSprezyn layout = set.UkladSprezyn();
  EXPECT_EQ(layout.sprezynyWPasmach + layout.sprezynyPozostale, set.LiczbaSprezyn());
  EXPECT_GE(layout.sprezynyPozostale, 300u);  // a band holds one spring a lower end
  ExpectPlainForces(set);
}

}  // namespace spring_layout_test
