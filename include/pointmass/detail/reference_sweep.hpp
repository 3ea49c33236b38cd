#pragma once
/// \file
/// The plain twin of spring_sweep.hpp: every force over every point, each spring once in the order
/// added, no bands, no blocks, no threads. The tests hold the fast sweep to it (equal to
/// rounding); define POINTMASS_REFERENCE_SWEEP before including the library to step every set
/// with it (CI runs the whole test suite so once).

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include "../forces/force.hpp"

namespace pointmass::detail {

/// sila = the sum of every force of `sily` at `chwila` [N], force by force in list order.
template <typename T, int D, typename Sily>
void PrzemiatajReferencyjnie(const Sily& sily, const TChwila<T, D>& chwila, TMacierz<T, D>& sila) {
  const Eigen::Index n = chwila.polozenie.cols();
  sila.setZero();
  sily.DlaKazdej([&](const auto& s) {
    if (s.Aktywna()) s.DodajSily(chwila, 0, n, sila);
  });
}

}  // namespace pointmass::detail
