// TPunktMaterialny against closed forms: free fall (eqs. 7-8) and the instants of its velocity.
#include <vector>

#include "test_support.hpp"

namespace point_mass_test {

using namespace pointmass;
using pointmass_test::Vec;

template <typename C>
class PointMassTest : public ::testing::Test {
 protected:
  using Scalar = typename C::Scalar;
  static constexpr int D = C::kDim;
  using Point = TPunktMaterialny<Scalar, D>;
  using Vector = TWektor<Scalar, D>;

  const Scalar mass = Scalar(2);
  const Vector r0 = Vec<Scalar, D>(0.5, 10, -1);
  const Vector v0 = Vec<Scalar, D>(1, 2, 0.5);
  const Vector g = Vec<Scalar, D>(0, -9.81, 0);
  const Scalar dt = Scalar(0.01);
  const int steps = 100;

  /// Free fall through `steps` steps with the caller supplying F = m g each time.
  Point Fall(Algorytm algorithm) const {
    Point p(mass, r0, v0);
    for (int i = 0; i < steps; ++i) {
      p.PrzygotujRuch(Vector(mass * g), dt, algorithm);
      p.WykonajRuch();
    }
    return p;
  }

  /// r0 + v0 t + g t^2/2 + bias g t dt/2: the closed form of eq. (8) plus each method's bias.
  Vector Expected(Scalar t, Scalar bias) const {
    return r0 + v0 * t + g * (t * t / Scalar(2)) + g * (bias * t * dt / Scalar(2));
  }

  /// Positions to rounding of their size; velocities (scale = |r| / dt) to rounding of the
  /// positions they are differences of.
  void ExpectNear(const Vector& actual, const Vector& expected, Scalar scale = Scalar(0)) const {
    const Scalar tolerance =
        pointmass_test::Rounding<Scalar>(16 * steps) * (expected.norm() + scale + Scalar(1));
    EXPECT_LE((actual - expected).norm(), tolerance)
        << "actual " << actual.transpose() << " expected " << expected.transpose();
  }
};
TYPED_TEST_SUITE(PointMassTest, pointmass_test::AllConfigs);

TYPED_TEST(PointMassTest, EulerFallsShortByHalfGTDt) {
  const auto p = this->Fall(Algorytm::Euler);
  this->ExpectNear(p.Polozenie(), this->Expected(p.Czas(), -1));
  this->ExpectNear(p.Predkosc(), this->v0 + this->g * p.Czas());
}

TYPED_TEST(PointMassTest, EulerCromerOvershootsByHalfGTDt) {
  const auto p = this->Fall(Algorytm::EulerCromer);
  this->ExpectNear(p.Polozenie(), this->Expected(p.Czas(), +1));
  this->ExpectNear(p.Predkosc(), this->v0 + this->g * p.Czas());
}

TYPED_TEST(PointMassTest, VerletAndVelocityVerletAreExact) {
  using T = typename TypeParam::Scalar;
  for (Algorytm algorithm : {Algorytm::Verlet, Algorytm::VelocityVerlet}) {
    SCOPED_TRACE(std::string(NazwaAlgorytmu(algorithm)));
    const auto p = this->Fall(algorithm);
    EXPECT_EQ(p.NumerKroku(), std::size_t(this->steps));
    const auto expected = this->Expected(p.Czas(), 0);
    if (algorithm == Algorytm::Verlet) {
      EXPECT_LE((p.Polozenie() - expected).norm(),
                pointmass_test::VerletRounding(this->steps, expected.norm()));
      continue;  // its velocity is a difference quotient of those positions
    }
    this->ExpectNear(p.Polozenie(), expected);
    // Between steps the stored velocity is the half-step one, and says so.
    EXPECT_FLOAT_EQ(float(p.OpoznieniePredkosci()), float(-this->dt / T(2)));
    const T scale = p.Polozenie().norm() / this->dt;
    this->ExpectNear(p.Predkosc(), this->v0 + this->g * (p.Czas() - this->dt / T(2)), scale);
    // Closed with the force at the same instant, it is v(t) exactly.
    this->ExpectNear(p.PredkoscWChwili(this->mass * this->g), this->v0 + this->g * p.Czas(), scale);
  }
}

TYPED_TEST(PointMassTest, TimeCorrectedVerletStaysExactWhenDtChanges) {
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  typename TestFixture::Point p(this->mass, this->r0, this->v0);
  const T sequence[] = {T(0.01), T(0.02), T(0.005), T(0.013), T(0.01), T(0.03)};
  for (int round = 0; round < 10; ++round)
    for (T step : sequence) {
      p.PrzygotujRuch(V(this->mass * this->g), step, Algorytm::Verlet);
      p.WykonajRuch();
    }
  const T t = p.Czas();
  const V expected = this->r0 + this->v0 * t + this->g * (t * t / T(2));
  EXPECT_LE((p.Polozenie() - expected).norm(),
            pointmass_test::VerletRounding(60, expected.norm() + T(1)));
}

TYPED_TEST(PointMassTest, VerletKeepsTheVelocityThroughStepsBelowThePositionsResolution) {
  // A step of 1e-17 s moves a point at 10 m by less than one ulp: the difference of positions
  // keeps no bits of v. Verlet must still come out of such steps (first, or between ordinary
  // ones, one or several in a row) on the closed form of free fall; the least subnormal step
  // must not give NaN.
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  const T tiny = T(1e-17), least = std::numeric_limits<T>::denorm_min(), step = this->dt;
  for (const auto& sequence :
       {std::vector<T>{step, tiny, step, least, step, tiny, tiny, step},
        std::vector<T>{least, step, least, least, tiny, step, tiny, tiny, step}}) {
    typename TestFixture::Point p(this->mass, this->r0, this->v0);
    for (T h : sequence) {
      p.PrzygotujRuch(V(this->mass * this->g), h, Algorytm::Verlet);
      p.WykonajRuch();
    }
    const T t = p.Czas();
    const V force = this->mass * this->g;
    this->ExpectNear(p.PredkoscWChwili(force), this->v0 + this->g * t, p.Polozenie().norm() / step);
    this->ExpectNear(p.Polozenie(), this->r0 + this->v0 * t + this->g * (t * t / T(2)));
  }
}

TYPED_TEST(PointMassTest, PrepareDoesNotChangeTheCommittedState) {
  using V = typename TestFixture::Vector;
  typename TestFixture::Point p(this->mass, this->r0, this->v0);
  p.PrzygotujRuch(V(this->mass * this->g), this->dt, Algorytm::EulerCromer);
  EXPECT_EQ(p.Polozenie(), this->r0);
  EXPECT_EQ(p.Predkosc(), this->v0);
  EXPECT_EQ(p.NumerKroku(), 0u);
}

TYPED_TEST(PointMassTest, SwitchingAlgorithmKeepsFreeFallConsistent) {
  // First-order steps after second-order ones start from the synchronous velocity, so the
  // velocity never lags: after any mix, v = v0 + g t exactly for the Euler family.
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  typename TestFixture::Point p(this->mass, this->r0, this->v0);
  for (Algorytm a : {Algorytm::VelocityVerlet, Algorytm::Verlet, Algorytm::EulerCromer,
                     Algorytm::Verlet, Algorytm::Euler}) {
    p.PrzygotujRuch(V(this->mass * this->g), this->dt, a);
    p.WykonajRuch();
  }
  EXPECT_EQ(p.OpoznieniePredkosci(), T(0));
  this->ExpectNear(p.Predkosc(), this->v0 + this->g * p.Czas(), p.Polozenie().norm() / this->dt);
}

TEST(PointMassOscillator, KineticEnergyUsesTheVelocityOfTheSameInstant) {
  // The article's Listing 2 trap: r(t+dt) with v(t) gives an energy error of order w dt.
  // With PredkoscWChwili the Verlet energy error is (w dt)^2/4 at most.
  const double k = 4.0, m = 1.0, w = 2.0, dt = 0.005;
  TPunktMaterialny<double> p(m, Eigen::Vector3d(1, 0, 0));
  double worst = 0, worstLagging = 0, previousKinetic = 0;
  for (int i = 0; i < 4000; ++i) {
    const Eigen::Vector3d force = -k * p.Polozenie();
    const double potential = k * p.Polozenie().squaredNorm() / 2;
    const double energy = p.EnergiaKinetyczna(force) + potential;
    worst = std::max(worst, std::abs(energy / 2.0 - 1));
    if (i > 0)
      worstLagging = std::max(worstLagging, std::abs((previousKinetic + potential) / 2.0 - 1));
    p.PrzygotujRuch(force, dt, Algorytm::Verlet);
    previousKinetic = p.EnergiaKinetyczna(force);  // v(t) paired with r(t+dt) after the commit
    p.WykonajRuch();
  }
  EXPECT_LT(worst, 1.05 * (w * dt) * (w * dt) / 4);
  EXPECT_GT(worstLagging, 0.5 * w * dt);
}

}  // namespace point_mass_test
