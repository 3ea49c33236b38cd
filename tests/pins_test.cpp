// Kinematic points (pins.hpp): fixed or on a path, whatever the forces and the algorithm.
#include <cmath>

#include "test_support.hpp"

namespace pins_test {

using namespace pointmass;
using pointmass_test::Vec;

template <typename C>
class PinTest : public pointmass_test::SetTest<C> {};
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

}  // namespace pins_test
