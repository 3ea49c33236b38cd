#pragma once
/// \file
/// Explicit instantiation, an opt-in for compile time: every member of the set and of the energy
/// ledger longer than a line (the step in both forms of PrzygotujRuch, the stability estimate, the
/// force sweep, the builders, setters and energies, the ledger's bookkeeping) is defined outside
/// its class body (point_set.hpp, set_state.hpp, energy_ledger.hpp), so that a TU which sees a
/// configuration declared extern compiles none of them (an inline member it calls, it would
/// compile again). One TU a configuration instantiates them with the same flags
/// (POINTMASS_INSTANTIATE); the CMake target pointmass::instances does it for the four
/// configurations and defines POINTMASS_EXTERN_TEMPLATES for whoever links it
/// (docs/compile_time.md).
///
///   POINTMASS_EXTERN_TEMPLATES   defined: every TU declares the four (float, double) x (2-D,
///                                3-D) configurations extern.
///   POINTMASS_EXTERN(T, D);      declares one configuration extern (for a project that names
///                                its own).
///   POINTMASS_INSTANTIATE(T, D); instantiates one, in exactly one TU of the program.
///
/// Without any of them the library stays header-only, as before.

#include "energy_ledger.hpp"
#include "point_set.hpp"
#include "set_state.hpp"

// The classes, and the step of each algorithm known at compile time (PrzygotujRuch<A>, a member
// template, which instantiating the class leaves out).
// clang-format off
#define POINTMASS_DETAIL_KROKI(P, T, D) P template bool ::pointmass::TZbiorPunktowMaterialnych<T, D>::PrzygotujRuch<::pointmass::Algorytm::Euler>(T); P template bool ::pointmass::TZbiorPunktowMaterialnych<T, D>::PrzygotujRuch<::pointmass::Algorytm::EulerCromer>(T); P template bool ::pointmass::TZbiorPunktowMaterialnych<T, D>::PrzygotujRuch<::pointmass::Algorytm::Verlet>(T); P template bool ::pointmass::TZbiorPunktowMaterialnych<T, D>::PrzygotujRuch<::pointmass::Algorytm::VelocityVerlet>(T); P template bool ::pointmass::TZbiorPunktowMaterialnych<T, D>::PrzygotujRuch<::pointmass::Algorytm::NiejawnyEuler>(T)  // NOLINT(bugprone-macro-parentheses)
#define POINTMASS_EXTERN(T, D) extern template class ::pointmass::TStanZbioru<T, D>; extern template class ::pointmass::TZbiorPunktowMaterialnych<T, D>; extern template class ::pointmass::TBilansEnergii<T, D>; POINTMASS_DETAIL_KROKI(extern, T, D)  // NOLINT(bugprone-macro-parentheses)
#define POINTMASS_INSTANTIATE(T, D) template class ::pointmass::TStanZbioru<T, D>; template class ::pointmass::TZbiorPunktowMaterialnych<T, D>; template class ::pointmass::TBilansEnergii<T, D>; POINTMASS_DETAIL_KROKI(, T, D)  // NOLINT(bugprone-macro-parentheses)
// clang-format on

#ifdef POINTMASS_EXTERN_TEMPLATES
POINTMASS_EXTERN(float, 2);
POINTMASS_EXTERN(float, 3);
POINTMASS_EXTERN(double, 2);
POINTMASS_EXTERN(double, 3);
#endif
