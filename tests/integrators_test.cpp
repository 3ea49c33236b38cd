// The stepping formulas on their own, against hand-worked numbers, and the identity between the
// article's central difference and Verlet's velocity at the instant of the position.
#include "test_support.hpp"

namespace integrators_test {

using namespace pointmass;
using V = Eigen::Vector3d;

TEST(Integrators, EulerAndEulerCromerDifferOnlyInWhichVelocityMoves) {
  const V r(1, 2, 3), v(0.5, 0, -1), a(0, -10, 0);
  V rn, vn;
  calkowanie::Euler(r, v, a, 0.1, rn, vn);
  EXPECT_TRUE(rn.isApprox(V(1.05, 2, 2.9)));
  EXPECT_TRUE(vn.isApprox(V(0.5, -1, -1)));
  calkowanie::EulerCromer(r, v, a, 0.1, rn, vn);
  EXPECT_TRUE(rn.isApprox(V(1.05, 1.9, 2.9)));
  EXPECT_TRUE(vn.isApprox(V(0.5, -1, -1)));
}

TEST(Integrators, VerletWithEqualStepsIsTheArticlesEquation15) {
  const V r(1, 2, 3), rPrev(0.9, 2.1, 3), a(1, -2, 0.5);
  const double dt = 0.05;
  V rn;
  calkowanie::VerletPolozenie(r, rPrev, a, dt, dt, rn);
  EXPECT_TRUE(rn.isApprox(V(2 * r - rPrev + a * dt * dt), 1e-15));
}

TEST(Integrators, VerletVelocityEqualsTheCentralDifference) {
  // v(t) = (r(t+dt) - r(t-dt)) / (2 dt) with r(t+dt) from eq. (15).
  const V r(1, 2, 3), rPrev(0.9, 2.1, 3), a(1, -2, 0.5);
  const double dt = 0.05;
  V rn, v;
  calkowanie::VerletPolozenie(r, rPrev, a, dt, dt, rn);
  calkowanie::PolKopniecie(V((r - rPrev) / dt), a, dt, v);  // the half-step velocity, closed
  EXPECT_TRUE(v.isApprox(V((rn - rPrev) / (2 * dt)), 1e-13));
}

TEST(Integrators, SecondOrderStartReproducesTheTaylorExpansionBackwards) {
  const V r(0, 10, 0), v(1, 0, 0), g(0, -9.81, 0);
  const double dt = 0.01;
  V rPrev;
  calkowanie::VerletPoczatek(r, v, g, dt, rPrev);
  const double tb = -dt;  // the exact free fall at t = -dt
  EXPECT_TRUE(rPrev.isApprox(V(r + v * tb + g * tb * tb / 2), 1e-15));
}

TEST(Integrators, KernelsWorkOnWholeSetsColumnByColumn) {
  // The same formula on a 3 x N matrix equals N separate vector calls.
  TMacierz<double, 3> r = TMacierz<double, 3>::Random(3, 5), v = TMacierz<double, 3>::Random(3, 5),
                      a = TMacierz<double, 3>::Random(3, 5), rn(3, 5), vn(3, 5);
  calkowanie::EulerCromer(r, v, a, 0.01, rn, vn);
  for (Eigen::Index i = 0; i < 5; ++i) {
    V rc, vc;
    calkowanie::EulerCromer(V(r.col(i)), V(v.col(i)), V(a.col(i)), 0.01, rc, vc);
    EXPECT_EQ(rc, V(rn.col(i)));
    EXPECT_EQ(vc, V(vn.col(i)));
  }
}

TEST(Algorithms, NamesRoundTrip) {
  for (Algorytm a : WszystkieAlgorytmy) EXPECT_EQ(AlgorytmZNazwy(NazwaAlgorytmu(a)), a);
  EXPECT_FALSE(AlgorytmZNazwy("rk4").has_value());
}

}  // namespace integrators_test
