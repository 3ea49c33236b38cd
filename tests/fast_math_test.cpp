// The checks of non-finite values survive -ffast-math, which many engines build with: under it
// std::isfinite and Eigen's allFinite() fold to true (the compiler assumes no NaN or infinity),
// so the library reads finiteness off the bits (detail/finite.hpp). This file is built with
// -ffast-math (tests/CMakeLists.txt), header-only; it steps with the algorithm known at compile
// time, so that it compiles two algorithms, not all five twice.
#include <limits>

#include "test_support.hpp"

namespace fast_math_test {

using namespace pointmass;
using pointmass_test::Vec;

TEST(FastMath, NonFiniteInputIsStillRejected) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  pointmass_test::Set<double> set;
  EXPECT_REJECTED(set.DodajPunkt(1.0, Vec<double, 3>(nan, 0, 0)), "polozenie");
  EXPECT_REJECTED(set.DodajPunkt(inf, Vec<double, 3>(0, 0, 0)), "masa");
  set.DodajPunkt(1.0, Vec<double, 3>(0, 0, 0));
  EXPECT_REJECTED(set.Krok<Algorytm::VelocityVerlet>(nan), "krokCzasowy");
  EXPECT_REJECTED(set.UstawGrawitacje(Vec<double, 3>(0, -inf, 0)), "grawitacja");
  EXPECT_EQ(set.LiczbaPunktow(), 1u);
}

TEST(FastMath, DiagnosisStillSeesANonFiniteState) {
  // A user force is trusted to be finite; when it is not, the state turns NaN and Diagnoza says so.
  pointmass_test::Set<float, 2> set;
  set.DodajPunkt(1.0f, Vec<float, 2>(0, 0));
  set.UstawSileUzytkownika(
      [](std::size_t, const TWektor<float, 2>&, const TWektor<float, 2>&, float) {
        return Vec<float, 2>(std::numeric_limits<float>::quiet_NaN(), 0);
      });
  EXPECT_TRUE(set.Diagnoza().stanSkonczony);
  set.Krok<Algorytm::EulerCromer>(0.01f);
  EXPECT_FALSE(set.Diagnoza().stanSkonczony);
}

}  // namespace fast_math_test
