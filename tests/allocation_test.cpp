// No heap allocation inside a step once the set is built, on one thread and on two, and the
// two-thread step gives the same bits as the one-thread step. Building is all or nothing when an
// allocation fails part way, and a thread that cannot start leaves the set's threads as they were.
//
// Every allocation is counted at malloc, which Eigen (aligned_malloc) and operator new both reach:
// under AddressSanitizer through its malloc hook, otherwise by interposing glibc's malloc.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <new>
#include <system_error>
#include <vector>

#include "support/counting_malloc.hpp"
#include "test_support.hpp"

namespace {

using pointmass::Algorytm;
using pointmass::TMacierz;
using pointmass::TWiersz;

using pointmass_test::Set;
using pointmass_test::Vector;

/// The jelly cube with every force and constraint the set has: gravity, drag, an anchor, a grab,
/// a pinned point, a floor it lands on, a spin so the springs work.
template <typename T>
Set<T> BusyCube(std::size_t n) {
  pointmass::sceny::TUstawieniaKostkiNadPodloga<T> scenario;
  scenario.kostka.liczbaNaKrawedz = n;
  scenario.kostka.srodek = Vector<T>(T(0), T(0.52), T(0));
  scenario.oporLiniowy = T(0.001);
  Set<T> set = pointmass::sceny::KostkaNadPodloga(scenario);
  for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i)
    set.UstawPredkosc(
        i, Vector<T>(T(0.5) * set.Polozenie(i).y(), T(-1), T(-0.5) * set.Polozenie(i).x()));
  set.DodajKotwice(1, T(10), set.Polozenie(1));
  set.ChwycPunkt(2, set.Polozenie(2) + Vector<T>(T(0), T(0.1), T(0)), T(50), T(1));
  set.PrzypnijPunkt(set.LiczbaPunktow() - 1);
  return set;
}

template <typename T>
T SafeStep(const Set<T>& set) {
  return set.MaksymalnyStabilnyKrokBezTlumienia() / T(4);
}

template <typename T>
class AllocationTest : public ::testing::Test {};
TYPED_TEST_SUITE(AllocationTest, pointmass_test::Scalars);

TEST(AllocationCounter, CountsEigenAndStdAllocations) {
  // The counter itself must see both kinds of allocation, or the tests below prove nothing.
  const long before = pointmass_test::AllocationCount().load();
  Eigen::MatrixXd m(7, 9);
  m.setZero();
  std::vector<int> v(5, 1);
  EXPECT_GE(pointmass_test::AllocationCount().load() - before, 2) << m.sum() + v[0];
}

TYPED_TEST(AllocationTest, StepsAfterBuildingNeverAllocate) {
  using T = TypeParam;
  for (Algorytm algorithm : pointmass::WszystkieAlgorytmy) {
    SCOPED_TRACE(std::string(pointmass::NazwaAlgorytmu(algorithm)));
    Set<T> set = BusyCube<T>(5);
    const T dt = SafeStep(set);
    // Implicit Euler sizes its solver's storage in its first step (implicit_euler.hpp).
    if (algorithm == Algorytm::NiejawnyEuler) set.Krok(dt, algorithm);
    const long before = pointmass_test::AllocationCount().load();
    // From the very first step: the spring layout is built in storage reserved while building.
    for (int s = 0; s < 40; ++s) {
      set.DodajSileZewnetrzna(3, Vector<T>(T(0.01), T(0), T(0)));
      set.PrzesunCelChwytu(set.Polozenie(2) + Vector<T>(T(0), T(0.05), T(0)));
      set.Krok(dt, algorithm);
    }
    EXPECT_EQ(pointmass_test::AllocationCount().load() - before, 0);
    EXPECT_TRUE(set.Diagnoza().stanSkonczony);
  }
}

TYPED_TEST(AllocationTest, CollidersContactRecordsAndTheFrameLoopAllocateNothingOnceWarm) {
  // Every shape, one moving, points with a radius colliding with each other, the record and the
  // callback on, tearing checked, stepped by the fixed-step driver and drawn into a vertex buffer:
  // after a second of warm-up (the record has grown to the most contacts a step sees) nothing
  // allocates.
  using T = TypeParam;
  for (Algorytm algorithm : pointmass::WszystkieAlgorytmy) {
    SCOPED_TRACE(std::string(pointmass::NazwaAlgorytmu(algorithm)));
    Set<T> set = BusyCube<T>(5);
    for (std::size_t i = 0; i < set.LiczbaPunktow(); ++i) set.UstawPromien(i, T(0.01));
    set.DodajZderzacz({pointmass::TKula<T>{Vector<T>(T(0.3), T(0.1), T(0)), T(0.2)}});
    set.DodajZderzacz({pointmass::TKapsula<T>{Vector<T>(T(-1), T(0.05), T(-0.3)),
                                              Vector<T>(T(1), T(0.05), T(-0.3)), T(0.08)}});
    pointmass::TZderzacz<T> lift{pointmass::TProstopadloscian<T>{
        Vector<T>(T(-0.3), T(-0.05), T(0.3)), Vector<T>(T(0.2), T(0.1), T(0.2))}};
    lift.predkosc = Vector<T>(T(0.1), T(0.05), T(0));
    set.DodajZderzacz(lift);
    pointmass::TZderzeniaPunktow<T> collisions;
    collisions.wlaczone = true;
    set.UstawZderzeniaPunktow(collisions);
    pointmass::TRozrywanie<T> tearing;  // checked every step, never reached
    tearing.wydluzenie = T(10);
    set.UstawRozrywanie(tearing);
    std::size_t seen = 0;
    set.UstawObslugeKontaktow(
        [&seen](const std::vector<pointmass::TKontakt<T>>& contacts) { seen += contacts.size(); });
    pointmass::TStalyKrok<T> loop(SafeStep(set), algorithm, 64);
    Eigen::Matrix<float, 3, Eigen::Dynamic> buffer(3, Eigen::Index(set.LiczbaPunktow()));
    Eigen::Map<Eigen::Matrix<float, 3, Eigen::Dynamic>> vertices(buffer.data(), 3, buffer.cols());
    const T frame = T(2.5) * SafeStep(set);
    for (int f = 0; f < 400; ++f) loop.Klatka(set, frame);
    const long before = pointmass_test::AllocationCount().load();
    const std::size_t seenBefore = seen;
    for (int f = 0; f < 40; ++f) {
      loop.Klatka(set, frame);
      loop.Interpoluj(set, vertices);
    }
    EXPECT_EQ(pointmass_test::AllocationCount().load() - before, 0);
    EXPECT_GT(seen, seenBefore);  // the contacts really ran
    EXPECT_TRUE(set.Diagnoza().stanSkonczony);
  }
}

TYPED_TEST(AllocationTest, ImplicitStepsWithTheMultigridAllocateOnlyInTheFirst) {
  // At a frame step the springs dominate the cube's system, so the V-cycle has coarse levels
  // (it takes fewer iterations than block Jacobi alone: it runs); its levels are built in the
  // first step, and later steps, contacts, grab and pin included, allocate nothing.
  using T = TypeParam;
  const T dt = T(1) / T(60);
  std::size_t iterations[2] = {0, 0};
  for (bool multigrid : {true, false}) {
    Set<T> set = BusyCube<T>(6);
    pointmass::TUstawieniaNiejawnegoEulera<T> settings;
    settings.iteracjeNajwyzej = 1000;
    settings.wielosiatkaOd = multigrid ? 0 : std::numeric_limits<std::size_t>::max();
    set.UstawNiejawnyEuler(settings);
    set.Krok(dt, Algorytm::NiejawnyEuler);
    const long before = pointmass_test::AllocationCount().load();
    for (int s = 0; s < 20; ++s) {
      set.DodajSileZewnetrzna(3, Vector<T>(T(0.01), T(0), T(0)));
      set.PrzesunCelChwytu(set.Polozenie(2) + Vector<T>(T(0), T(0.05), T(0)));
      set.Krok(dt, Algorytm::NiejawnyEuler);
      iterations[multigrid ? 0 : 1] += set.Status().iteracjeNiejawne;
    }
    EXPECT_EQ(pointmass_test::AllocationCount().load() - before, 0) << multigrid;
    EXPECT_TRUE(set.Diagnoza().stanSkonczony);
  }
  EXPECT_LT(iterations[0], iterations[1]);
}

TYPED_TEST(AllocationTest, TwoThreadStepsNeverAllocateAndGiveTheSameBits) {
  using T = TypeParam;
  for (Algorytm algorithm : pointmass::WszystkieAlgorytmy) {
    SCOPED_TRACE(std::string(pointmass::NazwaAlgorytmu(algorithm)));
    // 16^3 points and 50k springs: above the size where the set starts using its threads.
    Set<T> one = BusyCube<T>(16);
    Set<T> two = one;
    Set<T> three = one;
    two.UstawLiczbeWatkow(2);
    three.UstawLiczbeWatkow(3);
    EXPECT_EQ(two.LiczbaWatkow(), 2u);
    const T dt = SafeStep(one);
    if (algorithm == Algorytm::NiejawnyEuler)
      for (Set<T>* set : {&one, &two, &three}) set->Krok(dt, algorithm);
    long allocations = 0;
    for (int s = 0; s < 25; ++s) {
      for (Set<T>* set : {&one, &two, &three}) {
        set->DodajSileZewnetrzna(3, Vector<T>(T(0.01), T(0), T(0)));
        const long before = pointmass_test::AllocationCount().load();
        set->Krok(dt, algorithm);
        allocations += pointmass_test::AllocationCount().load() - before;
      }
    }
    EXPECT_EQ(allocations, 0);
    const std::size_t bytes = sizeof(T) * std::size_t(one.Polozenia().size());
    for (const Set<T>* other : {&two, &three}) {
      EXPECT_EQ(std::memcmp(one.Polozenia().data(), other->Polozenia().data(), bytes), 0);
      EXPECT_EQ(std::memcmp(one.Predkosci().data(), other->Predkosci().data(), bytes), 0);
    }
    EXPECT_TRUE(one.Diagnoza().stanSkonczony);
  }
}

TYPED_TEST(AllocationTest, ARenumberedSetAllocatesInItsFirstStepOnly) {
  // The points of a cube in a random order: the sweep numbers them its own way, and sizes the
  // gathered state for it when it builds the layout (detail/point_numbering.hpp).
  using T = TypeParam;
  for (std::size_t threads : {1u, 2u}) {
    SCOPED_TRACE(threads);
    Set<T> set = pointmass_test::ShuffledCopy(BusyCube<T>(16), 2).set;
    set.UstawLiczbeWatkow(threads);
    const T dt = SafeStep(set);
    set.Krok(dt, Algorytm::EulerCromer);
    ASSERT_TRUE(set.UkladSprezyn().przenumerowany);
    const long before = pointmass_test::AllocationCount().load();
    for (Algorytm algorithm :
         {Algorytm::Euler, Algorytm::EulerCromer, Algorytm::Verlet, Algorytm::VelocityVerlet})
      for (int s = 0; s < 5; ++s) set.Krok(dt, algorithm);
    EXPECT_EQ(pointmass_test::AllocationCount().load() - before, 0);
    EXPECT_TRUE(set.Diagnoza().stanSkonczony);
  }
}

/// Everything observable of a set's state, and the same of the next step: equal for a set that a
/// failed call left alone and for an untouched copy.
template <typename T>
void ExpectSameSet(Set<T> a, Set<T> b) {
  ASSERT_EQ(a.LiczbaPunktow(), b.LiczbaPunktow());
  ASSERT_EQ(a.Masy().size(), b.Masy().size());
  ASSERT_EQ(a.LiczbaSprezyn(), b.LiczbaSprezyn());
  EXPECT_EQ(a.Polozenia(), b.Polozenia());
  EXPECT_EQ(a.Predkosci(), b.Predkosci());
  const T dt = SafeStep(a);
  a.Krok(dt, Algorytm::VelocityVerlet);
  b.Krok(dt, Algorytm::VelocityVerlet);
  EXPECT_EQ(a.Polozenia(), b.Polozenia());
  EXPECT_EQ(a.Predkosci(), b.Predkosci());
}

TYPED_TEST(AllocationTest, AddingPointsOneByOneAllocatesLogarithmicallyAndAfterRezerwujNothing) {
  // The oracle of amortised O(1): storage that grows geometrically allocates O(log N) times for N
  // points (a copy of everything each time would be N allocations, and O(N^2) bytes). Springs
  // of one material likewise. After Rezerwuj, adding allocates nothing until the points are
  // merged into the set's columns, which then allocates once per column matrix.
  using T = TypeParam;
  constexpr std::size_t kPoints = 1 << 14;
  Set<T> grown;
  long before = pointmass_test::AllocationCount().load();
  for (std::size_t i = 0; i < kPoints; ++i) {
    grown.DodajPunkt(T(1), Vector<T>(T(i), T(0), T(0)));
    if (i > 0) grown.DodajSprezyne(i - 1, i, T(10), T(0), T(1));
  }
  const long growing = pointmass_test::AllocationCount().load() - before;
  EXPECT_LE(growing, 20 * 14) << "about 20 growing arrays, each doubling 14 times at most";
  Set<T> reserved;
  reserved.Rezerwuj(kPoints, kPoints);
  // The first springs allocate their material and the room the material tables keep for one
  // more: what does not grow with the points.
  for (std::size_t i = 0; i < 3; ++i) {
    reserved.DodajPunkt(T(1), Vector<T>(T(i), T(0), T(0)));
    if (i > 0) reserved.DodajSprezyne(i - 1, i, T(10), T(0), T(1));
  }
  before = pointmass_test::AllocationCount().load();
  for (std::size_t i = 3; i < kPoints; ++i) {
    reserved.DodajPunkt(T(1), Vector<T>(T(i), T(0), T(0)));
    reserved.DodajSprezyne(i - 1, i, T(10), T(0), T(1));
  }
  EXPECT_EQ(pointmass_test::AllocationCount().load() - before, 0);
  before = pointmass_test::AllocationCount().load();
  reserved.UlozSprezyny();
  EXPECT_GT(pointmass_test::AllocationCount().load() - before, 0);
  EXPECT_TRUE(reserved.Polozenia() == grown.Polozenia());
  before = pointmass_test::AllocationCount().load();
  reserved.Krok(T(1e-3), Algorytm::VelocityVerlet);
  EXPECT_EQ(pointmass_test::AllocationCount().load() - before, 0);
}

#if POINTMASS_HAS_EXCEPTIONS
TYPED_TEST(AllocationTest, BuildingIsAllOrNothingWhenMemoryRunsOut) {
  // Every allocation that DodajPunkty, DodajPunkt, DodajSprezyne, PrzywrocStan and an edit of a
  // point (its first, with a kept force, lists each point's springs) make is failed in turn: the
  // call throws std::bad_alloc and leaves the set exactly as it was (its kept force too: the
  // step after it is compared), until one is past the call's last allocation and succeeds.
  using T = TypeParam;
  if (!pointmass_test::CanInjectFailures()) GTEST_SKIP() << "the sanitizer runtime owns malloc";
  const Set<T> start = [] {
    Set<T> s = BusyCube<T>(3);
    s.Krok(SafeStep(s), Algorytm::VelocityVerlet);  // keeps F(t)
    return s;
  }();
  const TMacierz<T, 3> r = start.Polozenia().leftCols(4) * T(1.5), v = r;
  Set<T> other = BusyCube<T>(2);
  other.Krok(SafeStep(other), Algorytm::VelocityVerlet);
  const std::vector<std::uint8_t> snapshot = other.ZapiszStan();
  const std::function<void(Set<T>&)> calls[] = {
      [&](Set<T>& s) { s.DodajPunkty(TWiersz<T>::Constant(4, T(0.1)), r, v); },
      [&](Set<T>& s) { s.DodajPunkt(T(0.1), Vector<T>(T(0), T(3), T(0))); },
      [&](Set<T>& s) { s.DodajSprezyne(0, 26, T(10), T(0.1), T(4)); },
      [&](Set<T>& s) { s.PrzywrocStan(snapshot); },
      [&](Set<T>& s) { s.Rezerwuj(100, 1000); },
      [&](Set<T>& s) { s.UstawPolozenie(13, Vector<T>(T(0.1), T(0.2), T(0.3))); }};
  for (const auto& call : calls) {
    long failed = 0;
    for (long n = 1;; ++n) {
      Set<T> set = start;
      set.UlozSprezyny();  // the copy's own allocations, before the failure is armed
      pointmass_test::FailNthAllocation(n);
      bool threw = false;
      try {
        call(set);
      } catch (const std::bad_alloc&) {
        threw = true;
      }
      pointmass_test::FailNthAllocation(0);
      if (!threw) break;
      ++failed;
      ExpectSameSet(set, start);
    }
    EXPECT_GE(failed, 1);  // the call does allocate: the loop tried something
  }
}

TYPED_TEST(AllocationTest, ARenumberingThatRunsOutOfMemoryLeavesTheSetAsItWas) {
  // Every allocation of the first step of a shuffled cube (the layout in the user's numbering
  // is reserved; the grid's numbering, its layout and the gathered state are not) fails in turn:
  // the step throws std::bad_alloc, and the set steps afterwards as an untouched copy does.
  using T = TypeParam;
  if (!pointmass_test::CanInjectFailures()) GTEST_SKIP() << "the sanitizer runtime owns malloc";
  const Set<T> start = pointmass_test::ShuffledCopy(BusyCube<T>(4), 3).set;
  long failed = 0;
  for (long n = 1;; ++n) {
    Set<T> set = start;
    pointmass_test::FailNthAllocation(n);
    bool threw = false;
    try {
      set.Krok(SafeStep(set), Algorytm::EulerCromer);
    } catch (const std::bad_alloc&) {
      threw = true;
    }
    pointmass_test::FailNthAllocation(0);
    if (!threw) {
      EXPECT_TRUE(set.UkladSprezyn().przenumerowany);
      break;
    }
    ++failed;
    ExpectSameSet(set, start);
  }
  EXPECT_GE(failed, 4);  // the numbering, its springs, its layout, the gathered state
}

TYPED_TEST(AllocationTest, ACollidingStepThatRunsOutOfMemoryLeavesTheSetAsItWas) {
  // A pile of balls on a floor, colliding with each other, its contacts recorded, warm-started
  // from the steps before: every allocation of a copy's first step (the grid, its pairs and
  // their states, the copies of the points, the records) fails in turn, under each algorithm.
  // The step throws std::bad_alloc, and the set (the kept impulses and the last step's contact
  // records too) is as an untouched copy.
  using T = TypeParam;
  if (!pointmass_test::CanInjectFailures()) GTEST_SKIP() << "the sanitizer runtime owns malloc";
  Set<T> pile;
  for (int i = 0; i < 64; ++i)
    pile.UstawPromien(
        pile.DodajPunkt(T(0.01), Vector<T>(T(0.019) * T(i % 4), T(0.01) + T(0.019) * T(i / 16),
                                           T(0.019) * T(i / 4 % 4))),
        T(0.01));
  pile.UstawGrawitacje(Vector<T>(T(0), T(-9.81), T(0)));
  pile.DodajZderzacz({pointmass::TPlaszczyzna<T>{}});
  pointmass::TZderzeniaPunktow<T> collisions;
  collisions.wlaczone = true;
  pile.UstawZderzeniaPunktow(collisions);
  pile.UstawZapisKontaktow(true);
  for (int k = 0; k < 10; ++k) pile.Krok(T(1e-3), Algorytm::VelocityVerlet);
  ASSERT_GT(pile.LiczbaKontaktow(), std::size_t(16));
  for (Algorytm algorithm : pointmass::WszystkieAlgorytmy) {
    SCOPED_TRACE(std::string(pointmass::NazwaAlgorytmu(algorithm)));
    long failed = 0;
    for (long n = 1;; ++n) {
      Set<T> set = pile;
      pointmass_test::FailNthAllocation(n);
      bool threw = false;
      try {
        set.Krok(T(1e-3), algorithm);
      } catch (const std::bad_alloc&) {
        threw = true;
      }
      pointmass_test::FailNthAllocation(0);
      if (!threw) break;
      ++failed;
      EXPECT_EQ(set.LiczbaKontaktow(), pile.LiczbaKontaktow());
      ASSERT_EQ(set.Kontakty().size(), pile.Kontakty().size());
      for (std::size_t k = 0; k < set.Kontakty().size(); ++k)
        EXPECT_EQ(set.Kontakty()[k].impuls, pile.Kontakty()[k].impuls);
      // The same state, and the same impulses kept: the next step gives the same bits.
      Set<T> untouched = pile;
      EXPECT_EQ(set.Polozenia(), untouched.Polozenia());
      EXPECT_EQ(set.Predkosci(), untouched.Predkosci());
      set.Krok(T(1e-3), Algorytm::VelocityVerlet);
      untouched.Krok(T(1e-3), Algorytm::VelocityVerlet);
      EXPECT_EQ(set.Polozenia(), untouched.Polozenia());
      EXPECT_EQ(set.Predkosci(), untouched.Predkosci());
    }
    EXPECT_GE(failed, 5);  // the step does allocate: the loop tried something
  }
}

TEST(ThreadStart, AThreadThatCannotStartLeavesTheOldThreadsAndDoesNotHang) {
  if (!pointmass_test::CanInjectFailures()) GTEST_SKIP() << "the sanitizer runtime owns threads";
  Set<double> set = BusyCube<double>(16), single = set;
  set.UstawLiczbeWatkow(2);
  pointmass_test::FailNthThreadStart(2);  // the second of the three new workers
  EXPECT_THROW(set.UstawLiczbeWatkow(4), std::system_error);
  pointmass_test::FailNthThreadStart(0);
  EXPECT_EQ(set.LiczbaWatkow(), 2u);
  for (int i = 0; i < 5; ++i) {
    set.Krok(SafeStep(set), Algorytm::VelocityVerlet);
    single.Krok(SafeStep(single), Algorytm::VelocityVerlet);
  }
  EXPECT_EQ(set.Polozenia(), single.Polozenia());
}
#endif

}  // namespace
