// The energy ledger (energy_ledger.hpp): K + U + D - W stays E0 to the integrator's own error.
// Oracles: the damped oscillator's closed form (dissipated = E0 - E(t) exactly), the convergence
// order of the residual over a dt sweep, and the exact work of a one-step kick.

#include <cmath>
#include <functional>
#include <string>

#include "test_support.hpp"

namespace energy_ledger_test {

using pointmass::Algorytm;
using pointmass::TBilansEnergii;
using pointmass::TZbiorPunktowMaterialnych;
using pointmass_test::Vector;

/// m x'' + gamma x' + k x = 0 from x(0) = 1, v(0) = 0 (underdamped): E(t) = m v^2/2 + k x^2/2.
double DampedOscillatorEnergy(double m, double k, double gamma, double t) {
  const double beta = gamma / (2 * m), w0 = std::sqrt(k / m), wd = std::sqrt(w0 * w0 - beta * beta);
  const double e = std::exp(-beta * t);
  const double x = e * (std::cos(wd * t) + beta / wd * std::sin(wd * t));
  const double v = -e * (w0 * w0 / wd) * std::sin(wd * t);
  return m * v * v / 2 + k * x * x / 2;
}

/// The ledger's dissipated energy against the closed form E0 - E(t), over [0, tEnd].
template <typename T>
double DissipationError(Algorytm a, double dt, bool dashpot, double tEnd) {
  const double m = 1, k = 1, c = 0.2;
  TZbiorPunktowMaterialnych<T, 3> set;
  if (dashpot) {
    // Two free 2 kg points on a damped spring of rest length 1 m, 2 m apart: the stretch x is the
    // damped oscillator of the reduced mass m = 1 kg, and the centre of mass stays at rest.
    set.DodajPunkt(T(2 * m), Vector<T>(T(-1), T(0), T(0)));
    set.DodajPunkt(T(2 * m), Vector<T>(T(1), T(0), T(0)));
    set.DodajSprezyne(0, 1, T(k), T(c), T(1));
  } else {
    set.DodajPunkt(T(m), Vector<T>(T(1), T(0), T(0)));
    set.DodajKotwice(0, T(k), Vector<T>::Zero());
    set.UstawOporLiniowy(T(c));
  }
  TBilansEnergii<T, 3> ledger(set);
  const double e0 = DampedOscillatorEnergy(m, k, c, 0);
  double worst = 0;
  const int steps = int(std::lround(tEnd / dt));
  for (int n = 0; n < steps; ++n) {
    set.Krok(T(dt), a);
    ledger.Aktualizuj(set);
    const auto& s = ledger.Skladniki();
    const double dissipated = double(dashpot ? s.template Rozproszona<pointmass::TSprezyny>()
                                             : s.template Rozproszona<pointmass::TOporLiniowy>());
    const double exact = e0 - DampedOscillatorEnergy(m, k, c, double(set.Czas()));
    worst = std::max(worst, std::abs(dissipated - exact));
  }
  return worst;
}

double Order(double coarse, double fine) { return std::log2(coarse / fine); }

using pointmass_theory::ExpectedOrder;

TEST(EnergyLedger, DampedOscillatorDissipationMatchesClosedForm) {
  for (bool dashpot : {false, true}) {
    for (Algorytm a : {Algorytm::EulerCromer, Algorytm::Verlet, Algorytm::VelocityVerlet}) {
      SCOPED_TRACE(std::string(pointmass::NazwaAlgorytmu(a)) + (dashpot ? " dashpot" : " drag"));
      const double coarse = DissipationError<double>(a, 0.01, dashpot, 20);
      const double fine = DissipationError<double>(a, 0.005, dashpot, 20);
      // E0 = 0.5 J; the dissipated energy over 20 s is about 0.49 J.
      EXPECT_LT(fine, a == Algorytm::EulerCromer ? 5e-3 : 1e-5);
      EXPECT_NEAR(Order(coarse, fine), ExpectedOrder(a), 0.2);
    }
  }
}

/// Max |residual| of the ledger over a damped cube under gravity and drag, held by the mouse
/// whose target moves every step, with optional extras.
struct Extras {
  bool floor = false, movingPin = false, fixedPin = false, kick = false, damped = true;
  bool colliders = false;  ///< Points of 2 cm radius; a sphere, and a box rising into the cube.
  bool tearing = false;    ///< Pinned by a corner, springs break above a strain (tearing.hpp).
};

template <typename T>
double CubeResidual(Algorytm a, double dt, Extras x, TBilansEnergii<T, 3>* out = nullptr) {
  pointmass::sceny::TUstawieniaKostkiNadPodloga<T> scenario;
  scenario.kostka.liczbaNaKrawedz = 3;
  scenario.kostka.srodek = Vector<T>(T(0), T(0.8), T(0));
  if (!x.damped) scenario.kostka.zeta = T(0);
  scenario.oporLiniowy = T(0.02);
  if (!x.floor) scenario.podloga.reset();
  scenario.sztywnoscChwytu = T(100);
  scenario.tlumienieChwytu = T(1);
  auto set = pointmass::sceny::KostkaNadPodloga(scenario);
  const Vector<T> start = set.Polozenie(pointmass::sceny::NaroznikGornyKostki(3));
  if (x.movingPin)
    set.PrzypnijPunkt(
        0, [](T t) { return Vector<T>(T(-0.5) + T(0.1) * std::sin(T(3) * t), T(0.3), T(-0.5)); });
  if (x.fixedPin || x.tearing) set.PrzypnijPunkt(1);
  if (x.tearing) {
    pointmass::TRozrywanie<T> tearing;
    tearing.wydluzenie = T(0.008);  // 7 of the 158 springs break, at each dt
    set.UstawRozrywanie(tearing);
  }
  if (x.colliders) {
    for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i) set.UstawPromien(i, T(0.02));
    set.DodajZderzacz({pointmass::TKula<T, 3>{Vector<T>(T(0.45), T(0.2), T(0.45)), T(0.2)}});
    pointmass::TZderzacz<T, 3> lift{pointmass::TProstopadloscian<T, 3>{
        Vector<T>(T(-0.5), T(0.05), T(0)), Vector<T>(T(0.3), T(0.1), T(0.3))}};
    lift.predkosc = Vector<T>(T(0), T(0.2), T(0));
    lift.restytucja = T(0.5);
    set.DodajZderzacz(lift);
  }
  TBilansEnergii<T, 3> ledger(set);
  const std::size_t springs = set.LiczbaSprezyn();
  double worst = 0;
  const int steps = int(std::lround(1.0 / dt));
  for (int n = 0; n < steps; ++n) {
    const double t = n * dt;
    const T lift = T(0.3 * std::sin(2 * t)), speed = T(0.6 * std::cos(2 * t));
    set.PrzesunCelChwytu(Vector<T>(start + Vector<T>(T(0), lift, T(0))),
                         Vector<T>(T(0), speed, T(0)));
    if (x.kick && n == steps / 2) set.DodajSileZewnetrzna(2, Vector<T>(T(0.05 / dt), T(0), T(0)));
    set.Krok(T(dt), a);
    ledger.Aktualizuj(set);
    worst = std::max(worst, std::abs(double(ledger.Niedomkniecie())));
  }
  EXPECT_TRUE(ledger.CzyCiagly());
  if (x.tearing) {
    EXPECT_LT(set.LiczbaSprezyn(), springs);
  }
  if (out) *out = ledger;
  return worst;
}

void ExpectClosesAtOrder(Algorytm a, Extras x, double minimumOrder, double fineBound) {
  SCOPED_TRACE(pointmass::NazwaAlgorytmu(a));
  const double coarse = CubeResidual<double>(a, 1e-3, x);
  const double fine = CubeResidual<double>(a, 5e-4, x);
  const double finer = CubeResidual<double>(a, 2.5e-4, x);
  EXPECT_LT(finer, fineBound);  // E0 is about 7 J
  EXPECT_GE(Order(coarse, fine), minimumOrder) << coarse << " " << fine;
  EXPECT_GE(Order(fine, finer), minimumOrder) << fine << " " << finer;
}

TEST(EnergyLedger, GrabDragAndDampingCloseAtTheAlgorithmsOrder) {
  for (Algorytm a : {Algorytm::EulerCromer, Algorytm::Verlet, Algorytm::VelocityVerlet})
    ExpectClosesAtOrder(a, Extras{}, ExpectedOrder(a) - 0.3,
                        a == Algorytm::EulerCromer ? 0.05 : 3e-4);
}

TEST(EnergyLedger, MovingPinOnUndampedSpringsClosesAtSecondOrder) {
  Extras x;
  x.movingPin = true;
  x.damped = false;
  ExpectClosesAtOrder(Algorytm::VelocityVerlet, x, 1.7, 3e-4);
}

TEST(EnergyLedger, ContactsCloseAtFirstOrderOrBetter) {
  Extras x;
  x.floor = true;
  for (Algorytm a : {Algorytm::EulerCromer, Algorytm::VelocityVerlet})
    ExpectClosesAtOrder(a, x, 0.8, a == Algorytm::EulerCromer ? 0.5 : 5e-3);
}

TEST(EnergyLedger, CollidersCloseAtFirstOrderOrBetter) {
  // Points with a radius on the floor, a sphere and a rising box, each contact a record: a point
  // touching two colliders adds up both jumps.
  Extras x;
  x.floor = true;
  x.colliders = true;
  // Measured at dt = 0.25 ms: 1.24 J (Euler-Cromer), 0.012 J (velocity Verlet) of E0 = 7 J.
  for (Algorytm a : {Algorytm::EulerCromer, Algorytm::VelocityVerlet})
    ExpectClosesAtOrder(a, x, 0.8, a == Algorytm::EulerCromer ? 2.0 : 0.02);
}

TEST(EnergyLedger, TearingClosesAtTheAlgorithmsOrderWithTheBrokenSpringsEnergyBooked) {
  // The grab tears the cube from its pinned corner: each broken spring's last step (its dashpot,
  // its pull on the pin) and its energy at the break are booked.
  Extras x;
  x.tearing = true;
  for (Algorytm a : {Algorytm::EulerCromer, Algorytm::Verlet, Algorytm::VelocityVerlet})
    ExpectClosesAtOrder(a, x, ExpectedOrder(a) - 0.3, a == Algorytm::EulerCromer ? 0.05 : 3e-4);
  TBilansEnergii<double, 3> ledger = [&] {
    pointmass::TZbiorPunktowMaterialnych<double, 3> empty;
    return TBilansEnergii<double, 3>(empty);
  }();
  CubeResidual<double>(Algorytm::VelocityVerlet, 2.5e-4, x, &ledger);
  EXPECT_GT(ledger.Skladniki().zabranaZerwaniem, 100 * 3e-4);
}

TEST(EnergyLedger, ContactDissipationIsPositiveAndBooked) {
  Extras x;
  x.floor = true;
  TBilansEnergii<double, 3> ledger = [] {
    TZbiorPunktowMaterialnych<double, 3> s;
    s.DodajPunkt(1.0, Vector<double>::Zero());
    return TBilansEnergii<double, 3>(s);
  }();
  CubeResidual<double>(Algorytm::VelocityVerlet, 2.5e-4, x, &ledger);
  EXPECT_GT(ledger.Skladniki().rozproszonaKontaktami, 0.1);
  EXPECT_GT(ledger.Skladniki().template Rozproszona<pointmass::TSprezyny>(), 0.0);
  EXPECT_GT(ledger.Skladniki().template Rozproszona<pointmass::TOporLiniowy>(), 0.0);
  EXPECT_NE(ledger.Skladniki().template Praca<pointmass::TChwyt>(), 0.0);
}

TEST(EnergyLedger, KickWorkIsExactForVelocityVerletAndOffByHalfJSquaredForFirstOrder) {
  // A free unit mass at rest, one step of force J/dt: K gains J^2/2m. Velocity Verlet moves it
  // by J dt/2m, so the work F . dr = J^2/2m exactly; Euler-Cromer moves it by J dt/m (work
  // J^2/m), Euler not at all (work 0): the ledger shows their own error, -+J^2/2m.
  for (Algorytm a : {Algorytm::Euler, Algorytm::EulerCromer, Algorytm::VelocityVerlet}) {
    SCOPED_TRACE(pointmass::NazwaAlgorytmu(a));
    TZbiorPunktowMaterialnych<double, 3> set;
    set.DodajPunkt(1.0, Vector<double>::Zero());
    TBilansEnergii<double, 3> ledger(set);
    const double dt = 0.01, impulse = 2.0;
    set.DodajSileZewnetrzna(0, Vector<double>(impulse / dt, 0, 0));
    set.Krok(dt, a);
    ledger.Aktualizuj(set);
    EXPECT_NEAR(ledger.Skladniki().kinetyczna, pointmass_theory::KickEnergy(impulse, 1), 1e-12);
    EXPECT_NEAR(ledger.Niedomkniecie(), pointmass_theory::KickLedgerJump(a, impulse, 1), 1e-12);
  }
}

TEST(EnergyLedger, KickOnTheCubeClosesForVelocityVerlet) {
  Extras x;
  x.kick = true;
  ExpectClosesAtOrder(Algorytm::VelocityVerlet, x, 1.7, 3e-4);
}

TEST(EnergyLedger, FloatSumsStayClose) {
  // The running sums are double for float sets: the float ledger tracks the double one.
  const double d = CubeResidual<double>(Algorytm::VelocityVerlet, 5e-4, Extras{});
  const double f = CubeResidual<float>(Algorytm::VelocityVerlet, 5e-4, Extras{});
  EXPECT_LT(d, 1e-3);
  EXPECT_NEAR(f, d, 0.2 * d);
}

TEST(EnergyLedger, EditsAreBookedByUwzglednijZmiane) {
  TZbiorPunktowMaterialnych<double, 3> set;
  set.DodajPunkt(2.0, Vector<double>::Zero(), Vector<double>(1, 0, 0));
  TBilansEnergii<double, 3> ledger(set);
  set.Krok(0.01, Algorytm::VelocityVerlet);
  ledger.Aktualizuj(set);
  EXPECT_NEAR(ledger.Niedomkniecie(), 0.0, 1e-14);
  set.UstawPredkosc(0, Vector<double>(3, 0, 0));  // K: 1 J -> 9 J
  ledger.UwzglednijZmiane(set);
  EXPECT_NEAR(ledger.Skladniki().pracaZmian, 8.0, 1e-12);
  EXPECT_NEAR(ledger.Niedomkniecie(), 0.0, 1e-12);
  set.Krok(0.01, Algorytm::VelocityVerlet);
  set.Krok(0.01, Algorytm::VelocityVerlet);  // a step the ledger does not see
  ledger.Aktualizuj(set);
  EXPECT_FALSE(ledger.CzyCiagly());
}

TEST(EnergyLedger, WindWorkAndDragCloseAtSecondOrder) {
  // A rope in a gusting wind field: the air does the work gamma w . v and its drag takes
  // gamma |v|^2; the ledger books both (it learns of the wind only from the force's own facets).
  const auto residual = [](double dt, pointmass::TSkladnikiBilansu<double, 3>* terms) {
    auto rope = pointmass::sceny::Lina(pointmass::sceny::TUstawieniaLiny<double, 3>{});
    rope.UstawGrawitacje(Vector<double>(0, -9.81, 0));
    rope.UstawSile(pointmass::TWiatr<double, 3>{
        0.05, Vector<double>::Zero(), [](const Vector<double>& r, double t) {
          return Vector<double>(2 + std::sin(3 * t + r.x()), 0, 1);
        }});
    TBilansEnergii<double, 3> ledger(rope);
    double worst = 0;
    for (int n = 0; n < int(std::lround(1.0 / dt)); ++n) {
      rope.Krok(dt, Algorytm::VelocityVerlet);
      ledger.Aktualizuj(rope);
      worst = std::max(worst, std::abs(ledger.Niedomkniecie()));
    }
    if (terms) *terms = ledger.Skladniki();
    return worst;
  };
  pointmass::TSkladnikiBilansu<double, 3> terms;
  const double coarse = residual(2e-4, nullptr), fine = residual(1e-4, &terms);
  EXPECT_GE(Order(coarse, fine), 1.7) << coarse << " " << fine;
  EXPECT_GT(terms.Rozproszona<pointmass::TWiatr>(), 0.0);
  EXPECT_LT(fine, 1e-4 * std::abs(terms.Praca<pointmass::TWiatr>()));
}

// Two defects of the set that the ledger once exposed, kept as regression tests:
//  - a pin with damped springs: in second-order steps the closing force must see the pinned point
//    with its path velocity, or velocity Verlet drops to first order;
//  - a one-step impulse J under Verlet with a history must deliver J, not 1.5 J.
TEST(EnergyLedger, PinWithDampedSpringsClosesAtSecondOrder) {
  Extras x;
  x.fixedPin = true;
  ExpectClosesAtOrder(Algorytm::VelocityVerlet, x, 1.7, 3e-4);
}

TEST(EnergyLedger, VerletKickIsExact) {
  TZbiorPunktowMaterialnych<double, 3> set;
  set.DodajPunkt(1.0, Vector<double>::Zero());
  set.Krok(0.01, Algorytm::Verlet);  // Verlet now has a history of its own
  TBilansEnergii<double, 3> ledger(set);
  set.DodajSileZewnetrzna(0, Vector<double>(200, 0, 0));
  set.Krok(0.01, Algorytm::Verlet);
  ledger.Aktualizuj(set);
  EXPECT_NEAR(ledger.Skladniki().kinetyczna, 2.0, 1e-12);
  EXPECT_NEAR(ledger.Niedomkniecie(), 0.0, 1e-12);
}

}  // namespace energy_ledger_test
