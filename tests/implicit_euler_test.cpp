// Algorytm::NiejawnyEuler (implicit_euler.hpp) against closed forms: backward Euler's exact
// energy factor and eigenvalues on the oscillator, free fall, a direct solve of the system with
// its matrix from finite differences of the forces, and stiff bodies at a game's frame step.

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <complex>
#include <tuple>
#include <vector>

#include "test_support.hpp"

namespace implicit_euler_test {

using pointmass::Algorytm;
using pointmass_test::Set;
using pointmass_test::Vector;

constexpr double kKlatka = 1.0 / 60;  // a game's frame step [s]

template <typename T>
class ImplicitEulerTest : public ::testing::Test {};
TYPED_TEST_SUITE(ImplicitEulerTest, pointmass_test::Scalars);

/// One point of mass m on an anchor k at the origin.
template <typename T>
Set<T> AnchoredPoint(T m, T k, const Vector<T>& r, const Vector<T>& v) {
  Set<T> set;
  set.DodajPunkt(m, r, v);
  set.DodajKotwice(0, k, Vector<T>::Zero());
  return set;
}

TYPED_TEST(ImplicitEulerTest, AnOscillatorKeepsExactlyOneOverOnePlusWDtSquaredOfItsEnergy) {
  // F = -k x is linear, so the linearised step is backward Euler exactly; its map is unitary
  // times 1 / sqrt(1 + (w dt)^2) in energy coordinates.
  using T = TypeParam;
  const T m = T(0.5), k = T(200), w = std::sqrt(k / m);
  for (double wdt : {0.1, 2.0, 30.0}) {
    SCOPED_TRACE(wdt);
    const T dt = T(wdt) / w;
    Set<T> set =
        AnchoredPoint(m, k, Vector<T>(T(0.1), T(-0.2), T(0.05)), Vector<T>(T(1), T(0.5), T(-2)));
    for (int s = 0; s < 5; ++s) {
      const T before = set.EnergiaCalkowita();
      set.Krok(dt, Algorytm::NiejawnyEuler);
      const T expected = before / T(1 + wdt * wdt);
      EXPECT_NEAR(set.EnergiaCalkowita(), expected,
                  expected * pointmass_test::Rounding<T>(64 * (1 + wdt * wdt)));
    }
    EXPECT_TRUE(set.Status().krokNiezbiezny == 0);
  }
}

TYPED_TEST(ImplicitEulerTest, ADampedOscillatorsStepHasBackwardEulersEigenvalues) {
  // x'' = -w^2 x - g x': backward Euler's map has eigenvalues 1 / (1 - dt lambda), lambda the
  // roots of lambda^2 + g lambda + w^2 = 0. The set's step (an anchor and drag) must be that map.
  using T = TypeParam;
  const T m = T(2), k = T(50), gamma = T(3);
  const double w2 = double(k / m), g = double(gamma / m);
  for (double dt : {0.01, 0.3, 5.0}) {
    SCOPED_TRACE(dt);
    Eigen::Matrix2d map;
    for (int column = 0; column < 2; ++column) {
      Set<T> set = AnchoredPoint(m, k, Vector<T>(T(column == 0), T(0), T(0)),
                                 Vector<T>(T(column == 1), T(0), T(0)));
      set.UstawOporLiniowy(gamma);
      set.Krok(T(dt), Algorytm::NiejawnyEuler);
      map.col(column) << double(set.Polozenie(0).x()), double(set.Predkosc(0).x());
    }
    const std::complex<double> root = std::sqrt(std::complex<double>(g * g / 4 - w2));
    std::vector<std::complex<double>> expected = {1.0 / (1.0 - dt * (-g / 2 + root)),
                                                  1.0 / (1.0 - dt * (-g / 2 - root))};
    const double half = map.trace() / 2;
    const std::complex<double> spread =
        std::sqrt(std::complex<double>(half * half - map.determinant()));
    std::vector<std::complex<double>> got = {half + spread, half - spread};
    const auto order = [](std::complex<double> a, std::complex<double> b) {
      return a.imag() < b.imag() || (a.imag() == b.imag() && a.real() < b.real());
    };
    std::sort(expected.begin(), expected.end(), order);
    std::sort(got.begin(), got.end(), order);
    const double tolerance = sizeof(T) == 4 ? 1e-5 : 1e-12;
    for (int i = 0; i < 2; ++i) EXPECT_LT(std::abs(got[i] - expected[i]), tolerance) << i;
    // And the stability analysis holds the same map (stability.hpp).
    const Eigen::Matrix3d analysed =
        pointmass::detail::MacierzKroku(Algorytm::NiejawnyEuler, w2, g, dt);
    EXPECT_LT((analysed.topLeftCorner<2, 2>() - map).cwiseAbs().maxCoeff(), tolerance);
    EXPECT_LE(pointmass::detail::PromienSpektralny(analysed), 1.0);
  }
  EXPECT_EQ(pointmass::detail::KrokStabilnyOscylatora(Algorytm::NiejawnyEuler, w2, g),
            std::numeric_limits<double>::infinity());
}

TYPED_TEST(ImplicitEulerTest, FreeFallHasTheExactVelocityAndEulerCromersPositionError) {
  // No stiffness: v(t) = v0 + g t exactly, r(t) = r0 + v0 t + g t^2/2 + g t dt/2 (the velocity is
  // updated first): first order.
  using T = TypeParam;
  const Vector<T> g(T(0), T(-9.81), T(0)), v0(T(1), T(2), T(0));
  for (T dt : {T(0.1), T(0.05)}) {
    Set<T> set;
    set.DodajPunkt(T(1), Vector<T>::Zero(), v0);
    set.UstawGrawitacje(g);
    const int steps = int(std::lround(1 / dt));
    for (int s = 0; s < steps; ++s) set.Krok(dt, Algorytm::NiejawnyEuler);
    const T t = set.Czas();
    const T scale = T(steps) * pointmass_test::Rounding<T>(8);
    EXPECT_LT((set.Predkosc(0) - (v0 + g * t)).norm(), scale * T(10));
    const Vector<T> exact = v0 * t + g * (t * t / 2);
    EXPECT_LT((set.Polozenie(0) - exact - g * (t * dt / 2)).norm(), scale * T(10));
  }
}

/// A jittered lattice with every force that has a Jacobian, every spring stretched (so that K is
/// the exact Jacobian: no compressed spring's transverse term is left out) and at rest (so that
/// the dashpots' turning with their axes, which K leaves out, is zero).
Set<double> StretchedNet() {
  Set<double> set;
  std::uint32_t seed = 7;
  const auto jitter = [&seed] {
    seed = seed * 1664525u + 1013904223u;
    return double(seed >> 8) / double(1u << 24) - 0.5;
  };
  const int n = 3;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        set.DodajPunkt(0.01 * (1 + 0.5 * jitter()),
                       Vector<double>(i + 0.2 * jitter(), j + 0.2 * jitter(), k + 0.2 * jitter()));
  for (std::size_t a = 0; a < set.LiczbaPunktow(); ++a)
    for (std::size_t b = a + 1; b < set.LiczbaPunktow(); ++b) {
      const double d = (set.Polozenie(b) - set.Polozenie(a)).norm();
      if (d < 1.5) set.DodajSprezyne(a, b, 1e4 * (1 + jitter()), 2 * (1 + jitter()), 0.8 * d);
    }
  set.UstawGrawitacje(Vector<double>(0, -9.81, 0));
  set.UstawOporLiniowy(0.05);
  set.DodajKotwice(4, 300, set.Polozenie(4) + Vector<double>(0.1, 0, 0));
  set.ChwycPunkt(9, set.Polozenie(9) + Vector<double>(0, 0.2, 0), 80, 3);
  set.PrzypnijPunkt(0);
  return set;
}

TEST(ImplicitEulerSolve, MatchesADirectSolveWithTheMatrixFromFiniteDifferencesOfTheForces) {
  Set<double> set = StretchedNet();
  pointmass::TUstawieniaNiejawnegoEulera<double> settings;
  settings.tolerancja = 1e-13;
  settings.iteracjeNajwyzej = 10000;
  set.UstawNiejawnyEuler(settings);
  const double dt = kKlatka;
  const Eigen::Index n = Eigen::Index(set.LiczbaPunktow()), dof = 3 * n;
  const pointmass::TMacierz<double, 3> r = set.Polozenia(), v = set.Predkosci();
  pointmass::TMacierz<double, 3> f0;
  set.ObliczSily(r, v, set.Czas(), f0);
  // A = M - dt dF/dv - dt^2 dF/dr, column by column from central differences.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(dof, dof);
  const double h = 1e-6;
  for (Eigen::Index c = 0; c < dof; ++c) {
    for (bool position : {true, false}) {
      pointmass::TMacierz<double, 3> rp = r, rm = r, vp = v, vm = v, fp, fm;
      (position ? rp : vp)(c % 3, c / 3) += h;
      (position ? rm : vm)(c % 3, c / 3) -= h;
      set.ObliczSily(rp, vp, set.Czas(), fp);
      set.ObliczSily(rm, vm, set.Czas(), fm);
      for (Eigen::Index row = 0; row < dof; ++row)
        a(row, c) -=
            (position ? dt * dt : dt) * (fp(row % 3, row / 3) - fm(row % 3, row / 3)) / (2 * h);
    }
    a(c, c) += set.Masa(std::size_t(c / 3));
  }
  // The pinned point 0 does not move: its rows and columns leave the system.
  Eigen::VectorXd b(dof);
  for (Eigen::Index row = 0; row < dof; ++row) b(row) = dt * f0(row % 3, row / 3);
  const Eigen::VectorXd dv = a.bottomRightCorner(dof - 3, dof - 3).ldlt().solve(b.tail(dof - 3));
  set.Krok(dt, Algorytm::NiejawnyEuler);
  EXPECT_EQ(set.Status().krokNiezbiezny, 0u);
  EXPECT_EQ(set.Predkosc(0), Vector<double>::Zero());
  double worst = 0;
  for (Eigen::Index i = 1; i < n; ++i) {
    const Vector<double> expected = dv.segment<3>(3 * (i - 1));
    worst = std::max(worst, (set.Predkosc(std::size_t(i)) - expected).norm() / dv.norm());
    EXPECT_LT((set.Polozenie(std::size_t(i)) - (Vector<double>(r.col(i)) + dt * expected)).norm(),
              1e-7);
  }
  EXPECT_LT(worst, 1e-6);
}

/// The jelly cube stretched by 2 % and spinning (every spring's transverse term and dashpot
/// act), rebuilt as a mesh loader would when `loader`: rest lengths from the coordinates, the
/// points in a shuffled order when `shuffled`, with a random network's springs on top (left out of
/// the bands) when `network`; resting on a floor, one point pinned, one anchored.
Set<double> TwinCube(bool loader, bool shuffled, bool network = false) {
  pointmass::sceny::TUstawieniaKostki<double> u;
  u.liczbaNaKrawedz = 6;
  u.sztywnosc = 1e5;
  const Set<double> lattice = pointmass::sceny::Kostka(u);
  const std::size_t n = lattice.LiczbaPunktow();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::uint32_t seed = 11;
  for (std::size_t i = n - 1; shuffled && i > 0; --i) {  // Fisher-Yates
    seed = seed * 1664525u + 1013904223u;
    std::swap(order[i], order[(seed >> 8) % (i + 1)]);
  }
  pointmass::TWiersz<double> m(1, Eigen::Index(n));
  pointmass::TMacierz<double, 3> r(3, Eigen::Index(n)), v(3, Eigen::Index(n));
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Index j = Eigen::Index(order[i]);
    m(j) = lattice.Masa(i);
    r.col(j) = 1.02 * lattice.Polozenie(i);
    v.col(j) = Vector<double>(-3 * r(1, j), 3 * r(0, j) - 2, 0.5);
  }
  Set<double> set;
  set.DodajPunkty(m, r, v);
  for (std::size_t s = 0; s < lattice.LiczbaSprezyn(); ++s) {
    const pointmass::TOpisSprezyny<double> d = lattice.Sprezyna(s);
    const std::size_t a = order[d.a], b = order[d.b];
    if (loader) {
      set.DodajSprezyne(a, b, d.material.sztywnosc, d.material.tlumienie);
    } else {
      set.DodajSprezyne(a, b, d.material.sztywnosc, d.material.tlumienie,
                        d.material.dlugoscSwobodna);
    }
  }
  for (std::size_t s = 0; network && s < lattice.LiczbaSprezyn() / 2; ++s) {
    seed = seed * 1664525u + 1013904223u;
    const std::size_t a = (seed >> 8) % n, b = (a + 1 + (seed >> 20) % (n - 1)) % n;
    set.DodajSprezyne(a, b, 0.01 * u.sztywnosc, 0.0);
  }
  set.UstawGrawitacje(Vector<double>(0, -9.81, 0));
  set.DodajZderzacz({pointmass::TPlaszczyzna<double>{
      Vector<double>(0, r.row(1).minCoeff() + 0.01, 0), Vector<double>(0, 1, 0)}});
  set.PrzypnijPunkt(order[n - 1]);
  set.DodajKotwice(order[n / 2], 500, set.Polozenie(order[n / 2]) + Vector<double>(0.05, 0, 0));
  return set;
}

TEST(ImplicitEulerSolve, TheLaidOutProductsMatchTheirPlainTwinOnEveryNumbering) {
  // The solve's springs from the force sweep's layout (bands of one material, bands with a rest
  // length a lane, listed springs) against a spring at a time in the order added (the reference
  // sweep's twin, which the direct solve above checks): the same dv to the solve's tolerance.
  pointmass::TUstawieniaNiejawnegoEulera<double> settings;
  settings.tolerancja = 1e-12;
  settings.iteracjeNajwyzej = 5000;
  for (const auto& [loader, shuffled, network] : {std::tuple{false, false, false},
                                                  {true, false, false},
                                                  {true, true, false},
                                                  {true, false, true}}) {
    SCOPED_TRACE(testing::Message()
                 << "loader " << loader << ", shuffled " << shuffled << ", network " << network);
    Set<double> fast = TwinCube(loader, shuffled, network);
    const pointmass::TUkladSprezyn layout = fast.UkladSprezyn();
    if (shuffled) {  // the sweep numbers it row by row; the products keep the user's numbering
      EXPECT_TRUE(layout.przenumerowany);
    } else if (network) {  // the products' listed springs
      EXPECT_FALSE(layout.przenumerowany);
      EXPECT_GT(layout.sprezynyPozostale, fast.LiczbaSprezyn() / 4);
    } else {
      EXPECT_GT(layout.sprezynyWPasmach, fast.LiczbaSprezyn() / 2);
    }
    Set<double> plain = fast;
    plain.UstawPrzemiatanieReferencyjne(true);
    std::size_t iterations[2] = {0, 0};
    for (int twin = 0; twin < 2; ++twin) {
      Set<double>* set = twin == 0 ? &fast : &plain;
      set->UstawNiejawnyEuler(settings);
      for (int s = 0; s < 3; ++s) {
        set->Krok(kKlatka, Algorytm::NiejawnyEuler);
        if (s == 0) {
          EXPECT_GT(set->LiczbaKontaktow(), 0u);
        }
        iterations[twin] += set->Status().iteracjeNiejawne;
      }
      EXPECT_EQ(set->Status().krokNiezbiezny, 0u);
    }
    // The same preconditioner (each point's block of the matrix, summed from the layout's
    // packets or a spring at a time) takes conjugate gradients the same way, to rounding.
    EXPECT_LE(std::max(iterations[0], iterations[1]) - std::min(iterations[0], iterations[1]), 2u);
    const double scale = plain.Predkosci().cwiseAbs().maxCoeff();
    EXPECT_LT((fast.Predkosci() - plain.Predkosci()).cwiseAbs().maxCoeff(), 1e-9 * scale);
    EXPECT_LT((fast.Polozenia() - plain.Polozenia()).cwiseAbs().maxCoeff(), 1e-9 * scale);
  }
}

TEST(ImplicitEulerGate, TheLaidOutGateTermsMatchTheirPlainTwinOnEveryNumbering) {
  // The energy gate's spring terms from the layout's packets (TBlokiPasmowe::SkladnikiBramki)
  // against the plain loops a spring at a time (TSprezyny::DywergencjaBregmana and Moc): the
  // Bregman divergence from r0 to r1 and the dashpots' power at (r1, v1) on the free ends, with
  // pinned ends, a spring shrunk to coincident ends and one to a subnormal |d|^2 (the plain
  // forms' lanes), in the user's numbering and in the grid's.
  using Macierz = pointmass::TMacierz<double, 3>;
  int gridNumbered = 0;
  for (const auto& [loader, shuffled, network] : {std::tuple{false, false, false},
                                                  {true, false, false},
                                                  {true, true, false},
                                                  {true, false, true}}) {
    const Set<double> set = TwinCube(loader, shuffled, network);
    const std::size_t n = set.LiczbaPunktow();
    pointmass::TSprezyny<double, 3> springs;
    for (std::size_t s = 0; s < set.LiczbaSprezyn(); ++s) {
      const pointmass::TOpisSprezyny<double> d = set.Sprezyna(s);
      springs.Dodaj(d.a, d.b, d.material);
    }
    const Macierz r0 = set.Polozenia();
    Macierz r1 = r0 + kKlatka * set.Predkosci() + 0.01 * Macierz::Random(3, Eigen::Index(n));
    const Macierz v1 = set.Predkosci() + Macierz::Random(3, Eigen::Index(n));
    const pointmass::TOpisSprezyny<double> shrunk = set.Sprezyna(0), tiny = set.Sprezyna(1);
    r1.col(Eigen::Index(shrunk.b)) = r1.col(Eigen::Index(shrunk.a));
    r1.col(Eigen::Index(tiny.b)) = r1.col(Eigen::Index(tiny.a)) + Vector<double>(1e-160, 0, 0);
    std::vector<unsigned char> pinned(n, 0);
    for (std::size_t i = 0; i < n; i += 7) pinned[i] = 1;
    const pointmass::TWyborPunktow counted{pinned.data(), true};
    const pointmass::TChwila<double, 3> end{r1, v1, 0.0, set.Masy()};
    const double divergence = springs.DywergencjaBregmana<double>(r0, r1);
    const double power = springs.Moc<double>(end, counted).rozproszona;
    for (const bool grid : {false, true}) {
      SCOPED_TRACE(testing::Message() << "loader " << loader << ", shuffled " << shuffled
                                      << ", network " << network << ", grid " << grid);
      const auto classes = [&](std::vector<std::uint32_t>& c) { springs.Klasy(c); };
      pointmass::detail::TNumeracja numbering;
      if (grid) numbering = pointmass::detail::NumeracjaSiatki<double, 3>(r0, springs.Lista());
      if (grid && !numbering.Aktywna()) continue;  // the grid's order is the user's own
      gridNumbered += grid;
      pointmass::detail::TPasmaSprezyn<double> layout;
      layout.Zbuduj(grid ? numbering.Przenumeruj(springs.Lista()) : springs.Lista(),
                    springs.Materialy(), classes, n);
      if (!shuffled || grid) {  // bands, not only listed springs
        EXPECT_GT(layout.Opis().sprezynyWPasmach, set.LiczbaSprezyn() / 4);
      }
      pointmass::detail::TBlokiPasmowe<double, 3> blocks;
      blocks.Przygotuj(layout, grid ? &numbering : nullptr, springs.Materialy().data(), r1, 1.0,
                       0.0);
      const auto [laidOutDivergence, laidOutPower] =
          blocks.SkladnikiBramki<double>(springs.Materialy().data(), r0, r1, v1, counted);
      EXPECT_NEAR(laidOutDivergence, divergence, 1e-12 * divergence);
      EXPECT_NEAR(laidOutPower, power, 1e-12 * std::abs(power));
      EXPECT_GT(std::abs(power), 0.0);
    }
  }
  EXPECT_GT(gridNumbered, 0);
}

TEST(ImplicitEulerSolve, AStartAlongTheAnswerIsScaledOntoItBeforeTheFirstIteration) {
  // The start's free part s is scaled by s^T b / s^T A s, the least A-norm error along it: a
  // start of a multiple of the answer becomes the answer, and conjugate gradients need no
  // iteration (from the start as it was, they would need up to one an unknown): 10^150 times
  // the answer too, whose scale, 10^-150, is lost in 1 + scale.
  constexpr int kPunkty = 4, kNiewiadome = 3 * kPunkty;
  const Eigen::MatrixXd m = Eigen::MatrixXd::Random(kNiewiadome, kNiewiadome);
  const Eigen::MatrixXd a =
      m * m.transpose() + kNiewiadome * Eigen::MatrixXd::Identity(kNiewiadome, kNiewiadome);
  using Macierz = pointmass::TMacierz<double, 3>;
  const auto razy = [&](const Macierz& x, Macierz& y) {
    y = Macierz::Zero(3, kPunkty);
    for (int i = 0; i < kNiewiadome; ++i)
      for (int j = 0; j < kNiewiadome; ++j) y(i % 3, i / 3) += a(i, j) * x(j % 3, j / 3);
  };
  const Macierz answer = Macierz::Random(3, kPunkty);
  Macierz b;
  razy(answer, b);
  for (const double multiple : {3.0, 1e150, 1e-150}) {
    SCOPED_TRACE(multiple);
    Macierz x = multiple * answer;
    pointmass::detail::TPraceGradientow<double, 3> work;
    const pointmass::TRaportNiejawny report = pointmass::detail::GradientySprzezone<double, 3>(
        [](Macierz&) {}, razy, [](const Macierz& r, Macierz& z) { z = r; }, b, 1e-10, 100, x, work);
    EXPECT_EQ(report.iteracje, 0u);
    EXPECT_TRUE(report.zbiezny);
    EXPECT_LT((x - answer).norm(), 1e-12 * answer.norm());
  }
}

/// A cloth of n x n points hanging from two corners under gravity, its springs k.
Set<double> HangingCloth(std::size_t n, double k) {
  pointmass::sceny::TUstawieniaTkaniny<double> u;
  u.liczbaX = u.liczbaZ = n;
  u.sztywnosc = k;
  Set<double> set = pointmass::sceny::Tkanina(u);
  set.UstawGrawitacje(Vector<double>(0, -9.81, 0));
  set.PrzypnijPunkt(0);
  set.PrzypnijPunkt(n - 1);
  return set;
}

/// A cloth of n x n points, its springs k, dropped flat under gravity onto the floor from 0.3 m
/// at its low edge, tilted by 0.2 m a metre along x.
Set<double> LandingCloth(std::size_t n, double k) {
  Set<double> set = HangingCloth(n, k);
  for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i) {
    Vector<double> r = set.Polozenie(i);
    r.y() += 0.3 + 0.2 * r.x();
    set.UstawPolozenie(i, r);
  }
  set.OdepnijPunkt(0);
  set.OdepnijPunkt(n - 1);
  set.DodajZderzacz({pointmass::TPlaszczyzna<double>{}});
  return set;
}

/// Steps `set` with implicit Euler preconditioned by the multigrid V-cycle or by block Jacobi
/// alone; returns the conjugate-gradient iterations it took.
std::size_t StepWith(Set<double>& set, bool multigrid, int steps, double tolerance) {
  pointmass::TUstawieniaNiejawnegoEulera<double> settings;
  settings.tolerancja = tolerance;
  settings.iteracjeNajwyzej = 20000;
  settings.wielosiatkaOd = multigrid ? 0 : std::numeric_limits<std::size_t>::max();
  set.UstawNiejawnyEuler(settings);
  std::size_t iterations = 0;
  for (int s = 0; s < steps; ++s) {
    set.Krok(kKlatka, Algorytm::NiejawnyEuler);
    iterations += set.Status().iteracjeNiejawne;
  }
  EXPECT_EQ(set.Status().krokNiezbiezny, 0u);
  return iterations;
}

TEST(ImplicitEulerMultigrid, TheVCycleSolvesTheSameSystemAsBlockJacobi) {
  // A preconditioner changes the path of conjugate gradients, not their answer: with a tight
  // tolerance both end on the same dv, through the pin, the anchor, the floor's contacts (the
  // cube, two levels), the pinned corners (the cloth, three) and the first contacts of a tilted
  // cloth landing, where a contact's block couples its normal to the floor's plane (filtered
  // naively, the smoother overshot, r^T z went negative and the V-cycle's solve stopped early;
  // its next frames are left out: which of many touching points hold follows from the sign of
  // impulses near 0, and the two solves' last bits then pick differently).
  const auto start = [](int scene) {
    if (scene == 2) return HangingCloth(40, 1e4);
    if (scene < 2) return TwinCube(true, scene == 1);
    Set<double> cloth = LandingCloth(16, 1e6);
    StepWith(cloth, true, 28, 1e-2);
    EXPECT_EQ(cloth.LiczbaKontaktow(), 0u) << "the cloth landed before its compared step";
    return cloth;
  };
  for (int scene = 0; scene < 4; ++scene) {
    SCOPED_TRACE(scene);
    Set<double> multigrid = start(scene);
    Set<double> jacobi = multigrid;
    const int steps = scene == 3 ? 1 : 3;
    StepWith(multigrid, true, steps, 1e-12);
    StepWith(jacobi, false, steps, 1e-12);
    if (scene != 2) {
      EXPECT_GT(multigrid.LiczbaKontaktow(), 0u);
    }
    const double scale = jacobi.Predkosci().cwiseAbs().maxCoeff();
    EXPECT_LT((multigrid.Predkosci() - jacobi.Predkosci()).cwiseAbs().maxCoeff(), 1e-8 * scale);
  }
}

TEST(ImplicitEulerMultigrid, CutsALargeClothsIterationsSeveralFold) {
  // Block Jacobi's count grows with the cloth's width in springs, the V-cycle's hardly: at 48 x 48
  // points and k = 10^4 N/m five frame steps take Jacobi 806 iterations, the V-cycle 123.
  Set<double> multigrid = HangingCloth(48, 1e4);
  Set<double> jacobi = multigrid;
  const std::size_t withMultigrid = StepWith(multigrid, true, 5, 1e-5);
  const std::size_t withJacobi = StepWith(jacobi, false, 5, 1e-5);
  EXPECT_LT(4 * withMultigrid, withJacobi) << withMultigrid << " against " << withJacobi;
}

/// The energy of a set never rises by more than 1e-6 of its start in a step (the solve's
/// tolerance); returns the set at its end.
Set<double> ExpectNoEnergyGained(Set<double> set, int steps) {
  const double start = set.EnergiaCalkowita();
  double before = start, worst = 0;
  for (int s = 0; s < steps; ++s) {
    set.Krok(kKlatka, Algorytm::NiejawnyEuler);
    const double now = set.EnergiaCalkowita();
    worst = std::max(worst, (now - before) / std::abs(start));
    before = now;
  }
  EXPECT_TRUE(set.Diagnoza().stanSkonczony);
  EXPECT_LT(worst, 1e-6) << "the energy rose by this fraction of its start in one step";
  EXPECT_EQ(set.Status().krokNiezbiezny, 0u);
  return set;
}

TEST(ImplicitEulerStiff, TheCubeTheRopeAndAClothComeToRestOnTheFloorAndAClothHangsAtAFramesStep) {
  // From 10^2 to 10^6 N/m.
#ifdef POINTMASS_TEST_TWO_CONFIGS
  const double ks[] = {1e2, 1e6};  // sanitizer builds: the ends of the range
#else
  const double ks[] = {1e2, 1e3, 1e4, 1e5, 1e6};
#endif
  for (double k : ks) {
    SCOPED_TRACE(k);
    pointmass::sceny::TUstawieniaKostkiNadPodloga<double> cube;
    cube.kostka.liczbaNaKrawedz = 6;
    cube.kostka.sztywnosc = k;
    cube.kostka.srodek = Vector<double>(0, 1, 0);
    Set<double> set = pointmass::sceny::KostkaNadPodloga(cube);
    // Explicit steps need dt below 2 / w_max: five or more of them a frame.
    EXPECT_LT(set.MaksymalnyStabilnyKrok(Algorytm::VelocityVerlet), kKlatka / 5);
    EXPECT_EQ(set.MaksymalnyStabilnyKrok(Algorytm::NiejawnyEuler),
              std::numeric_limits<double>::infinity());
    const double weight = 9.81 * cube.kostka.masaCalkowita;
    set = ExpectNoEnergyGained(set, 150);
    EXPECT_LT(set.EnergiaKinetyczna(), 1e-4 * weight) << "the cube is not at rest";
    EXPECT_NEAR(set.SrodekMasy().y(), 0.5, 0.01) << "the cube does not rest on the floor";

    pointmass::sceny::TUstawieniaLiny<double> rope;
    rope.sztywnosc = k;
    rope.poczatek = Vector<double>(0, 1, 0);
    Set<double> line = pointmass::sceny::Lina(rope);
    line.UstawGrawitacje(Vector<double>(0, -9.81, 0));
    line.OdepnijPunkt(0);
    line.DodajZderzacz({pointmass::TPlaszczyzna<double>{}});
    line = ExpectNoEnergyGained(line, 300);
    EXPECT_LT(line.EnergiaKinetyczna(), 1e-4 * 9.81 * rope.masaCalkowita) << "rope not at rest";
    EXPECT_LT(line.Polozenia().row(1).maxCoeff(), 1e-9) << "the rope does not lie on the floor";

    // Swinging down from two corners, one linearisation's drift gains up to 22 % of the energy
    // in a frame at k = 10^6 N/m; the energy gate's Newton iterations take that out.
    Set<double> flag = HangingCloth(16, k);
    // At k >= 10^5 block Jacobi runs past its cap of 200 iterations in some frames (its count
    // grows with the cloth's width in springs); the V-cycle takes a fifth of them.
    pointmass::TUstawieniaNiejawnegoEulera<double> vCycle;
    vCycle.wielosiatkaOd = 0;
    flag.UstawNiejawnyEuler(vCycle);
    ExpectNoEnergyGained(flag, 300);

    // Dropped flat: a landing contact that the floor would have to pull down onto it does work
    // (1.2e-5 to 6.3e-5 of the energy in the frame at 10^4 to 10^6 N/m before the gate counted it;
    // up to 2e-3 under the V-cycle before its contact blocks were the filtered blocks' inverses).
    Set<double> landing = LandingCloth(16, k);
    landing.UstawNiejawnyEuler(vCycle);
    landing = ExpectNoEnergyGained(landing, 300);
    EXPECT_LT(landing.EnergiaKinetyczna(), 1e-4 * 9.81 * landing.Masy().sum()) << "not at rest";
    EXPECT_LT(landing.Polozenia().row(1).cwiseAbs().maxCoeff(), 1e-9) << "not flat on the floor";
  }
}

TEST(ImplicitEulerContacts, APointAHairAboveTheFloorUnderAFallingBodyLandsAsOneOnIt) {
  // A point at rest 1e-12 m above the floor, a spring (k = 10^4 N/m) up to a point falling at
  // 2 m/s: the spring pushes it onto the floor within the frame, though its own velocity does not.
  // The step must not depend on that 1e-12 m: it was left free, pushed 3 cm into the floor, and
  // projected out after the step with the spring compressed by as much (0.2 J became 1.5 J).
  const auto drop = [](double gap) {
    Set<double> set;
    set.DodajPunkt(0.1, Vector<double>(0, gap, 0), Vector<double>::Zero());
    set.DodajPunkt(0.1, Vector<double>(0, gap + 0.2, 0), Vector<double>(0, -2, 0));
    set.DodajSprezyne(0, 1, 1e4, 0.0);
    set.DodajZderzacz({pointmass::TPlaszczyzna<double>{}});
    return set;
  };
  Set<double> hair = drop(1e-12), touching = drop(0);
  const double start = hair.EnergiaCalkowita();
  for (int s = 0; s < 5; ++s) {
    hair.Krok(kKlatka, Algorytm::NiejawnyEuler);
    touching.Krok(kKlatka, Algorytm::NiejawnyEuler);
    EXPECT_LE(hair.EnergiaCalkowita(), start) << "step " << s;
    EXPECT_LT((hair.Polozenia() - touching.Polozenia()).cwiseAbs().maxCoeff(), 1e-9) << s;
    EXPECT_LT((hair.Predkosci() - touching.Predkosci()).cwiseAbs().maxCoeff(), 1e-6) << s;
  }
}

TEST(ImplicitEulerContacts, TheRecordedImpulsesCloseTheMomentumBalanceThroughNewtonIterations) {
  // A cube resting on the floor, spinning about the vertical at 2 rad/s, k = 10^5 N/m: one
  // linearisation's drift gains energy, so Newton iterates, with the floor's contacts held by the
  // weight. The springs' forces cancel in pairs, so a step changes the momentum by gravity's
  // impulse and the floor's: the recorded impulses (each contact's at its last iterate, normal
  // and friction; the iterates' were added up, counting the normal impulse twice).
  pointmass::sceny::TUstawieniaKostkiNadPodloga<double> scene;
  scene.kostka.liczbaNaKrawedz = 6;
  scene.kostka.sztywnosc = 1e5;
  scene.kostka.srodek = Vector<double>(0, 0.5, 0);
  Set<double> set = pointmass::sceny::KostkaNadPodloga(scene);
  for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i) {
    const Vector<double> r = set.Polozenie(i) - scene.kostka.srodek;
    set.UstawPredkosc(i, 2.0 * Vector<double>(r.z(), 0, -r.x()));
  }
  pointmass::TUstawieniaNiejawnegoEulera<double> tight;
  tight.tolerancja = 1e-10;
  tight.iteracjeNajwyzej = 2000;
  set.UstawNiejawnyEuler(tight);
  set.UstawZapisKontaktow(true);
  const double mass = set.Masy().sum();
  const Vector<double> weightImpulse = kKlatka * mass * scene.grawitacja;
  for (int s = 0; s < 10; ++s) {
    SCOPED_TRACE(s);
    const Vector<double> before = set.Ped();
    set.Krok(kKlatka, Algorytm::NiejawnyEuler);
    const Vector<double> after = set.Ped();
    ASSERT_GT(set.Kontakty().size(), 0u);
    Vector<double> floor = Vector<double>::Zero();
    for (const auto& contact : set.Kontakty()) floor += contact.impuls;
    EXPECT_LT((after - before - weightImpulse - floor).norm(), 1e-6 * weightImpulse.norm())
        << "the floor's recorded impulse " << floor.transpose() << " against the weight's "
        << weightImpulse.transpose();
  }
  EXPECT_EQ(set.Status().krokNiezbiezny, 0u);
}

TEST(ImplicitEulerLedger, ClosesWithTheNumericalDissipationAsItsOwnTerm) {
  // An anchored point: the linearised step is exact, so the ledger closes to rounding and its
  // numerical term is all the energy lost.
  {
    Set<double> set = AnchoredPoint(0.5, 200.0, Vector<double>(0.1, 0, 0), Vector<double>(0, 1, 0));
    pointmass::TBilansEnergii<double> ledger(set);
    const double start = set.EnergiaCalkowita();
    for (int s = 0; s < 50; ++s) {
      set.Krok(0.1, Algorytm::NiejawnyEuler);  // w dt = 2
      ledger.Aktualizuj(set);
    }
    EXPECT_NEAR(ledger.Skladniki().rozproszonaNumerycznie, start - set.EnergiaCalkowita(),
                1e-12 * start);
    EXPECT_LT(std::abs(ledger.Niedomkniecie()), 1e-12 * start);
  }
  // A damped cube stretched and spinning at a frame step: nonlinear, so the ledger closes only
  // to the linearisation's error, a small part of what the step took.
  pointmass::sceny::TUstawieniaKostki<double> cube;
  cube.liczbaNaKrawedz = 5;
  cube.sztywnosc = 1e4;
  Set<double> set = pointmass::sceny::Kostka(cube);
  for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i) {
    const Vector<double> r = set.Polozenie(i);
    set.UstawPolozenie(i, 1.05 * r);
    set.UstawPredkosc(i, Vector<double>(-r.y(), r.x(), 0));
  }
  pointmass::TBilansEnergii<double> ledger(set);
  for (int s = 0; s < 60; ++s) {
    set.Krok(kKlatka, Algorytm::NiejawnyEuler);
    ledger.Aktualizuj(set);
  }
  const auto& terms = ledger.Skladniki();
  EXPECT_GT(terms.rozproszonaNumerycznie, 0.5 * terms.energiaPoczatkowa);
  EXPECT_LT(std::abs(ledger.Niedomkniecie()), 0.02 * terms.Rozproszona())
      << "numerical " << terms.rozproszonaNumerycznie << ", dampers "
      << terms.Rozproszona() - terms.rozproszonaNumerycznie;
}

TEST(ImplicitEulerNewton, TheEnergyGateKeepsASpinningCubesSpinAndNeverGainsEnergy) {
  // A free cube spinning at 5 rad/s, k = 10^5 N/m, at a frame step. The internal forces are
  // central, so L is conserved exactly by the motion and a rigid rotation stretches no spring.
  // One linearisation's drift r + dt v+ stretches the turning springs by (w dt)^2 / 2: the first
  // frame gains energy, and their pull back through K takes most of L within 10 frames. The
  // default iterates Newton while an iterate would gain energy (docs/physics.md).
  pointmass::sceny::TUstawieniaKostki<double> cube;
  cube.liczbaNaKrawedz = 6;
  cube.sztywnosc = 1e5;
  Set<double> spinning = pointmass::sceny::Kostka(cube);
  for (std::size_t i = 0; i < spinning.LiczbaPunktow(); ++i) {
    const Vector<double> r = spinning.Polozenie(i);
    spinning.UstawPredkosc(i, Vector<double>(5 * r.y(), -5 * r.x(), 0));
  }
  const double l0 = spinning.MomentPedu().z(), e0 = spinning.EnergiaCalkowita();
  Set<double> once = spinning;
  pointmass::TUstawieniaNiejawnegoEulera<double> settings;
  settings.iteracjeNewtona = 1;
  once.UstawNiejawnyEuler(settings);
  once.Krok(kKlatka, Algorytm::NiejawnyEuler);
  const std::size_t onceIterations = once.Status().iteracjeNiejawne;
  EXPECT_GT(once.EnergiaCalkowita(), 2 * e0) << "one linearisation: the drift the docs state";
  for (int s = 1; s < 10; ++s) once.Krok(kKlatka, Algorytm::NiejawnyEuler);
  EXPECT_LT(once.MomentPedu().z() / l0, 0.1);

  Set<double> gated = spinning;
  EXPECT_EQ(gated.UstawieniaNiejawnegoEulera().iteracjeNewtona, 4u);
  double before = e0;
  for (int s = 0; s < 10; ++s) {
    gated.Krok(kKlatka, Algorytm::NiejawnyEuler);
    if (s == 0) {
      EXPECT_GT(gated.Status().iteracjeNiejawne, onceIterations) << "the gate did not iterate";
    }
    EXPECT_LE(gated.EnergiaCalkowita(), before) << "step " << s;
    before = gated.EnergiaCalkowita();
  }
  EXPECT_EQ(gated.Status().krokNiezbiezny, 0u);
  // Exact backward Euler keeps about (1 - (w dt)^2)^10 = 0.93 of L here; the gate stops at the
  // first iterate that gains no energy, which keeps some of the drift's loss (0.84 measured).
  EXPECT_GT(gated.MomentPedu().z() / l0, 0.8);
}

TEST(ImplicitEulerNewton, WhereTheLinearisationIsExactTheGatePassesAtOnce) {
  // An anchored point (linear) and a body in free fall: the first iterate is the backward Euler
  // step itself, so the default's result is the same bits as one linearisation's.
  for (int scene = 0; scene < 2; ++scene) {
    SCOPED_TRACE(scene);
    Set<double> gated =
        scene == 0 ? AnchoredPoint(0.5, 200.0, Vector<double>(0.1, 0, 0), Vector<double>(0, 1, 0))
                   : AnchoredPoint(0.5, 0.0, Vector<double>(0, 1, 0), Vector<double>(1, 0, 0));
    if (scene == 1) gated.UstawGrawitacje(Vector<double>(0, -9.81, 0));
    Set<double> once = gated;
    pointmass::TUstawieniaNiejawnegoEulera<double> settings;
    settings.iteracjeNewtona = 1;
    once.UstawNiejawnyEuler(settings);
    for (int s = 0; s < 20; ++s) {
      gated.Krok(kKlatka, Algorytm::NiejawnyEuler);
      once.Krok(kKlatka, Algorytm::NiejawnyEuler);
      ASSERT_EQ(gated.Status().iteracjeNiejawne, once.Status().iteracjeNiejawne);
    }
    EXPECT_EQ(gated.Polozenia(), once.Polozenia());
    EXPECT_EQ(gated.Predkosci(), once.Predkosci());
  }
}

TEST(ImplicitEulerNewton, AStepStillGainingEnergyAfterItsLastIterationIsReported) {
  // The 16 x 16 cloth at k = 10^5 N/m with at most two Newton iterations gains energy in some
  // frames (three are enough here): the first such frame is at or after the first step reported.
  Set<double> cloth = HangingCloth(16, 1e5);
  pointmass::TUstawieniaNiejawnegoEulera<double> settings;
  settings.iteracjeNewtona = 2;
  settings.iteracjeNajwyzej = 2000;
  cloth.UstawNiejawnyEuler(settings);
  const double start = cloth.EnergiaCalkowita();
  std::size_t firstGain = 0;
  double before = start;
  for (int s = 1; s <= 150 && firstGain == 0; ++s) {
    cloth.Krok(kKlatka, Algorytm::NiejawnyEuler);
    if (cloth.EnergiaCalkowita() - before > 1e-6 * start) firstGain = std::size_t(s);
    before = cloth.EnergiaCalkowita();
  }
  ASSERT_GT(firstGain, 0u) << "no frame gained energy: the test shows nothing";
  EXPECT_GT(cloth.Status().krokNiezbiezny, 0u);
  EXPECT_LE(cloth.Status().krokNiezbiezny, firstGain);
}

TEST(ImplicitEulerStatus, AStepThatRunsOutOfIterationsIsReportedAndStaysFinite) {
  pointmass::sceny::TUstawieniaKostki<double> cube;
  cube.liczbaNaKrawedz = 5;
  cube.sztywnosc = 1e5;
  Set<double> set = pointmass::sceny::Kostka(cube);
  for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i)
    set.UstawPredkosc(i, Vector<double>(0, set.Polozenie(i).x(), 0));
  pointmass::TUstawieniaNiejawnegoEulera<double> settings;
  settings.iteracjeNajwyzej = 1;
  set.UstawNiejawnyEuler(settings);
  set.Krok(kKlatka, Algorytm::NiejawnyEuler);
  set.Krok(kKlatka, Algorytm::NiejawnyEuler);
  EXPECT_EQ(set.Status().krokNiezbiezny, 1u);
  EXPECT_EQ(set.Status().iteracjeNiejawne, 1u);
  EXPECT_GT(set.Status().residuumNiejawne, settings.tolerancja);
  EXPECT_TRUE(set.Diagnoza().stanSkonczony);
  set.ZerujStatus();
  settings.iteracjeNajwyzej = 500;
  set.UstawNiejawnyEuler(settings);
  set.Krok(kKlatka, Algorytm::NiejawnyEuler);
  EXPECT_EQ(set.Status().krokNiezbiezny, 0u);
  EXPECT_GT(set.Status().iteracjeNiejawne, 1u);
  EXPECT_LE(set.Status().residuumNiejawne, settings.tolerancja);
}

TEST(ImplicitEulerBoundary, BadSettingsAndAPointAreRejectedByName) {
  Set<double> set = AnchoredPoint(1.0, 10.0, Vector<double>(1, 0, 0), Vector<double>(0, 0, 0));
  pointmass::TUstawieniaNiejawnegoEulera<double> bad;
  for (double tolerance : {0.0, -1.0, 2.0, std::numeric_limits<double>::quiet_NaN()}) {
    bad.tolerancja = tolerance;
    EXPECT_REJECTED(set.UstawNiejawnyEuler(bad), "UstawNiejawnyEuler", "tolerancja");
  }
  bad = {};
  bad.iteracjeNajwyzej = 0;
  EXPECT_REJECTED(set.UstawNiejawnyEuler(bad), "UstawNiejawnyEuler", "iteracjeNajwyzej");
  bad = {};
  bad.iteracjeNewtona = 0;
  EXPECT_REJECTED(set.UstawNiejawnyEuler(bad), "UstawNiejawnyEuler", "iteracjeNewtona");
  EXPECT_EQ(set.UstawieniaNiejawnegoEulera().tolerancja,
            pointmass::TUstawieniaNiejawnegoEulera<double>{}.tolerancja);
  EXPECT_EQ(set.UstawieniaNiejawnegoEulera().iteracjeNajwyzej,
            pointmass::TUstawieniaNiejawnegoEulera<double>{}.iteracjeNajwyzej);

  pointmass::TPunktMaterialny<double> point(1.0, Vector<double>::Zero(), Vector<double>::Zero());
  EXPECT_REJECTED(point.PrzygotujRuch(Vector<double>::UnitX(), 0.01, Algorytm::NiejawnyEuler),
                  "NiejawnyEuler", "Jacobian");
}

}  // namespace implicit_euler_test
