// Bad input: every rejected call names the parameter and its value, and leaves the state exactly
// as it was. Works with exceptions (std::invalid_argument) and under -fno-exceptions (handler).
#include <limits>

#include "test_support.hpp"

namespace validation_test {

using namespace pointmass;
using pointmass_test::Vec;

template <typename C>
class ValidationTest : public ::testing::Test {
 protected:
  using Scalar = typename C::Scalar;
  static constexpr int D = C::kDim;
  using Set = TZbiorPunktowMaterialnych<Scalar, D>;
  using Vector = TWektor<Scalar, D>;

  const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
  const Scalar inf = std::numeric_limits<Scalar>::infinity();

  Set Sample() const {
    Set set;
    set.DodajPunkt(Scalar(1), Vec<Scalar, D>(0, 0, 0), Vec<Scalar, D>(1, 0, 0));
    set.DodajPunkt(Scalar(2), Vec<Scalar, D>(1, 0, 0));
    set.DodajSprezyne(0, 1, Scalar(10), Scalar(0.1));
    set.UstawGrawitacje(Vec<Scalar, D>(0, -9.81, 0));
    set.Krok(Scalar(0.01), Algorytm::Verlet);
    return set;
  }

  /// Everything observable about a set, to compare before and after a rejected call.
  static auto Snapshot(const Set& s) {
    return std::make_tuple(
        typename Set::Macierz(s.Polozenia()), typename Set::Macierz(s.Predkosci()),
        Eigen::Matrix<Scalar, 1, Eigen::Dynamic>(s.Masy().matrix()), s.LiczbaSprezyn(), s.Czas(),
        s.NumerKroku(), s.EnergiaCalkowita(), s.CzyChwycony());
  }

  /// The rejected call on a copy must leave it equal to the original, and the next step equal too.
  template <typename Call>
  void ExpectRejectedAndUnchanged(Call call, std::initializer_list<const char*> fragments) {
    Set set = Sample();
    const auto before = Snapshot(set);
    const std::string message = pointmass_test::RejectionMessage([&] { call(set); });
    ASSERT_FALSE(message.empty()) << "the call was accepted";
    for (const char* fragment : fragments)
      EXPECT_NE(message.find(fragment), std::string::npos) << message << " lacks " << fragment;
    EXPECT_EQ(Snapshot(set), before) << message;
    Set reference = Sample();
    set.Krok(Scalar(0.01), Algorytm::Verlet);
    reference.Krok(Scalar(0.01), Algorytm::Verlet);
    EXPECT_EQ(set.Polozenia(), reference.Polozenia()) << message;
  }
};
TYPED_TEST_SUITE(ValidationTest, pointmass_test::AllConfigs);

TYPED_TEST(ValidationTest, PointsNeedPositiveFiniteMassAndFiniteVectors) {
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  using S = typename TestFixture::Set;
  const T qnan = this->nan, infinity = this->inf;
  // A subnormal mass passes "> 0" but 1/m overflows: NaN after one step.
  const T subnormal = std::numeric_limits<T>::denorm_min() * T(4);
  for (T bad : {T(0), T(-1), qnan, infinity, subnormal})
    this->ExpectRejectedAndUnchanged(
        [bad](S& s) { EXPECT_EQ(s.DodajPunkt(bad, V::Zero()), S::NiepoprawnyIndeks); },
        {"DodajPunkt", "masa"});
  EXPECT_REJECTED((TPunktMaterialny<T, TestFixture::D>(subnormal, V::Zero())), "1/masa");
  V withNan = V::Zero();
  withNan(1) = qnan;
  this->ExpectRejectedAndUnchanged([&](S& s) { s.DodajPunkt(T(1), withNan); },
                                   {"polozenie", "nan"});
  this->ExpectRejectedAndUnchanged(
      [&](S& s) { s.DodajPunkt(T(1), V::Zero(), V::Constant(infinity)); }, {"predkosc", "inf"});
}

TYPED_TEST(ValidationTest, SpringsNeedTwoDistinctPointsInRangeAndNonNegativeParameters) {
  using T = typename TypeParam::Scalar;
  using S = typename TestFixture::Set;
  const T qnan = this->nan;
  this->ExpectRejectedAndUnchanged([](S& s) { s.DodajSprezyne(0, 0, T(1), T(0)); },
                                   {"DodajSprezyne", "b = 0", "differ"});
  this->ExpectRejectedAndUnchanged([](S& s) { s.DodajSprezyne(0, 7, T(1), T(0)); },
                                   {"b = 7", "out of range"});
  this->ExpectRejectedAndUnchanged([](S& s) { s.DodajSprezyne(5, 1, T(1), T(0), T(1)); },
                                   {"a = 5"});
  this->ExpectRejectedAndUnchanged([](S& s) { s.DodajSprezyne(0, 1, T(-1), T(0)); },
                                   {"sztywnosc = -1"});
  this->ExpectRejectedAndUnchanged([](S& s) { s.DodajSprezyne(0, 1, T(1), T(-0.5)); },
                                   {"tlumienie = -0.5"});
  this->ExpectRejectedAndUnchanged([](S& s) { s.DodajSprezyne(0, 1, T(1), T(0), T(-2)); },
                                   {"dlugoscSwobodna = -2"});
  this->ExpectRejectedAndUnchanged([qnan](S& s) { s.DodajSprezyne(0, 1, qnan, T(0)); },
                                   {"sztywnosc = nan"});
}

TYPED_TEST(ValidationTest, ExtremeButFiniteValuesAreCaughtOrWorked) {
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  using S = typename TestFixture::Set;
  // k L overflows: the packet form k - k L / |d| would be -inf - NaN.
  const T big = std::numeric_limits<T>::max() / T(8);
  this->ExpectRejectedAndUnchanged([big](S& s) { s.DodajSprezyne(0, 1, big, T(0), T(100)); },
                                   {"sztywnosc * dlugoscSwobodna"});
  // Plane normals far from unit length are normalised without overflow or underflow.
  for (T scale : {big, std::numeric_limits<T>::min() * T(4)}) {
    S set = this->Sample();
    TPlaszczyzna<T, TestFixture::D> plane;
    plane.normalna = V::Zero();
    plane.normalna(1) = scale;
    plane.punkt(1) = T(-5);
    set.DodajZderzacz({plane});
    set.Krok(T(0.01), Algorytm::VelocityVerlet);
    EXPECT_TRUE(set.Diagnoza().stanSkonczony) << scale;
  }
  // The forces need positions and velocities of every point.
  const S set = this->Sample();
  typename S::Macierz f, three = S::Macierz::Zero(TestFixture::D, 3);
  EXPECT_REJECTED(set.ObliczSily(three, three, T(0), f), "ObliczSily", "r.cols()");
  // Getters with a bad index; on an empty set (without exceptions they give NaN, never a crash).
  const S empty;
  EXPECT_REJECTED(empty.Polozenie(0), "indeks = 0");
  EXPECT_REJECTED(empty.Masa(3), "indeks = 3");
  EXPECT_REJECTED(empty.DlugoscSprezyny(0), "DlugoscSprezyny", "s = 0");
  EXPECT_EQ(empty.SrodekMasy(), V::Zero());
  // Room beyond what 32-bit indices address is refused by name, before anything is allocated.
  S reserving;
  EXPECT_REJECTED(reserving.Rezerwuj(std::size_t(1) << 33, 10), "Rezerwuj", "punkty = 8589934592");
  EXPECT_REJECTED(reserving.Rezerwuj(10, ~std::size_t(0)), "Rezerwuj", "sprezyny");
}

TYPED_TEST(ValidationTest, StepsNeedPositiveFiniteTimeStepAndAKnownAlgorithm) {
  using T = typename TypeParam::Scalar;
  using S = typename TestFixture::Set;
  for (T bad : {T(0), T(-0.01), this->nan, this->inf})
    for (Algorytm algorithm : WszystkieAlgorytmy) {
      this->ExpectRejectedAndUnchanged([=](S& s) { s.Krok(bad, algorithm); },
                                       {"PrzygotujRuch", "krokCzasowy"});
    }
  this->ExpectRejectedAndUnchanged([](S& s) { s.Krok(T(0.01), static_cast<Algorytm>(42)); },
                                   {"algorytm = 42"});
  this->ExpectRejectedAndUnchanged([](S& s) { s.WykonajRuch(); }, {"WykonajRuch", "prepared"});
  // A change after preparing voids the prepared motion.
  S set = this->Sample();
  set.PrzygotujRuch(T(0.01), Algorytm::EulerCromer);
  set.UstawOporLiniowy(T(1));
  EXPECT_REJECTED(set.WykonajRuch(), "WykonajRuch");
  EXPECT_EQ(set.NumerKroku(), 1u);
}

TYPED_TEST(ValidationTest, ForcesAndConstraintsRejectBadValues) {
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  using S = typename TestFixture::Set;
  const T qnan = this->nan, infinity = this->inf;
  this->ExpectRejectedAndUnchanged([&](S& s) { s.UstawGrawitacje(V::Constant(qnan)); },
                                   {"UstawGrawitacje", "grawitacja"});
  this->ExpectRejectedAndUnchanged([](S& s) { s.UstawOporLiniowy(T(-1)); }, {"gamma = -1"});
  this->ExpectRejectedAndUnchanged([](S& s) { s.DodajKotwice(9, T(1), V::Zero()); },
                                   {"DodajKotwice", "indeks = 9"});
  this->ExpectRejectedAndUnchanged([&](S& s) { s.DodajSileZewnetrzna(0, V::Constant(infinity)); },
                                   {"DodajSileZewnetrzna", "sila"});
  this->ExpectRejectedAndUnchanged([](S& s) { s.ChwycPunkt(3, V::Zero(), T(1), T(1)); },
                                   {"ChwycPunkt", "indeks = 3"});
  this->ExpectRejectedAndUnchanged([](S& s) { s.PrzesunCelChwytu(V::Zero()); },
                                   {"PrzesunCelChwytu", "no point is grabbed"});
  this->ExpectRejectedAndUnchanged([](S& s) { s.PrzypnijPunkt(2); }, {"PrzypnijPunkt"});
  this->ExpectRejectedAndUnchanged(
      [qnan](S& s) { s.PrzypnijPunkt(0, [qnan](T) { return V::Constant(qnan); }); }, {"sciezka"});
  this->ExpectRejectedAndUnchanged([](S& s) { s.UstawPolozenie(2, V::Zero()); },
                                   {"UstawPolozenie"});
  this->ExpectRejectedAndUnchanged([&](S& s) { s.UstawPredkosc(0, V::Constant(qnan)); },
                                   {"UstawPredkosc"});
  TPlaszczyzna<T, TestFixture::D> flat;
  flat.normalna = V::Zero();
  this->ExpectRejectedAndUnchanged([&](S& s) { s.DodajZderzacz({flat}); }, {"normalna"});
  TZderzacz<T, TestFixture::D> bouncy;
  bouncy.restytucja = T(1.5);
  this->ExpectRejectedAndUnchanged([&](S& s) { s.DodajZderzacz(bouncy); }, {"restytucja = 1.5"});
  TZderzacz<T, TestFixture::D> moving;
  moving.predkosc(0) = infinity;
  this->ExpectRejectedAndUnchanged([&](S& s) { s.DodajZderzacz(moving); }, {"predkosc"});
  this->ExpectRejectedAndUnchanged(
      [&](S& s) {
        s.DodajZderzacz({TKula<T, TestFixture::D>{V::Zero(), T(-1)}});
      },
      {"DodajZderzacz", "promien = -1"});
  this->ExpectRejectedAndUnchanged(
      [&](S& s) { s.DodajZderzacz({TKapsula<T, TestFixture::D>{V::Constant(qnan)}}); }, {"a = "});
  TProstopadloscian<T, TestFixture::D> sheared, mirrored;
  sheared.obrot(0, 1) = T(0.5);
  mirrored.obrot(0, 0) = T(-1);
  this->ExpectRejectedAndUnchanged([&](S& s) { s.DodajZderzacz({sheared}); },
                                   {"obrot", "must be at most 1e-4"});
  this->ExpectRejectedAndUnchanged([&](S& s) { s.DodajZderzacz({mirrored}); },
                                   {"obrot.determinant() = -1"});
  mirrored.polowy(0) = T(-0.1);
  this->ExpectRejectedAndUnchanged([&](S& s) { s.DodajZderzacz({mirrored}); }, {"polowy"});
  // Replacing: a collider that exists, with a valid one.
  this->ExpectRejectedAndUnchanged(
      [&](S& s) { s.UstawZderzacz(0, TZderzacz<T, TestFixture::D>{}); },
      {"UstawZderzacz", "indeks = 0"});
  S withCollider = this->Sample();
  withCollider.DodajZderzacz({TKula<T, TestFixture::D>{V::Zero(), T(0.25)}});
  EXPECT_REJECTED(withCollider.UstawZderzacz(0, bouncy), "UstawZderzacz", "restytucja = 1.5");
  using Sphere = TKula<T, TestFixture::D>;
  EXPECT_EQ(std::get<Sphere>(withCollider.Zderzacze()[0].ksztalt).promien, T(0.25));
  EXPECT_EQ(withCollider.Zderzacze()[0].restytucja, T(0.3));
  this->ExpectRejectedAndUnchanged([](S& s) { s.UstawPromien(0, T(-0.5)); },
                                   {"UstawPromien", "promien = -0.5"});
  this->ExpectRejectedAndUnchanged([&](S& s) { s.UstawPromien(0, qnan); }, {"promien", "finite"});
  this->ExpectRejectedAndUnchanged([](S& s) { s.UstawPromien(7, T(1)); }, {"indeks = 7"});
}

TYPED_TEST(ValidationTest, PointMassRejectsBadInputAndKeepsItsState) {
  using T = typename TypeParam::Scalar;
  using V = typename TestFixture::Vector;
  TPunktMaterialny<T, TestFixture::D> p(T(1), V::Zero(), V::Ones());
  p.PrzygotujRuch(V::Ones(), T(0.01), Algorytm::Verlet);
  p.WykonajRuch();
  const V r = p.Polozenie(), v = p.Predkosc();
  EXPECT_REJECTED(p.PrzygotujRuch(V::Constant(this->nan), T(0.01), Algorytm::Verlet), "sila");
  EXPECT_REJECTED(p.PrzygotujRuch(V::Ones(), T(-1), Algorytm::Verlet), "krokCzasowy = -1");
  EXPECT_REJECTED(p.WykonajRuch(), "WykonajRuch");
  EXPECT_REJECTED(p.UstawPolozenie(V::Constant(this->inf)), "UstawPolozenie");
  EXPECT_EQ(p.Polozenie(), r);
  EXPECT_EQ(p.Predkosc(), v);
  EXPECT_EQ(p.NumerKroku(), 1u);
  EXPECT_REJECTED((TPunktMaterialny<T, TestFixture::D>(T(0), V::Zero())), "masa = 0");
}

}  // namespace validation_test
