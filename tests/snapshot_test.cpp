// Snapshots (ZapiszStan / PrzywrocStan): save, step, restore, step again gives the same bits at
// every step (GGPO's rollback); every truncation, every corrupted byte, a wrong version, a wrong
// type and crafted invalid values are rejected and leave the set exactly as it was.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace snapshot_test {

using namespace pointmass;
using pointmass_test::Vec;
using Bytes = std::vector<std::uint8_t>;

constexpr std::size_t kHeader = 28;  // docs/snapshots.md

/// A buffer whose checksum is made right again after an edit (a crafted, not a corrupted, one).
void Reseal(Bytes& b) {
  detail::TSkrot sum;
  sum.DodajBajty(b.data() + kHeader, b.size() - kHeader);
  const std::uint64_t s = sum.Wartosc();
  for (int i = 0; i < 8; ++i) b[20 + std::size_t(i)] = std::uint8_t(s >> (8 * i));
}

template <typename C>
class SnapshotTest : public pointmass_test::SetTest<C> {
 protected:
  using Real = typename C::Scalar;
  static constexpr int Dim = C::kDim;
  using S = pointmass_test::Set<Real, Dim>;

  /// Every kind of state a snapshot holds: springs of two materials, gravity, drag, wind, an
  /// anchor, a grab, a fixed pin and a pin on a path, a floor, a pending one-step force.
  S RichScene() const {
    S set = this->FallingPair();
    set.DodajPunkt(Real(1), Vec<Real, Dim>(1, 5, 0.5), Vec<Real, Dim>(0.5, 0, -1));
    set.DodajPunkt(Real(0.7), Vec<Real, Dim>(2, 6, -0.5));
    set.DodajPunkt(Real(0.3), Vec<Real, Dim>(0, 7, 1));
    set.DodajSprezyne(0, 2, Real(200), Real(0.5));
    set.DodajSprezyne(2, 3, Real(200), Real(0.5));
    set.DodajSprezyne(1, 2, Real(80), Real(0.1), Real(1.5));
    set.DodajSprezyne(3, 4, Real(200), Real(0.5));
    set.UstawOporLiniowy(Real(0.01));
    TWiatr<Real, Dim> wind;
    wind.wspolczynnik = Real(0.02);
    wind.predkosc = Vec<Real, Dim>(1, 0, 0.5);
    set.UstawSile(wind);
    set.DodajKotwice(1, Real(30), Vec<Real, Dim>(-3, 5, 2));
    set.ChwycPunkt(0, Vec<Real, Dim>(1, 9, -1), Real(40), Real(1));
    set.PrzypnijPunkt(
        4, [](Real t) { return Vec<Real, Dim>(std::sin(Real(3) * t), Real(6), Real(0.5) * t); });
    set.PrzypnijPunkt(3);
    set.DodajZderzacz({TPlaszczyzna<Real, Dim>{}});
    TZderzacz<Real, Dim> ball{TKula<Real, Dim>{Vec<Real, Dim>(0.5, 4, 0), Real(1.5)}};
    ball.predkosc = Vec<Real, Dim>(0.25, -1, 0);
    set.DodajZderzacz(ball);
    TProstopadloscian<Real, Dim> box{Vec<Real, Dim>(-2, 5, 1), Vec<Real, Dim>(1, 2, 0.5)};
    box.obrot.col(0).swap(box.obrot.col(1));
    box.obrot.col(0) *= Real(-1);
    set.DodajZderzacz({box});
    set.DodajZderzacz({TKapsula<Real, Dim>{Vec<Real, Dim>(1, 3, 0), Vec<Real, Dim>(3, 4, 1)}});
    set.UstawPromien(2, Real(0.3));
    TRozrywanie<Real> tearing;
    tearing.wydluzenie = Real(0.6);  // the spring to the path tears after the save
    set.UstawRozrywanie(tearing);
    return set;
  }

  /// What must come back bit for bit.
  static void ExpectSameState(const S& a, const S& b) {
    EXPECT_EQ(a.SkrotStanu(), b.SkrotStanu());
    EXPECT_EQ(a.Polozenia(), b.Polozenia());
    EXPECT_EQ(a.Predkosci(), b.Predkosci());
    EXPECT_EQ(a.NumerKroku(), b.NumerKroku());
    EXPECT_EQ(a.Czas(), b.Czas());
    ASSERT_EQ(a.Zderzacze().size(), b.Zderzacze().size());
    const auto probe = Vec<Real, Dim>(0.3, 2, -0.4);
    for (std::size_t k = 0; k < a.Zderzacze().size(); ++k) {
      EXPECT_EQ(a.Zderzacze()[k].ksztalt.index(), b.Zderzacze()[k].ksztalt.index());
      EXPECT_EQ(a.Zderzacze()[k].Odleglosc(probe).odleglosc,
                b.Zderzacze()[k].Odleglosc(probe).odleglosc);
      EXPECT_EQ(a.Zderzacze()[k].Odleglosc(probe).normalna,
                b.Zderzacze()[k].Odleglosc(probe).normalna);
      EXPECT_EQ(a.Zderzacze()[k].predkosc, b.Zderzacze()[k].predkosc);
      EXPECT_EQ(a.Zderzacze()[k].tarcie, b.Zderzacze()[k].tarcie);
    }
    for (std::size_t i = 0; i < a.LiczbaPunktow(); ++i) EXPECT_EQ(a.Promien(i), b.Promien(i));
    EXPECT_EQ(a.LiczbaSprezyn(), b.LiczbaSprezyn());
    EXPECT_EQ(a.Rozrywanie().wydluzenie, b.Rozrywanie().wydluzenie);
    EXPECT_EQ(a.Rozrywanie().sila, b.Rozrywanie().sila);
  }
};
TYPED_TEST_SUITE(SnapshotTest, pointmass_test::AllConfigs);

TYPED_TEST(SnapshotTest, RollbackGivesTheSameBitsAtEveryStep) {
  using T = typename TestFixture::Scalar;
  using V = typename TestFixture::Vector;
  for (Algorytm algorytm : WszystkieAlgorytmy) {
    SCOPED_TRACE(std::string(NazwaAlgorytmu(algorytm)));
    auto set = this->RichScene();
    for (int k = 0; k < 20; ++k) set.Krok(this->dt, algorytm);
    set.DodajSileZewnetrzna(2, V::Constant(T(3)));  // pending when saved
    const Bytes saved = set.ZapiszStan();
    std::vector<std::uint64_t> hashes;
    for (int k = 0; k < 300; ++k) {
      if (k == 150) set.PuscPunkt();  // the grab ends part way
      set.Krok(this->dt, algorytm);
      hashes.push_back(set.SkrotStanu());
    }
    ASSERT_TRUE(set.Diagnoza().stanSkonczony);
    EXPECT_LT(set.LiczbaSprezyn(), 4u);
    const auto end = set;
    // Back to the saved state in this set, and in a fresh one built with the same path.
    ASSERT_TRUE(set.PrzywrocStan(saved));
    for (int k = 0; k < 300; ++k) {
      if (k == 150) set.PuscPunkt();
      set.Krok(this->dt, algorytm);
      ASSERT_EQ(set.SkrotStanu(), hashes[std::size_t(k)]) << "step " << k;
    }
    this->ExpectSameState(set, end);
    auto fresh = this->RichScene();
    fresh.UstawGrawitacje(V::Zero());  // differs, and the snapshot restores it
    fresh.UstawRozrywanie({});
    ASSERT_TRUE(fresh.PrzywrocStan(saved));
    for (int k = 0; k < 300; ++k) {
      if (k == 150) fresh.PuscPunkt();
      fresh.Krok(this->dt, algorytm);
    }
    this->ExpectSameState(fresh, end);
    EXPECT_EQ(fresh.ZapiszStan(), end.ZapiszStan());
  }
}

// A resting pile's contacts carry its weight through the impulses each step hands to the next
// (the warm start): restored into a fresh set, with them, the pile goes on bit for bit.
TYPED_TEST(SnapshotTest, APileRestoresTheImpulsesThatCarryItsWeight) {
  using T = typename TestFixture::Scalar;
  const T radius = T(0.05);
  const auto pile = [&] {
    typename TestFixture::S set;
    for (int l = 0; l < 6; ++l)
      for (int a = 0; a < 3; ++a)
        set.UstawPromien(
            set.DodajPunkt(T(0.1), Vec<T, TestFixture::Dim>(T(0.101) * a + T(0.0004) * l,
                                                            radius + T(0.101) * l, 0)),
            radius);
    set.DodajZderzacz({TPlaszczyzna<T, TestFixture::Dim>{}});
    set.UstawGrawitacje(Vec<T, TestFixture::Dim>(0, -9.81, 0));
    TZderzeniaPunktow<T> collisions;
    collisions.wlaczone = true;
    set.UstawZderzeniaPunktow(collisions);
    return set;
  };
  auto set = pile();
  for (int k = 0; k < 300; ++k) set.Krok(T(1e-3), Algorytm::VelocityVerlet);
  const Bytes saved = set.ZapiszStan();
  std::vector<std::uint64_t> hashes;
  for (int k = 0; k < 100; ++k) {
    set.Krok(T(1e-3), Algorytm::VelocityVerlet);
    hashes.push_back(set.SkrotStanu());
  }
  auto fresh = pile();
  ASSERT_TRUE(fresh.PrzywrocStan(saved));
  for (int k = 0; k < 100; ++k) {
    fresh.Krok(T(1e-3), Algorytm::VelocityVerlet);
    ASSERT_EQ(fresh.SkrotStanu(), hashes[std::size_t(k)]) << "step " << k;
  }
  EXPECT_EQ(fresh.ZapiszStan(), set.ZapiszStan());
}

TYPED_TEST(SnapshotTest, AnEmptySetRoundTrips) {
  typename TestFixture::S empty, other = this->FallingPair();
  ASSERT_TRUE(other.PrzywrocStan(empty.ZapiszStan()));
  EXPECT_EQ(other.LiczbaPunktow(), 0u);
  EXPECT_EQ(other.ZapiszStan(), empty.ZapiszStan());
}

TYPED_TEST(SnapshotTest, EveryTruncationAndEveryCorruptedByteIsRejected) {
  auto set = this->RichScene();
  for (int k = 0; k < 5; ++k) set.Krok(this->dt, Algorytm::Verlet);
  const Bytes saved = set.ZapiszStan();
  const Bytes before = set.ZapiszStan();
  const std::uint64_t hash = set.SkrotStanu();
  std::size_t rejected = 0;
  for (std::size_t n = 0; n < saved.size(); ++n) {
    EXPECT_REJECTED(set.PrzywrocStan(saved.data(), n), "PrzywrocStan", "snapshot is rejected");
    ++rejected;
  }
  for (std::size_t i = 0; i < saved.size(); ++i) {
    Bytes bad = saved;
    bad[i] ^= std::uint8_t(1u << (i % 8));
    EXPECT_REJECTED(set.PrzywrocStan(bad), "snapshot is rejected");
    ++rejected;
  }
  EXPECT_EQ(rejected, 2 * saved.size());
  EXPECT_EQ(set.SkrotStanu(), hash);
  EXPECT_EQ(set.ZapiszStan(), before);
  Bytes longer = saved;
  longer.push_back(0);
  EXPECT_REJECTED(set.PrzywrocStan(longer), "truncated or padded");
}

TYPED_TEST(SnapshotTest, AWrongVersionTypeOrCraftedValueIsNamed) {
  using T = typename TestFixture::Scalar;
  auto set = this->RichScene();
  set.Krok(this->dt, Algorytm::VelocityVerlet);
  const Bytes saved = set.ZapiszStan();
  const std::uint64_t hash = set.SkrotStanu();
  Bytes version = saved;
  version[4] = 3;
  EXPECT_REJECTED(set.PrzywrocStan(version), "format version 3", "reads version 6");
  pointmass_test::Set<T, TestFixture::Dim == 3 ? 2 : 3> otherDimension;
  EXPECT_REJECTED(otherDimension.PrzywrocStan(saved), "-D");
  // The first mass, after the scalars and the mass row's length: made negative, checksum redone.
  Bytes crafted = saved;
  // (5 scalars and the implicit tolerance in T, 8 counters, the residual, the iteration caps and
  // the multigrid's threshold, the two tearing limits in T, the algorithm, 3 flags.)
  const std::size_t firstMass = kHeader + 8 * sizeof(T) + 8 * 8 + 8 + 8 + 8 + 8 + 1 + 3 + 8;
  const T minusOne = T(-1);
  std::memcpy(crafted.data() + firstMass, &minusOne, sizeof(T));
  Reseal(crafted);
  EXPECT_REJECTED(set.PrzywrocStan(crafted), "masa", "-1");
  EXPECT_EQ(set.SkrotStanu(), hash);
  // A pin on a path needs the restored set's own path for that point.
  typename TestFixture::S withoutPath = this->FallingPair();
  EXPECT_REJECTED(withoutPath.PrzywrocStan(saved), "pin", "path");
  EXPECT_EQ(withoutPath.LiczbaPunktow(), 2u);
}

TYPED_TEST(SnapshotTest, RestoringFromInsideAStepIsRefused) {
  using T = typename TestFixture::Scalar;
  using V = typename TestFixture::Vector;
  auto set = this->FallingPair();
  const Bytes saved = set.ZapiszStan();
  std::string refused;
  set.UstawSileUzytkownika([&](std::size_t, const V&, const V&, T) -> V {
    refused = pointmass_test::RejectionMessage([&] { set.PrzywrocStan(saved); });
    return V::Zero();
  });
  set.Krok(this->dt, Algorytm::EulerCromer);
  EXPECT_NE(refused.find("middle of a step"), std::string::npos) << refused;
  EXPECT_EQ(set.NumerKroku(), 1u);
}

}  // namespace snapshot_test
