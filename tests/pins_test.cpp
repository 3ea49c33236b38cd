// Kinematic points (pins.hpp): fixed or on a path, whatever the forces and the algorithm.
#include <cmath>
#include <limits>

#include "test_support.hpp"

namespace pins_test {

using namespace pointmass;
using pointmass_test::Vec;

template <typename C>
class PinTest : public pointmass_test::SetTest<C> {
 protected:
  /// The falling pair joined by a damped spring, point 0 pinned where it starts.
  typename pointmass_test::SetTest<C>::Set PinnedSpringPair() const {
    using T = typename C::Scalar;
    auto set = this->FallingPair();
    set.DodajSprezyne(0, 1, T(20), T(0.5));
    set.PrzypnijPunkt(0);
    return set;
  }
};
TYPED_TEST_SUITE(PinTest, pointmass_test::AllConfigs);

TYPED_TEST(PinTest, PinnedPointsHoldOrFollowTheirPath) {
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
  EXPECT_LE((set.Polozenie(1) - (start + velocity * set.Czas())).norm(),
            this->Tolerance(start, 200));
  EXPECT_LE((set.Predkosc(1) - velocity).norm(), T(1e-3) * velocity.norm());
  set.OdepnijPunkt(0);
  set.Krok(this->dt, Algorytm::EulerCromer);
  EXPECT_LT(set.Polozenie(0)(1), fixed(1));  // free again: it falls
}

TYPED_TEST(PinTest, APinsPointIsCheckedAsThePinLeavesIt) {
  // A NaN force on a pinned point moves nothing (the pin sets the point), nor its neighbour on a
  // damped spring, so the step's state is finite; a path whose velocity (r(t + dt) - r(t)) / dt
  // overflows is reported, with its point. Under every algorithm: a first-order step checks its
  // blocks before its pins set their points, the Verlets' half kicks come after them.
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(NazwaAlgorytmu(algorithm));
    auto set = this->PinnedSpringPair();
    set.UstawSileUzytkownika([](std::size_t i, const V&, const V&, T) -> V {
      return i == 0 ? V::Constant(std::numeric_limits<T>::quiet_NaN()) : V::Zero();
    });
    for (int k = 0; k < 3; ++k) set.Krok(this->dt, algorithm);
    EXPECT_EQ(set.Status().krokNieskonczony, 0u);
    EXPECT_TRUE(set.Diagnoza().stanSkonczony);

    auto far = this->FallingPair();
    const T big = std::numeric_limits<T>::max() / T(2);
    far.UstawPolozenie(1, V::Constant(-big));
    far.PrzypnijPunkt(1, [big](T t) -> V { return V::Constant(t > T(0) ? big : -big); });
    far.Krok(this->dt, algorithm);
    EXPECT_EQ(far.Status().krokNieskonczony, 1u);
    EXPECT_EQ(far.Status().punktNieskonczony, 1u);
  }
}

TYPED_TEST(PinTest, MovingAPinnedPointMovesItsPinAndTheStepTakesItThere) {
  // A kinematic target set each frame: the point is not teleported, the next step takes it to the
  // target with the velocity that does it, (target - r) / dt, which the springs' dashpots see.
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(NazwaAlgorytmu(algorithm));
    auto set = this->PinnedSpringPair();
    const V start = set.Polozenie(0), target = start + Vec<T, TestFixture::D>(0.02, -0.01, 0.03);
    set.UstawPolozenie(0, target);
    EXPECT_EQ(set.Polozenie(0), start);  // until the step
    set.Krok(this->dt, algorithm);
    EXPECT_EQ(set.Polozenie(0), target);
    EXPECT_LE((set.Predkosc(0) - (target - start) / this->dt).norm(),
              this->Tolerance(start, 8) / this->dt);
    set.Krok(this->dt, algorithm);
    EXPECT_EQ(set.Polozenie(0), target);  // held there
    EXPECT_EQ(set.Predkosc(0), V::Zero());
    // A pin's velocity is its own, and a path sets its point's position: both are named.
    EXPECT_REJECTED(set.UstawPredkosc(0, V::Ones()), "UstawPredkosc", "indeks = 0", "is pinned");
    set.PrzypnijPunkt(1, [target](T) { return target; });
    EXPECT_REJECTED(set.UstawPolozenie(1, V::Zero()), "UstawPolozenie", "indeks = 1",
                    "follows a path");
    EXPECT_EQ(set.Polozenie(1), target);
  }
}

}  // namespace pins_test
