#pragma once
/// \file
/// TListaSil: the registered forces of a set in one tuple, and the loops over them that the sweep,
/// the energies, the stability estimates and the energy ledger share.

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

namespace pointmass::detail {

/// Position of S in Sily... (a compile error when absent).
template <typename S, typename... Sily>
constexpr std::size_t IndeksSily() {
  constexpr bool jest[] = {std::is_same_v<S, Sily>...};
  for (std::size_t i = 0; i < sizeof...(Sily); ++i)
    if (jest[i]) return i;
  return sizeof...(Sily);
}

/// The forces of a set, in the order they add onto each point.
template <typename... Sily>
class TListaSil {
 public:
  static constexpr std::size_t kLiczba = sizeof...(Sily);
  template <typename S>
  static constexpr std::size_t kIndeks = IndeksSily<S, Sily...>();

  template <typename S>
  S& Pobierz() {
    static_assert(kIndeks<S> < kLiczba, "this force is not registered in forces.hpp");
    return std::get<kIndeks<S>>(sily_);
  }
  template <typename S>
  const S& Pobierz() const {
    static_assert(kIndeks<S> < kLiczba, "this force is not registered in forces.hpp");
    return std::get<kIndeks<S>>(sily_);
  }

  /// f(sila) for every force, in order; g(i, sila) also gives its index.
  template <typename F>
  void DlaKazdej(F&& f) const {
    std::apply([&](const auto&... s) { (f(s), ...); }, sily_);
  }
  template <typename F>
  void DlaKazdej(F&& f) {
    std::apply([&](auto&... s) { (f(s), ...); }, sily_);
  }
  template <typename G>
  void DlaKazdejZIndeksem(G&& g) const {
    DlaZakresu<0, kLiczba>(g);
  }
  /// f(sila) for the forces before (or after) the force Granica, in order.
  template <typename Granica, typename F>
  void DlaPrzed(F&& f) const {
    DlaZakresu<0, kIndeks<Granica>>([&](std::size_t, const auto& s) { f(s); });
  }
  template <typename Granica, typename F>
  void DlaPo(F&& f) const {
    DlaZakresu<kIndeks<Granica> + 1, kLiczba>([&](std::size_t, const auto& s) { f(s); });
  }

  /// Some force calls the user's code, which may not be thread-safe.
  bool TylkoJedenWatek() const {
    bool jeden = false;
    DlaKazdej([&](const auto& s) { jeden = jeden || (s.Aktywna() && s.TylkoJedenWatek()); });
    return jeden;
  }

 private:
  template <std::size_t Od, std::size_t Do, typename G>
  void DlaZakresu(G&& g) const {
    if constexpr (Od < Do) {
      g(Od, std::get<Od>(sily_));
      DlaZakresu<Od + 1, Do>(g);
    }
  }

  std::tuple<Sily...> sily_;
};

}  // namespace pointmass::detail
