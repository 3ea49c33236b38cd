// No heap allocation inside a step once the set is built (issue 5), on one thread and on two,
// and the two-thread step gives the same bits as the one-thread step.
//
// Every allocation is counted at malloc, which Eigen (aligned_malloc) and operator new both reach:
// under AddressSanitizer through its malloc hook, otherwise by interposing glibc's malloc.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "support/counting_malloc.hpp"
#include "test_support.hpp"

namespace {

using pointmass::Algorytm;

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

}  // namespace
