// The sweep's spring layout (bands of SIMD packets plus a gathered list) computes the forces of
// the obvious loop over the springs, for lattices, irregular networks, duplicate springs and more
// than 256 materials, and gives the same bits on any number of threads.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <limits>
#include <random>

#include <pointmass/pointmass.hpp>

namespace {

using pointmass::Algorytm;

template <typename T>
using Set = pointmass::TZbiorPunktowMaterialnych<T, 3>;
template <typename T>
using V = pointmass::TWektor<T, 3>;

template <typename T>
class SpringLayoutTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(SpringLayoutTest, Scalars);

template <typename T>
Set<T> Cube(std::size_t n) {
  pointmass::sceny::TUstawieniaKostki<T> settings;
  settings.liczbaNaKrawedz = n;
  Set<T> set = pointmass::sceny::Kostka(settings);
  set.UstawGrawitacje(V<T>(T(0), T(-9.81), T(0)));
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
    set.DodajPunkt(T(0.01), V<T>(T(unit(random)), T(unit(random)), T(unit(random))));
  std::uniform_int_distribution<std::size_t> pick(0, points - 1);
  for (std::size_t i = 0; i < points; ++i)
    for (std::size_t s = 0; s < springsPerPoint; ++s) {
      std::size_t j = pick(random);
      if (j == i) j = (i + 1) % points;
      set.DodajSprezyne(i, j, T(100 + 10 * unit(random)), T(0.1));
    }
  set.UstawGrawitacje(V<T>(T(0), T(-9.81), T(0)));
  return set;
}

/// Gravity plus every spring through spring.hpp's SilaSprezyny, compared with ObliczSily at a
/// stretched and spinning state, to the rounding of k L on a point.
template <typename T>
void ExpectPlainForces(const Set<T>& set) {
  typename Set<T>::Macierz r = set.Polozenia() * T(1.05), v = set.Polozenia();
  v.row(0).swap(v.row(1));
  typename Set<T>::Macierz sila, plain;
  set.ObliczSily(r, v, T(0), sila);
  plain = set.Grawitacja() * set.Masy().matrix();
  T rounding = T(0);
  for (std::size_t s = 0; s < set.LiczbaSprezyn(); ++s) {
    const pointmass::TOpisSprezyny<T> d = set.Sprezyna(s);
    const V<T> f = pointmass::SilaSprezyny(V<T>(r.col(d.b) - r.col(d.a)),
                                           V<T>(v.col(d.b) - v.col(d.a)), d.material);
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

TYPED_TEST(SpringLayoutTest, AnIrregularNetworkIsGatheredAndAgrees) {
  const Set<TypeParam> network = RandomNetwork<TypeParam>(500, 4, 7);
  const pointmass::TUkladSprezyn layout = network.UkladSprezyn();
  EXPECT_EQ(layout.sprezynyWPasmach + layout.sprezynyPozostale, network.LiczbaSprezyn());
  EXPECT_GT(layout.sprezynyPozostale, network.LiczbaSprezyn() / 2);
  ExpectPlainForces(network);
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

TYPED_TEST(SpringLayoutTest, BandsAndGatheredSpringsGiveTheSameBitsOnAnyThreadCount) {
  using T = TypeParam;
  // A cube (bands, cut by the part boundaries) with an irregular network's springs on top
  // (gathered): above the size where the set starts using its threads.
  Set<T> one = Cube<T>(14);
  std::mt19937 random(3);
  std::uniform_int_distribution<std::size_t> pick(0, one.LiczbaPunktow() - 1);
  for (int s = 0; s < 5000; ++s) {
    const std::size_t a = pick(random), b = pick(random);
    if (a != b) one.DodajSprezyne(a, b, T(5), T(0.01));
  }
  for (std::size_t i = 0; i < one.LiczbaPunktow(); ++i)
    one.UstawPredkosc(i, V<T>(one.Polozenie(i).y(), T(0), -one.Polozenie(i).x()));
  ASSERT_GT(one.UkladSprezyn().sprezynyPozostale, 4000u);
  for (Algorytm algorithm : pointmass::WszystkieAlgorytmy) {
    SCOPED_TRACE(std::string(pointmass::NazwaAlgorytmu(algorithm)));
    Set<T> single = one, two = one, three = one;
    two.UstawLiczbeWatkow(2);
    three.UstawLiczbeWatkow(3);
    const T dt = one.MaksymalnyStabilnyKrokBezTlumienia() / T(4);
    for (int s = 0; s < 20; ++s)
      for (Set<T>* set : {&single, &two, &three}) set->Krok(dt, algorithm);
    const std::size_t bytes = sizeof(T) * std::size_t(single.Polozenia().size());
    for (const Set<T>* other : {&two, &three}) {
      EXPECT_EQ(std::memcmp(single.Polozenia().data(), other->Polozenia().data(), bytes), 0);
      EXPECT_EQ(std::memcmp(single.Predkosci().data(), other->Predkosci().data(), bytes), 0);
    }
    EXPECT_TRUE(single.Diagnoza().stanSkonczony);
  }
}

}  // namespace
