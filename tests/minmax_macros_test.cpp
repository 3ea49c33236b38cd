// <windows.h> defines min and max as function-like macros (unless NOMINMAX is defined), and an
// engine's TU may include it before the library. The headers must compile under them, as Eigen's
// do: every call is written (std::max)(a, b), (std::numeric_limits<T>::max)(), (a.max)(b).
// libstdc++'s own headers do not survive the macros (MSVC's do), so they and Eigen come first;
// the library's headers are then read with the macros defined.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <atomic>
#include <cassert>
#include <cmath>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>
#if defined(__x86_64__) || defined(_M_X64) || defined(__i386__) || defined(_M_IX86)
#include <immintrin.h>
#endif

// As <windows.h> (minwindef.h) defines them.
#define min(a, b) (((a) < (b)) ? (a) : (b))  // NOLINT(cppcoreguidelines-macro-usage)
#define max(a, b) (((a) > (b)) ? (a) : (b))  // NOLINT(cppcoreguidelines-macro-usage)

#include <pointmass/pointmass.hpp>

namespace minmax_macros_test {

using namespace pointmass;

static_assert(max(1, 2) == 2 && min(1, 2) == 1, "the macros are in force below the include");

TEST(WindowsMinMaxMacros, TheLibraryCompilesAndStepsUnderThem) {
  // A rope of 8 points hanging from its first, stepped by every algorithm: the code that reads
  // (std::max), (std::min) and numeric_limits' (max)() and (min)() runs here.
  for (const Algorytm algorytm : {Algorytm::Euler, Algorytm::EulerCromer, Algorytm::Verlet,
                                  Algorytm::VelocityVerlet, Algorytm::NiejawnyEuler}) {
    TZbiorPunktowMaterialnych<double, 3> lina;
    for (int i = 0; i < 8; ++i) lina.DodajPunkt(0.1, TWektor<double, 3>(0.1 * i, 0, 0));
    for (std::size_t i = 0; i + 1 < 8; ++i) lina.DodajSprezyne(i, i + 1, 500.0, 0.5);
    lina.UstawGrawitacje(TWektor<double, 3>(0, -9.81, 0));
    lina.PrzypnijPunkt(0);
    const double dt = (std::min)(0.5 * lina.MaksymalnyStabilnyKrok(algorytm), 1.0 / 60);
    for (int s = 0; s < 100; ++s) lina.Krok(dt, algorytm);
    // The free end fell and the fixed one stayed: gravity acted and the pin held.
    EXPECT_LT(lina.Polozenie(7).y(), 0.0) << NazwaAlgorytmu(algorytm);
    EXPECT_TRUE(lina.Polozenie(0).isZero(0.0)) << NazwaAlgorytmu(algorytm);
    EXPECT_TRUE(lina.Diagnoza().stanSkonczony) << NazwaAlgorytmu(algorytm);
  }
}

}  // namespace minmax_macros_test
