// TZbiorPunktowMaterialnych against closed forms: free fall, drag, impulses, pins, the grab
// spring, contact with restitution and friction, and the diagnostics of a hand-computed state.
#include <cmath>
#include <vector>

#include "test_support.hpp"

namespace {

using namespace pointmass;
using pointmass_test::Vec;

template <typename C>
class PointSetTest : public ::testing::Test {
 protected:
  using Scalar = typename C::Scalar;
  static constexpr int D = C::kDim;
  using Set = TZbiorPunktowMaterialnych<Scalar, D>;
  using Vector = TWektor<Scalar, D>;

  const Vector g = Vec<Scalar, D>(0, -9.81, 0);
  const Scalar dt = Scalar(0.01);
  const int steps = 100;

  /// Two unconnected points falling under gravity.
  Set FallingPair() const {
    Set set;
    set.DodajPunkt(Scalar(2), Vec<Scalar, D>(0.5, 10, -1), Vec<Scalar, D>(1, 2, 0.5));
    set.DodajPunkt(Scalar(0.5), Vec<Scalar, D>(-3, 4, 2), Vec<Scalar, D>(0, -1, 3));
    set.UstawGrawitacje(g);
    return set;
  }

  Scalar Tolerance(const Vector& scale, double operations) const {
    return pointmass_test::Rounding<Scalar>(operations) * (scale.norm() + Scalar(1));
  }
};
TYPED_TEST_SUITE(PointSetTest, pointmass_test::AllConfigs);

TYPED_TEST(PointSetTest, FreeFallMatchesEachMethodsClosedForm) {
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  // bias: the g t dt / 2 term, -1 for Euler, +1 for Euler-Cromer, 0 for both Verlets.
  const std::pair<Algorytm, T> cases[] = {{Algorytm::Euler, T(-1)},
                                          {Algorytm::EulerCromer, T(1)},
                                          {Algorytm::Verlet, T(0)},
                                          {Algorytm::VelocityVerlet, T(0)}};
  for (const auto& [algorithm, bias] : cases) {
    SCOPED_TRACE(std::string(NazwaAlgorytmu(algorithm)));
    auto set = this->FallingPair();
    const auto start = set.Polozenia();
    const auto startVelocity = set.Predkosci();
    for (int i = 0; i < this->steps; ++i) set.Krok(this->dt, algorithm);
    const T t = set.Czas();
    for (std::size_t p = 0; p < 2; ++p) {
      const V expected = V(start.col(p)) + V(startVelocity.col(p)) * t +
                         this->g * (t * t / T(2) + bias * t * this->dt / T(2));
      if (algorithm == Algorytm::Verlet) {
        EXPECT_LE((set.Polozenie(p) - expected).norm(),
                  pointmass_test::VerletRounding(this->steps, expected.norm() + T(1)));
        continue;  // its velocity is a difference quotient of those positions
      }
      EXPECT_LE((set.Polozenie(p) - expected).norm(), this->Tolerance(expected, 16 * this->steps));
      // Every algorithm reports the velocity of the same instant as the position.
      const V expectedVelocity = V(startVelocity.col(p)) + this->g * t;
      // Verlet's velocity is a difference of positions: rounding of |r| / dt.
      const V scale = expectedVelocity + V::Constant(expected.norm() / this->dt);
      EXPECT_LE((set.Predkosc(p) - expectedVelocity).norm(), this->Tolerance(scale, 16 * this->steps));
    }
  }
}

TYPED_TEST(PointSetTest, VerletStaysExactForFreeFallWithChangingDt) {
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  auto set = this->FallingPair();
  const V r0 = set.Polozenie(0), v0 = set.Predkosc(0);
  const T sequence[] = {T(0.01), T(0.02), T(0.005), T(0.013)};
  for (int round = 0; round < 20; ++round)
    for (T step : sequence) set.Krok(step, Algorytm::Verlet);
  const T t = set.Czas();
  const V expected = r0 + v0 * t + this->g * (t * t / T(2));
  EXPECT_LE((set.Polozenie(0) - expected).norm(), pointmass_test::VerletRounding(80, expected.norm() + T(1)));
}

TYPED_TEST(PointSetTest, TwoPhaseStepEqualsKrokAndPrepareChangesNothing) {
  auto a = this->FallingPair(), b = this->FallingPair();
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    const auto before = a.Polozenia();
    a.PrzygotujRuch(this->dt, algorithm);
    EXPECT_EQ(a.Polozenia(), before);
    a.WykonajRuch();
    b.Krok(this->dt, algorithm);
    EXPECT_EQ(a.Polozenia(), b.Polozenia());
    EXPECT_EQ(a.Predkosci(), b.Predkosci());
  }
  EXPECT_EQ(a.NumerKroku(), 4u);
}

TYPED_TEST(PointSetTest, LinearDragDecaysGeometricallyUnderEulerCromer) {
  // v' = v - (gamma/m) v dt: v_n = v0 (1 - gamma dt / m)^n exactly.
  using T = typename TypeParam::Scalar;
  typename TestFixture::Set set;
  const T m = T(2), gamma = T(3);
  set.DodajPunkt(m, Vec<T, TestFixture::D>(0, 0, 0), Vec<T, TestFixture::D>(4, -2, 1));
  set.UstawOporLiniowy(gamma);
  const auto v0 = set.Predkosc(0);
  for (int i = 0; i < this->steps; ++i) set.Krok(this->dt, Algorytm::EulerCromer);
  const T factor = std::pow(T(1) - gamma * this->dt / m, T(this->steps));
  EXPECT_LE((set.Predkosc(0) - v0 * factor).norm(), this->Tolerance(v0, 8 * this->steps));
}

TYPED_TEST(PointSetTest, ExternalForceActsForOneStepOnly) {
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  typename TestFixture::Set set;
  set.DodajPunkt(T(2), V::Zero());
  const V force = Vec<T, TestFixture::D>(10, 0, -4);
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(std::string(NazwaAlgorytmu(algorithm)));
    set.UstawPredkosc(0, V::Zero());
    set.Krok(this->dt, algorithm);  // so that Verlet kicks with a history of its own
    set.DodajSileZewnetrzna(0, force);
    set.Krok(this->dt, algorithm);
    const V impulse = force * (this->dt / T(2));  // F dt / m
    EXPECT_LE((set.Predkosc(0) - impulse).norm(), this->Tolerance(impulse, 8));
    set.Krok(this->dt, algorithm);
    EXPECT_LE((set.Predkosc(0) - impulse).norm(), this->Tolerance(impulse, 8));
  }
}

TYPED_TEST(PointSetTest, UserForceEqualToGravityGivesTheSameMotion) {
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  auto withGravity = this->FallingPair();
  auto withUserForce = this->FallingPair();
  withUserForce.UstawGrawitacje(V::Zero());
  const V gravity = this->g;
  withUserForce.UstawSileUzytkownika([&withUserForce, gravity](std::size_t i, const V&, const V&, T) -> V {
    return withUserForce.Masa(i) * gravity;
  });
  for (int i = 0; i < 20; ++i) {
    withGravity.Krok(this->dt, Algorytm::VelocityVerlet);
    withUserForce.Krok(this->dt, Algorytm::VelocityVerlet);
  }
  EXPECT_LE((withGravity.Polozenia() - withUserForce.Polozenia()).norm(),
            this->Tolerance(withGravity.Polozenie(0), 100));
}

TYPED_TEST(PointSetTest, PinnedPointsHoldOrFollowTheirPath) {
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  auto set = this->FallingPair();
  const V fixed = set.Polozenie(0);
  set.PrzypnijPunkt(0);
  const V start = set.Polozenie(1), velocity = Vec<T, TestFixture::D>(0.5, 0, -0.25);
  set.PrzypnijPunkt(1, [start, velocity](T t) -> V { return start + velocity * t; });
  for (Algorytm algorithm : WszystkieAlgorytmy)
    for (int i = 0; i < 10; ++i) set.Krok(this->dt, algorithm);
  EXPECT_EQ(set.Polozenie(0), fixed);
  EXPECT_EQ(set.Predkosc(0), V::Zero());
  EXPECT_LE((set.Polozenie(1) - (start + velocity * set.Czas())).norm(), this->Tolerance(start, 200));
  EXPECT_LE((set.Predkosc(1) - velocity).norm(), T(1e-3) * velocity.norm());
  set.OdepnijPunkt(0);
  set.Krok(this->dt, Algorytm::EulerCromer);
  EXPECT_LT(set.Polozenie(0)(1), fixed(1));  // free again: it falls
}

TYPED_TEST(PointSetTest, GrabSpringHoldsThePointWhereGravityBalancesIt) {
  // Static equilibrium of -k (r - target) + m g = 0: r = target + m g / k.
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  typename TestFixture::Set set;
  const T m = T(0.5), k = T(200);
  set.DodajPunkt(m, Vec<T, TestFixture::D>(1, 0, 0));
  set.UstawGrawitacje(this->g);
  const V target = Vec<T, TestFixture::D>(0, 1, 0.5);
  set.ChwycPunkt(0, target, k, TlumienieWzgledne(k, m, T(0.7)));
  EXPECT_TRUE(set.CzyChwycony());
  const T startDistance = (set.Polozenie(0) - target).norm();
  for (int i = 0; i < 1000; ++i) set.Krok(T(0.002), Algorytm::VelocityVerlet);
  const V expected = target + this->g * (m / k);
  EXPECT_LT((set.Polozenie(0) - expected).norm(), T(1e-4) * startDistance);
  set.PuscPunkt();
  set.Krok(T(0.002), Algorytm::VelocityVerlet);
  EXPECT_FALSE(set.CzyChwycony());
}

TYPED_TEST(PointSetTest, FloorStopsAFallingPointAndRestitutionSetsTheBounce) {
  // Dropped from h with e = 0.5, the first bounce rises to e^2 h (to O(dt)); no point ever lies
  // below the floor beyond rounding.
  using T = typename TypeParam::Scalar;
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(std::string(NazwaAlgorytmu(algorithm)));
    typename TestFixture::Set set;
    const T h = T(1);
    set.DodajPunkt(T(1), Vec<T, TestFixture::D>(0, h, 0));
    set.UstawGrawitacje(this->g);
    TPlaszczyzna<T, TestFixture::D> floor;
    floor.restytucja = T(0.5);
    floor.tarcie = T(0);
    set.DodajPlaszczyzne(floor);
    T lowest = h, apex = 0;
    bool bounced = false;
    // dt = 1 ms: at smaller steps float's rounding of position Verlet dominates (test_support.hpp).
    for (int i = 0; i < 1200; ++i) {
      set.Krok(T(1e-3), algorithm);
      const T y = set.Polozenie(0)(1);
      lowest = std::min(lowest, y);
      if (set.LiczbaKontaktow() > 0) bounced = true;
      if (bounced && !(set.Predkosc(0)(1) < 0)) apex = std::max(apex, y);
      if (bounced && set.Predkosc(0)(1) < 0 && apex > 0) break;
    }
    EXPECT_GE(lowest, -pointmass_test::Rounding<T>(4));
    EXPECT_NEAR(apex, T(0.25) * h, T(0.01) * h);
  }
}

TYPED_TEST(PointSetTest, FrictionStopsASlidingPointAfterVSquaredOverTwoMuG) {
  using T = typename TypeParam::Scalar;
  typename TestFixture::Set set;
  const T mu = T(0.4), v0 = T(2);
  set.DodajPunkt(T(1), Vec<T, TestFixture::D>(0, 0, 0), Vec<T, TestFixture::D>(v0, 0, 0));
  set.UstawGrawitacje(this->g);
  TPlaszczyzna<T, TestFixture::D> floor;
  floor.restytucja = T(0);
  floor.tarcie = mu;
  set.DodajPlaszczyzne(floor);
  for (int i = 0; i < 20000; ++i) set.Krok(T(1e-4), Algorytm::EulerCromer);
  const T expected = v0 * v0 / (T(2) * mu * T(9.81));
  EXPECT_NEAR(set.Polozenie(0)(0), expected, T(0.01) * expected);
  EXPECT_EQ(set.Predkosc(0)(0), T(0));
}

TYPED_TEST(PointSetTest, DiagnosticsOfAHandComputedState) {
  using T = typename TypeParam::Scalar;
  constexpr int Dim = TestFixture::D;
  typename TestFixture::Set set;
  set.DodajPunkt(T(1), Vec<T, Dim>(0, 0, 0), Vec<T, Dim>(1, 0, 0));
  set.DodajPunkt(T(3), Vec<T, Dim>(0, 2, 0), Vec<T, Dim>(0, 0, 0));
  set.DodajSprezyne(0, 1, T(10), T(0), T(1.5));  // stretched by 0.5: U = 10 * 0.25 / 2
  set.UstawGrawitacje(this->g);
  set.DodajKotwice(1, T(4), Vec<T, Dim>(1, 2, 0));  // |r - r0| = 1: U = 2
  EXPECT_FLOAT_EQ(float(set.EnergiaKinetyczna()), 0.5f);
  EXPECT_FLOAT_EQ(float(set.EnergiaPotencjalnaSprezyn()), 1.25f);
  EXPECT_FLOAT_EQ(float(set.EnergiaPotencjalnaGrawitacji()), float(3 * 9.81 * 2));
  EXPECT_FLOAT_EQ(float(set.EnergiaPotencjalnaKotwic()), 2.0f);
  EXPECT_FLOAT_EQ(float(set.EnergiaCalkowita()), float(0.5 + 1.25 + 3 * 9.81 * 2 + 2));
  EXPECT_EQ(set.Ped(), (Vec<T, Dim>(1, 0, 0)));
  EXPECT_EQ(set.SrodekMasy(), (Vec<T, Dim>(0, 1.5, 0)));
  EXPECT_EQ(set.DlugoscSprezyny(0), T(2));
  EXPECT_EQ(set.MomentPedu()(Dim == 3 ? 2 : 0), T(0));  // r0 = 0 carries the only velocity
  set.UstawPolozenie(0, Vec<T, Dim>(0, 1, 0));          // now L_z = m (x vy - y vx) = -1
  EXPECT_EQ(set.MomentPedu()(Dim == 3 ? 2 : 0), T(-1));
}

TYPED_TEST(PointSetTest, PredictedStabilityLimitIsExactForOneSpring) {
  // Two masses m on a spring k: w^2 = k / m_red = 2k/m, and Gershgorin gives exactly that.
  using T = typename TypeParam::Scalar;
  typename TestFixture::Set set;
  set.DodajPunkt(T(2), Vec<T, TestFixture::D>(0, 0, 0));
  set.DodajPunkt(T(2), Vec<T, TestFixture::D>(1, 0, 0));
  set.DodajSprezyne(0, 1, T(50), T(0));
  EXPECT_NEAR(set.MaksymalnyStabilnyKrokBezTlumienia(), T(2) / std::sqrt(T(50)), T(1e-5));
  set.Krok(T(0.1), Algorytm::EulerCromer);
  EXPECT_TRUE(set.Diagnoza().krokWGranicyStabilnosci);
  set.Krok(T(0.5), Algorytm::EulerCromer);
  EXPECT_FALSE(set.Diagnoza().krokWGranicyStabilnosci);
  EXPECT_TRUE(set.Diagnoza().stanSkonczony);
}

TYPED_TEST(PointSetTest, DampedStabilityLimitIsExactForOneDampedAnchor) {
  // One anchored point is the test oscillator itself: at the predicted dt the step's spectral
  // radius is 1; 2% above it the energy grows, 2% below it it does not.
  using T = typename TypeParam::Scalar;
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(std::string(NazwaAlgorytmu(algorithm)));
    auto set = sceny::Oscylator<T, TestFixture::D>(T(1), T(100), Vec<T, TestFixture::D>(1, 0, 0));
    set.UstawOporLiniowy(T(4));  // zeta = 0.2
    const T limit = set.MaksymalnyStabilnyKrok(algorithm);
    ASSERT_GT(limit, T(0));
    if (algorithm == Algorytm::EulerCromer) {
      // Jury's criterion on its step map: (w dt)^2 + 2 (gamma/w) (w dt) < 4.
      EXPECT_NEAR(limit, (std::sqrt(T(0.16) + T(4)) - T(0.4)) / T(10), T(1e-5));
    } else if (algorithm == Algorytm::Euler) {
      EXPECT_NEAR(limit, T(0.04), T(1e-4));  // dt < gamma / w^2
    } else {
      EXPECT_LT(limit, T(0.2));  // damping lowers the Verlets' limit
    }
    for (const auto& [factor, grows] : {std::pair{T(0.98), false}, std::pair{T(1.02), true}}) {
      auto run = set;
      for (int i = 0; i < 3000; ++i) run.Krok(limit * factor, algorithm);
      EXPECT_EQ(!(std::abs(run.Polozenie(0)(0)) <= T(1)), grows) << "at " << factor << " of the limit";
    }
  }
  sceny::TUstawieniaKostki<T> cube;
  cube.zeta = T(0.3);
  const auto jelly = sceny::Kostka(cube);
  EXPECT_LT(jelly.MaksymalnyStabilnyKrok(Algorytm::VelocityVerlet), jelly.MaksymalnyStabilnyKrokBezTlumienia());
}

TYPED_TEST(PointSetTest, CoincidentSpringEndsGiveZeroForceNotNaN) {
  using T = typename TypeParam::Scalar;
  typename TestFixture::Set set;
  set.DodajPunkt(T(1), Vec<T, TestFixture::D>(1, 1, 1));
  set.DodajPunkt(T(1), Vec<T, TestFixture::D>(1, 1, 1));
  set.DodajSprezyne(0, 1, T(100), T(1), T(0.5));
  for (Algorytm algorithm : WszystkieAlgorytmy) set.Krok(T(0.01), algorithm);
  EXPECT_TRUE(set.Diagnoza().stanSkonczony);
  EXPECT_EQ(set.Polozenie(0), (Vec<T, TestFixture::D>(1, 1, 1)));
}

}  // namespace
