// Integrals of motion (the article's section 7) and convergence orders, against theory:
// the oscillator's energy laws per algorithm, stability limits, global error slopes; momentum and
// angular momentum of a free spring network.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>
#include <vector>

#include "test_support.hpp"

namespace conservation_test {

using namespace pointmass;
using pointmass_test::Vec;

/// The article's oscillator along x: m = 1, k = w^2, x0 = 1, v0 = 0, so 2E0 = k (eq. 18).
template <typename T, int D>
TZbiorPunktowMaterialnych<T, D> Oscillator(T omega) {
  return sceny::Oscylator<T, D>(T(1), omega * omega, Vec<T, D>(1, 0, 0));
}

/// Relative energy error |E/E0 - 1| after each of `steps` steps.
template <typename T, int D>
std::vector<double> EnergyErrors(Algorytm algorithm, T omega, T dt, long steps) {
  auto set = Oscillator<T, D>(omega);
  const double e0 = double(set.EnergiaCalkowita());
  std::vector<double> errors(std::size_t(steps), 0.0);
  for (long i = 0; i < steps; ++i) {
    set.Krok(dt, algorithm);
    errors[std::size_t(i)] = std::abs(double(set.EnergiaCalkowita()) / e0 - 1);
  }
  return errors;
}

/// The fitted order of errors over a dt sweep (every point counts).
double Slope(const std::vector<double>& dt, const std::vector<double>& errors) {
  return pointmass_theory::FitOrder(dt, errors, 0, INFINITY).order;
}

double MaxOver(const std::vector<double>& v, std::size_t from, std::size_t to) {
  return *std::max_element(v.begin() + long(from), v.begin() + long(to));
}

template <typename C>
class OscillatorTest : public ::testing::Test {
 protected:
  using Scalar = typename C::Scalar;
  static constexpr int D = C::kDim;
  // w dt = 0.01 over 1e5 steps as the figures; float's rounding of position Verlet
  // (n^2 eps) would swamp (w dt)^2 / 4 = 2.5e-5 there, so float runs w dt = 0.1 over 1e4 steps.
  static constexpr bool kDouble = std::is_same_v<Scalar, double>;
  const Scalar omega = Scalar(1);
  const Scalar h = Scalar(kDouble ? 0.01 : 0.1);
  const long steps = kDouble ? 100000 : 10000;
};
TYPED_TEST_SUITE(OscillatorTest, pointmass_test::AllConfigs);

TYPED_TEST(OscillatorTest, EulerEnergyGrowsExactlyAsOnePlusWSquaredDtSquaredToTheN) {
  using T = typename TypeParam::Scalar;
  auto set = Oscillator<T, TestFixture::D>(this->omega);
  const double e0 = double(set.EnergiaCalkowita());
  const long n = 1000;
  for (long i = 0; i < n; ++i) set.Krok(this->h, Algorytm::Euler);
  const double expected = std::pow(1.0 + double(this->h * this->h), double(n));
  EXPECT_NEAR(double(set.EnergiaCalkowita()) / e0, expected,
              double(pointmass_test::Rounding<T>(40 * n)) * expected);
}

TYPED_TEST(OscillatorTest, EulerCromerEnergyErrorStaysNearHalfWDtWithoutGrowth) {
  const auto errors = EnergyErrors<typename TypeParam::Scalar, TestFixture::D>(
      Algorytm::EulerCromer, this->omega, this->h, this->steps);
  // The modified energy 2H = v^2 + w^2 x^2 - w^2 h x v is conserved exactly; from x0 at rest it
  // bounds the error by 1/(1 - w dt/2) - 1 = w dt/2 + O(dt^2), reached twice a period.
  const double wdt = double(this->omega * this->h);
  const double bound = pointmass_theory::TheoryOscillator(Algorytm::EulerCromer, wdt, 1);
  const std::size_t n = errors.size();
  EXPECT_NEAR(MaxOver(errors, 0, n), bound, 0.01 * bound);
  // No secular growth: the worst error late in the run equals the worst early on.
  EXPECT_NEAR(MaxOver(errors, n * 9 / 10, n), MaxOver(errors, n / 10, n / 5), 0.02 * bound);
}

TYPED_TEST(OscillatorTest, VerletFamilyEnergyErrorStaysNearQuarterWDtSquaredWithoutGrowth) {
  for (Algorytm algorithm : {Algorytm::Verlet, Algorytm::VelocityVerlet}) {
    SCOPED_TRACE(std::string(NazwaAlgorytmu(algorithm)));
    const auto errors = EnergyErrors<typename TypeParam::Scalar, TestFixture::D>(
        algorithm, this->omega, this->h, this->steps);
    const double wdt = double(this->omega * this->h);
    // 2H = v^2 + w^2 x^2 (1 - (w dt)^2/4) is conserved: from x0 at rest the error is at most
    // (w dt)^2 / 4, reached twice a period.
    const double bound = pointmass_theory::TheoryOscillator(algorithm, wdt, 1);
    const std::size_t n = errors.size();
    EXPECT_NEAR(MaxOver(errors, 0, n), bound, 0.02 * bound);
    EXPECT_NEAR(MaxOver(errors, n * 9 / 10, n), MaxOver(errors, n / 10, n / 5), 0.05 * bound);
  }
}

TYPED_TEST(OscillatorTest, SymplecticMethodsAreBoundedBelowWDtTwoAndDivergeAbove) {
  using T = typename TypeParam::Scalar;
  for (Algorytm algorithm : {Algorytm::EulerCromer, Algorytm::Verlet, Algorytm::VelocityVerlet}) {
    SCOPED_TRACE(std::string(NazwaAlgorytmu(algorithm)));
    // Below the limit a modified energy is conserved exactly, which bounds E/E0 (h = w dt):
    // Euler-Cromer's 2H = v^2 + w^2 x^2 - w^2 h x v gives E/E0 <= 1/(1 - h/2) = 200 at h = 1.99;
    // Verlet's 2H = v^2 + w^2 x^2 (1 - h^2/4) gives E/E0 in [1 - h^2/4, 1] from x0 at rest.
    const T limit = T(1.99);
    const double bound = pointmass_theory::TheoryOscillator(algorithm, double(limit), 1);
    const auto below = EnergyErrors<T, TestFixture::D>(algorithm, T(1), limit, 10000);
    EXPECT_LT(MaxOver(below, 0, below.size()), 1.001 * bound);
    EXPECT_GT(MaxOver(below, 0, below.size()), 0.9 * bound);
    // Above it the amplification per step is |lambda| = 1.22: E grows by 1.22^2 each step.
    const auto above = EnergyErrors<T, TestFixture::D>(algorithm, T(1), T(2.01), 60);
    EXPECT_GT(above.back(), 1e8);
  }
}

TEST(OscillatorConvergence, GlobalErrorSlopesAreOneOneTwoTwo) {
  // Position error at t = 2 against x(t) = cos(w t) over a dt sweep; fitted log-log slope.
  const double omega = 2.0, t = 2.0;
  const std::pair<Algorytm, double> expected[] = {{Algorytm::Euler, 1.0},
                                                  {Algorytm::EulerCromer, 1.0},
                                                  {Algorytm::Verlet, 2.0},
                                                  {Algorytm::VelocityVerlet, 2.0}};
  for (const auto& [algorithm, order] : expected) {
    SCOPED_TRACE(std::string(NazwaAlgorytmu(algorithm)));
    std::vector<double> steps, errors;
    for (long n = 400; n <= 6400; n *= 2) {
      auto set = Oscillator<double, 3>(omega);
      for (long i = 0; i < n; ++i) set.Krok(t / double(n), algorithm);
      steps.push_back(t / double(n));
      errors.push_back(std::abs(set.Polozenie(0).x() - std::cos(omega * t)));
    }
    EXPECT_NEAR(Slope(steps, errors), order, 0.1);
  }
}

TEST(OscillatorConvergence, TimeCorrectedVerletKeepsSecondOrderWithAlternatingDt) {
  // Steps alternate between h and 2h; halving h must divide the error by 4.
  const double omega = 2.0, t = 2.4;
  std::vector<double> hs, errors;
  for (int n = 200; n <= 1600; n *= 2) {
    const double h = t / (1.5 * n);
    auto set = Oscillator<double, 3>(omega);
    for (int i = 0; i < n; ++i) set.Krok(i % 2 ? 2 * h : h, Algorytm::Verlet);
    hs.push_back(h);
    errors.push_back(std::abs(set.Polozenie(0).x() - std::cos(omega * set.Czas())));
  }
  EXPECT_NEAR(Slope(hs, errors), 2.0, 0.1);
}

/// A free network of random masses and damped springs, moving and spinning.
template <typename T, int D>
TZbiorPunktowMaterialnych<T, D> FreeNetwork(unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  TZbiorPunktowMaterialnych<T, D> set;
  const int points = 12;
  for (int i = 0; i < points; ++i)
    set.DodajPunkt(T(0.5 + (unit(random) + 1)), Vec<T, D>(unit(random), unit(random), unit(random)),
                   Vec<T, D>(unit(random), unit(random), unit(random)));
  for (int i = 0; i < points; ++i)
    for (int j = i + 1; j < points; ++j)
      if ((i + j) % 3 == 0)
        set.DodajSprezyne(std::size_t(i), std::size_t(j), T(40), T(0.3), T(0.5));
  return set;
}

/// Verlet's velocity is (r - r_prev)/dt + a dt/2: each step rounds it by eps |r| / dt, a random
/// walk over the 2000 steps of dt = 2 ms below: sqrt(n) eps sum m |r|^power / dt. Zero for the
/// others.
template <typename T, int D>
T VerletVelocityRounding(const TZbiorPunktowMaterialnych<T, D>& set, Algorytm algorithm,
                         int power) {
  if (algorithm != Algorytm::Verlet) return T(0);
  T sum = 0;
  for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i)
    sum += set.Masa(i) * std::pow(set.Polozenie(i).norm(), T(power));
  return pointmass_test::Rounding<T>(std::sqrt(2000.0)) * sum / T(0.002);
}

template <typename C>
class NetworkTest : public ::testing::Test {};
TYPED_TEST_SUITE(NetworkTest, pointmass_test::AllConfigs);

TYPED_TEST(NetworkTest, MomentumIsConservedByEveryAlgorithm) {
  using T = typename TypeParam::Scalar;
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(std::string(NazwaAlgorytmu(algorithm)));
    auto set = FreeNetwork<T, TypeParam::kDim>(7);
    const auto p0 = set.Ped();
    T scale = 0;
    for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i)
      scale += set.Masa(i) * set.Predkosc(i).norm();
    for (int i = 0; i < 2000; ++i) set.Krok(T(0.002), algorithm);
    EXPECT_LE((set.Ped() - p0).norm(), pointmass_test::Rounding<T>(2000) * scale +
                                           VerletVelocityRounding(set, algorithm, 1));
  }
}

TYPED_TEST(NetworkTest, AngularMomentumIsConservedBySymplecticEulerAndVerlets) {
  using T = typename TypeParam::Scalar;
  for (Algorytm algorithm : {Algorytm::EulerCromer, Algorytm::Verlet, Algorytm::VelocityVerlet}) {
    SCOPED_TRACE(std::string(NazwaAlgorytmu(algorithm)));
    auto set = FreeNetwork<T, TypeParam::kDim>(11);
    const auto l0 = set.MomentPedu();
    T scale = 0;
    for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i)
      scale += set.Masa(i) * set.Polozenie(i).norm() * set.Predkosc(i).norm();
    for (int i = 0; i < 2000; ++i) set.Krok(T(0.002), algorithm);
    EXPECT_LE((set.MomentPedu() - l0).norm(), pointmass_test::Rounding<T>(4000) * scale +
                                                  VerletVelocityRounding(set, algorithm, 2));
  }
}

TEST(NetworkTest, ExplicitEulerDoesNotConserveAngularMomentum) {
  // The check above can fail: Euler's r(t+dt) = r + v(t) dt breaks L by r x F dt^2 terms.
  auto set = FreeNetwork<double, 3>(11);
  const auto l0 = set.MomentPedu();
  for (int i = 0; i < 2000; ++i) set.Krok(0.002, Algorytm::Euler);
  EXPECT_GT((set.MomentPedu() - l0).norm(), 1e-6);
}

}  // namespace conservation_test
