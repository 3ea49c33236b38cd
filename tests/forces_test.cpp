// The forces (forces/*.hpp): each against its closed form, and every registered force's facets
// against each other: its power against F . v, its stiffness and damping against finite
// differences of its force, its conservative force against finite differences of its energy.
#include <cmath>
#include <random>
#include <string>
#include <typeinfo>

#include "test_support.hpp"

namespace forces_test {

using namespace pointmass;
using pointmass_test::Set;
using pointmass_test::Vec;

/// Six points with every registered force active: gravity, drag, two anchors, springs stretched
/// off their rest length (so that the transverse stiffness works), the grab, a user force of (i, t)
/// only (the set is told no stiffness and no damping of it), a gusting wind (its field is uniform:
/// the set knows no stiffness of a field), and one pinned point.
template <int D>
Set<double, D> EveryForce() {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  Set<double, D> set;
  for (int i = 0; i < 6; ++i)
    set.DodajPunkt(0.5 + 0.1 * i, Vec<double, D>(unit(random), unit(random), unit(random)),
                   Vec<double, D>(unit(random), unit(random), unit(random)));
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = i + 1; j < 6; ++j)
      if ((i + j) % 2)  // stretched: a compressed spring's K leaves out its transverse part
        set.DodajSprezyne(i, j, 30.0 + double(i), 0.4,
                          0.6 * (set.Polozenie(j) - set.Polozenie(i)).norm());
  set.UstawGrawitacje(Vec<double, D>(0, -9.81, 0));
  set.UstawOporLiniowy(0.3);
  set.DodajKotwice(1, 5, Vec<double, D>(0.2, 0.1, 0));
  set.DodajKotwice(4, 7, Vec<double, D>(-0.3, 0, 0.4));
  set.ChwycPunkt(3, Vec<double, D>(0.5, 0.5, 0.5), 40, 2);
  set.PrzesunCelChwytu(Vec<double, D>(0.5, 0.6, 0.5), Vec<double, D>(0.1, 0, -0.2));
  set.UstawSileUzytkownika(
      [](std::size_t i, const TWektor<double, D>&, const TWektor<double, D>&, double t) {
        return Vec<double, D>(std::sin(double(i) + t), 0.2, 0.1);
      });
  TWiatr<double, D> wind;
  wind.wspolczynnik = 0.2;
  wind.pole = [](const TWektor<double, D>&, double t) { return Vec<double, D>(2 + t, 0.5, 0); };
  set.UstawSile(wind);
  set.PrzypnijPunkt(5);
  return set;
}

/// The force of s alone at (r, v, t).
template <typename S, int D>
TMacierz<double, D> ForceOf(const S& s, const Set<double, D>& set, const TMacierz<double, D>& r,
                            const TMacierz<double, D>& v) {
  TMacierz<double, D> f = TMacierz<double, D>::Zero(D, r.cols());
  s.DodajSily(TChwila<double, D>{r, v, set.Czas(), set.Masy()}, 0, r.cols(), f);
  return f;
}

template <int D>
void ExpectFacetsAgree() {
  const Set<double, D> set = EveryForce<D>();
  const TMacierz<double, D>& r = set.Polozenia();
  const TMacierz<double, D>& v = set.Predkosci();
  const TChwila<double, D> now{r, v, set.Czas(), set.Masy()};
  std::vector<unsigned char> pinned(set.LiczbaPunktow(), 0);
  pinned[5] = 1;
  const TWyborPunktow free{pinned.data(), true};
  TMacierz<double, D> x(D, r.cols());
  std::mt19937 random(9);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (Eigen::Index i = 0; i < x.size(); ++i) x(i) = unit(random);
  const double eps = 1e-6;
  int active = 0;
  set.Sily().DlaKazdej([&](const auto& s) {
    SCOPED_TRACE(typeid(s).name());
    ASSERT_TRUE(s.Aktywna());
    ++active;
    // Power on the free points, supplied - dissipated: the part of F . v that U does not account
    // for (of the whole force, for an outside agent).
    TMacierz<double, D> grad = TMacierz<double, D>::Zero(D, r.cols());
    s.DodajSileZachowawcza(now, {}, grad);
    const TMacierz<double, D> f = ForceOf(s, set, r, v) - (s.zewnetrzna ? 0 * grad : grad);
    double fv = 0;
    for (Eigen::Index i = 0; i < r.cols(); ++i)
      if (free(std::size_t(i))) fv += f.col(i).dot(v.col(i));
    const TMoc<double> power = s.template Moc<double>(now, free);
    EXPECT_NEAR(power.praca - power.rozproszona, fv, 1e-12 * (1 + std::abs(fv)));
    EXPECT_GE(power.rozproszona, 0.0);
    // Stiffness K = -dF/dr (at rest: the dashpots' turning with the axis is left out) and damping
    // C = -dF/dv, along x, by central differences.
    const TMacierz<double, D> still = TMacierz<double, D>::Zero(D, r.cols());
    TMacierz<double, D> kx = still, cx = still;
    s.DodajIloczynSztywnosci(now, x, kx);
    s.DodajIloczynTlumienia(now, x, cx);
    const TMacierz<double, D> rp = r + eps * x, rm = r - eps * x, vp = v + eps * x,
                              vm = v - eps * x;
    const TMacierz<double, D> dr =
        -(ForceOf(s, set, rp, still) - ForceOf(s, set, rm, still)) / (2 * eps);
    const TMacierz<double, D> dv = -(ForceOf(s, set, r, vp) - ForceOf(s, set, r, vm)) / (2 * eps);
    EXPECT_LE((kx - dr).cwiseAbs().maxCoeff(), 1e-6 * (1 + dr.cwiseAbs().maxCoeff()));
    EXPECT_LE((cx - dv).cwiseAbs().maxCoeff(), 1e-6 * (1 + dv.cwiseAbs().maxCoeff()));
    // Conservative force = -grad U: U(r + eps x) - U(r - eps x) = -2 eps F . x.
    const double up = s.template EnergiaPotencjalna<double>({rp, v, set.Czas(), set.Masy()}, {});
    const double um = s.template EnergiaPotencjalna<double>({rm, v, set.Czas(), set.Masy()}, {});
    const double work = (grad.array() * x.array()).sum();
    EXPECT_NEAR(-(up - um) / (2 * eps), work, 1e-6 * (1 + std::abs(work)));
  });
  EXPECT_EQ(active, int(TSilyZbioru<double, D>::kLiczba));
}

TEST(ForceFacets, PowerStiffnessDampingAndPotentialOfEveryForceAgreeWithItsForce3D) {
  ExpectFacetsAgree<3>();
}
TEST(ForceFacets, PowerStiffnessDampingAndPotentialOfEveryForceAgreeWithItsForce2D) {
  ExpectFacetsAgree<2>();
}

TEST(ForceFacets, TheSetsForceIsTheSumOfItsForces) {
  const Set<double, 3> set = EveryForce<3>();
  TMacierz<double, 3> sum = TMacierz<double, 3>::Zero(3, 6), all;
  set.Sily().DlaKazdej(
      [&](const auto& s) { sum += ForceOf(s, set, set.Polozenia(), set.Predkosci()); });
  set.ObliczSily(set.Polozenia(), set.Predkosci(), set.Czas(), all);
  EXPECT_LE((all - sum).cwiseAbs().maxCoeff(), 1e-12 * sum.cwiseAbs().maxCoeff());
}

template <typename C>
class ForceTest : public pointmass_test::SetTest<C> {};
TYPED_TEST_SUITE(ForceTest, pointmass_test::AllConfigs);

TYPED_TEST(ForceTest, LinearDragDecaysGeometricallyUnderEulerCromer) {
  // v' = v - (gamma/m) v dt: v_n = v0 (1 - gamma dt / m)^n exactly.
  using T = typename TypeParam::Scalar;
  Set<T, TestFixture::D> set;
  const T m = T(2), gamma = T(3);
  set.DodajPunkt(m, Vec<T, TestFixture::D>(0, 0, 0), Vec<T, TestFixture::D>(4, -2, 1));
  set.UstawOporLiniowy(gamma);
  const auto v0 = set.Predkosc(0);
  for (int i = 0; i < this->steps; ++i) set.Krok(this->dt, Algorytm::EulerCromer);
  const T factor = std::pow(T(1) - gamma * this->dt / m, T(this->steps));
  EXPECT_LE((set.Predkosc(0) - v0 * factor).norm(), this->Tolerance(v0, 8 * this->steps));
}

TYPED_TEST(ForceTest, ExternalForceActsForOneStepOnly) {
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  Set<T, TestFixture::D> set;
  set.DodajPunkt(T(2), V::Zero());
  const V force = Vec<T, TestFixture::D>(10, 0, -4);
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(std::string(NazwaAlgorytmu(algorithm)));
    set.UstawPredkosc(0, V::Zero());
    set.Krok(this->dt, algorithm);  // so that Verlet kicks with a history of its own
    set.DodajSileZewnetrzna(0, force);
    set.Krok(this->dt, algorithm);
    const V impulse = force * (this->dt / T(2));  // F dt / m
    EXPECT_LE((set.Predkosc(0) - impulse).norm(), this->Tolerance(impulse, 8));
    set.Krok(this->dt, algorithm);
    EXPECT_LE((set.Predkosc(0) - impulse).norm(), this->Tolerance(impulse, 8));
  }
}

TYPED_TEST(ForceTest, UserForceEqualToGravityGivesTheSameMotion) {
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  Set<T, TestFixture::D> withGravity, withUserForce;
  for (Set<T, TestFixture::D>* set : {&withGravity, &withUserForce}) {
    set->DodajPunkt(T(2), Vec<T, TestFixture::D>(0.5, 10, -1), Vec<T, TestFixture::D>(1, 2, 0.5));
    set->DodajPunkt(T(0.5), Vec<T, TestFixture::D>(-3, 4, 2), Vec<T, TestFixture::D>(0, -1, 3));
  }
  withGravity.UstawGrawitacje(this->g);
  const V gravity = this->g;
  withUserForce.UstawSileUzytkownika(
      [&withUserForce, gravity](std::size_t i, const V&, const V&, T) -> V {
        return withUserForce.Masa(i) * gravity;
      });
  for (int i = 0; i < 20; ++i) {
    withGravity.Krok(this->dt, Algorytm::VelocityVerlet);
    withUserForce.Krok(this->dt, Algorytm::VelocityVerlet);
  }
  EXPECT_LE((withGravity.Polozenia() - withUserForce.Polozenia()).norm(),
            this->Tolerance(withGravity.Polozenie(0), 100));
}

TYPED_TEST(ForceTest, GrabSpringHoldsThePointWhereGravityBalancesIt) {
  // Static equilibrium of -k (r - target) + m g = 0: r = target + m g / k.
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  Set<T, TestFixture::D> set;
  const T m = T(0.5), k = T(200);
  set.DodajPunkt(m, Vec<T, TestFixture::D>(1, 0, 0));
  set.UstawGrawitacje(this->g);
  const V target = Vec<T, TestFixture::D>(0, 1, 0.5);
  set.ChwycPunkt(0, target, k, TlumienieWzgledne(k, m, T(0.7)));
  EXPECT_TRUE(set.CzyChwycony());
  const T startDistance = (set.Polozenie(0) - target).norm();
  for (int i = 0; i < 1000; ++i) set.Krok(T(0.002), Algorytm::VelocityVerlet);
  const V expected = target + this->g * (m / k);
  EXPECT_LT((set.Polozenie(0) - expected).norm(), T(1e-4) * startDistance);
  set.PuscPunkt();
  set.Krok(T(0.002), Algorytm::VelocityVerlet);
  EXPECT_FALSE(set.CzyChwycony());
}

TYPED_TEST(ForceTest, CoincidentSpringEndsGiveZeroForceNotNaN) {
  using T = typename TypeParam::Scalar;
  Set<T, TestFixture::D> set;
  set.DodajPunkt(T(1), Vec<T, TestFixture::D>(1, 1, 1));
  set.DodajPunkt(T(1), Vec<T, TestFixture::D>(1, 1, 1));
  set.DodajSprezyne(0, 1, T(100), T(1), T(0.5));
  for (Algorytm algorithm : WszystkieAlgorytmy) set.Krok(T(0.01), algorithm);
  EXPECT_TRUE(set.Diagnoza().stanSkonczony);
  EXPECT_EQ(set.Polozenie(0), (Vec<T, TestFixture::D>(1, 1, 1)));
}

TYPED_TEST(ForceTest, APointInAUniformWindReachesTheWindsVelocity) {
  // m v' = -gamma (v - w) from rest: v(t) = w (1 - exp(-gamma t / m)), second order in dt for
  // velocity Verlet (its damping sees the predicted velocity).
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  Set<T, TestFixture::D> set;
  const T m = T(2), gamma = T(0.5);
  const V w = Vec<T, TestFixture::D>(3, 0, -1);
  set.DodajPunkt(m, V::Zero());
  TWiatr<T, TestFixture::D> wind;
  wind.wspolczynnik = gamma;
  wind.predkosc = w;
  set.UstawSile(wind);
  for (int i = 0; i < 4000; ++i) set.Krok(T(1e-3), Algorytm::VelocityVerlet);
  const V expected = w * (T(1) - std::exp(-gamma * set.Czas() / m));
  EXPECT_LE((set.Predkosc(0) - expected).norm(),
            T(std::is_same_v<T, float> ? 1e-4 : 1e-7) * w.norm());
  EXPECT_GT(expected.norm(), T(0.6) * w.norm());  // well on its way
}

TEST(Springs, HookePlusDashpotAlongTheAxis) {
  using V = Eigen::Vector3d;
  const TMaterialSprezyny<double> m{100, 2, 1};
  // Stretched to 2 along x, ends closing at 0.5 m/s: F_i = (100 * 1 + 2 * (-0.5)) x = 99 x.
  const V f = SilaSprezyny(V(2, 0, 0), V(-0.5, 0.3, 0), m);
  EXPECT_TRUE(f.isApprox(V(99, 0, 0)));
  EXPECT_DOUBLE_EQ(EnergiaSprezyny(V(0, 2, 0), m), 50);
  EXPECT_EQ(SilaSprezyny(V(0, 0, 0), V(1, 1, 1), m), V::Zero());
  EXPECT_DOUBLE_EQ(TlumienieWzgledne(100.0, 0.25, 1.0), 10);
  EXPECT_DOUBLE_EQ(MasaZredukowana(1.0, 3.0), 0.75);
}

TEST(Springs, ACompressedSpringsStiffnessIsItsAxialPartOnly) {
  // Compressed to 0.5 of L along x: along the axis K x = -dF/dr x = k x; across it the force's
  // derivative is k (1 - L/|d|) = -k (a buckling), and K leaves it out (spring.hpp).
  Set<double, 3> set;
  set.DodajPunkt(1, Eigen::Vector3d(0, 0, 0));
  set.DodajPunkt(1, Eigen::Vector3d(0.5, 0, 0));
  const double k = 40;
  set.DodajSprezyne(0, 1, k, 0, 1);
  const auto& springs = set.Sily().Pobierz<TSprezyny<double, 3>>();
  const TChwila<double, 3> now{set.Polozenia(), set.Predkosci(), set.Czas(), set.Masy()};
  for (const auto& [axis, expected] : {std::pair{0, k}, std::pair{1, 0.0}, std::pair{2, 0.0}}) {
    TMacierz<double, 3> x = TMacierz<double, 3>::Zero(3, 2), kx = x;
    x(axis, 1) = 1;
    springs.DodajIloczynSztywnosci(now, x, kx);
    EXPECT_DOUBLE_EQ(kx(axis, 1), expected) << "axis " << axis;
    const double eps = 1e-6;
    const TMacierz<double, 3> plus = set.Polozenia() + eps * x, minus = set.Polozenia() - eps * x;
    const TMacierz<double, 3> still = TMacierz<double, 3>::Zero(3, 2);
    const double derivative = -(ForceOf(springs, set, plus, still)(axis, 1) -
                                ForceOf(springs, set, minus, still)(axis, 1)) /
                              (2 * eps);
    EXPECT_NEAR(derivative, axis == 0 ? k : -k, 1e-6 * k) << "axis " << axis;
  }
}

TEST(Springs, TheLengthNeitherOverflowsNorUnderflows) {
  using V = Eigen::Vector3d;
  EXPECT_DOUBLE_EQ(Dlugosc(V(3e200, 4e200, 0)), 5e200);     // d . d = inf
  EXPECT_DOUBLE_EQ(Dlugosc(V(3e-170, 0, 4e-170)), 5e-170);  // d . d = 0
  const V d(0.3, -1.7, 2.9);
  EXPECT_EQ(Dlugosc(d), d.norm());  // the same bits in range
  // Ends 1.7e184 m apart: F = k |d| = 1.7e183 N (the plain formula once gave inf * 0 = NaN).
  const TMaterialSprezyny<double> m{0.1, 1, 0};
  const V f = SilaSprezyny(V(0, 0, 1.7e184), V(0, 0, 0), m);
  EXPECT_DOUBLE_EQ(f(2), 1.7e183);
  EXPECT_DOUBLE_EQ(EnergiaSprezyny(V(0, 0, 1e150), m), 0.05 * 1e300);
  // The set's spring length and the rest length taken from the coordinates.
  Set<double, 3> set;
  set.DodajPunkt(1, V(0, 0, -1e200));
  set.DodajPunkt(1, V(0, 0, 1e200));
  set.DodajSprezyne(0, 1, 1e-100, 0);
  EXPECT_DOUBLE_EQ(set.Sprezyna(0).material.dlugoscSwobodna, 2e200);
  EXPECT_DOUBLE_EQ(set.DlugoscSprezyny(0), 2e200);
}

TEST(Springs, PacketFormEqualsTheAxisForm) {
  // MnoznikSilySprezyny's s d against SilaSprezyny, lane by lane, for springs stretched,
  // compressed, moving apart and together.
  using A = Eigen::Array<double, 4, 1>;
  const A d[3] = {A(1.5, 0.2, -0.7, 3), A(0, 0.9, 0.1, -1), A(0.4, 0, 0.2, 0.5)};
  const A dv[3] = {A(0.3, -1, 0, 2), A(1, 0.5, -0.2, 0), A(0, 0, 0.7, -1)};
  const TMaterialSprezyny<double> m{80, 1.5, 1.1};
  const A s = MnoznikSilySprezyny(d, dv, m.sztywnosc, m.sztywnosc * m.dlugoscSwobodna, m.tlumienie);
  for (int j = 0; j < 4; ++j) {
    const Eigen::Vector3d dj(d[0](j), d[1](j), d[2](j)), dvj(dv[0](j), dv[1](j), dv[2](j));
    EXPECT_LE((s(j) * dj - SilaSprezyny(dj, dvj, m)).norm(), 1e-12 * 100) << "lane " << j;
  }
}

}  // namespace forces_test
