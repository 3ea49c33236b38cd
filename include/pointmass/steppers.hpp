#pragma once
/// \file
/// The step of each algorithm, written once over the formulas of integrators.hpp. Three users share
/// it: TPunktMaterialny (one point, the caller's force), TZbiorPunktowMaterialnych (a set, its own
/// forces) and the stability estimate's step map (stability.hpp), so that what the estimate
/// analyses is exactly what the set runs.
///
/// A step has up to three phases:
///  0. implicit Euler: the kinematic points' r(t+dt), then the solve for dv and the update of
///     the free points (NiejawnyEuler), in one call of the system;
///  1. first order: r(t+dt), v(t+dt) from a(t) (PierwszegoRzedu);
///  2. second order, opening: r(t+dt) and the half-step velocity v(t+dt/2) from a(t)
///     (OtworzDrugiegoRzedu);
///  3. second order, closing: v(t+dt) = v(t+dt/2) + a(t+dt) dt/2 (calkowanie::PolKopniecie).
/// A point closes a step at its next PrzygotujRuch, when the caller brings a(t+dt); a set and the
/// step map run all phases in one call of PrzygotujKrok, over a system (the concept below).

#include <Eigen/Core>

#include "algorithm.hpp"
#include "integrators.hpp"

namespace pointmass::kroki {

/// The matrices a step reads and writes, one column per point (a D-vector for one point).
template <typename M>
struct TStanKroku {
  const M& polozenie;            ///< r(t) [m].
  const M& predkosc;             ///< v(t) [m/s].
  const M& poprzedniePolozenie;  ///< r(t - dtPoprzedni) [m]: Verlet's history.
  M& nastepnePolozenie;          ///< r(t + dt) [m], prepared.
  M& nastepnaPredkosc;  ///< v(t + dt) [m/s], prepared (v(t + dt/2) between phases 2 and 3).
  M& schowek;           ///< Scratch: Verlet's start, then the predicted velocity.
};

/// Phase 1: Euler, eqs. (11) and (13), or Euler-Cromer, eq. (14), on a block of columns.
template <typename R, typename V, typename A, typename RN, typename VN, typename T>
void PierwszegoRzedu(Algorytm algorytm, const Eigen::MatrixBase<R>& r,
                     const Eigen::MatrixBase<V>& v, const Eigen::MatrixBase<A>& a, T dt,
                     Eigen::MatrixBase<RN>& rNastepne, Eigen::MatrixBase<VN>& vNastepne) {
  if (algorytm == Algorytm::Euler) {
    calkowanie::Euler(r, v, a, dt, rNastepne, vNastepne);
  } else {
    calkowanie::EulerCromer(r, v, a, dt, rNastepne, vNastepne);
  }
}

/// A Verlet history spanning less than this fraction of the step, or a step shorter than this
/// fraction of the history's span, carries too few bits of the velocity in a difference of
/// positions: the step starts afresh from (r, v), exactly Verlet in exact arithmetic.
inline constexpr double kKrotkiKrokVerleta = 1.0 / 1024;

/// Phase 2: r(t+dt) and v(t+dt/2) from a(t).
///  - Verlet, eq. (15), from its history (historia, spanning dtPoprzedni) or, without one or with
///    one far shorter than dt, from its second-order start; its history integrates aStanu, the
///    acceleration of the state; dodajZewnetrzne(r(t+dt), v(t+dt/2)) then adds the drift
///    a_z dt^2/2 and the half kick a_z dt/2 of a one-step force, which acts over this step alone.
///  - velocity Verlet: v(t+dt/2) = v(t) + a dt/2, r(t+dt) = r(t) + v(t+dt/2) dt, with a = aStanu
///    plus the one-step force.
/// poPolozeniu() runs as soon as r(t+dt) is known: kinematic points take their path there, so
/// that every later force sees it.
template <typename M, typename A, typename AS, typename T, typename Zewnetrzne, typename Po>
void OtworzDrugiegoRzedu(Algorytm algorytm, const TStanKroku<M>& s, const A& a, const AS& aStanu,
                         T dt, T dtPoprzedni, bool historia, Zewnetrzne&& dodajZewnetrzne,
                         Po&& poPolozeniu) {
  if (algorytm == Algorytm::Verlet) {
    if (historia && dtPoprzedni >= dt * T(kKrotkiKrokVerleta)) {
      calkowanie::VerletPolozenie(s.polozenie, s.poprzedniePolozenie, aStanu, dt, dtPoprzedni,
                                  s.nastepnePolozenie);
      calkowanie::VerletPredkoscPolKroku(s.polozenie, s.poprzedniePolozenie, aStanu, dt,
                                         dtPoprzedni, s.nastepnaPredkosc);
    } else {
      calkowanie::VerletPoczatek(s.polozenie, s.predkosc, aStanu, dt, s.schowek);
      calkowanie::VerletPolozenie(s.polozenie, s.schowek, aStanu, dt, dt, s.nastepnePolozenie);
      calkowanie::PolKopniecie(s.predkosc, aStanu, dt, s.nastepnaPredkosc);
    }
    dodajZewnetrzne(s.nastepnePolozenie, s.nastepnaPredkosc);
    poPolozeniu();
  } else {
    calkowanie::PolKopniecie(s.predkosc, a, dt, s.nastepnaPredkosc);
    calkowanie::Dryf(s.polozenie, s.nastepnaPredkosc, dt, s.nastepnePolozenie);
    poPolozeniu();
  }
}

/// Whether a committed Verlet step of dt leaves a history for the next: not when dt is far
/// below krokHistorii, the step of the last history made (its positions moved by too few bits),
/// which the caller then keeps; otherwise krokHistorii becomes dt.
template <typename T>
bool ZostawiaHistorieVerleta(T dt, T& krokHistorii) {
  if (krokHistorii > T(0) && dt < krokHistorii * T(kKrotkiKrokVerleta)) return false;
  krokHistorii = dt;
  return true;
}

/// All phases of one step of `algorytm` over dt [s] on a system u, which provides:
///  - Stan(): the TStanKroku of its matrices; KrokPoprzedni() [s], HistoriaVerleta();
///  - PrzyspieszeniaTeraz(dalej): a(t) at the current state (the one-step force included), handed
///    over block by block as dalej(q0, n, a) for columns q0 .. q0 + n - 1, every column once and in
///    order, each block as soon as it is final (a set fuses its force sweep with the formula);
///  - PrzygotujPrzyspieszenieTeraz(), then PrzyspieszenieTeraz() and PrzyspieszenieStanuTeraz():
///    a(t) with and without the one-step force as whole expressions (second order: a set keeps
///    a(t) from the previous step, so that a step evaluates its forces once);
///  - DodajDryfZewnetrzny(r, dt): the drift of the one-step force (Verlet);
///  - PrzyspieszeniaPotem(r, v, dt, dalej): a(t+dt) at the prepared position and the predicted
///    velocity v(t+dt/2) + a(t) dt/2 (damping at the end of the step sees it: Groot and Warren's
///    lambda = 1/2), block by block as above;
///  - Kinematyka(dt): kinematic points (pins, paths) take r(t+dt) and their velocity over the
///    step, the one place they are moved; they have zero inverse mass, so no formula moves them;
///  - PredkosciKinematyczne(v, dt): their velocity over the step again in v after a half kick (a
///    non-finite force on such a point, times its zero inverse mass, is NaN, not 0);
///  - Kontakty(dt): contact resolution on the prepared state, the colliders moved over dt;
///  - KrokNiejawny(dt): implicit Euler's solve for dv = v(t+dt) - v(t) (implicit_euler.hpp),
///    with the kinematic points' v(t+dt) as its constraints, and calkowanie::NiejawnyEuler on the
///    free points.
/// One step of an explicit algorithm (any but NiejawnyEuler), chosen at run time.
template <typename Uklad, typename T>
void PrzygotujKrokJawny(Uklad& u, Algorytm algorytm, T dt) {
  const auto s = u.Stan();
  if (!CzyDrugiegoRzedu(algorytm)) {
    u.PrzyspieszeniaTeraz([&](Eigen::Index q0, Eigen::Index n, const auto& a) {
      auto rN = s.nastepnePolozenie.middleCols(q0, n);
      auto vN = s.nastepnaPredkosc.middleCols(q0, n);
      PierwszegoRzedu(algorytm, s.polozenie.middleCols(q0, n), s.predkosc.middleCols(q0, n), a, dt,
                      rN, vN);
    });
    u.Kinematyka(dt);
    u.Kontakty(dt);
    return;
  }
  u.PrzygotujPrzyspieszenieTeraz();
  OtworzDrugiegoRzedu(
      algorytm, s, u.PrzyspieszenieTeraz(), u.PrzyspieszenieStanuTeraz(), dt, u.KrokPoprzedni(),
      u.HistoriaVerleta(), [&](auto& r, auto& v) { u.DodajDryfZewnetrzny(r, v, dt); },
      [&] { u.Kinematyka(dt); });
  u.Kontakty(dt);
  calkowanie::PolKopniecie(s.nastepnaPredkosc, u.PrzyspieszenieTeraz(), dt, s.schowek);
  u.PredkosciKinematyczne(s.schowek, dt);
  u.PrzyspieszeniaPotem(s.nastepnePolozenie, s.schowek, dt,
                        [&](Eigen::Index q0, Eigen::Index n, const auto& aNastepne) {
                          auto vN = s.nastepnaPredkosc.middleCols(q0, n);
                          calkowanie::PolKopniecie(vN, aNastepne, dt, vN);
                        });
  u.PredkosciKinematyczne(s.nastepnaPredkosc, dt);
}

/// One step of algorithm A, known at compile time: implicit Euler's solve (most of a step's
/// code) is compiled only where A is NiejawnyEuler.
template <Algorytm A, typename Uklad, typename T>
void PrzygotujKrok(Uklad& u, T dt) {
  if constexpr (A == Algorytm::NiejawnyEuler) {
    u.Kinematyka(dt);
    u.KrokNiejawny(dt);
    u.Kontakty(dt);
  } else {
    PrzygotujKrokJawny(u, A, dt);
  }
}

/// One step of any algorithm, chosen at run time.
template <typename Uklad, typename T>
void PrzygotujKrok(Uklad& u, Algorytm algorytm, T dt) {
  if (algorytm == Algorytm::NiejawnyEuler) {
    PrzygotujKrok<Algorytm::NiejawnyEuler>(u, dt);
  } else {
    PrzygotujKrokJawny(u, algorytm, dt);
  }
}

/// After a committed Verlet step in which a contact or a one-step force changed some velocities
/// apart from the positions (a bounce, the second half kick of an impulse): Verlet's previous
/// position of each such point (zmieniony(i)) is rebuilt from its new (r, v, a) by the
/// second-order start, so that the next step carries the change. a = F w, w the inverse masses.
template <typename M, typename W, typename T, typename Zmieniony>
void OdnowHistorieVerleta(const M& polozenie, const M& predkosc, const M& sila, const W& w, T dt,
                          M& poprzedniePolozenie, Zmieniony&& zmieniony) {
  using Wektor = Eigen::Matrix<typename M::Scalar, M::RowsAtCompileTime, 1>;
  for (Eigen::Index i = 0; i < polozenie.cols(); ++i) {
    if (!zmieniony(i)) continue;
    Wektor start;
    calkowanie::VerletPoczatek(Wektor(polozenie.col(i)), Wektor(predkosc.col(i)),
                               Wektor(sila.col(i) * w(i)), dt, start);
    poprzedniePolozenie.col(i) = start;
  }
}

}  // namespace pointmass::kroki
