// Shared by the tests: the type aliases, the scalar/dimension grid, tolerances, and a check of
// rejected calls that works with exceptions on and off.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <pointmass/pointmass.hpp>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "support/theory.hpp"  // closed forms and fits, shared with the energy-drift benchmark

namespace pointmass_test {

template <typename T, int D = 3>
using Set = pointmass::TZbiorPunktowMaterialnych<T, D>;
template <typename T, int D = 3>
using Vector = pointmass::TWektor<T, D>;
template <typename T, int D = 3>
using Matrix = pointmass::TMacierz<T, D>;

/// Both scalars, for tests that run in 3-D only.
using Scalars = ::testing::Types<float, double>;

/// A scalar type and a dimension, the axes of every TYPED_TEST.
template <typename T, int D>
struct Config {
  using Scalar = T;
  static constexpr int kDim = D;
};

#ifdef POINTMASS_TEST_TWO_CONFIGS
// Sanitizer builds (presets asan-noexcept, tsan): both scalars and both dimensions in two of the
// four pairs, which halves the slowest part of CI; the release build runs all four.
using AllConfigs = ::testing::Types<Config<float, 2>, Config<double, 3>>;
#else
using AllConfigs =
    ::testing::Types<Config<float, 2>, Config<float, 3>, Config<double, 2>, Config<double, 3>>;
#endif

/// Relative tolerance for results of ~n operations each rounding by eps.
template <typename T>
T Rounding(double operations) {
  return T(operations) * std::numeric_limits<T>::epsilon();
}

/// EXPECT that `call` is rejected with a message mentioning every fragment.
#define EXPECT_REJECTED(call, ...)                                                  \
  do {                                                                              \
    const std::string message_ = ::pointmass_test::RejectionMessage([&] { call; }); \
    EXPECT_FALSE(message_.empty()) << #call " was accepted";                        \
    for (const char* fragment_ : {__VA_ARGS__})                                     \
      EXPECT_NE(message_.find(fragment_), std::string::npos)                        \
          << "message \"" << message_ << "\" lacks \"" << fragment_ << "\"";        \
  } while (0)

inline std::string& RecordedMessage() {
  static std::string message;
  return message;
}

/// Rounding of position Verlet after n steps at positions of size |r|: each step's rounding of r
/// acts as a velocity error eps |r| / dt, so position errors grow as n^2 eps |r| (the price of
/// storing two positions instead of a position and a velocity; velocity Verlet has no such term).
template <typename T>
T VerletRounding(double steps, T positionScale) {
  return T(steps * steps) * std::numeric_limits<T>::epsilon() * positionScale;
}

/// Calls `call`, which the library must reject, and returns the message it reported.
/// With exceptions: catches std::invalid_argument. Without: a recording handler that returns.
inline std::string RejectionMessage(const std::function<void()>& call) {
  RecordedMessage().clear();
#if POINTMASS_HAS_EXCEPTIONS
  try {
    call();
  } catch (const std::invalid_argument& e) {
    RecordedMessage() = e.what();
  }
#else
  const auto previous =
      pointmass::UstawObslugeBledu([](const char* message) { RecordedMessage() = message; });
  call();
  pointmass::UstawObslugeBledu(previous);
#endif
  return RecordedMessage();
}

/// A D-vector from the first D of (x, y, z).
template <typename T, int D>
pointmass::TWektor<T, D> Vec(double x, double y, double z = 0) {
  const double all[3] = {x, y, z};
  pointmass::TWektor<T, D> v;
  for (int i = 0; i < D; ++i) v(i) = T(all[i]);
  return v;
}

/// The fixture of the typed tests of a set: its types, gravity, a step, two falling points.
template <typename C>
class SetTest : public ::testing::Test {
 protected:
  using Scalar = typename C::Scalar;
  static constexpr int D = C::kDim;
  using Set = pointmass_test::Set<Scalar, D>;
  using Vector = pointmass::TWektor<Scalar, D>;

  const Vector g = Vec<Scalar, D>(0, -9.81, 0);
  const Scalar dt = Scalar(0.01);
  const int steps = 100;

  /// Two unconnected points falling under gravity.
  Set FallingPair() const {
    Set set;
    set.DodajPunkt(Scalar(2), Vec<Scalar, D>(0.5, 10, -1), Vec<Scalar, D>(1, 2, 0.5));
    set.DodajPunkt(Scalar(0.5), Vec<Scalar, D>(-3, 4, 2), Vec<Scalar, D>(0, -1, 3));
    set.UstawGrawitacje(g);
    return set;
  }
  /// Rounding of `operations` operations on numbers of the size of `scale`.
  Scalar Tolerance(const Vector& scale, double operations) const {
    return Rounding<Scalar>(operations) * (scale.norm() + Scalar(1));
  }
};

/// A set's points and springs (each with its k, c and L) in a random order, as a loader that
/// numbers a mesh its own way adds them, with its gravity; order[i] is the new index of point i.
template <typename T, int D>
struct Shuffled {
  Set<T, D> set;
  std::vector<std::size_t> order;
};
template <typename T, int D>
Shuffled<T, D> ShuffledCopy(const Set<T, D>& original, unsigned seed) {
  Shuffled<T, D> out;
  const std::size_t n = original.LiczbaPunktow();
  std::mt19937 random(seed);
  out.order.resize(n);
  for (std::size_t i = 0; i < n; ++i) out.order[i] = i;
  std::shuffle(out.order.begin(), out.order.end(), random);
  pointmass::TWiersz<T> m(1, Eigen::Index(n));
  Matrix<T, D> r(D, Eigen::Index(n)), v(D, Eigen::Index(n));
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Index j = Eigen::Index(out.order[i]);
    m(j) = original.Masa(i);
    r.col(j) = original.Polozenie(i);
    v.col(j) = original.Predkosc(i);
  }
  out.set.DodajPunkty(m, r, v);
  std::vector<std::size_t> springs(original.LiczbaSprezyn());
  for (std::size_t s = 0; s < springs.size(); ++s) springs[s] = s;
  std::shuffle(springs.begin(), springs.end(), random);
  for (std::size_t s : springs) {
    const pointmass::TOpisSprezyny<T> d = original.Sprezyna(s);
    out.set.DodajSprezyne(out.order[d.a], out.order[d.b], d.material.sztywnosc,
                          d.material.tlumienie, d.material.dlugoscSwobodna);
  }
  out.set.UstawGrawitacje(original.Grawitacja());
  return out;
}

}  // namespace pointmass_test
