// Collisions between points (point_collisions.hpp): two balls against the closed form of a
// collision with restitution; momentum kept to rounding and energy never rising when two jelly
// cubes collide; spring ends and one body's points excluded; no tunnelling below a speed of
// (r_i + r_j) / step; a cloth over a ball; a pile of a thousand balls at rest; the broadphase
// against a brute-force check.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "test_support.hpp"

namespace point_collisions_test {

using namespace pointmass;
using pointmass_test::Vec;

template <typename C>
class PointCollisionsTest : public pointmass_test::SetTest<C> {
 protected:
  using Real = typename C::Scalar;
  static TZderzeniaPunktow<Real> On(Real e, Real mu) {
    TZderzeniaPunktow<Real> z;
    z.wlaczone = true;
    z.restytucja = e;
    z.tarcie = mu;
    return z;
  }
};
TYPED_TEST_SUITE(PointCollisionsTest, pointmass_test::AllConfigs);

TYPED_TEST(PointCollisionsTest, TwoBallsLeaveAsTheClosedFormOfACollisionWithRestitutionSays) {
  // m1 = 1 kg at +2 m/s, m2 = 3 kg at -1 m/s, e = 0.5, head-on: v1' = (p - m2 e (v1 - v2)) / M,
  // v2' = (p + m1 e (v1 - v2)) / M, with p = m1 v1 + m2 v2 and M = m1 + m2.
  using T = typename TestFixture::Real;
  constexpr int Dim = TestFixture::D;
  const T m1 = 1, m2 = 3, v1 = 2, v2 = -1, e = T(0.5);
  const T p = m1 * v1 + m2 * v2, M = m1 + m2;
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(NazwaAlgorytmu(algorithm));
    typename TestFixture::Set set;
    set.DodajPunkt(m1, Vec<T, Dim>(-0.5, 0, 0), Vec<T, Dim>(v1, 0, 0));
    set.DodajPunkt(m2, Vec<T, Dim>(0.5, 0, 0), Vec<T, Dim>(v2, 0, 0));
    set.UstawPromien(0, T(0.1));
    set.UstawPromien(1, T(0.1));
    set.UstawZderzeniaPunktow(TestFixture::On(e, T(0.4)));
    for (int i = 0; i < 1000; ++i) set.Krok(T(1e-3), algorithm);
    EXPECT_NEAR(set.Predkosc(0)(0), (p - m2 * e * (v1 - v2)) / M, T(1e-4));
    EXPECT_NEAR(set.Predkosc(1)(0), (p + m1 * e * (v1 - v2)) / M, T(1e-4));
    EXPECT_NEAR(set.Ped()(0), p, pointmass_test::Rounding<T>(64) * T(10));
    EXPECT_GE(set.Polozenie(1)(0) - set.Polozenie(0)(0), T(0.2) - T(1e-5));
  }
}

TYPED_TEST(PointCollisionsTest, TwoJellyCubesBounceOffKeepingMomentumAndNeverGainingEnergy) {
  using T = typename TestFixture::Real;
  if constexpr (TestFixture::D == 3) {
    sceny::TUstawieniaKostki<T> cube;
    cube.liczbaNaKrawedz = 4;
    cube.srodek = Vec<T, 3>(-0.8, 0, 0);
    typename TestFixture::Set set = sceny::Kostka(cube);
    const std::size_t n = set.LiczbaPunktow();
    cube.srodek = Vec<T, 3>(0.8, 0.1, 0.05);
    const typename TestFixture::Set other = sceny::Kostka(cube);
    for (std::size_t i = 0; i < n; ++i) set.DodajPunkt(other.Masa(i), other.Polozenie(i));
    for (std::size_t s = 0; s < other.LiczbaSprezyn(); ++s) {
      const TOpisSprezyny<T> o = other.Sprezyna(s);
      set.DodajSprezyne(o.a + n, o.b + n, o.material.sztywnosc, o.material.tlumienie,
                        o.material.dlugoscSwobodna);
    }
    const T spacing = cube.bok / T(cube.liczbaNaKrawedz - 1);
    for (std::size_t i = 0; i < 2 * n; ++i) {
      set.UstawPromien(i, T(0.45) * spacing);
      set.UstawCialo(i, i < n ? 0 : 1);
      set.UstawPredkosc(i, Vec<T, 3>(i < n ? 1.5 : -1.5, 0, 0));
    }
    TZderzeniaPunktow<T> z = TestFixture::On(T(0.5), T(0.3));
    z.wCiele = false;
    set.UstawZderzeniaPunktow(z);
    const auto centre = [&](std::size_t from) {
      TWektor<T, 3> c = TWektor<T, 3>::Zero();
      for (std::size_t i = from; i < from + n; ++i) c += set.Polozenie(i) / T(n);
      return c;
    };
    const TWektor<T, 3> momentum = set.Ped();
    T energy = set.EnergiaCalkowita(), closest = 10;
    bool touched = false;
    const T step = set.MaksymalnyStabilnyKrokBezTlumienia() / T(4);
    for (int i = 0; i < 3000; ++i) {
      set.Krok(step, Algorytm::VelocityVerlet);
      touched = touched || set.LiczbaKontaktow() > 0;
      const T now = set.EnergiaCalkowita();
      EXPECT_LE(now, energy + T(1e-5) * set.EnergiaCalkowita() + T(1e-9)) << "step " << i;
      energy = now;
      closest = std::min(closest, (centre(n) - centre(0)).norm());
      EXPECT_LT((set.Ped() - momentum).norm(), T(1e-4) * momentum.norm() + T(1e-5));
    }
    EXPECT_TRUE(touched);
    EXPECT_GT(closest, T(0.8) * cube.bok);  // they touched, and did not pass into each other
    EXPECT_LT(centre(0)(0), T(-0.6));       // and came back
    EXPECT_GT(centre(n)(0), T(0.6));
  }
}

TYPED_TEST(PointCollisionsTest, SpringEndsAndOneBodysPointsDoNotCollideUnlessAsked) {
  using T = typename TestFixture::Real;
  constexpr int Dim = TestFixture::D;
  // A spring between two overlapping points: as if collisions were off, to the bit.
  typename TestFixture::Set joined, free;
  for (auto* set : {&joined, &free}) {
    set->DodajPunkt(T(1), Vec<T, Dim>(0, 0, 0), Vec<T, Dim>(0.5, 0, 0));
    set->DodajPunkt(T(1), Vec<T, Dim>(0.1, 0, 0));
    set->DodajSprezyne(0, 1, T(10), T(0.1));
    set->UstawPromien(0, T(0.2));
    set->UstawPromien(1, T(0.2));
  }
  joined.UstawZderzeniaPunktow(TestFixture::On(T(0.5), T(0.3)));
  for (int i = 0; i < 200; ++i) {
    joined.Krok(T(1e-3), Algorytm::VelocityVerlet);
    free.Krok(T(1e-3), Algorytm::VelocityVerlet);
  }
  EXPECT_EQ(joined.Polozenia(), free.Polozenia());
  EXPECT_EQ(joined.LiczbaKontaktow(), 0u);
  // Two unjoined overlapping points of one body: pushed apart only with wCiele.
  for (bool withinBodies : {true, false}) {
    typename TestFixture::Set set;
    set.DodajPunkt(T(1), Vec<T, Dim>(0, 0, 0));
    set.DodajPunkt(T(1), Vec<T, Dim>(0.1, 0, 0));
    set.UstawPromien(0, T(0.2));
    set.UstawPromien(1, T(0.2));
    TZderzeniaPunktow<T> z = TestFixture::On(T(0), T(0));
    z.wCiele = withinBodies;
    set.UstawZderzeniaPunktow(z);
    set.UstawZapisKontaktow(true);
    set.Krok(T(1e-3), Algorytm::EulerCromer);
    EXPECT_EQ(set.LiczbaKontaktow(), withinBodies ? 2u : 0u);
    if (withinBodies) {
      EXPECT_NEAR(set.Polozenie(1)(0) - set.Polozenie(0)(0), T(0.4), T(1e-6));
      ASSERT_EQ(set.Kontakty().size(), 2u);
      EXPECT_EQ(set.Kontakty()[0].innyPunkt, 1u);
      EXPECT_EQ(set.Kontakty()[0].zderzacz, (TKontakt<T, Dim>::kZadnego));
      EXPECT_NEAR(set.Kontakty()[0].glebokosc, T(0.3), T(1e-6));
      EXPECT_EQ(set.Kontakty()[1].normalna, (TWektor<T, Dim>(-set.Kontakty()[0].normalna)));
    }
    set.UstawCialo(1, 7);
    set.Krok(T(1e-3), Algorytm::EulerCromer);
    EXPECT_EQ(set.Cialo(1), 7u);
  }
}

TYPED_TEST(PointCollisionsTest, NothingTunnelsBelowASpeedOfTheRadiiOverTheStep) {
  // A ball at 0.95 (r_1 + r_2) / step at a resting one, from several starting phases: it always
  // bounces back (e = 1, equal masses: they swap velocities).
  using T = typename TestFixture::Real;
  constexpr int Dim = TestFixture::D;
  const T step = T(1e-3), radius = T(0.05), speed = T(0.95) * T(2) * radius / step;
  for (int phase = 0; phase < 10; ++phase) {
    typename TestFixture::Set set;
    set.DodajPunkt(T(1), Vec<T, Dim>(-1 - 0.01 * phase, 0, 0), Vec<T, Dim>(speed, 0, 0));
    set.DodajPunkt(T(1), Vec<T, Dim>(0, 0, 0));
    set.UstawPromien(0, radius);
    set.UstawPromien(1, radius);
    set.UstawZderzeniaPunktow(TestFixture::On(T(1), T(0)));
    for (int i = 0; i < 30; ++i) set.Krok(step, Algorytm::VelocityVerlet);
    EXPECT_LT(set.Polozenie(0)(0), set.Polozenie(1)(0)) << phase;
    EXPECT_NEAR(set.Predkosc(1)(0), speed, T(1e-3) * speed) << phase;
  }
}

// A cloth dropped on a ball folds over it and onto itself: no point sinks into the ball by more
// than a fifth of its radius, and no two points that no spring joins come closer than one radius
// (their spheres would have passed through each other), checked every tenth step of 2 s.
TEST(PointCollisionsCloth, ACollidingClothDrapedOverABallPassesThroughNeitherItNorItself) {
  using Set = TZbiorPunktowMaterialnych<double, 3>;
  using V = TWektor<double, 3>;
  sceny::TUstawieniaTkaniny<double> cloth;
  cloth.liczbaX = cloth.liczbaZ = 16;
  cloth.naroznik = V(-0.5, 0.75, -0.5);
  Set set = sceny::Tkanina(cloth);
  for (const std::size_t pin : set.PunktyPrzypiete()) set.OdepnijPunkt(pin);
  const double cell = 1.0 / 15, radius = 0.4 * cell;
  for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i) set.UstawPromien(i, radius);
  const TKula<double, 3> ball{V(0.1, 0.3, 0.05), 0.3};
  set.DodajZderzacz({ball});
  set.DodajZderzacz({TPlaszczyzna<double, 3>{}});
  set.UstawGrawitacje(V(0, -9.81, 0));
  TZderzeniaPunktow<double> collisions;
  collisions.wlaczone = true;
  collisions.restytucja = 0;
  set.UstawZderzeniaPunktow(collisions);
  std::vector<std::vector<bool>> joined(set.LiczbaPunktow(),
                                        std::vector<bool>(set.LiczbaPunktow(), false));
  for (std::size_t s = 0; s < set.LiczbaSprezyn(); ++s)
    joined[set.Sprezyna(s).a][set.Sprezyna(s).b] = joined[set.Sprezyna(s).b][set.Sprezyna(s).a] =
        true;
  double intoBall = 0, closest = 1;
  for (int n = 0; n < 4000; ++n) {
    set.Krok(5e-4, Algorytm::VelocityVerlet);
    if (n % 10) continue;
    const auto& r = set.Polozenia();
    for (Eigen::Index i = 0; i < r.cols(); ++i) {
      intoBall = std::max(intoBall, ball.promien + radius - (V(r.col(i)) - ball.srodek).norm());
      for (Eigen::Index j = i + 1; j < r.cols(); ++j)
        if (!joined[std::size_t(i)][std::size_t(j)])
          closest = std::min(closest, (r.col(i) - r.col(j)).norm());
    }
  }
  ASSERT_TRUE(set.Diagnoza().stanSkonczony);
  EXPECT_LT(intoBall, 0.2 * radius);
  EXPECT_GT(closest, radius);
  EXPECT_LT(set.Polozenia().row(1).maxCoeff(), 0.75);  // it fell onto the ball
}

// A light ball 1.5 radii from a wall, a heavy one nearly on top of it: the pass pushes the light
// ball 2 radii, past the wall it was not near before the passes (so not in its list of near
// colliders); having moved more than a radius, it is checked against every collider again and
// ends outside the wall.
TEST(PointCollisionsWalls, APushIntoAWallThatWasNotNearIsUndone) {
  using Set = TZbiorPunktowMaterialnych<double, 3>;
  using V = TWektor<double, 3>;
  const double radius = 0.1;
  Set set;
  set.UstawPromien(set.DodajPunkt(1e-3, V(0.25, 0, 0)), radius);
  set.UstawPromien(set.DodajPunkt(1e3, V(0.255, 0, 0)), radius);
  TZderzacz<double, 3> wall{TPlaszczyzna<double, 3>{V(0, 0, 0), V(1, 0, 0)}};
  wall.restytucja = 0;
  set.DodajZderzacz(wall);
  TZderzeniaPunktow<double> collisions;
  collisions.wlaczone = true;
  set.UstawZderzeniaPunktow(collisions);
  set.Krok(1e-6, Algorytm::VelocityVerlet);
  EXPECT_GE(set.Polozenie(0)(0), radius * (1 - 1e-12));
}

// A thousand balls stacked 28 high in a box that fits them (simple cubic), under gravity: the
// warm-started relaxation carries the stack's weight, so after 1 s they rest. Oracles: the
// kinetic energy of resting contact, at most N m ((1 + e) g dt)^2 (each ball's velocity after a
// step is within the bounce of one step's fall, (1 + e) g dt, of rest), the stack's height (the
// top centre at r + 27 (2 r)), and no two balls inside each other by more than 5 % of a radius.
/// 1,008 balls stacked 28 high in a box, added in the order `order` gives (order[k]: the place
/// in the stack of the k-th point added), stepped 1 s: the pile comes to rest. The bounds: the
/// kinetic energy under N m ((1 + e) g dt)^2, what one step of free fall and a bounce leave;
/// the top at the stack's height within 0.1 radius; no ball into the floor or into another by
/// more than 5 % of a radius.
void ExpectAPileToComeToRest(const std::vector<int>& order) {
  using Set = TZbiorPunktowMaterialnych<double, 3>;
  using V = TWektor<double, 3>;
  const double radius = 0.005, mass = 0.001, step = 1e-3, g = 9.81, e = 0.1;
  const int side = 6, layers = 28;
  ASSERT_EQ(order.size(), std::size_t(side * side * layers));
  Set set;
  for (const int place : order) {
    const int l = place / (side * side), a = place / side % side, b = place % side;
    set.UstawPromien(set.DodajPunkt(mass, V((a + 0.5) * 2 * radius, radius + l * 2.02 * radius,
                                            (b + 0.5) * 2 * radius)),
                     radius);
  }
  const double width = side * 2 * radius * 1.001;
  set.DodajZderzacz({TPlaszczyzna<double, 3>{}});
  set.DodajZderzacz({TPlaszczyzna<double, 3>{V(0, 0, 0), V(1, 0, 0)}});
  set.DodajZderzacz({TPlaszczyzna<double, 3>{V(width, 0, 0), V(-1, 0, 0)}});
  set.DodajZderzacz({TPlaszczyzna<double, 3>{V(0, 0, 0), V(0, 0, 1)}});
  set.DodajZderzacz({TPlaszczyzna<double, 3>{V(0, 0, width), V(0, 0, -1)}});
  set.UstawGrawitacje(V(0, -g, 0));
  TZderzeniaPunktow<double> collisions;
  collisions.wlaczone = true;
  collisions.restytucja = e;
  collisions.tarcie = 0.3;
  set.UstawZderzeniaPunktow(collisions);
  for (int n = 0; n < 1000; ++n) set.Krok(step, Algorytm::VelocityVerlet);
  ASSERT_TRUE(set.Diagnoza().stanSkonczony);
  const double n = double(set.LiczbaPunktow());
  EXPECT_LT(set.EnergiaKinetyczna(), n * mass * std::pow((1 + e) * g * step, 2));
  const auto& r = set.Polozenia();
  EXPECT_NEAR(r.row(1).maxCoeff(), radius + (layers - 1) * 2 * radius, 0.1 * radius);
  EXPECT_GT(r.row(1).minCoeff(), 0.95 * radius);
  double deepest = 0;
  for (Eigen::Index i = 0; i < r.cols(); ++i)
    for (Eigen::Index j = i + 1; j < r.cols(); ++j)
      deepest = std::max(deepest, 2 * radius - (r.col(i) - r.col(j)).norm());
  EXPECT_LT(deepest, 0.05 * radius);
}

TEST(PointCollisionsPile, AThousandBallsStackedInABoxComeToRestWithoutSinkingIntoEachOther) {
  std::vector<int> layerByLayer(6 * 6 * 28);
  std::iota(layerByLayer.begin(), layerByLayer.end(), 0);
  ExpectAPileToComeToRest(layerByLayer);
}

// As a user's loader may add them: in no order at all (the sweeps and the passes then visit the
// balls in another order, and the pile must still stand).
TEST(PointCollisionsPile, ComesToRestWhateverTheOrderTheBallsWereAddedIn) {
  std::vector<int> shuffled(6 * 6 * 28);
  std::iota(shuffled.begin(), shuffled.end(), 0);
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(11));
  ExpectAPileToComeToRest(shuffled);
}

// The broadphase against a brute-force check: isolated pairs of balls of random radii, in random
// orientations (so that a pair straddles every kind of cell boundary) and numbered in random
// order, some overlapping; one relaxation pass without restitution or friction pushes apart
// exactly the pairs that overlap, so the step's contact records must name exactly those. Spread
// over a few metres the grid's cells pack into a 64-bit key; spread over 10^9 m they do not, and
// the grid sorts them by comparison: both must find the same pairs.
/// One step of the set with one relaxation pass, without restitution or friction: the pairs
/// (lower point first, sorted) its contact records name.
template <int D>
std::vector<std::pair<std::size_t, std::size_t>> PairsPushedApartInOnePass(
    TZbiorPunktowMaterialnych<double, D>& set) {
  TZderzeniaPunktow<double> collisions;
  collisions.wlaczone = true;
  collisions.restytucja = 0;
  collisions.tarcie = 0;
  collisions.iteracje = 1;
  set.UstawZderzeniaPunktow(collisions);
  set.UstawZapisKontaktow(true);
  set.Krok(1e-3, Algorytm::VelocityVerlet);
  std::vector<std::pair<std::size_t, std::size_t>> found;
  for (const auto& contact : set.Kontakty())
    if (contact.innyPunkt != TKontakt<double, D>::kZadnego && contact.punkt < contact.innyPunkt)
      found.emplace_back(contact.punkt, contact.innyPunkt);
  std::sort(found.begin(), found.end());
  return found;
}

void ExpectTheOverlappingPairsFound(double spread) {
  using Set = TZbiorPunktowMaterialnych<double, 3>;
  using V = TWektor<double, 3>;
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(0, 1), radii(0.01, 0.05), axis(-1, 1);
  const int pairs = 300;
  std::vector<int> order(2 * pairs);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), random);
  std::vector<V> r(2 * pairs);
  std::vector<double> radius(2 * pairs);
  std::vector<std::pair<std::size_t, std::size_t>> overlapping;
  for (int p = 0; p < pairs; ++p) {
    // Centres on a grid of 1 m (far from the other pairs), the grid scaled to the spread.
    const V centre = V(p % 7, p / 7 % 7, p / 49) * (spread / 7) + V(unit(random), 0, 0) * 0.3;
    V direction(axis(random), axis(random), axis(random));
    direction.normalize();
    const std::size_t a = std::size_t(order[std::size_t(2 * p)]),
                      b = std::size_t(order[std::size_t(2 * p + 1)]);
    radius[a] = radii(random);
    radius[b] = radii(random);
    // Half overlap by up to 20 % of the sum, half are apart by up to 20 %.
    const double gap = (radius[a] + radius[b]) * (p % 2 == 0 ? -0.2 : 0.2) * unit(random);
    r[a] = centre;
    r[b] = centre + direction * (radius[a] + radius[b] + gap);
    if (gap < 0) overlapping.emplace_back(std::min(a, b), std::max(a, b));
  }
  Set set;
  for (std::size_t i = 0; i < r.size(); ++i) set.UstawPromien(set.DodajPunkt(1, r[i]), radius[i]);
  const std::vector<std::pair<std::size_t, std::size_t>> found = PairsPushedApartInOnePass(set);
  std::sort(overlapping.begin(), overlapping.end());
  ASSERT_GT(overlapping.size(), std::size_t(pairs / 3));
  EXPECT_EQ(found, overlapping);
  // And pushed apart: each overlapping pair now touches to rounding (at 10^9 m, its ulp).
  const double ulp = spread * std::numeric_limits<double>::epsilon() * 8;
  for (const auto& [a, b] : overlapping)
    EXPECT_GE((set.Polozenie(a) - set.Polozenie(b)).norm(), radius[a] + radius[b] - ulp);
}

TEST(PointCollisionsBroadphase, FindsExactlyTheOverlappingPairsABruteForceCheckFinds) {
  ExpectTheOverlappingPairsFound(7);
}

TEST(PointCollisionsBroadphase, FindsThemToOverASpreadTooWideToPackItsCellsIn64Bits) {
  ExpectTheOverlappingPairsFound(7e9);
}

// Radii over three orders of magnitude, as a boulder among a game's pebbles: each level of radius
// of the grid (detail/point_collision_grid.hpp) must find its pairs with the others. Clusters far
// apart, each a pinned ball of 0.5 to 2 m with 12 balls (6 disks in 2-D) of 10^-3 to 0.1 times its
// radius around it in directions about a radian apart, each overlapping the big one or not by up to
// 20 % of their radii's sum, and one pair across the edge of the big balls' cells: one pass must
// push apart exactly the overlapping pairs a brute-force check finds, and each must then touch to
// rounding.
template <int D>
void ExpectThePairsFoundAcrossLevelsOfRadius() {
  using Set = TZbiorPunktowMaterialnych<double, D>;
  using V = TWektor<double, D>;
  std::mt19937 random(9);
  std::uniform_real_distribution<double> unit(0, 1);
  Set set;
  std::vector<std::pair<std::size_t, std::size_t>> overlapping;
  std::vector<double> radius;
  const auto add = [&](const V& r, double rho) {
    const std::size_t i = set.DodajPunkt(1, r);
    set.UstawPromien(i, rho);
    radius.push_back(rho);
    return i;
  };
  for (int c = 0; c < 40; ++c) {
    const V cell =
        D == 3 ? Vec<double, D>(c % 4, c / 4 % 4, c / 16) : Vec<double, D>(c % 8, c / 8, 0);
    const V centre = cell * 10.0 + Vec<double, D>(unit(random), unit(random), 0);
    const double big = 0.5 + 1.5 * unit(random);
    const std::size_t b = add(centre, big);
    set.PrzypnijPunkt(b);
    // Directions a radian apart or more: on a spiral over the sphere, or around the circle.
    const int around = D == 3 ? 12 : 6;
    for (int k = 0; k < around; ++k) {
      const double z = D == 3 ? 1 - (2 * k + 1) / 12.0 : 0, across = std::sqrt(1 - z * z),
                   turn = D == 3 ? 2.399963 * k : 6.283185307179586 * k / around;
      const V direction = Vec<double, D>(across * std::cos(turn), across * std::sin(turn), z);
      const double small = big * std::pow(10.0, -3 + 2 * unit(random));
      const double gap = (big + small) * (k % 2 == 0 ? -0.2 : 0.2) * unit(random);
      const std::size_t s = add(centre + direction * (big + small + gap), small);
      if (gap < 0) overlapping.emplace_back(std::min(b, s), std::max(b, s));
    }
  }
  // And one past the big balls' last cell along x (cells of 2.2 times the largest big radius): a
  // big ball just inside its cell, overlapped by a small one that lies in the next cell.
  const double cell = 2.2 * std::max(1.0, *std::max_element(radius.begin(), radius.end()));
  const double edge = (std::ceil(100 / cell) + 1) * cell;
  const std::size_t last = add(Vec<double, D>(edge - 0.01, 1, 1), 1);
  set.PrzypnijPunkt(last);
  const std::size_t beyond = add(Vec<double, D>(edge - 0.01 + 1.09 * 0.9, 1, 1), 0.09);
  overlapping.emplace_back(last, beyond);
  const std::vector<std::pair<std::size_t, std::size_t>> found = PairsPushedApartInOnePass(set);
  std::sort(overlapping.begin(), overlapping.end());
  ASSERT_GT(overlapping.size(), std::size_t(D == 3 ? 150 : 70));
  EXPECT_EQ(found, overlapping);
  for (const auto& [a, b] : overlapping)
    EXPECT_GE((set.Polozenie(a) - set.Polozenie(b)).norm(), (radius[a] + radius[b]) * (1 - 1e-12));
}

TEST(PointCollisionsBroadphase, FindsThemBetweenBallsOfRadiiAThousandTimesApart) {
  ExpectThePairsFoundAcrossLevelsOfRadius<3>();
}

TEST(PointCollisionsBroadphase, FindsThemBetweenDisksOfRadiiAThousandTimesApart) {
  ExpectThePairsFoundAcrossLevelsOfRadius<2>();
}

// The packed key at its widest: in a 2-D set, a lone ball 1.3 * 10^17 m left of the origin
// spreads the cells over 61 bits along x, and the pairs near the origin take 3 along y, so the
// key needs all 64 bits. The pairs lie across the cell whose offset from the least is 2^60, so
// that a key one bit short along x would sort half of them into the wrong rows. They must be
// found as a brute-force check finds them, and the lone ball left alone.
TEST(PointCollisionsBroadphase, FindsThemWhenTheSpreadTakesAllOfTheKeysBits) {
  using Set = TZbiorPunktowMaterialnych<double, 2>;
  using V = TWektor<double, 2>;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0, 1), radii(0.01, 0.05), angle(0, 6.283185307179586);
  Set set;
  std::vector<std::pair<std::size_t, std::size_t>> overlapping;
  for (int p = 0; p < 100; ++p) {
    const double ra = radii(random), rb = radii(random), turn = angle(random);
    const double gap = (ra + rb) * (p % 2 == 0 ? -0.2 : 0.2) * unit(random);
    const V centre(0.5 * p, 0.3 * unit(random));
    const std::size_t a = set.DodajPunkt(1, centre);
    const std::size_t b =
        set.DodajPunkt(1, V(centre + V(std::cos(turn), std::sin(turn)) * (ra + rb + gap)));
    set.UstawPromien(a, ra);
    set.UstawPromien(b, rb);
    if (gap < 0) overlapping.emplace_back(a, b);
  }
  // Cells of 2.2 times the largest radius, 0.05 m: the lone ball's is 2^60 cells left of the one
  // at x = 25 m, give or take the 16 m between doubles there.
  const double cell = 0.11, far = 25 - cell * std::ldexp(1.0, 60);
  const std::size_t lone = set.DodajPunkt(1, V(far, 0));
  set.UstawPromien(lone, 0.05);
  const std::vector<std::pair<std::size_t, std::size_t>> found = PairsPushedApartInOnePass(set);
  ASSERT_GT(overlapping.size(), std::size_t(30));
  EXPECT_EQ(found, overlapping);
  EXPECT_EQ(set.Polozenie(lone), V(far, 0));
}

}  // namespace point_collisions_test
