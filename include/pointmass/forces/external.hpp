#pragma once
/// \file
/// One-step external forces: a kick, an explosion, a hit, applied over the next step only.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "force.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "../detail/validation.hpp"

namespace pointmass {

/// Forces F_i [N] that act over the next step alone, constant over it, then are cleared. Not a
/// function of the state, so not among the registered forces: the step adds them to the state's
/// force (a = (F + F_z) / m), Verlet adds their drift F_z dt^2 / (2 m) apart from its history, and
/// their work over the step is exactly F_z . (r(t+dt) - r(t)).
template <typename T, int D = 3>
class TSilaZewnetrzna {
 public:
  bool Aktywna() const { return aktywna_; }
  const TMacierz<T, D>& Sily() const { return sila_; }

  /// Room for n points, the new ones without a force. Strong guarantee: a failed allocation
  /// leaves it as it was.
  void ZmienLiczbePunktow(Eigen::Index n) {
    TMacierz<T, D> nowa = TMacierz<T, D>::Zero(D, n);
    const Eigen::Index stare = (std::min)(n, sila_.cols());
    nowa.leftCols(stare) = sila_.leftCols(stare);
    sila_.swap(nowa);
  }
  /// Keeps the forces of the points `zostaja` lists (old indices, increasing), renumbered in
  /// that order. Strong guarantee.
  void Wybierz(const std::vector<std::uint32_t>& zostaja) {
    TMacierz<T, D> nowa = sila_(Eigen::all, zostaja);
    sila_.swap(nowa);
  }
  void Dodaj(std::size_t indeks, const TWektor<T, D>& sila) {
    sila_.col(Eigen::Index(indeks)) += sila;
    aktywna_ = true;
  }
  void Wyczysc() {
    if (aktywna_) sila_.setZero();
    aktywna_ = false;
  }
  bool NaPunkcie(Eigen::Index i) const { return aktywna_ && !sila_.col(i).isZero(T(0)); }

  /// Work [J] over the displacement r -> rNastepne, summed over the free points (a force on a
  /// pinned point does no work on the set: its pin takes it).
  T Praca(const TMacierz<T, D>& r, const TMacierz<T, D>& rNastepne, TWyborPunktow przypiete) const {
    T praca = (sila_.array() * (rNastepne - r).array()).sum();
    for (Eigen::Index i = 0; przypiete.zaznaczone && i < r.cols(); ++i)
      if (przypiete(std::size_t(i))) praca -= sila_.col(i).dot(rNastepne.col(i) - r.col(i));
    return praca;
  }

  /// Its fields, in the order of a snapshot (detail/snapshot.hpp).
  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.sila_);
    a(ja.aktywna_);
  }
  /// One finite force a point, for a restored snapshot: false after reporting.
  bool Sprawdz(const char* gdzie, std::size_t liczbaPunktow) const {
    return (std::size_t(sila_.cols()) == liczbaPunktow ||
            !detail::Odrzucono(gdzie, "sila_zewnetrzna.cols()", sila_.cols(),
                               "must equal the number of points")) &&
           detail::WymagajSkonczonej(gdzie, "sila_zewnetrzna", sila_);
  }

 private:
  TMacierz<T, D> sila_;
  bool aktywna_ = false;
};

}  // namespace pointmass
