// Contact with planes (plane_contact.hpp): the bounce height from restitution, the sliding
// distance from Coulomb friction.
#include <cmath>

#include "test_support.hpp"

namespace contact_test {

using namespace pointmass;
using pointmass_test::Vec;

template <typename C>
class ContactTest : public pointmass_test::SetTest<C> {};
TYPED_TEST_SUITE(ContactTest, pointmass_test::AllConfigs);

TYPED_TEST(ContactTest, FloorStopsAFallingPointAndRestitutionSetsTheBounce) {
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
    // Implicit Euler's contacts are inelastic (detail/implicit_solver.hpp): it lands and stays.
    EXPECT_NEAR(apex, algorithm == Algorytm::NiejawnyEuler ? T(0) : T(0.25) * h, T(0.01) * h);
  }
}

TYPED_TEST(ContactTest, FrictionStopsASlidingPointAfterVSquaredOverTwoMuG) {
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

}  // namespace contact_test
