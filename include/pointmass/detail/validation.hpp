#pragma once
/// \file
/// Checks at the library's boundary. Each returns true when the value is acceptable and otherwise
/// reports a message naming the call, the parameter and its value, then returns false.

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <type_traits>

#include "../algorithm.hpp"
#include "../error.hpp"
#include "finite.hpp"

namespace pointmass::detail {

template <typename Wartosc>
void ZapiszWartosc(std::ostringstream& wyjscie, const Wartosc& wartosc) {
  if constexpr (std::is_arithmetic_v<Wartosc>) {
    wyjscie << wartosc;
  } else {
    wyjscie << '(';
    for (Eigen::Index i = 0; i < wartosc.size(); ++i) wyjscie << (i ? ", " : "") << wartosc(i);
    wyjscie << ')';
  }
}

template <typename Wartosc>
bool Odrzucono(const char* gdzie, const char* nazwa, const Wartosc& wartosc,
               const char* wymaganie) {
  std::ostringstream komunikat;
  komunikat.precision(17);
  komunikat << "pointmass: " << gdzie << ": " << nazwa << " = ";
  ZapiszWartosc(komunikat, wartosc);
  komunikat << ' ' << wymaganie;
  Odrzuc(komunikat.str());
  return false;
}

template <typename Wartosc>
bool CzySkonczona(const Wartosc& wartosc) {
  if constexpr (std::is_arithmetic_v<Wartosc>) {
    return Skonczona(wartosc);
  } else {
    return WszystkieSkonczone(wartosc);
  }
}

template <typename Wartosc>
bool WymagajSkonczonej(const char* gdzie, const char* nazwa, const Wartosc& wartosc) {
  return CzySkonczona(wartosc) || Odrzucono(gdzie, nazwa, wartosc, "must be finite");
}

template <typename T>
bool WymagajDodatniej(const char* gdzie, const char* nazwa, T wartosc) {
  return (Skonczona(wartosc) && wartosc > T(0)) ||
         Odrzucono(gdzie, nazwa, wartosc, "must be finite and > 0");
}

/// A mass [kg]: finite and > 0, with a finite inverse (1/m is what a step multiplies by).
template <typename T>
bool WymagajMasy(const char* gdzie, const char* nazwa, T masa) {
  return (Skonczona(masa) && masa > T(0) && Skonczona(T(1) / masa)) ||
         Odrzucono(gdzie, nazwa, masa, "must be finite and > 0, with a finite 1/masa");
}

template <typename T>
bool WymagajNieujemnej(const char* gdzie, const char* nazwa, T wartosc) {
  return (Skonczona(wartosc) && wartosc >= T(0)) ||
         Odrzucono(gdzie, nazwa, wartosc, "must be finite and >= 0");
}

template <typename T>
bool WymagajPrzedzialu(const char* gdzie, const char* nazwa, T wartosc, T od, T doWlacznie) {
  if (Skonczona(wartosc) && wartosc >= od && wartosc <= doWlacznie) return true;
  std::ostringstream wymaganie;
  wymaganie << "must be in [" << od << ", " << doWlacznie << "]";
  return Odrzucono(gdzie, nazwa, wartosc, wymaganie.str().c_str());
}

inline bool WymagajIndeksu(const char* gdzie, const char* nazwa, std::size_t indeks,
                           std::size_t liczba) {
  if (indeks < liczba) return true;
  std::ostringstream wymaganie;
  wymaganie << "is out of range (the set has " << liczba << " points)";
  return Odrzucono(gdzie, nazwa, indeks, wymaganie.str().c_str());
}

inline bool WymagajAlgorytmu(const char* gdzie, Algorytm algorytm) {
  for (Algorytm znany : WszystkieAlgorytmy) {
    if (algorytm == znany) return true;
  }
  return Odrzucono(gdzie, "algorytm", static_cast<int>(algorytm), "is not an Algorytm");
}

}  // namespace pointmass::detail
