// TZbiorPunktowMaterialnych against closed forms: free fall under each algorithm, Verlet with a
// changing dt, the two-phase step, building all or nothing, and the diagnostics of a
// hand-computed state. Forces, pins, contact and stability have their own tests.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace point_set_test {

using namespace pointmass;
using pointmass_test::Vec;

template <typename C>
class PointSetTest : public pointmass_test::SetTest<C> {};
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
      EXPECT_LE((set.Predkosc(p) - expectedVelocity).norm(),
                this->Tolerance(scale, 16 * this->steps));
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
  EXPECT_LE((set.Polozenie(0) - expected).norm(),
            pointmass_test::VerletRounding(80, expected.norm() + T(1)));
}

TYPED_TEST(PointSetTest, VerletKeepsTheVelocityThroughStepsBelowThePositionsResolution) {
  // As for the single point: steps that move no position by a whole ulp, first or between
  // ordinary ones, one or several in a row, leave Verlet on the closed form of free fall.
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  const T tiny = T(1e-17), least = std::numeric_limits<T>::denorm_min(), step = this->dt;
  for (const auto& sequence :
       {std::vector<T>{step, tiny, step, least, step, tiny, tiny, step},
        std::vector<T>{least, step, least, least, tiny, step, tiny, tiny, step}}) {
    auto set = this->FallingPair();
    const V r0 = set.Polozenie(0), v0 = set.Predkosc(0);
    for (T h : sequence) set.Krok(h, Algorytm::Verlet);
    const T t = set.Czas();
    const V r = r0 + v0 * t + this->g * (t * t / T(2)), v = v0 + this->g * t;
    EXPECT_LE((set.Polozenie(0) - r).norm(), this->Tolerance(r, 64));
    EXPECT_LE((set.Predkosc(0) - v).norm(), this->Tolerance(r, 64) / step);
  }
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

TYPED_TEST(PointSetTest, TheSetCannotBeChangedFromInsideItsStep) {
  // A user force that tries to add a point is refused (the step holds references into the set);
  // reading the set from it is fine, and the step goes on.
  using T = typename TestFixture::Scalar;
  using V = typename TestFixture::Vector;
  auto set = this->FallingPair();
  std::string refused;
  std::size_t seen = 0;
  set.UstawSileUzytkownika([&](std::size_t, const V&, const V&, T) -> V {
    seen = set.LiczbaPunktow();
    refused = pointmass_test::RejectionMessage([&] { set.DodajPunkt(T(1), V::Zero()); });
    return V::Zero();
  });
  set.Krok(this->dt, Algorytm::VelocityVerlet);
  EXPECT_NE(refused.find("middle of a step"), std::string::npos) << refused;
  EXPECT_EQ(seen, 2u);
  EXPECT_EQ(set.LiczbaPunktow(), 2u);
  EXPECT_EQ(set.NumerKroku(), 1u);
  // After the step, changes are welcome again.
  set.UstawSileUzytkownika({});
  EXPECT_EQ(set.DodajPunkt(T(1), V::Zero()), 2u);
}

#if POINTMASS_HAS_EXCEPTIONS
TYPED_TEST(PointSetTest, AThrowingForceLeavesNothingPreparedAndTheStateAsItWas) {
  // An earlier prepared step must not be committed after a later PrzygotujRuch threw part way.
  using T = typename TestFixture::Scalar;
  using V = typename TestFixture::Vector;
  auto set = this->FallingPair();
  bool fail = false;
  set.UstawSileUzytkownika([&](std::size_t i, const V&, const V&, T) -> V {
    if (fail && i == 1) throw std::runtime_error("the game's force failed");
    return V::Zero();
  });
  set.Krok(this->dt, Algorytm::VelocityVerlet);
  const auto before = set.Polozenia();
  set.PrzygotujRuch(this->dt, Algorytm::EulerCromer);
  fail = true;
  EXPECT_THROW(set.PrzygotujRuch(T(2) * this->dt, Algorytm::EulerCromer), std::runtime_error);
  EXPECT_REJECTED(set.WykonajRuch(), "no prepared motion");
  EXPECT_EQ(set.Polozenia(), before);
  fail = false;
  auto reference = this->FallingPair();
  reference.Krok(this->dt, Algorytm::VelocityVerlet);
  set.Krok(this->dt, Algorytm::VelocityVerlet);
  reference.Krok(this->dt, Algorytm::VelocityVerlet);
  EXPECT_EQ(set.Polozenia(), reference.Polozenia());
}
#endif

TYPED_TEST(PointSetTest, ADiscardedFirstOrderStepDoesNotDisturbTheVerletsForce) {
  // Velocity Verlet keeps F(t) from its last step, with the damping's predicted velocity; a
  // first-order PrzygotujRuch that is never committed must leave it alone.
  using T = typename TestFixture::Scalar;
  auto a = this->FallingPair();
  a.DodajSprezyne(0, 1, T(50), T(2), T(3));
  auto b = a;
  for (int i = 0; i < 5; ++i)
    for (auto* set : {&a, &b}) set->Krok(this->dt, Algorytm::VelocityVerlet);
  a.PrzygotujRuch(this->dt, Algorytm::EulerCromer);  // discarded
  for (int i = 0; i < 100; ++i)
    for (auto* set : {&a, &b}) set->Krok(this->dt, Algorytm::VelocityVerlet);
  EXPECT_EQ(a.Polozenia(), b.Polozenia());
  EXPECT_EQ(a.Predkosci(), b.Predkosci());
}

TYPED_TEST(PointSetTest, StatusNamesTheFirstStepThatLeftANonFiniteState) {
  // A user force turns NaN for point 1 from step 4 on: Status() names step 4 and point 1 under
  // every algorithm, keeps them through later steps, and forgets them on ZerujStatus().
  using T = typename TestFixture::Scalar;
  using V = typename TestFixture::Vector;
  for (Algorytm algorytm : WszystkieAlgorytmy) {
    auto set = this->FallingPair();
    set.UstawSileUzytkownika([&](std::size_t i, const V&, const V&, T) -> V {
      V f = V::Zero();
      if (i == 1 && set.NumerKroku() >= 3) f(0) = std::numeric_limits<T>::quiet_NaN();
      return f;
    });
    for (int k = 0; k < 3; ++k) set.Krok(this->dt, algorytm);
    EXPECT_EQ(set.Status().krokNieskonczony, 0u) << NazwaAlgorytmu(algorytm);
    for (int k = 0; k < 3; ++k) set.Krok(this->dt, algorytm);
    EXPECT_EQ(set.Status().krokNieskonczony, 4u) << NazwaAlgorytmu(algorytm);
    EXPECT_EQ(set.Status().punktNieskonczony, 1u) << NazwaAlgorytmu(algorytm);
    EXPECT_EQ(set.Status().krokNieskonczony == 0, set.Diagnoza().stanSkonczony);
    set.ZerujStatus();
    EXPECT_EQ(set.Status().krokNieskonczony, 0u);
  }
}

TYPED_TEST(PointSetTest, StatusNamesTheFirstStepFasterThanTheBound) {
  // Free fall from v0: |v(t)| passes vmax at a time the closed form gives; the status names the
  // first step that ends past it, and the point.
  using T = typename TestFixture::Scalar;
  auto set = this->FallingPair();
  EXPECT_EQ(set.GranicaPredkosci(), std::numeric_limits<T>::infinity());
  EXPECT_REJECTED(set.UstawGranicePredkosci(T(-1)), "vmax", "-1");
  EXPECT_REJECTED(set.UstawGranicePredkosci(std::numeric_limits<T>::quiet_NaN()), "vmax");
  const T vmax = T(8);
  set.UstawGranicePredkosci(vmax);
  std::size_t expected = 0;
  for (std::size_t k = 1; k <= 400 && expected == 0; ++k) {
    for (std::size_t i = 0; i < 2; ++i) {
      const typename TestFixture::Vector v = set.Predkosc(i) + this->g * (T(k) * this->dt);
      if (v.norm() > vmax * T(1.001) && expected == 0) expected = k;
    }
  }
  ASSERT_GT(expected, 1u);
  for (std::size_t k = 0; k < expected + 5; ++k) set.Krok(this->dt, Algorytm::EulerCromer);
  EXPECT_NEAR(double(set.Status().krokPonadGranica), double(expected), 1.0);
  EXPECT_EQ(set.Status().krokNieskonczony, 0u);
  EXPECT_GT(set.Predkosc(set.Status().punktPonadGranica).norm(), vmax);
}

}  // namespace point_set_test
