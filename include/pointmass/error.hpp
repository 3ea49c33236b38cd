#pragma once
/// \file
/// One mechanism for rejected calls: std::invalid_argument when exceptions are enabled, a
/// user-replaceable handler under -fno-exceptions (as fmt's FMT_THROW or Box2D's b2SetAssertFcn).
/// A rejected call always leaves the object exactly as it was.

#include <cstdio>
#include <cstdlib>
#include <string>

#if defined(__cpp_exceptions) || defined(__EXCEPTIONS) || defined(_CPPUNWIND)
#define POINTMASS_HAS_EXCEPTIONS 1
#include <stdexcept>
#else
#define POINTMASS_HAS_EXCEPTIONS 0
#endif

namespace pointmass {

/// Receives the message of a rejected call when exceptions are disabled. It may abort, log, or
/// return; if it returns, the rejected call returns without any effect.
using ObslugaBledu = void (*)(const char* komunikat);

namespace detail {

inline void DomyslnaObslugaBledu(const char* komunikat) {
  std::fprintf(stderr, "%s\n", komunikat);
  std::abort();
}

inline ObslugaBledu& BiezacaObslugaBledu() noexcept {
  static ObslugaBledu obsluga = &DomyslnaObslugaBledu;
  return obsluga;
}

/// Reports a rejected call; returns (only under -fno-exceptions with a returning handler).
inline void Odrzuc(const std::string& komunikat) {
#if POINTMASS_HAS_EXCEPTIONS
  throw std::invalid_argument(komunikat);
#else
  BiezacaObslugaBledu()(komunikat.c_str());
#endif
}

}  // namespace detail

/// Installs the handler used under -fno-exceptions (ignored when exceptions are on); returns the
/// previous one. Passing nullptr restores the default, which prints the message and aborts.
inline ObslugaBledu UstawObslugeBledu(ObslugaBledu obsluga) noexcept {
  ObslugaBledu poprzednia = detail::BiezacaObslugaBledu();
  detail::BiezacaObslugaBledu() = obsluga ? obsluga : &detail::DomyslnaObslugaBledu;
  return poprzednia;
}

}  // namespace pointmass
