#pragma once
/// \file
/// TPunktMaterialny: one point mass whose force the caller supplies each step, the class of the
/// article's Listings 1 and 2, stepping with the shared formulas of integrators.hpp.

#include <cstddef>

#include "algorithm.hpp"
#include "integrators.hpp"
#include "steppers.hpp"
#include "types.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "detail/validation.hpp"

namespace pointmass {

/// A point mass (the article's TPunktMaterialny<T>) in D dimensions.
///
/// Stepping is two-phase, as in the article: PrzygotujRuch(sila, krokCzasowy, algorytm) computes
/// the next state from the force at the current state; WykonajRuch() commits it. The article's
/// PrzygotujRuch_Euler and PrzygotujRuch_Verlet run the phases of steppers.hpp, shared with the
/// set.
///
/// Instants. Polozenie() always belongs to Czas(). Predkosc() belongs to Czas() after Euler and
/// Euler-Cromer steps. After Verlet and velocity-Verlet steps it is the half-step velocity
/// v(Czas() - dt/2), exact to second order there: v(Czas()) needs the force at Czas(), which only
/// the next call brings. PredkoscWChwili(sila) gives v(Czas()) from that force; use it (never
/// Predkosc()) when pairing velocity with position, e.g. for energy. OpoznieniePredkosci() says
/// which case holds.
template <typename T, int D = 3>
class TPunktMaterialny {
  static_assert(D == 2 || D == 3, "pointmass supports 2-D and 3-D");

 public:
  using Skalar = T;
  using Wektor = TWektor<T, D>;
  static constexpr int Wymiar = D;

  /// masa [kg] > 0, polozenie [m], predkosc [m/s] at time 0. Rejected arguments (see error.hpp)
  /// leave a unit mass at rest in the origin when the handler returns.
  TPunktMaterialny(T masaPunktu, const Wektor& polozenieStartowe,
                   const Wektor& predkoscStartowa = Wektor::Zero()) {
    if (detail::WymagajMasy("TPunktMaterialny", "masa", masaPunktu) &&
        detail::WymagajSkonczonej("TPunktMaterialny", "polozenie", polozenieStartowe) &&
        detail::WymagajSkonczonej("TPunktMaterialny", "predkosc", predkoscStartowa)) {
      masa = masaPunktu;
      polozenie = polozenieStartowe;
      predkosc = predkoscStartowa;
    }
    poprzedniePolozenie = this->polozenie;
  }

  /// Computes the next state from sila [N], the force at the current state, over krokCzasowy
  /// [s] > 0, with the steps of steppers.hpp. Does not change the current state; a second call
  /// replaces the prepared one. Algorytm::NiejawnyEuler is rejected: it needs the force's
  /// Jacobian, which a point given only its force does not have (a set has its forces').
  void PrzygotujRuch(const Wektor& sila, T krokCzasowy, Algorytm algorytm) {
    constexpr const char* gdzie = "TPunktMaterialny::PrzygotujRuch";
    if (!detail::WymagajSkonczonej(gdzie, "sila", sila) ||
        !detail::WymagajDodatniej(gdzie, "krokCzasowy", krokCzasowy) ||
        !detail::WymagajAlgorytmu(gdzie, algorytm))
      return;
    if (algorytm == Algorytm::NiejawnyEuler) {
      detail::Odrzuc(
          "pointmass: TPunktMaterialny::PrzygotujRuch: algorytm NiejawnyEuler needs the Jacobian "
          "of the force, which a point given only its force does not have; step a "
          "TZbiorPunktowMaterialnych, whose forces provide theirs");
      return;
    }
    przygotowanyKrok = T(0);
    const Wektor przyspieszenie = sila / masa;
    switch (algorytm) {
      case Algorytm::Euler: PrzygotujRuch_Euler(przyspieszenie, krokCzasowy); break;
      case Algorytm::EulerCromer: PrzygotujRuch_EulerCromer(przyspieszenie, krokCzasowy); break;
      case Algorytm::Verlet: PrzygotujRuch_Verlet(przyspieszenie, krokCzasowy); break;
      case Algorytm::VelocityVerlet:
        PrzygotujRuch_VelocityVerlet(przyspieszenie, krokCzasowy);
        break;
      case Algorytm::NiejawnyEuler: return;  // rejected above
    }
    przygotowanyAlgorytm = algorytm;
    przygotowanyKrok = krokCzasowy;
  }

  /// Commits the prepared state (previous = current, current = next, ++step). Rejected when no
  /// PrzygotujRuch came since the last commit.
  void WykonajRuch() {
    if (!(przygotowanyKrok > T(0))) {
      detail::Odrzuc(
          "pointmass: TPunktMaterialny::WykonajRuch: no prepared motion (call PrzygotujRuch "
          "first)");
      return;
    }
    poprzedniePolozenie = polozenie;
    polozenie = nastepnePolozenie;
    predkosc = nastepnaPredkosc;
    predkoscPolKroku = CzyDrugiegoRzedu(przygotowanyAlgorytm);
    historiaVerleta = przygotowanyAlgorytm == Algorytm::Verlet &&
                      kroki::ZostawiaHistorieVerleta(przygotowanyKrok, krokHistorii);
    krokPoprzedni = przygotowanyKrok;
    czas += przygotowanyKrok;
    przygotowanyKrok = T(0);
    ++numerKroku;
  }

  const Wektor& Polozenie() const { return polozenie; }  ///< r(Czas()) [m].
  /// [m/s]; belongs to Czas() + OpoznieniePredkosci() (see the class comment).
  const Wektor& Predkosc() const { return predkosc; }
  T Masa() const { return masa; }                        ///< [kg].
  std::size_t NumerKroku() const { return numerKroku; }  ///< Committed steps.
  T Czas() const { return czas; }                        ///< Sum of committed time steps [s].

  /// Time of Predkosc() minus time of Polozenie() [s]: 0, or -dt/2 after a second-order step.
  T OpoznieniePredkosci() const { return predkoscPolKroku ? -krokPoprzedni / T(2) : T(0); }

  /// v(Czas()) [m/s] given sila [N], the force at Czas(): closes the half step of a second-order
  /// algorithm, v(t) = v(t - dt/2) + (F/m) dt/2; otherwise returns Predkosc().
  Wektor PredkoscWChwili(const Wektor& sila) const { return PredkoscSynchroniczna(sila / masa); }

  /// Kinetic energy at Czas(), m v(t)^2 / 2 [J], with v from PredkoscWChwili(sila).
  T EnergiaKinetyczna(const Wektor& sila) const {
    return masa * PredkoscWChwili(sila).squaredNorm() / T(2);
  }

  /// Places the point (a teleport): the next Verlet step starts afresh from (r, v).
  void UstawPolozenie(const Wektor& r) {
    if (!detail::WymagajSkonczonej("TPunktMaterialny::UstawPolozenie", "polozenie", r)) return;
    polozenie = r;
    Zresetuj();
  }

  /// Sets v(Czas()); the next Verlet step starts afresh from (r, v).
  void UstawPredkosc(const Wektor& v) {
    if (!detail::WymagajSkonczonej("TPunktMaterialny::UstawPredkosc", "predkosc", v)) return;
    predkosc = v;
    predkoscPolKroku = false;
    Zresetuj();
  }

 private:
  void Zresetuj() {
    historiaVerleta = false;
    przygotowanyKrok = T(0);
    poprzedniePolozenie = polozenie;
  }

  /// Velocity at the instant of the position, the starting point of first-order steps.
  Wektor PredkoscSynchroniczna(const Wektor& przyspieszenie) const {
    if (!predkoscPolKroku) return predkosc;
    Wektor v;
    calkowanie::PolKopniecie(predkosc, przyspieszenie, krokPoprzedni, v);
    return v;
  }

  // The article's Listing 2: one per algorithm, each a phase of steppers.hpp.
  void PrzygotujRuch_Euler(const Wektor& przyspieszenie, T krokCzasowy) {
    kroki::PierwszegoRzedu(Algorytm::Euler, polozenie, PredkoscSynchroniczna(przyspieszenie),
                           przyspieszenie, krokCzasowy, nastepnePolozenie, nastepnaPredkosc);
  }
  void PrzygotujRuch_EulerCromer(const Wektor& przyspieszenie, T krokCzasowy) {
    kroki::PierwszegoRzedu(Algorytm::EulerCromer, polozenie, PredkoscSynchroniczna(przyspieszenie),
                           przyspieszenie, krokCzasowy, nastepnePolozenie, nastepnaPredkosc);
  }
  void PrzygotujRuch_Verlet(const Wektor& przyspieszenie, T krokCzasowy) {
    OtworzKrok(Algorytm::Verlet, przyspieszenie, krokCzasowy);
  }
  void PrzygotujRuch_VelocityVerlet(const Wektor& przyspieszenie, T krokCzasowy) {
    OtworzKrok(Algorytm::VelocityVerlet, przyspieszenie, krokCzasowy);
  }
  /// The opening phase of a second-order step; its closing half kick waits for the next force.
  void OtworzKrok(Algorytm algorytm, const Wektor& przyspieszenie, T krokCzasowy) {
    const Wektor v = PredkoscSynchroniczna(przyspieszenie);
    Wektor schowek;
    const kroki::TStanKroku<Wektor> stan{
        polozenie, v, poprzedniePolozenie, nastepnePolozenie, nastepnaPredkosc, schowek};
    kroki::OtworzDrugiegoRzedu(
        algorytm, stan, przyspieszenie, przyspieszenie, krokCzasowy, krokPoprzedni, historiaVerleta,
        [](Wektor&, Wektor&) {}, [] {});
  }

  // The article's Listing 1.
  Wektor polozenie = Wektor::Zero();            ///< r [m].
  Wektor predkosc = Wektor::Zero();             ///< v [m/s] (instant: see the class comment).
  Wektor poprzedniePolozenie = Wektor::Zero();  ///< r at the previous step [m].
  Wektor nastepnePolozenie = Wektor::Zero();    ///< Prepared r [m].
  Wektor nastepnaPredkosc = Wektor::Zero();     ///< Prepared v [m/s].
  T masa = T(1);                                ///< m [kg].
  std::size_t numerKroku = 0;
  // Beyond the article: what a correct Verlet and honest instants need.
  T czas = T(0);              ///< [s].
  T krokPoprzedni = T(0);     ///< Last committed dt [s].
  T krokHistorii = T(0);      ///< dt of the step that made Verlet's last history [s].
  T przygotowanyKrok = T(0);  ///< dt of the prepared step, 0 when none [s].
  Algorytm przygotowanyAlgorytm = Algorytm::EulerCromer;
  bool predkoscPolKroku = false;  ///< predkosc is v(t - dt/2).
  bool historiaVerleta = false;   ///< poprzedniePolozenie comes from a Verlet step.
};

}  // namespace pointmass
