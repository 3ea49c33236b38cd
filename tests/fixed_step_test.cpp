// The frame loop (fixed_step.hpp): any sequence of frame times gives the bits of the same fixed
// steps; the interpolated positions lie between the last two states; the cap drops time and says
// how much; a frame of 0 is a no-op; a throwing step leaves the driver as it was.
#include <cmath>
#include <random>
#include <stdexcept>

#include "test_support.hpp"

namespace fixed_step_test {

using namespace pointmass;
using pointmass_test::Vec;

template <typename C>
class FixedStepTest : public pointmass_test::SetTest<C> {
 protected:
  using Real = typename C::Scalar;
  /// A damped rope falling under gravity onto a floor: springs, contact and damping in one.
  typename pointmass_test::SetTest<C>::Set Rope() const {
    auto set = this->FallingPair();
    set.DodajSprezyne(0, 1, Real(50), Real(0.5));
    set.DodajZderzacz({TPlaszczyzna<Real, C::kDim>{}});
    return set;
  }
};
TYPED_TEST_SUITE(FixedStepTest, pointmass_test::AllConfigs);

TYPED_TEST(FixedStepTest, AnySequenceOfFrameTimesGivesTheBitsOfTheSameFixedSteps) {
  using T = typename TestFixture::Real;
  const T step = T(1) / T(120);
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(NazwaAlgorytmu(algorithm));
    auto driven = this->Rope(), stepped = this->Rope();
    TStalyKrok<T, TestFixture::D> driver(step, algorithm, 64);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> jitter(0.5, 1.5);
    T total = 0;
    std::size_t taken = 0;
    for (int frame = 0; frame < 200; ++frame) {
      // Mostly 60 Hz with jitter, some frames of 0, of 1e-17 s (an accumulator's leftovers) and
      // one long hitch.
      T frameTime = T(jitter(random) / 60);
      if (frame % 17 == 0) frameTime = 0;
      if (frame % 23 == 0) frameTime = T(1e-17);
      if (frame == 100) frameTime = T(0.3);
      const std::size_t now = driver.Klatka(driven, frameTime);
      for (std::size_t k = 0; k < now; ++k) stepped.Krok(step, algorithm);
      taken += now;
      total += frameTime;
      ASSERT_EQ(driven.Polozenia(), stepped.Polozenia());
      ASSERT_EQ(driven.Predkosci(), stepped.Predkosci());
      EXPECT_GE(driver.Alfa(), T(0));
      EXPECT_LT(driver.Alfa(), T(1));
    }
    EXPECT_EQ(driver.Porzucone(), T(0));  // a cap of 64 steps drops nothing here
    // Every second of frame time became steps, but for the fraction still due.
    EXPECT_NEAR(T(taken) * step + driver.Alfa() * step, total, T(1e-3) * total);
    EXPECT_EQ(driven.NumerKroku(), taken);
  }
}

TYPED_TEST(FixedStepTest, TheInterpolatedPositionsLieBetweenTheLastTwoStates) {
  // Oracle: a twin stepped by hand as many times, keeping its positions before its last step.
  using T = typename TestFixture::Real;
  using M = TMacierz<T, TestFixture::D>;
  const T step = T(1) / T(60);
  auto set = this->Rope(), twin = this->Rope();
  TStalyKrok<T, TestFixture::D> driver(step, Algorytm::VelocityVerlet);
  M drawn(TestFixture::D, 2);
  driver.Interpoluj(set, drawn);
  EXPECT_EQ(drawn, set.Polozenia());  // nothing to interpolate from yet
  std::mt19937 random(5);
  std::uniform_real_distribution<double> frames(0.2, 2.5);
  M lastBefore = set.Polozenia();
  const T slack = T(64) * std::numeric_limits<T>::epsilon();
  for (int frame = 0; frame < 100; ++frame) {
    const std::size_t taken = driver.Klatka(set, T(frames(random)) * step);
    for (std::size_t k = 0; k < taken; ++k) {
      lastBefore = twin.Polozenia();
      twin.Krok(step, Algorytm::VelocityVerlet);
    }
    driver.Interpoluj(set, drawn);
    const M& after = set.Polozenia();
    ASSERT_EQ(after, twin.Polozenia());
    const M low = lastBefore.cwiseMin(after), high = lastBefore.cwiseMax(after);
    EXPECT_TRUE(
        ((drawn.array() >= low.array() - slack) && (drawn.array() <= high.array() + slack)).all());
    const M expected = lastBefore + (after - lastBefore) * driver.Alfa();
    EXPECT_LT((drawn - expected).cwiseAbs().maxCoeff(), slack);
  }
  // Into a float vertex buffer, a column a point.
  Eigen::Matrix<float, TestFixture::D, Eigen::Dynamic> buffer(TestFixture::D, 2);
  driver.Interpoluj(set, Eigen::Map<Eigen::Matrix<float, TestFixture::D, Eigen::Dynamic>>(
                             buffer.data(), TestFixture::D, 2));
  EXPECT_LT((buffer.template cast<T>() - drawn).cwiseAbs().maxCoeff(), T(1e-5) * T(20));
}

TYPED_TEST(FixedStepTest, TheCapDropsTheTimeItCannotStepAndSaysHowMuch) {
  using T = typename TestFixture::Real;
  auto set = this->Rope();
  const T step = T(0.01);
  TStalyKrok<T, TestFixture::D> driver(step, Algorytm::EulerCromer, 8);
  EXPECT_EQ(driver.Klatka(set, T(1.005)), 8u);  // a one-second hitch
  EXPECT_EQ(set.NumerKroku(), 8u);
  EXPECT_NEAR(driver.PorzuconeWKlatce(), T(0.92), T(1e-4));
  EXPECT_NEAR(driver.Alfa(), T(0.5), T(1e-3));
  EXPECT_EQ(driver.Klatka(set, T(0.004)), 0u);  // 0.009 s due: no step, no drop
  EXPECT_EQ(driver.PorzuconeWKlatce(), T(0));
  EXPECT_EQ(driver.Klatka(set, T(0.004)), 1u);
  EXPECT_NEAR(driver.Porzucone(), T(0.92), T(1e-4));
  // A frame of 1e30 s is capped too, and leaves a fraction of a step due.
  EXPECT_EQ(driver.Klatka(set, T(1e30)), 8u);
  EXPECT_GE(driver.Alfa(), T(0));
  EXPECT_LT(driver.Alfa(), T(1));
}

TYPED_TEST(FixedStepTest, AZeroFrameIsANoOpAndBadFramesAndSettingsAreNamed) {
  using T = typename TestFixture::Real;
  auto set = this->Rope();
  TStalyKrok<T, TestFixture::D> driver(T(0.01), Algorytm::Verlet);
  EXPECT_EQ(driver.Klatka(set, T(0.015)), 1u);
  const std::uint64_t hash = set.SkrotStanu();
  const T alpha = driver.Alfa();
  EXPECT_EQ(driver.Klatka(set, T(0)), 0u);
  EXPECT_EQ(set.SkrotStanu(), hash);
  EXPECT_EQ(driver.Alfa(), alpha);
  for (T bad : {T(-1), std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity()})
    EXPECT_REJECTED(driver.Klatka(set, bad), "TStalyKrok::Klatka", "czasKlatki");
  EXPECT_EQ(set.SkrotStanu(), hash);
  EXPECT_EQ(driver.Alfa(), alpha);
  EXPECT_REJECTED(TStalyKrok<T>(T(0), Algorytm::Verlet), "TStalyKrok", "krok = 0");
  EXPECT_REJECTED(TStalyKrok<T>(T(0.01), Algorytm(99)), "TStalyKrok");
  EXPECT_REJECTED(TStalyKrok<T>(T(0.01), Algorytm::Verlet, 0), "najwiecejKrokow = 0");
}

TYPED_TEST(FixedStepTest, TheCallbackSeesEveryStepAsALedgerSteppedByHandDoes) {
  // Oracle: a twin stepped by hand, its ledger updated after each step.
  using T = typename TestFixture::Real;
  const T step = T(1) / T(240);
  auto set = this->Rope(), twin = this->Rope();
  TBilansEnergii<T, TestFixture::D> ledger(set), twinLedger(twin);
  TStalyKrok<T, TestFixture::D> driver(step, Algorytm::VelocityVerlet, 16);
  std::size_t calls = 0, taken = 0;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> frames(0.0, 3.0);
  for (int frame = 0; frame < 120; ++frame) {
    const std::size_t now = driver.Klatka(set, T(frames(random) / 60), [&](const auto& stepped) {
      ++calls;
      ASSERT_EQ(stepped.NumerKroku(), calls);  // called after each step, once
      ledger.Aktualizuj(stepped);
    });
    for (std::size_t k = 0; k < now; ++k) {
      twin.Krok(step, Algorytm::VelocityVerlet);
      twinLedger.Aktualizuj(twin);
    }
    taken += now;
    ASSERT_EQ(calls, taken);
  }
  EXPECT_GT(taken, 100u);
  EXPECT_TRUE(ledger.CzyCiagly());
  EXPECT_EQ(ledger.Niedomkniecie(), twinLedger.Niedomkniecie());
  EXPECT_EQ(set.Polozenia(), twin.Polozenia());
}

// From its own callback: the set may be edited (a push between two steps), the driver may not be
// re-entered. Oracle: a twin stepped by hand with the same push.
TYPED_TEST(FixedStepTest, ACallbackMayEditTheSetButNotReenterTheFrame) {
  using T = typename TestFixture::Real;
  using V = typename TestFixture::Vector;
  const T step = T(0.01);
  auto set = this->Rope(), twin = this->Rope();
  TStalyKrok<T, TestFixture::D> driver(step, Algorytm::EulerCromer);
  int calls = 0;
  const V push = V::UnitX() * T(0.5);
  const std::size_t taken = driver.Klatka(set, T(0.035), [&](auto& stepped) {
    EXPECT_REJECTED(driver.Klatka(stepped, T(1)), "TStalyKrok::Klatka", "poKroku");
    if (++calls == 2) stepped.UstawPredkosc(0, stepped.Predkosc(0) + push);
  });
  EXPECT_EQ(taken, 3u);
  for (int k = 1; k <= 3; ++k) {
    twin.Krok(step, Algorytm::EulerCromer);
    if (k == 2) twin.UstawPredkosc(0, twin.Predkosc(0) + push);
  }
  EXPECT_EQ(set.Polozenia(), twin.Polozenia());
  EXPECT_EQ(set.Predkosci(), twin.Predkosci());
  EXPECT_EQ(driver.Klatka(set, T(0.006)), 1u);  // the frame is over: Klatka works again
}

#if POINTMASS_HAS_EXCEPTIONS
TYPED_TEST(FixedStepTest, AThrowingCallbackKeepsItsStepTakenAndTheRestDue) {
  using T = typename TestFixture::Real;
  const T step = T(0.01);
  auto set = this->Rope(), twin = this->Rope();
  TStalyKrok<T, TestFixture::D> driver(step, Algorytm::EulerCromer), twinDriver = driver;
  int calls = 0;
  const auto failOnThird = [&](const auto&) {
    if (++calls == 3) throw std::runtime_error("the game's script failed");
  };
  EXPECT_THROW(driver.Klatka(set, T(0.055), failOnThird), std::runtime_error);
  EXPECT_EQ(set.NumerKroku(), 3u);  // the third step happened; the callback failed after it
  EXPECT_EQ(driver.Klatka(set, T(0.001)), 2u);  // the two steps still due
  EXPECT_EQ(twinDriver.Klatka(twin, T(0.056)), 5u);
  EXPECT_EQ(set.Polozenia(), twin.Polozenia());
  EXPECT_NEAR(driver.Alfa(), twinDriver.Alfa(), T(1e-4));
}
#endif

#if POINTMASS_HAS_EXCEPTIONS
TYPED_TEST(FixedStepTest, AThrowingStepLeavesTheDriverAsItWasAndItsTimeDue) {
  using T = typename TestFixture::Real;
  using V = typename TestFixture::Vector;
  auto set = this->Rope(), reference = this->Rope();
  int calls = 0;
  bool fail = true;
  set.UstawSileUzytkownika([&](std::size_t, const V&, const V&, T) -> V {
    if (fail && ++calls > 6) throw std::runtime_error("the game's force failed");
    return V::Zero();
  });
  reference.UstawSileUzytkownika([](std::size_t, const V&, const V&, T) { return V::Zero(); });
  const T step = T(0.01);
  TStalyKrok<T, TestFixture::D> driver(step, Algorytm::EulerCromer), twin = driver;
  // Two points a step: the fourth step throws part way.
  EXPECT_THROW(driver.Klatka(set, T(0.055)), std::runtime_error);
  EXPECT_EQ(set.NumerKroku(), 3u);
  for (int k = 0; k < 3; ++k) reference.Krok(step, Algorytm::EulerCromer);
  EXPECT_EQ(set.Polozenia(), reference.Polozenia());
  fail = false;
  EXPECT_EQ(driver.Klatka(set, T(0)), 0u);      // still a no-op
  EXPECT_EQ(driver.Klatka(set, T(0.001)), 2u);  // the two steps still due, then 0.006 s
  auto fresh = this->Rope();
  fresh.UstawSileUzytkownika([](std::size_t, const V&, const V&, T) { return V::Zero(); });
  EXPECT_EQ(twin.Klatka(fresh, T(0.056)), 5u);
  EXPECT_EQ(set.Polozenia(), fresh.Polozenia());
  EXPECT_NEAR(driver.Alfa(), twin.Alfa(), T(1e-4));
}
#endif

}  // namespace fixed_step_test
