// Number and name formats shared by the benchmark's tables, checks and progress line.
#pragma once

#include <cmath>
#include <iomanip>
#include <pointmass/algorithm.hpp>
#include <sstream>
#include <string>

namespace energy_drift {

/// x with `digits` significant digits; "nan", "inf" and "-inf" spelled out.
inline std::string Fmt(double x, int digits = 4) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s << std::setprecision(digits) << x;
  return s.str();
}

/// x in scientific notation with `digits` digits after the point.
inline std::string Sci(double x, int digits = 2) {
  if (!std::isfinite(x)) return Fmt(x);
  std::ostringstream s;
  s << std::scientific << std::setprecision(digits) << x;
  return s.str();
}

/// The algorithm's command-line name, as every output spells it.
inline std::string Name(pointmass::Algorytm a) { return std::string(pointmass::NazwaAlgorytmu(a)); }

}  // namespace energy_drift
