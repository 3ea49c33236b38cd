// Topology at run time (point_set.hpp, tearing.hpp): removing springs and points keeps every
// index contract, and the set then moves as a twin built without them from the start (the
// oracle); a cut rope's lower part falls with its momentum growing by M g dt a step; a spring
// breaks exactly when its strain or tension passes the limit, against the closed form of a mass
// dropped on a spring.
#include <algorithm>
#include <cmath>

#include "test_support.hpp"

namespace topology_test {

using namespace pointmass;
using pointmass_test::Vec;

template <typename C>
class TopologyTest : public pointmass_test::SetTest<C> {
 protected:
  using Real = typename C::Scalar;
  using Set = typename pointmass_test::SetTest<C>::Set;
  using V = TWektor<Real, C::kDim>;

  /// Point i of a bent chain, at (i, sin i, 0.1 i) m, with mass 1 + i/10 kg and a velocity.
  static V ChainPosition(int i) { return Vec<Real, C::kDim>(i, std::sin(i), 0.1 * i); }
  static void AddChainPoint(Set& set, int i) {
    set.DodajPunkt(Real(1 + 0.1 * i), ChainPosition(i),
                   Vec<Real, C::kDim>(0.1 * i, -0.2, 0.05 * i));
  }
  /// Springs i-(i+1) and i-(i+2) of a chain of n, stretched by 10 %, those that keep(i, j)
  /// says, between the set's points at(i) and at(j).
  template <typename Keep, typename At>
  static void AddChainSprings(Set& set, int n, Keep&& keep, At&& at) {
    for (int i = 0; i + 1 < n; ++i)
      for (int j : {i + 1, i + 2})
        if (j < n && keep(i, j))
          set.DodajSprezyne(at(i), at(j), Real(50 + i), Real(0.3),
                            Dlugosc(V(ChainPosition(j) - ChainPosition(i))) / Real(1.1));
  }
  static void AddChainSprings(Set& set, int n) {
    AddChainSprings(
        set, n, [](int, int) { return true; }, [](int i) { return std::size_t(i); });
  }
  /// A copy that evaluates its forces afresh at its next step (an edit drops the kept F(t) and
  /// Verlet's history).
  static Set Afresh(const Set& set) {
    Set copy = set;
    copy.UstawGrawitacje(set.Grawitacja());
    return copy;
  }
  /// Implicit Euler's solve to rounding, so that sets that differ in their warm start agree.
  static void SolveToRounding(Set& set) {
    TUstawieniaNiejawnegoEulera<Real> solve = set.UstawieniaNiejawnegoEulera();
    solve.tolerancja = pointmass_test::Rounding<Real>(100);
    solve.iteracjeNajwyzej = 1000;
    set.UstawNiejawnyEuler(solve);
  }
  /// a and b step 50 times alike: to rounding, or for the velocity Verlets, whose kept F(t) is of
  /// the predicted velocity, within c |v - v_pred| dt^2 / m a step (about 1e-9 m here); a spring's
  /// force left out moves the points by about 6 mm.
  static void ExpectSameMotion(Set& a, Set& b, Algorytm algorithm) {
    SolveToRounding(a);
    SolveToRounding(b);
    for (int n = 0; n < 50; ++n) {
      a.Krok(Real(1e-3), algorithm);
      b.Krok(Real(1e-3), algorithm);
    }
    ASSERT_EQ(a.LiczbaPunktow(), b.LiczbaPunktow());
    const Real tolerance = std::is_same_v<Real, float> ? Real(5e-4) : Real(1e-7);
    for (std::size_t i = 0; i < a.LiczbaPunktow(); ++i) {
      EXPECT_LT((a.Polozenie(i) - b.Polozenie(i)).norm(), tolerance) << "point " << i;
      EXPECT_LT((a.Predkosc(i) - b.Predkosc(i)).norm(), tolerance * Real(100)) << "point " << i;
    }
  }
};
TYPED_TEST_SUITE(TopologyTest, pointmass_test::AllConfigs);

TYPED_TEST(TopologyTest, ARemovedSpringLeavesTheOthersInOrderAndItsForceLeavesTheKeptForce) {
  // The oracle of the kept F(t) after the cut: a copy that evaluates it afresh. Verlet keeps no
  // force, and its history is the same either way: a fresh copy would restart it.
  using Points = typename TestFixture::Set;
  const int n = 6;
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(NazwaAlgorytmu(algorithm));
    Points cut;
    for (int i = 0; i < n; ++i) TestFixture::AddChainPoint(cut, i);
    cut.UstawGrawitacje(this->g);
    TestFixture::AddChainSprings(cut, n);
    cut.Krok(typename TestFixture::Real(1e-3), algorithm);
    const std::size_t before = cut.LiczbaSprezyn();
    const TOpisSprezyny<typename TestFixture::Real> next = cut.Sprezyna(4);
    ASSERT_EQ(cut.Sprezyna(3).a, 1u);
    ASSERT_EQ(cut.Sprezyna(3).b, 3u);
    cut.UsunSprezyne(3);
    ASSERT_EQ(cut.LiczbaSprezyn(), before - 1);
    EXPECT_EQ(cut.Sprezyna(3).a, next.a);
    EXPECT_EQ(cut.Sprezyna(3).b, next.b);
    EXPECT_EQ(cut.Sprezyna(3).material.sztywnosc, next.material.sztywnosc);
    if (algorithm == Algorytm::Verlet) continue;
    Points fresh = TestFixture::Afresh(cut);
    TestFixture::ExpectSameMotion(cut, fresh, algorithm);
  }
}

TYPED_TEST(TopologyTest, RemovedPointsTakeTheirSpringsPinsAnchorsAndGrabAndTheRestMoveDown) {
  using Points = typename TestFixture::Set;
  using T = typename TestFixture::Real;
  constexpr int Dim = TestFixture::D;
  const int n = 8;
  // Points 0, 2 and 6 go: old 1, 3, 4, 5, 7 become 0, 1, 2, 3, 4.
  const std::vector<std::size_t> removed = {6, 0, 2, 0};
  const std::vector<int> kept = {1, 3, 4, 5, 7};
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(NazwaAlgorytmu(algorithm));
    Points full, twin;
    for (int i = 0; i < n; ++i) TestFixture::AddChainPoint(full, i);
    for (int i : kept) TestFixture::AddChainPoint(twin, i);
    const auto newIndex = [&](int i) {
      return std::size_t(std::find(kept.begin(), kept.end(), i) - kept.begin());
    };
    TestFixture::AddChainSprings(full, n);
    TestFixture::AddChainSprings(
        twin, n,
        [&](int i, int j) { return newIndex(i) < kept.size() && newIndex(j) < kept.size(); },
        newIndex);
    for (Points* set : {&full, &twin}) {
      const bool isFull = set == &full;
      const auto at = [&](int i) { return isFull ? std::size_t(i) : newIndex(i); };
      set->UstawGrawitacje(this->g);
      set->PrzypnijPunkt(at(7));
      set->DodajKotwice(at(4), T(20), Vec<T, Dim>(4, 0, 0));
      set->ChwycPunkt(at(5), Vec<T, Dim>(5, 2, 0), T(30), T(2));
      set->UstawPromien(at(3), T(0.25));
      set->UstawCialo(at(1), 7);
      if (isFull) {
        set->DodajKotwice(0, T(20), Vec<T, Dim>(0, 0, 0));
        set->PrzypnijPunkt(2);
        set->UstawPromien(6, T(0.5));
      }
    }
    full.Krok(T(1e-3), algorithm);
    // The twin starts from the full set's state after its step (a step of its own first, for
    // the time and the last dt, from which the velocity Verlets predict a damped velocity).
    twin.Krok(T(1e-3), algorithm);
    for (int i : kept) {
      if (i != 7) twin.UstawPolozenie(newIndex(i), full.Polozenie(std::size_t(i)));
      if (i != 7) twin.UstawPredkosc(newIndex(i), full.Predkosc(std::size_t(i)));
    }
    full.UsunPunkty(removed);
    ASSERT_EQ(full.LiczbaPunktow(), kept.size());
    EXPECT_EQ(full.LiczbaSprezyn(), twin.LiczbaSprezyn());
    for (std::size_t s = 0; s < twin.LiczbaSprezyn(); ++s) {
      EXPECT_EQ(full.Sprezyna(s).a, twin.Sprezyna(s).a) << "spring " << s;
      EXPECT_EQ(full.Sprezyna(s).b, twin.Sprezyna(s).b) << "spring " << s;
    }
    EXPECT_EQ(full.PunktyPrzypiete(), std::vector<std::size_t>{4});
    ASSERT_EQ(full.LiczbaKotwic(), 1u);
    EXPECT_EQ(full.OpisKotwicy(0).indeks, 2u);
    ASSERT_TRUE(full.CzyChwycony());
    EXPECT_EQ(full.OpisChwytu()->indeks, 3u);
    for (std::size_t i = 0; i < kept.size(); ++i) {
      EXPECT_EQ(full.Promien(i), i == 1 ? T(0.25) : T(0)) << "point " << i;
      EXPECT_EQ(full.Cialo(i), i == 0 ? 7u : 0u) << "point " << i;
      EXPECT_EQ(full.Masa(i), twin.Masa(i)) << "point " << i;
    }
    for (std::size_t i = 0; i < kept.size(); ++i) {
      EXPECT_EQ(full.Polozenie(i), twin.Polozenie(i)) << "point " << i;
      EXPECT_EQ(full.Predkosc(i), twin.Predkosc(i)) << "point " << i;
    }
    // The structure against the twin, both afresh (the velocity Verlets' kept F(t) is of their
    // predicted velocity, so edits and a fresh evaluation differ by c (v - v_pred)); the kept
    // F(t) against a fresh copy.
    Points fresh = TestFixture::Afresh(full);
    if (algorithm != Algorytm::Verlet) {
      Points incremental = full;
      TestFixture::ExpectSameMotion(incremental, fresh, algorithm);
      fresh = TestFixture::Afresh(full);
    }
    Points twinFresh = TestFixture::Afresh(twin);
    TestFixture::ExpectSameMotion(fresh, twinFresh, algorithm);
  }
}

TYPED_TEST(TopologyTest,
           RemovingAGrabbedPointReleasesTheGrabAndAllOfThemLeavesAnEmptySetThatSteps) {
  using Points = typename TestFixture::Set;
  using T = typename TestFixture::Real;
  Points set;
  for (int i = 0; i < 4; ++i) TestFixture::AddChainPoint(set, i);
  TestFixture::AddChainSprings(set, 4);
  set.ChwycPunkt(2, Vec<T, TestFixture::D>(0, 0, 0), T(10), T(1));
  set.UsunPunkt(2);
  EXPECT_FALSE(set.CzyChwycony());
  EXPECT_EQ(set.LiczbaPunktow(), 3u);
  EXPECT_EQ(set.LiczbaSprezyn(), 2u);  // 0-1 and 1-3 (now 1-2) stay
  EXPECT_EQ(set.Sprezyna(1).a, 1u);
  EXPECT_EQ(set.Sprezyna(1).b, 2u);
  set.UsunPunkty({0, 1, 2});
  EXPECT_EQ(set.LiczbaPunktow(), 0u);
  EXPECT_EQ(set.LiczbaSprezyn(), 0u);
  set.Krok(T(1e-3), Algorytm::VelocityVerlet);
  EXPECT_EQ(set.NumerKroku(), 1u);
}

TYPED_TEST(TopologyTest, ARejectedRemovalNamesTheIndexAndChangesNothing) {
  using Points = typename TestFixture::Set;
  Points set;
  for (int i = 0; i < 4; ++i) TestFixture::AddChainPoint(set, i);
  TestFixture::AddChainSprings(set, 4);
  set.Krok(typename TestFixture::Real(1e-3), Algorytm::VelocityVerlet);
  const auto hash = set.SkrotStanu();
  const auto springs = set.LiczbaSprezyn();
  EXPECT_REJECTED(set.UsunPunkty({1, 4}), "indeks = 4");
  const std::string index = "s = " + std::to_string(springs);
  EXPECT_REJECTED(set.UsunSprezyne(springs), index.c_str());
  EXPECT_EQ(set.SkrotStanu(), hash);
  EXPECT_EQ(set.LiczbaPunktow(), 4u);
  EXPECT_EQ(set.LiczbaSprezyn(), springs);
}

TYPED_TEST(TopologyTest, ACutRopesLowerPartFallsWithItsMomentumGrowingByMgDtAStep) {
  // A rope hanging from a pin, cut in the middle: the springs of the lower part are internal, so
  // its momentum grows by exactly (its mass) g dt a step (up to rounding), whatever the motion.
  using T = typename TestFixture::Real;
  constexpr int Dim = TestFixture::D;
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(NazwaAlgorytmu(algorithm));
    typename TestFixture::Set rope;
    const int n = 12;
    for (int i = 0; i < n; ++i) rope.DodajPunkt(T(0.1), Vec<T, Dim>(0.05 * i, -0.1 * i, 0));
    for (int i = 0; i + 1 < n; ++i)
      rope.DodajSprezyne(std::size_t(i), std::size_t(i + 1), T(200), T(0.05));
    rope.PrzypnijPunkt(0);
    rope.UstawGrawitacje(this->g);
    TestFixture::SolveToRounding(rope);
    const T step = T(1e-3);
    for (int k = 0; k < 100; ++k) rope.Krok(step, algorithm);
    rope.UsunSprezyne(5);  // between points 5 and 6
    const auto lowerMomentum = [&] {
      TWektor<T, Dim> p = TWektor<T, Dim>::Zero();
      for (std::size_t i = 6; i < std::size_t(n); ++i) p += rope.Masa(i) * rope.Predkosc(i);
      return p;
    };
    const T mass = T(0.1) * T(n - 6);
    // Verlet's velocity is central, (r(t + dt) - r(t - dt)) / 2 dt: it sees the cut a step late.
    rope.Krok(step, algorithm);
    TWektor<T, Dim> p = lowerMomentum();
    for (int k = 0; k < 200; ++k) {
      rope.Krok(step, algorithm);
      const TWektor<T, Dim> next = lowerMomentum();
      const T tolerance = algorithm == Algorytm::Verlet
                              ? pointmass_test::VerletRounding<T>(k + 101, T(30))
                              : pointmass_test::Rounding<T>(200) * T(10);
      EXPECT_LT((next - p - mass * this->g * step).norm(), tolerance) << "step " << k;
      p = next;
    }
  }
}

TYPED_TEST(TopologyTest, ASpringBreaksExactlyWhenAMassDroppedOnItPassesTheStrainLimit) {
  // A mass m hung at rest length L from a pin falls: undamped, it oscillates about the static
  // stretch mg/k with amplitude mg/k, so the largest strain is 2 mg / (k L). A limit 5 % below it
  // breaks the spring (once, at a strain within one step of the limit, then m falls freely); 5 %
  // above, never.
  using T = typename TestFixture::Real;
  constexpr int Dim = TestFixture::D;
  const T m = T(0.5), k = T(100), L = T(0.5), gravity = T(9.81);
  const T peak = 2 * m * gravity / (k * L);
  for (Algorytm algorithm : {Algorytm::EulerCromer, Algorytm::Verlet, Algorytm::VelocityVerlet,
                             Algorytm::NiejawnyEuler}) {
    for (const T factor : {T(0.95), T(1.05)}) {
      SCOPED_TRACE(std::string(NazwaAlgorytmu(algorithm)) + " limit x " + std::to_string(factor));
      typename TestFixture::Set set;
      set.DodajPunkt(T(1), Vec<T, Dim>(0, 0, 0));
      set.DodajPunkt(m, Vec<T, Dim>(0, -L, 0));
      set.DodajSprezyne(0, 1, k, T(0));
      set.PrzypnijPunkt(0);
      set.UstawGrawitacje(Vec<T, Dim>(0, -gravity, 0));
      TRozrywanie<T> tearing;
      tearing.wydluzenie = factor * peak;
      set.UstawRozrywanie(tearing);
      const T step = T(2e-4);
      int broke = -1;
      for (int n = 0; n < 5000 && broke < 0; ++n) {
        set.Krok(step, algorithm);
        if (!set.Zerwane().empty()) broke = n;
      }
      if (factor > 1) {
        EXPECT_EQ(broke, -1);
        EXPECT_EQ(set.LiczbaSprezyn(), 1u);
        continue;
      }
      ASSERT_GE(broke, 0);
      EXPECT_EQ(set.LiczbaSprezyn(), 0u);
      ASSERT_EQ(set.Zerwane().size(), 1u);
      const TZerwanaSprezyna<T>& z = set.Zerwane()[0];
      EXPECT_EQ(z.indeks, 0u);
      EXPECT_EQ(z.opis.b, 1u);
      const T stretch = -set.Polozenie(1)(1) - L;  // at the step's end, where it broke
      const T speedBound = std::sqrt(gravity * peak * L * 2);
      EXPECT_GT(stretch, factor * peak * L);
      EXPECT_LT(stretch, factor * peak * L + speedBound * step * T(1.01));
      EXPECT_NEAR(z.napiecie, k * stretch, k * stretch * T(1e-4));
      EXPECT_NEAR(z.energia, k * stretch * stretch / 2, k * stretch * stretch * T(1e-4));
      // From then on m falls freely: v grows by g dt a step.
      const T v0 = set.Predkosc(1)(1);
      for (int n = 0; n < 10; ++n) set.Krok(step, algorithm);
      if (algorithm != Algorytm::Verlet) {  // its central velocity lags the break by a step
        EXPECT_NEAR(set.Predkosc(1)(1) - v0, -gravity * 10 * step, gravity * step * T(1e-3));
      }
    }
  }
}

TYPED_TEST(TopologyTest, ATensionLimitBreaksOnlyTheSpringThatPassesIt) {
  // A chain of three masses hanging from a pin: the top spring carries the weight of all three,
  // the next two, the last one. A tension limit between 2 and 3 weights breaks the top one only.
  using T = typename TestFixture::Real;
  constexpr int Dim = TestFixture::D;
  const T m = T(0.2), gravity = T(9.81);
  typename TestFixture::Set set;
  set.DodajPunkt(T(1), Vec<T, Dim>(0, 0, 0));
  for (int i = 1; i <= 3; ++i) set.DodajPunkt(m, Vec<T, Dim>(0, -0.2 * i, 0));
  for (int i = 0; i < 3; ++i)
    set.DodajSprezyne(std::size_t(i), std::size_t(i + 1), T(500), T(5), T(0.2));
  set.PrzypnijPunkt(0);
  set.UstawGrawitacje(Vec<T, Dim>(0, -gravity, 0));
  for (int n = 0; n < 20000; ++n) set.Krok(T(2e-4), Algorytm::VelocityVerlet);  // at rest
  EXPECT_NEAR(set.DlugoscSprezyny(0) - T(0.2), 3 * m * gravity / T(500), T(1e-4));
  TRozrywanie<T> tearing;
  tearing.sila = T(2.5) * m * gravity;
  set.UstawRozrywanie(tearing);
  set.Krok(T(2e-4), Algorytm::VelocityVerlet);
  ASSERT_EQ(set.Zerwane().size(), 1u);
  EXPECT_EQ(set.Zerwane()[0].indeks, 0u);
  EXPECT_NEAR(set.Zerwane()[0].napiecie, 3 * m * gravity, m * gravity * T(0.01));
  EXPECT_EQ(set.LiczbaSprezyn(), 2u);
  EXPECT_EQ(set.Sprezyna(0).a, 1u);  // the old spring 1 moved down
  set.Krok(T(2e-4), Algorytm::VelocityVerlet);
  EXPECT_TRUE(set.Zerwane().empty());
}

TYPED_TEST(TopologyTest, BadTearingLimitsAreRejectedByName) {
  using T = typename TestFixture::Real;
  typename TestFixture::Set set;
  for (const T bad :
       {T(0), T(-1), std::numeric_limits<T>::quiet_NaN(), -std::numeric_limits<T>::infinity()}) {
    TRozrywanie<T> tearing;
    tearing.wydluzenie = bad;
    EXPECT_REJECTED(set.UstawRozrywanie(tearing), "wydluzenie");
    tearing = {};
    tearing.sila = bad;
    EXPECT_REJECTED(set.UstawRozrywanie(tearing), "sila");
  }
  EXPECT_FALSE(set.Rozrywanie().Aktywne());
}

}  // namespace topology_test
