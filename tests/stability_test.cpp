// The stability limits (stability.hpp): exact for one spring and one damped anchor, the highest
// mode against a dense eigen-solver of the set's own force Jacobian, the top mode against a scan
// of all modes, and the limit against where a damped cube really blows up.
#include <Eigen/Eigenvalues>
#include <cmath>

#include "test_support.hpp"

namespace stability_test {

using namespace pointmass;
using pointmass_test::Set;
using pointmass_test::Vec;

template <typename C>
class StabilityTest : public pointmass_test::SetTest<C> {};
TYPED_TEST_SUITE(StabilityTest, pointmass_test::AllConfigs);

TYPED_TEST(StabilityTest, UndampedBoundAndSharpLimitAreExactForOneSpring) {
  // Two masses m on a spring k: w^2 = k / m_red = 2k/m, and Gershgorin gives exactly that.
  using T = typename TypeParam::Scalar;
  typename TestFixture::Set set;
  set.DodajPunkt(T(2), Vec<T, TestFixture::D>(0, 0, 0));
  set.DodajPunkt(T(2), Vec<T, TestFixture::D>(1, 0, 0));
  set.DodajSprezyne(0, 1, T(50), T(0));
  EXPECT_NEAR(set.MaksymalnyStabilnyKrokBezTlumienia(), T(2) / std::sqrt(T(50)), T(1e-5));
  EXPECT_NEAR(set.MaksymalnyStabilnyKrok(Algorytm::VelocityVerlet), T(2) / std::sqrt(T(50)),
              T(1e-5));
  set.Krok(T(0.1), Algorytm::EulerCromer);
  EXPECT_TRUE(set.Diagnoza().krokWGranicyStabilnosci);
  set.Krok(T(0.5), Algorytm::EulerCromer);
  EXPECT_FALSE(set.Diagnoza().krokWGranicyStabilnosci);
  EXPECT_TRUE(set.Diagnoza().stanSkonczony);
}

TYPED_TEST(StabilityTest, DampedStabilityLimitIsExactForOneDampedAnchor) {
  // One anchored point is the test oscillator itself: at the predicted dt the step's spectral
  // radius is 1; 2% above it the energy grows, 2% below it it does not.
  using T = typename TypeParam::Scalar;
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(std::string(NazwaAlgorytmu(algorithm)));
    auto set = sceny::Oscylator<T, TestFixture::D>(T(1), T(100), Vec<T, TestFixture::D>(1, 0, 0));
    set.UstawOporLiniowy(T(4));  // zeta = 0.2
    const T limit = set.MaksymalnyStabilnyKrok(algorithm);
    if (algorithm == Algorytm::NiejawnyEuler) {  // A-stable (implicit_euler_test.cpp)
      EXPECT_EQ(limit, std::numeric_limits<T>::infinity());
      continue;
    }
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
      EXPECT_EQ(!(std::abs(run.Polozenie(0)(0)) <= T(1)), grows)
          << "at " << factor << " of the limit";
    }
  }
  // Damping lowers the limit of Euler-Cromer and the Verlets on a whole cube as well.
  sceny::TUstawieniaKostki<T> cube;
  const T undamped = sceny::Kostka(cube).MaksymalnyStabilnyKrok(Algorytm::VelocityVerlet);
  cube.zeta = T(0.3);
  EXPECT_LT(sceny::Kostka(cube).MaksymalnyStabilnyKrok(Algorytm::VelocityVerlet),
            T(0.9) * undamped);
}

/// w_max^2 of M^-1 K over the free points by a dense eigen-solver, K assembled column by column
/// from central differences of the set's own forces (velocity zero): an independent route to
/// what GranicaStabilnosci finds through the forces' stiffness and Lanczos.
double DenseOmega2(const Set<double, 3>& set) {
  const Eigen::Index n = Eigen::Index(set.LiczbaPunktow());
  const TMacierz<double, 3> still = TMacierz<double, 3>::Zero(3, n);
  std::vector<Eigen::Index> free;
  const std::vector<std::size_t> pins = set.PunktyPrzypiete();
  for (Eigen::Index i = 0; i < n; ++i)
    if (std::find(pins.begin(), pins.end(), std::size_t(i)) == pins.end()) free.push_back(i);
  const Eigen::Index m = Eigen::Index(free.size()) * 3;
  Eigen::MatrixXd a(m, m);
  const double eps = 1e-6;
  TMacierz<double, 3> plus, minus;
  for (Eigen::Index c = 0; c < m; ++c) {
    TMacierz<double, 3> r = set.Polozenia();
    const Eigen::Index point = free[std::size_t(c / 3)], axis = c % 3;
    r(axis, point) += eps;
    set.ObliczSily(r, still, set.Czas(), plus);
    r(axis, point) -= 2 * eps;
    set.ObliczSily(r, still, set.Czas(), minus);
    for (Eigen::Index row = 0; row < m; ++row) {
      const Eigen::Index p = free[std::size_t(row / 3)];
      a(row, c) = -(plus(row % 3, p) - minus(row % 3, p)) / (2 * eps) /
                  std::sqrt(set.Masa(std::size_t(p)) * set.Masa(std::size_t(point)));
    }
  }
  const Eigen::MatrixXd symmetric = (a + a.transpose()) / 2;
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(symmetric, Eigen::EigenvaluesOnly)
      .eigenvalues()
      .maxCoeff();
}

TEST(StabilityLimit, HighestModeAgreesWithADenseEigenSolverOfTheForces) {
  // A jelly cube stretched off its rest shape (so that the springs' transverse stiffness works),
  // anchored, grabbed and pinned at a corner; then a rope pinned at its head.
  sceny::TUstawieniaKostki<double> u;
  u.liczbaNaKrawedz = 4;
  u.zeta = 0.2;
  Set<double, 3> cube =
      sceny::WirujacaKostka(u, Eigen::Vector3d(1.1, 1.2, 1.05), Eigen::Vector3d(0, 0, 0));
  cube.DodajKotwice(5, 300, Eigen::Vector3d(0, 0, 0));
  cube.ChwycPunkt(63, Eigen::Vector3d(1, 1, 1), 200, 3);
  cube.PrzypnijPunkt(0);
  sceny::TUstawieniaLiny<double> rope;
  for (const Set<double, 3>& s : {cube, sceny::Lina(rope)}) {
    const double dense = DenseOmega2(s);
    const TGranicaStabilnosci<double> limit = s.GranicaStabilnosci(Algorytm::VelocityVerlet);
    EXPECT_NEAR(limit.omegaMax * limit.omegaMax, dense, 1e-6 * dense);
    EXPECT_GT(limit.tlumienieNajwyzszej, 0.0);
  }
}

TEST(StabilityLimit, ASquashedCubesHighestModeIsBoundedByTheSafeSide) {
  // Squashed along y, springs are compressed: K without their transverse buckling is at least the
  // true K, so its w_max^2 is at least the dense solver's and at most Gershgorin's bound.
  sceny::TUstawieniaKostki<double> u;
  u.liczbaNaKrawedz = 4;
  const Set<double, 3> cube =
      sceny::WirujacaKostka(u, Eigen::Vector3d(1.1, 0.8, 1.05), Eigen::Vector3d(0, 0, 0));
  const double dense = DenseOmega2(cube);
  const double omega = cube.GranicaStabilnosci(Algorytm::VelocityVerlet).omegaMax;
  EXPECT_GE(omega * omega, dense * (1 - 1e-6));
  const double gershgorin = 2 / cube.MaksymalnyStabilnyKrokBezTlumienia();
  EXPECT_LE(omega, gershgorin * (1 + 1e-9));
}

TEST(StabilityLimit, TheTopModeSetsTheLimitOfProportionallyDampedModes) {
  // Dashpots proportional to the springs damp the mode w at g = r w^2: scanning 400 modes up to
  // w_max gives the limit of the top mode alone, for every algorithm but explicit Euler.
  const double wMax = 300;
  for (double r : {0.0, 0.002, 0.006, 0.02}) {
    for (Algorytm algorithm : {Algorytm::EulerCromer, Algorytm::Verlet, Algorytm::VelocityVerlet}) {
      SCOPED_TRACE(std::string(NazwaAlgorytmu(algorithm)) + " r = " + std::to_string(r));
      const double top = detail::KrokStabilnyOscylatora(algorithm, wMax * wMax, r * wMax * wMax);
      double scan = std::numeric_limits<double>::infinity();
      for (int i = 1; i <= 400; ++i) {
        const double w = wMax * i / 400;
        scan = std::min(scan, detail::KrokStabilnyOscylatora(algorithm, w * w, r * w * w));
      }
      EXPECT_NEAR(scan, top, 1e-9 * top);
    }
  }
}

TEST(StabilityLimit, ADampedCubeBlowsUpJustAboveItsLimitAndNotBelow) {
  // The damped cube at rest, every point nudged by 0.1 mm: small oscillations of every mode, where
  // the linear limit is exact. 2 % below it the nudge dies out; 5 % above it the cube explodes.
  sceny::TUstawieniaKostki<double> u;
  u.zeta = 0.2;
  for (Algorytm algorithm : {Algorytm::EulerCromer, Algorytm::Verlet, Algorytm::VelocityVerlet}) {
    SCOPED_TRACE(std::string(NazwaAlgorytmu(algorithm)));
    Set<double, 3> cube = sceny::Kostka(u);
    for (std::size_t i = 0; i < cube.LiczbaPunktow(); ++i)
      cube.UstawPolozenie(i, cube.Polozenie(i) + 1e-4 * Eigen::Vector3d(std::sin(1.3 * double(i)),
                                                                        std::cos(2.1 * double(i)),
                                                                        std::sin(0.7 * double(i))));
    const double limit = cube.MaksymalnyStabilnyKrok(algorithm);
    for (const auto& [factor, grows] : {std::pair{0.98, false}, std::pair{1.05, true}}) {
      Set<double, 3> run = cube;
      for (int i = 0; i < 4000; ++i) run.Krok(limit * factor, algorithm);
      const double spread = (run.Polozenia() - cube.Polozenia()).cwiseAbs().maxCoeff();
      EXPECT_EQ(!(spread < 1e-3), grows) << "at " << factor << " of the limit: " << spread;
    }
  }
}

TEST(StabilityLimit, TheLimitIsScaleFree) {
  // The same oscillator in other units: w dt is the same, to the last bits, from w^2 = 1e-100 to
  // 1e+200 (the search once worked in seconds and was 0.56x off at 1e110). Undamped it is 2 (to
  // the 1e-9 that the spectral radius is allowed above 1, about 1e-8 in w dt).
  for (Algorytm algorithm : {Algorytm::EulerCromer, Algorytm::Verlet, Algorytm::VelocityVerlet})
    for (double zeta : {0.0, 0.2}) {
      const double unit = detail::KrokStabilnyOscylatora(algorithm, 1.0, 2 * zeta);
      if (zeta == 0) {
        EXPECT_NEAR(unit, 2.0, 1e-7);
      }
      for (double w2 : {1e-100, 1e110, 1e200}) {
        const double w = std::sqrt(w2);
        EXPECT_NEAR(detail::KrokStabilnyOscylatora(algorithm, w2, 2 * zeta * w) * w, unit, 1e-12)
            << "w^2 = " << w2;
      }
    }
}

TYPED_TEST(StabilityTest, ACollapsedSpringKeepsItsAxialMode) {
  // Two points of 0.5 kg on an undamped spring of k = 100 N/m and L = 1 m, squeezed to a gap of 0.5
  // m down to 1e-100 m: the axial mode w^2 = k / m_red = 400 / s^2 whatever the gap (velocity
  // Verlet's limit 2 / w = 0.1 s). The transverse k (1 - L/|d|) = -1e102 once hid it from Lanczos:
  // 0.5 s for the query, and w_max = 0 (a limit of 2.5 s) at 1e-20 m.
  using T = typename TypeParam::Scalar;
  std::vector<double> gaps = {0.5, 1e-3, 1e-20};
  if (std::is_same_v<T, double>) gaps.push_back(1e-100);
  for (const double gap : gaps) {
    SCOPED_TRACE(testing::Message() << "gap " << gap);
    typename TestFixture::Set set;
    set.DodajPunkt(T(0.5), Vec<T, TestFixture::D>(0, 0, 0));
    set.DodajPunkt(T(0.5), Vec<T, TestFixture::D>(0, gap, 0));
    set.DodajSprezyne(0, 1, T(100), T(0), T(1));
    const TGranicaStabilnosci<T> limit = set.GranicaStabilnosci(Algorytm::VelocityVerlet);
    EXPECT_NEAR(limit.omegaMax, T(20), T(20e-6));
    EXPECT_NEAR(set.MaksymalnyStabilnyKrok(Algorytm::VelocityVerlet), T(0.1), T(1e-6));
  }
}

TYPED_TEST(StabilityTest, LanczosStopsWithinTheFreeCoordinatesInEveryPrecision) {
  // A tangled web of five points (the float finding of fuzz/regressions: 2^38 m/s after 8 steps):
  // the iteration stops within the free coordinates + 8 steps and finds the dense solver's w_max^2
  // of the same K (float's rounding never met the old 1e-9 test: 400 steps for 10 coordinates).
  using T = typename TypeParam::Scalar;
  constexpr int kD = TestFixture::D;
  typename TestFixture::Set set;
  for (const auto& [x, y] : {std::pair{0, 1}, std::pair{1, 1}, std::pair{0, 2}, std::pair{1, 2}})
    set.DodajPunkt(T(0.5), Vec<T, kD>(x, y, 0.3 * x));
  set.DodajSprezyne(0, 1, T(1000), T(1));
  set.DodajSprezyne(0, 2, T(1000), T(1));
  set.DodajSprezyne(1, 3, T(1000), T(1));
  set.DodajSprezyne(0, 3, T(1000), T(0.375));
  set.DodajPunkt(T(1), Vec<T, kD>(1000, 1, 0));
  set.UstawGrawitacje(Vec<T, kD>(0, -9.81, 0));
  for (int i = 0; i < 8; ++i) set.Krok(T(0.125), Algorytm::VelocityVerlet);
  ASSERT_TRUE(set.Diagnoza().stanSkonczony);
  const TWiersz<T> w = set.Masy().cwiseInverse();
  const TChwila<T, kD> now{set.Polozenia(), set.Predkosci(), set.Czas(), set.Masy()};
  const auto product = [&](const TMacierz<T, kD>& x, TMacierz<T, kD>& y) {
    set.Sily().DlaKazdej([&](const auto& s) { s.DodajIloczynSztywnosci(now, x, y); });
  };
  const detail::TNajwyzszyMod<T, kD> mode = detail::NajwyzszyMod<T, kD>(w, product);
  EXPECT_LE(mode.iteracje, kD * 5 + 8);
  // The dense oracle: the matrix of W^1/2 K W^1/2, column by column from the same product.
  const Eigen::Index m = kD * 5;
  Eigen::MatrixXd a(m, m);
  for (Eigen::Index c = 0; c < m; ++c) {
    TMacierz<T, kD> x = TMacierz<T, kD>::Zero(kD, 5), y = x;
    x(c % kD, c / kD) = std::sqrt(w(c / kD));
    product(x, y);
    for (Eigen::Index r = 0; r < m; ++r) a(r, c) = double(y(r % kD, r / kD)) * std::sqrt(w(r / kD));
  }
  const double dense = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>((a + a.transpose()) / 2)
                           .eigenvalues()
                           .maxCoeff();
  EXPECT_NEAR(double(mode.omega2), dense, 1e-4 * dense);
}

TEST(StabilityLimit, HugeOrInfiniteStiffnessReturnsAtOnce) {
  // w^2 near and beyond the largest double: a limit of 0 (or a tiny one), never a hang.
  Set<double, 3> set;
  set.DodajPunkt(1e-300, Eigen::Vector3d::Zero());
  set.DodajPunkt(1e-300, Eigen::Vector3d(1, 0, 0));
  set.DodajSprezyne(0, 1, 1e300, 1);
  for (Algorytm algorithm : WszystkieAlgorytmy)
    EXPECT_GE(set.MaksymalnyStabilnyKrok(algorithm), 0.0);
}

}  // namespace stability_test
