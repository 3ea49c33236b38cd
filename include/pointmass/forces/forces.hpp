#pragma once
/// \file
/// The registry: the forces a set holds, in the order they add onto each point (the order fixes
/// the rounding of every force, so it is part of the set's determinism). To add a force, write its
/// type as forces/force.hpp describes, include it here and add it to the list; the set, its
/// energies, its stability estimates and the energy ledger then take it into account
/// (docs/architecture.md, "How to add a force").

#include "anchor.hpp"
#include "drag.hpp"
#include "external.hpp"
#include "force.hpp"
#include "grab.hpp"
#include "gravity.hpp"
#include "spring.hpp"
#include "user.hpp"
#include "wind.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "../detail/force_list.hpp"

namespace pointmass {

/// The state-dependent forces of TZbiorPunktowMaterialnych<T, D>. The springs act between pairs
/// of points and are evaluated by the set's sweep; every other force acts point by point, those
/// before the springs as a point's force is started, those after as it is finished.
template <typename T, int D>
using TSilyZbioru =
    detail::TListaSil<TGrawitacja<T, D>, TOporLiniowy<T, D>, TKotwice<T, D>, TSprezyny<T, D>,
                      TChwyt<T, D>, TSilaUzytkownika<T, D>, TWiatr<T, D>>;

}  // namespace pointmass
