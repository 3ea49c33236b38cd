#pragma once
/// \file
/// How a set's sweep is split between threads: contiguous ranges of points on the block grid,
/// equal in springs plus points, and the rule for when threads pay at all.

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <algorithm>
#include <cstddef>

#include "spring_layout.hpp"
#include "thread_pool.hpp"

namespace pointmass::detail {

/// Below this many springs plus points one thread steps: waking a second one costs more.
constexpr std::size_t kProgWatkow = 30000;

/// First point of part czesc of czesci: equal shares of springs plus points, on the block grid.
template <typename Uklad>
std::size_t GranicaCzesci(const Uklad& uklad, std::size_t liczbaSprezyn, std::size_t czesc,
                          std::size_t czesci) {
  const std::size_t n = uklad.LiczbaPunktow();
  if (czesc == 0) return 0;
  if (czesc >= czesci) return n;
  const std::size_t praca = n + liczbaSprezyn;
  const std::size_t cel = praca / czesci * czesc + praca % czesci * czesc / czesci;
  std::size_t od = 0, doB = uklad.LiczbaBlokow();  // first block k: k 64 + springs before >= cel
  while (od < doB) {
    const std::size_t srodek = od + (doB - od) / 2;
    if (srodek * Uklad::kPunktyBloku + uklad.SprezynyPrzedBlokiem(srodek) < cel) {
      od = srodek + 1;
    } else {
      doB = srodek;
    }
  }
  return (std::min)(n, od * Uklad::kPunktyBloku);
}

/// Runs praca(p0, p1) on every part of the points: on the pool's threads when there is a pool,
/// the set is large enough and nothing must stay on one thread; otherwise once, on all points.
template <typename Uklad, typename Praca>
void NaCzesciach(TPulaWatkow* pula, const Uklad& uklad, std::size_t liczbaSprezyn, bool jedenWatek,
                 Praca&& praca) {
  const std::size_t n = uklad.LiczbaPunktow();
  if (!pula || jedenWatek || n + liczbaSprezyn < kProgWatkow) {
    praca(std::size_t(0), n);
    return;
  }
  const std::size_t czesci = pula->Liczba();
  auto zadanie = [&](std::size_t czesc) {
    praca(GranicaCzesci(uklad, liczbaSprezyn, czesc, czesci),
          GranicaCzesci(uklad, liczbaSprezyn, czesc + 1, czesci));
  };
  pula->Wykonaj(zadanie);
}

}  // namespace pointmass::detail
