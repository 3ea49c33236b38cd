// Colliders (colliders/*.hpp): each shape's distance and normal against its definition; the bounce
// height from restitution and the sliding distance from Coulomb friction on each shape, for points
// with a radius; moving colliders (restitution and friction relative to them); the contact record
// against a step without the collider.
#include <cmath>
#include <random>

#include "test_support.hpp"

namespace contact_test {

using namespace pointmass;
using pointmass_test::Vec;

template <typename C>
class ContactTest : public pointmass_test::SetTest<C> {
 protected:
  using Real = typename C::Scalar;
  static constexpr int kDim = C::kDim;
  using Box = TProstopadloscian<Real, kDim>;

  /// A rotation that keeps the vertical (y) axis: 30 degrees about it in 3-kDim, a half turn in
  /// 2-kDim.
  static typename Box::Obrot AboutTheVertical() {
    typename Box::Obrot r = Box::Obrot::Identity();
    if constexpr (kDim == 3) {
      const Real c = std::cos(Real(0.5236)), s = std::sin(Real(0.5236));
      r(0, 0) = r(2, 2) = c;
      r(0, 2) = s;
      r(2, 0) = -s;
    } else {
      r = -r;
    }
    return r;
  }
  /// Four shapes whose top is the plane y = 0 near x = 0: a plane, a sphere, a capsule along x
  /// and a box turned about the vertical.
  static std::vector<std::pair<const char*, TKsztalt<Real, kDim>>> TopsAtZero() {
    Box box{Vec<Real, kDim>(0, -0.5, 0), Vec<Real, kDim>(1, 0.5, 1)};
    box.obrot = AboutTheVertical();
    return {{"plane", TPlaszczyzna<Real, kDim>{}},
            {"sphere", TKula<Real, kDim>{Vec<Real, kDim>(0, -2, 0), Real(2)}},
            {"capsule", TKapsula<Real, kDim>{Vec<Real, kDim>(-1, -0.5, 0),
                                             Vec<Real, kDim>(1, -0.5, 0), Real(0.5)}},
            {"box", box}};
  }
};
TYPED_TEST_SUITE(ContactTest, pointmass_test::AllConfigs);

TYPED_TEST(ContactTest, EachShapesDistanceAndNormalMatchItsDefinition) {
  // Oracles: the point r - d n lies on the surface (each shape's own equation, written here), and
  // n is the gradient of d (central differences), away from the shapes' edges and medial axes.
  using T = typename TestFixture::Real;
  constexpr int Dim = TestFixture::kDim;
  using V = TWektor<T, Dim>;
  const TKula<T, Dim> sphere{Vec<T, Dim>(0.3, -0.2, 0.1), T(0.8)};
  const TKapsula<T, Dim> capsule{Vec<T, Dim>(-0.5, 0.1, 0.2), Vec<T, Dim>(0.6, 0.4, -0.3), T(0.4)};
  typename TestFixture::Box box{Vec<T, Dim>(0.1, 0.2, -0.1), Vec<T, Dim>(0.7, 0.3, 0.5)};
  box.obrot = TestFixture::AboutTheVertical();
  const TPlaszczyzna<T, Dim> plane =
      TPlaszczyzna<T, Dim>{Vec<T, Dim>(0, 0.2, 0), Vec<T, Dim>(1, 2, -1)}.Znormalizowany();
  const auto onSphere = [&](const V& q) { return (q - sphere.srodek).norm() - sphere.promien; };
  const auto onCapsule = [&](const V& q) {
    // The segment's nearest point by bisection on the convex |q - a - t (b - a)|.
    T lo = 0, hi = 1;
    const auto at = [&](T t) { return (q - capsule.a - t * (capsule.b - capsule.a)).norm(); };
    for (int i = 0; i < 60; ++i) {
      const T m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
      (at(m1) < at(m2) ? hi : lo) = at(m1) < at(m2) ? m2 : m1;
    }
    return at((lo + hi) / 2) - capsule.promien;
  };
  const auto onBox = [&](const V& q) {
    const V x = box.obrot.transpose() * (q - box.srodek);
    return (x.cwiseAbs() - box.polowy).maxCoeff();  // 0 exactly on the boundary
  };
  const auto onPlane = [&](const V& q) { return (q - plane.punkt).dot(plane.normalna); };
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
  constexpr bool kFloat = std::is_same_v<T, float>;
  const T h = T(kFloat ? 3e-3 : 1e-6), gradientTolerance = T(kFloat ? 3e-3 : 1e-6);
  int checked = 0;
  for (int n = 0; n < 400; ++n) {
    V r;
    for (int d = 0; d < Dim; ++d) r(d) = T(coordinate(random));
    const auto check = [&](const char* name, const auto& shape, const auto& surface) {
      SCOPED_TRACE(name);
      const TOdleglosc<T, Dim> od = shape.Odleglosc(r);
      EXPECT_NEAR(od.normalna.norm(), T(1), T(1e-5));
      EXPECT_NEAR(surface(V(r - od.odleglosc * od.normalna)), T(0), T(1e-5));
      // The gradient, where d is smooth: both sides of r give the same nearest feature.
      V gradient;
      for (int d = 0; d < Dim; ++d) {
        V up = r, down = r;
        up(d) += h;
        down(d) -= h;
        const TOdleglosc<T, Dim> a = shape.Odleglosc(up), b = shape.Odleglosc(down);
        if ((a.normalna - b.normalna).norm() > T(0.1)) return;
        gradient(d) = (a.odleglosc - b.odleglosc) / (T(2) * h);
      }
      EXPECT_LT((gradient - od.normalna).norm(), gradientTolerance);
      ++checked;
    };
    check("sphere", sphere, onSphere);
    check("capsule", capsule, onCapsule);
    check("box", box, onBox);
    check("plane", plane, onPlane);
  }
  EXPECT_GT(checked, 1200);  // most points are away from the edges
  // Inside a box: minus the depth to the nearest face, with its outward normal.
  const TOdleglosc<T, Dim> centre = box.Odleglosc(box.srodek + Vec<T, Dim>(0, 0.25, 0));
  EXPECT_NEAR(centre.odleglosc, T(-0.05), T(1e-6));
  EXPECT_NEAR(centre.normalna(1), T(1), T(1e-6));
}

TYPED_TEST(ContactTest, ABallBouncesToESquaredItsHeightOnEveryShape) {
  // A ball of radius 0.1 m dropped from h = 1 m above each shape's top with e = 0.5 rises to
  // e^2 h (to O(step)); its sphere never lies inside the shape beyond rounding.
  using T = typename TestFixture::Real;
  const T h = T(1), radius = T(0.1);
  for (const auto& [name, shape] : TestFixture::TopsAtZero()) {
    for (Algorytm algorithm : WszystkieAlgorytmy) {
      SCOPED_TRACE(std::string(name) + " " + std::string(NazwaAlgorytmu(algorithm)));
      typename TestFixture::Set set;
      set.DodajPunkt(T(1), Vec<T, TestFixture::kDim>(0, radius + h, 0));
      set.UstawPromien(0, radius);
      set.UstawGrawitacje(this->g);
      TZderzacz<T, TestFixture::kDim> collider{shape};
      collider.restytucja = T(0.5);
      collider.tarcie = T(0);
      set.DodajZderzacz(collider);
      T lowest = h, apex = 0;
      bool bounced = false;
      // step = 1 ms: at smaller steps float's rounding of position Verlet dominates.
      for (int i = 0; i < 1200; ++i) {
        set.Krok(T(1e-3), algorithm);
        lowest = std::min(lowest, collider.Odleglosc(set.Polozenie(0)).odleglosc - radius);
        const T y = set.Polozenie(0)(1) - radius;
        if (set.LiczbaKontaktow() > 0) bounced = true;
        if (bounced && !(set.Predkosc(0)(1) < 0)) apex = std::max(apex, y);
        if (bounced && set.Predkosc(0)(1) < 0 && apex > 0) break;
      }
      EXPECT_TRUE(bounced);
      EXPECT_GE(lowest, -pointmass_test::Rounding<T>(8));
      // Implicit Euler's contacts are inelastic (detail/implicit_solver.hpp): it lands and stays.
      EXPECT_NEAR(apex, algorithm == Algorytm::NiejawnyEuler ? T(0) : T(0.25) * h, T(0.01) * h);
    }
  }
}

TYPED_TEST(ContactTest, FrictionStopsASlidingBallAfterVSquaredOverTwoMuG) {
  // On the flat tops (the plane, the box's face, the capsule's top line along its axis), with
  // e = 0: each step's normal impulse is g step a unit of mass, so friction takes mu g step,
  // Coulomb's deceleration mu g exactly; the ball stops dead after v0^2 / (2 mu g).
  using T = typename TestFixture::Real;
  const T mu = T(0.4), v0 = T(2), radius = T(0.05);
  for (const auto& [name, shape] : TestFixture::TopsAtZero()) {
    if (std::string(name) == "sphere") continue;
    for (Algorytm algorithm : WszystkieAlgorytmy) {
      SCOPED_TRACE(std::string(name) + " " + std::string(NazwaAlgorytmu(algorithm)));
      typename TestFixture::Set set;
      set.DodajPunkt(T(1), Vec<T, TestFixture::kDim>(0, radius, 0),
                     Vec<T, TestFixture::kDim>(v0, 0, 0));
      set.UstawPromien(0, radius);
      set.UstawGrawitacje(this->g);
      TZderzacz<T, TestFixture::kDim> collider{shape};
      collider.restytucja = T(0);
      collider.tarcie = mu;
      set.DodajZderzacz(collider);
      // dt = 1 ms: at smaller steps float's rounding of position Verlet dominates.
      for (int i = 0; i < 800; ++i) set.Krok(T(1e-3), algorithm);
      const T expected = v0 * v0 / (T(2) * mu * T(9.81));
      EXPECT_NEAR(set.Polozenie(0)(0), expected, T(0.01) * expected);
      EXPECT_EQ(set.Predkosc(0)(0), T(0));
      EXPECT_NEAR(set.Polozenie(0)(1), radius, T(1e-3));
    }
  }
}

TYPED_TEST(ContactTest, AMovingBoxCarriesARestingBallByFrictionToItsOwnSpeed) {
  // A box sliding at u = 1 m/s under a ball at rest: friction acts on the velocity relative to
  // the box, accelerating the ball at mu g until it moves with the box (after u / (mu g)), then
  // carries it; the set moves the box by u step a step.
  using T = typename TestFixture::Real;
  constexpr int Dim = TestFixture::kDim;
  const T mu = T(0.5), u = T(1), step = T(1e-4);
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(NazwaAlgorytmu(algorithm));
    typename TestFixture::Set set;
    set.DodajPunkt(T(1), Vec<T, Dim>(0, 0, 0));
    set.UstawGrawitacje(this->g);
    TZderzacz<T, Dim> box{
        typename TestFixture::Box{Vec<T, Dim>(0, -0.5, 0), Vec<T, Dim>(2, 0.5, 2)}};
    box.predkosc = Vec<T, Dim>(u, 0, 0);
    box.restytucja = T(0);
    box.tarcie = mu;
    set.DodajZderzacz(box);
    for (int i = 0; i < 1000; ++i) set.Krok(step, algorithm);
    EXPECT_NEAR(set.Predkosc(0)(0), mu * T(9.81) * T(0.1), T(0.01) * mu * T(9.81) * T(0.1));
    for (int i = 0; i < 4000; ++i) set.Krok(step, algorithm);
    EXPECT_NEAR(set.Predkosc(0)(0), u, T(1e-5));
    const auto& moved = std::get<typename TestFixture::Box>(set.Zderzacze()[0].ksztalt);
    EXPECT_NEAR(moved.srodek(0), u * T(0.5), T(1e-3));
    EXPECT_NEAR(set.Polozenie(0)(1), T(0), T(1e-3));
  }
}

TYPED_TEST(ContactTest, ARisingPlatformLiftsABallAndAMovingWallBouncesItRelativeToItself) {
  using T = typename TestFixture::Real;
  constexpr int Dim = TestFixture::kDim;
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(NazwaAlgorytmu(algorithm));
    {
      // The platform rises at 0.5 m/s: the ball on it rises with it, its sphere on the top face.
      typename TestFixture::Set set;
      set.DodajPunkt(T(1), Vec<T, Dim>(0, 0.1, 0));
      set.UstawPromien(0, T(0.1));
      set.UstawGrawitacje(this->g);
      TZderzacz<T, Dim> platform{typename TestFixture::Box{Vec<T, Dim>(0, -0.5, 0)}};
      platform.predkosc = Vec<T, Dim>(0, 0.5, 0);
      platform.restytucja = T(0);
      set.DodajZderzacz(platform);
      for (int i = 0; i < 1000; ++i) set.Krok(T(1e-3), algorithm);
      EXPECT_NEAR(set.Polozenie(0)(1), T(0.6), T(2e-2));
      EXPECT_NEAR(set.Predkosc(0)(1), T(0.5), T(2e-2));
    }
    {
      // A ball at -1 m/s meets a wall moving at +1 m/s with e = 1: the relative velocity -2
      // becomes +2, so the ball leaves at 3 m/s (implicit Euler: inelastic, it leaves with the
      // wall's 1 m/s).
      typename TestFixture::Set set;
      set.DodajPunkt(T(1), Vec<T, Dim>(0.5, 0, 0), Vec<T, Dim>(-1, 0, 0));
      TZderzacz<T, Dim> wall{TPlaszczyzna<T, Dim>{Vec<T, Dim>(0, 0, 0), Vec<T, Dim>(1, 0, 0)}};
      wall.predkosc = Vec<T, Dim>(1, 0, 0);
      wall.restytucja = T(1);
      wall.tarcie = T(0);
      set.DodajZderzacz(wall);
      for (int i = 0; i < 5000; ++i) set.Krok(T(1e-4), algorithm);
      const bool inelastic = algorithm == Algorytm::NiejawnyEuler;
      EXPECT_NEAR(set.Predkosc(0)(0), inelastic ? T(1) : T(3),
                  T(std::is_same_v<T, float> ? 3e-3 : 1e-6));
      const T wallAt = std::get<TPlaszczyzna<T, Dim>>(set.Zderzacze()[0].ksztalt).punkt(0);
      EXPECT_GE(set.Polozenie(0)(0), wallAt - T(1e-5));
    }
  }
}

TYPED_TEST(ContactTest, TheRecordMatchesTheSameStepWithoutTheCollider) {
  // The same ball stepped with and without a sphere under it: the record of the step in which
  // it touches names the point and the collider, the depth its free position reached, the
  // normal there, and the impulse m (v - v_free).
  using T = typename TestFixture::Real;
  constexpr int Dim = TestFixture::kDim;
  using V = TWektor<T, Dim>;
  const T mass = T(2), radius = T(0.2), step = T(1e-3);
  const TKula<T, Dim> sphere{Vec<T, Dim>(0.1, -1, 0), T(1)};
  for (Algorytm algorithm : WszystkieAlgorytmy) {
    SCOPED_TRACE(NazwaAlgorytmu(algorithm));
    typename TestFixture::Set with, without;
    for (auto* set : {&with, &without}) {
      set->DodajPunkt(mass, Vec<T, Dim>(0, 0.5, 0), Vec<T, Dim>(0.3, 0, 0));
      set->UstawPromien(0, radius);
      set->UstawGrawitacje(this->g);
    }
    with.DodajZderzacz({TPlaszczyzna<T, Dim>{Vec<T, Dim>(0, -5, 0)}});  // never touched
    with.DodajZderzacz({sphere});
    with.UstawZapisKontaktow(true);
    int touched = 0;
    for (int i = 0; i < 2000 && touched == 0; ++i) {
      with.Krok(step, algorithm);
      without.Krok(step, algorithm);
      if (with.Kontakty().empty()) {
        ASSERT_EQ(with.Polozenie(0), without.Polozenie(0));
        continue;
      }
      ++touched;
      ASSERT_EQ(with.Kontakty().size(), 1u);
      const TKontakt<T, Dim>& k = with.Kontakty()[0];
      EXPECT_EQ(k.punkt, 0u);
      EXPECT_EQ(k.zderzacz, 1u);
      const V free = without.Polozenie(0);
      const V outwards = (free - sphere.srodek).normalized();
      EXPECT_LT((k.normalna - outwards).norm(), T(1e-3));
      const T depth = radius + sphere.promien - (free - sphere.srodek).norm();
      const V impulse = mass * (with.Predkosc(0) - without.Predkosc(0));
      EXPECT_LT((k.impuls - impulse).norm(), T(1e-3) * impulse.norm());
      if (algorithm == Algorytm::NiejawnyEuler) {
        // Its solve lands the ball on the sphere: a speculative contact, nothing pushed out.
        EXPECT_EQ(k.glebokosc, T(0));
        EXPECT_NEAR((with.Polozenie(0) - sphere.srodek).norm(), radius + sphere.promien, T(1e-4));
      } else {
        EXPECT_NEAR(k.glebokosc, depth, T(1e-4));
        EXPECT_GT(depth, T(0));
        EXPECT_LT((k.skokPolozenia - (with.Polozenie(0) - free)).norm(), T(1e-5));
      }
    }
    EXPECT_EQ(touched, 1);
  }
}

TYPED_TEST(ContactTest, TheCallbackSeesEachStepsContactsAndCannotChangeTheSet) {
  using T = typename TestFixture::Real;
  constexpr int Dim = TestFixture::kDim;
  typename TestFixture::Set set;
  set.DodajPunkt(T(1), Vec<T, Dim>(0, 0.05, 0));
  set.DodajPunkt(T(1), Vec<T, Dim>(0.5, 0.5, 0));
  set.UstawGrawitacje(this->g);
  set.DodajZderzacz({TPlaszczyzna<T, Dim>{}});
  std::size_t calls = 0, contacts = 0;
  std::string rejected;
  set.UstawObslugeKontaktow([&](const std::vector<TKontakt<T, Dim>>& list) {
    ++calls;
    contacts += list.size();
    EXPECT_EQ(&list, &set.Kontakty());
    for (const TKontakt<T, Dim>& k : list) EXPECT_GE(k.impuls(1), T(0));
    rejected =
        pointmass_test::RejectionMessage([&] { set.DodajPunkt(T(1), Vec<T, Dim>(0, 0, 0)); });
  });
  std::size_t touching = 0;
  for (int i = 0; i < 400; ++i) {
    set.Krok(T(1e-3), Algorytm::VelocityVerlet);
    touching += set.LiczbaKontaktow();
  }
  EXPECT_GT(calls, 0u);
  EXPECT_EQ(contacts, touching);  // one record a touching point: one collider here
  EXPECT_NE(rejected.find("DodajPunkt"), std::string::npos) << rejected;
  EXPECT_EQ(set.LiczbaPunktow(), 2u);
  set.UstawObslugeKontaktow({});
  set.Krok(T(1e-3), Algorytm::VelocityVerlet);
  EXPECT_EQ(set.LiczbaPunktow(), 2u);
}

}  // namespace contact_test
