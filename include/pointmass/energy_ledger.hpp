#pragma once
/// \file
/// TBilansEnergii: the energy ledger of a set of point masses. A damped, grabbed, bouncing jelly
/// cube does not conserve its mechanical energy, but it must account for it:
///
///   K + U + D - W = E0,
///
/// K the kinetic energy, U the potential (of the set's own forces: springs, gravity, anchors), D
/// the energy taken by dampers (each force's dissipated power, contacts), W the work done on the
/// set from outside (each force's supplied power: the grab spring, the user force; the one-step
/// external forces, the pins moving along their paths, edits accepted by UwzglednijZmiane). The
/// difference of the two sides, Niedomkniecie(), is the integrator's own error: it shrinks with
/// dt at the algorithm's order (contact impacts, which no fixed-step integrator resolves in time,
/// make it first order). One number to watch. Every registered force enters through its own Moc,
/// EnergiaPotencjalna and DodajSileZachowawcza (forces/force.hpp).

#include <array>
#include <cstddef>
#include <type_traits>
#include <vector>

#include "forces/forces.hpp"
#include "point_set.hpp"
#include "types.hpp"

namespace pointmass {

/// The terms of the ledger at one instant, all in joules.
template <typename T, int D = 3>
struct TSkladnikiBilansu {
  using Sily = TSilyZbioru<T, D>;
  T kinetyczna = T(0);   ///< K = sum m v^2 / 2 at the instant [J].
  T potencjalna = T(0);  ///< U of the set's own forces at the instant [J].
  std::array<T, Sily::kLiczba> rozproszonaSilami{};  ///< Dissipated by each registered force [J].
  std::array<T, Sily::kLiczba> pracaSil{};           ///< Supplied by each registered force [J].
  T rozproszonaKontaktami = T(0);  ///< Taken by contact impulses and projections [J].
  /// Taken by implicit Euler itself: a step's (dv^T M dv + dt^2 v+^T K v+) / 2 [J], its loss on
  /// the linearised system (docs/physics.md); 0 for the explicit algorithms.
  T rozproszonaNumerycznie = T(0);
  /// Taken by broken springs (tearing.hpp): the elastic energy each had when it broke [J].
  T zabranaZerwaniem = T(0);
  T pracaZewnetrzna = T(0);    ///< Done by one-step external forces, sum F . dr [J].
  T pracaKinematyczna = T(0);  ///< Done by the pins on their paths [J].
  T pracaZmian = T(0);         ///< Jumps of K + U at edits accepted by UwzglednijZmiane [J].
  T energiaPoczatkowa = T(0);  ///< E0 = K + U when the ledger started [J].

  /// Dissipated by force S, e.g. Rozproszona<TSprezyny>() for the dashpots [J].
  template <template <typename, int> class S>
  T Rozproszona() const {
    return rozproszonaSilami[Sily::template kIndeks<S<T, D>>];
  }
  /// Supplied by force S, e.g. Praca<TChwyt>() for the mouse [J].
  template <template <typename, int> class S>
  T Praca() const {
    return pracaSil[Sily::template kIndeks<S<T, D>>];
  }
  /// D: everything the dampers took, implicit Euler's own loss, and the broken springs' [J].
  T Rozproszona() const {
    return Suma(rozproszonaSilami) + rozproszonaKontaktami + rozproszonaNumerycznie +
           zabranaZerwaniem;
  }
  /// W: everything done on the set from outside [J].
  T Praca() const { return Suma(pracaSil) + pracaZewnetrzna + pracaKinematyczna + pracaZmian; }
  /// K + U + D - W - E0 [J]: zero up to the integrator's error.
  T Niedomkniecie() const {
    return kinetyczna + potencjalna + Rozproszona() - Praca() - energiaPoczatkowa;
  }

 private:
  static T Suma(const std::array<T, Sily::kLiczba>& a) {
    T s = T(0);
    for (T x : a) s += x;
    return s;
  }
};

/// The energy ledger of a TZbiorPunktowMaterialnych<T, D>. Create it on the set (it turns on the
/// set's record of contact jumps), then call Aktualizuj(zbior) after every committed step.
///
/// Instants. All four algorithms report r and v at one instant after each step, so K and U are
/// exact functions of the reported state, and every power is evaluated on the reported states at
/// the ends of the step, t and t + dt, with the forces that the step used (so that a grab target
/// moved every frame is booked exactly).
///
/// Quadrature. Each power P(t) of a force is integrated over the step by the trapezoid rule,
/// int P dt ~ (P(t) + P(t + dt)) dt / 2: the only rule that uses just the two states of one
/// instant the step provides, second order (local error O(dt^3)) like Verlet and velocity Verlet,
/// so the quadrature never hides the integrator's error behind its own, and symmetric in time like
/// them, so it adds no drift of its own to a periodic power. Exceptions, each exact or second
/// order:
///  - one-step external forces are constant over their step: their work is exactly F . dr, taken
///    by the set itself (PracaSilZewnetrznychKroku);
///  - a pinned point's velocity is its mean over the step, not a velocity of one instant, so the
///    work of the pins is dK_pinned - (F(t) + F(t + dt))/2 . dr (the trapezoid on the force times
///    the exact displacement), F the conservative forces on the pinned point: the energy the pins
///    put into K + U. The powers count only the free points: a dashpot with a pinned end counts
///    its power on the free end, and drag, grab or user force on a pinned point exchange energy
///    with the pin alone, never with K + U;
///  - a spring that breaks (tearing.hpp) acts over its last step and leaves at its end: its
///    dashpot's power and its pull on the pins enter that step's trapezoid, its elastic energy
///    at the end is booked as zabranaZerwaniem;
///  - contact resolution is instantaneous: the set records each jump (dr, dv), and the ledger books
///    -(dK + dU), with dU exact (U of the elements touching the moved points, before and after)
///    and dK = m (|v|^2 - |v - dv|^2) / 2 exact for Euler and Euler-Cromer, second order for the
///    Verlets, whose contact acts on the half-step velocity.
///
/// Precision: the sums are kept in double at least, so for float the ledger adds no rounding of
/// its own beyond the float state it reads.
///
/// Weak points: a force parameter changed between steps (drag, springs, the user force function),
/// a teleport or a new pin changes K + U without a step; call UwzglednijZmiane(zbior) after it,
/// or the jump shows in Niedomkniecie(). Steps that Aktualizuj did not see make the ledger
/// approximate: CzyCiagly() then returns false.
template <typename T, int D = 3>
class TBilansEnergii {
 public:
  using Zbior = TZbiorPunktowMaterialnych<T, D>;
  using Wektor = TWektor<T, D>;
  using Macierz = TMacierz<T, D>;
  using Sily = TSilyZbioru<T, D>;
  /// The type of the running sums: at least double.
  using Suma = detail::TSumaEnergii<T>;

  /// Starts the ledger at the current state of zbior: E0 = K + U, every other term zero. Turns on
  /// the set's record of contact jumps (UstawZapisKontaktow), which costs a step nothing more
  /// unless a point touches a collider.
  explicit TBilansEnergii(Zbior& zbior) {
    zbior.UstawZapisKontaktow(true);
    Rozpocznij(zbior);
    skladniki_.energiaPoczatkowa = T(energiaMechaniczna_);
    energiaPoczatkowa_ = energiaMechaniczna_;
  }

  /// Books the step(s) committed since the last call. Call it after every WykonajRuch (or Krok);
  /// a call without a new step does nothing.
  void Aktualizuj(const Zbior& zbior);

  /// Accepts an edit made between steps (a teleport, a new pin, a changed spring, drag or user
  /// force): the jump of K + U is booked as pracaZmian.
  void UwzglednijZmiane(const Zbior& zbior);

  /// The terms at the instant of the last Aktualizuj [J].
  const TSkladnikiBilansu<T, D>& Skladniki() const { return skladniki_; }
  /// K + U + D - W - E0 [J], from the running sums at full precision.
  T Niedomkniecie() const { return T(NiedomkniecieSumy()); }
  /// False when Aktualizuj missed a step (the ledger is then approximate).
  bool CzyCiagly() const { return ciagly_; }

 private:
  using Moce = std::array<TMoc<Suma>, Sily::kLiczba>;

  void Rozpocznij(const Zbior& zbior);

  void OznaczPrzypiete(const Zbior& zbior);
  TWyborPunktow Wolne() const { return {przypiety_.data(), true}; }

  /// State of the instant, kept for the next step's start.
  void Zapamietaj(const Zbior& zbior, bool policzSile);

  /// U of the set's own forces (not of the outside agents) over the chosen points' elements.
  static Suma Potencjalna(const Zbior& zbior, const TChwila<T, D>& c, TWyborPunktow wybor);

  Moce ObliczMoce(const Zbior& zbior, const TChwila<T, D>& c) const;

  /// Implicit Euler's own loss over the step from `poczatek`: on the linearised system
  /// E+ - E = -dt v+^T C v+ - (dv^T M dv + dt^2 v+^T K v+) / 2 exactly (docs/physics.md); the
  /// second term, over the free points, with K of the step's start [J].
  Suma StrataNiejawna(const Zbior& zbior, const TChwila<T, D>& poczatek, Suma dt);

  /// -(dK + dU) of the contact jumps of the last step, over the free points [J]. A point that
  /// touched several colliders has a record for each: their jumps add up.
  Suma EnergiaZabranaPrzezKontakty(const Zbior& zbior);

  /// Conservative forces (those of the set's own forces) on the pinned points [N]; the other
  /// columns are zero.
  void SilyZachowawczePrzypietych(const Zbior& zbior, const TChwila<T, D>& c, Macierz& sila) const;

  /// Work of the pins over the last step: dK of the pinned points minus the work of the
  /// conservative forces on them, (F(t) + F(t + dt))/2 . dr [J]: the energy that the pins put
  /// into K + U. Uses sila_ of the start and refreshes it.
  Suma PracaPrzypiec(const Zbior& zbior);

  /// The springs the last step broke (Zbior::Zerwane), in zerwane_: their dashpots' power at both
  /// ends of the step joins the springs', their energy at its end is booked.
  void Zerwane(const Zbior& zbior, const TChwila<T, D>& poczatek, const TChwila<T, D>& koniec,
               Moce& mocePoczatku, Moce& moceKonca);

  Suma NiedomkniecieSumy() const;

  void Odswiez();

  TSkladnikiBilansu<T, D> skladniki_;
  Suma energiaPoczatkowa_ = Suma(0), energiaMechaniczna_ = Suma(0);
  Suma kinetyczna_ = Suma(0), potencjalna_ = Suma(0);
  std::array<Suma, Sily::kLiczba> rozproszona_{}, praca_{};
  Suma rozproszonaKontaktami_ = Suma(0), pracaZewnetrzna_ = Suma(0);
  Suma rozproszonaNumerycznie_ = Suma(0), zabranaZerwaniem_ = Suma(0);
  Suma pracaKinematyczna_ = Suma(0), pracaZmian_ = Suma(0);
  Macierz polozenie_, predkosc_, sila_, silaNowa_, przed_, predkoscPrzed_, kv_, silaZerwanych_;
  TSprezyny<T, D> zerwane_;  ///< The springs the last step broke.
  T czas_ = T(0);
  std::size_t numerKroku_ = 0, liczbaPunktow_ = 0;
  std::vector<unsigned char> przypiety_, dotknal_;
  std::vector<std::size_t> przypiete_;
  bool ciagly_ = true;
};

// Defined out of the class body, so that a configuration declared extern (instances.hpp)
// compiles none of these.

template <typename T, int D>
void TBilansEnergii<T, D>::Aktualizuj(const Zbior& zbior) {
  const std::size_t krok = zbior.NumerKroku();
  if (krok == numerKroku_) return;
  if (krok != numerKroku_ + 1 || zbior.LiczbaPunktow() != liczbaPunktow_) ciagly_ = false;
  if (zbior.LiczbaPunktow() != liczbaPunktow_) {
    UwzglednijZmiane(zbior);  // the set was rebuilt: nothing to integrate over
    return;
  }
  const Suma dt = Suma(zbior.Czas()) - Suma(czas_);
  OznaczPrzypiete(zbior);
  const TChwila<T, D> poczatek{polozenie_, predkosc_, czas_, zbior.Masy()};
  const TChwila<T, D> koniec{zbior.Polozenia(), zbior.Predkosci(), zbior.Czas(), zbior.Masy()};
  Moce mocePoczatku = ObliczMoce(zbior, poczatek), moceKonca = ObliczMoce(zbior, koniec);
  Zerwane(zbior, poczatek, koniec, mocePoczatku, moceKonca);
  for (std::size_t k = 0; k < Sily::kLiczba; ++k) {
    rozproszona_[k] += (mocePoczatku[k].rozproszona + moceKonca[k].rozproszona) * dt / Suma(2);
    praca_[k] += (mocePoczatku[k].praca + moceKonca[k].praca) * dt / Suma(2);
  }
  pracaZewnetrzna_ += Suma(zbior.PracaSilZewnetrznychKroku());
  if (zbior.OstatniAlgorytm() == Algorytm::NiejawnyEuler)
    rozproszonaNumerycznie_ += StrataNiejawna(zbior, poczatek, dt);
  rozproszonaKontaktami_ += EnergiaZabranaPrzezKontakty(zbior);
  pracaKinematyczna_ += PracaPrzypiec(zbior);  // leaves the force of the new state in sila_
  Zapamietaj(zbior, false);
  numerKroku_ = krok;
  Odswiez();
}

template <typename T, int D>
void TBilansEnergii<T, D>::UwzglednijZmiane(const Zbior& zbior) {
  const Suma przed = energiaMechaniczna_;
  Rozpocznij(zbior);
  pracaZmian_ += energiaMechaniczna_ - przed;
  Odswiez();
}

template <typename T, int D>
void TBilansEnergii<T, D>::Rozpocznij(const Zbior& zbior) {
  liczbaPunktow_ = zbior.LiczbaPunktow();
  numerKroku_ = zbior.NumerKroku();
  OznaczPrzypiete(zbior);
  Zapamietaj(zbior, true);
  Odswiez();
}

template <typename T, int D>
void TBilansEnergii<T, D>::OznaczPrzypiete(const Zbior& zbior) {
  przypiety_.assign(zbior.LiczbaPunktow(), 0);
  przypiete_ = zbior.PunktyPrzypiete();
  for (std::size_t i : przypiete_) przypiety_[i] = 1;
}

template <typename T, int D>
void TBilansEnergii<T, D>::Zapamietaj(const Zbior& zbior, bool policzSile) {
  polozenie_ = zbior.Polozenia();
  predkosc_ = zbior.Predkosci();
  czas_ = zbior.Czas();
  const TChwila<T, D> teraz{polozenie_, predkosc_, czas_, zbior.Masy()};
  if (policzSile) SilyZachowawczePrzypietych(zbior, teraz, sila_);
  kinetyczna_ = Suma(zbior.EnergiaKinetyczna());
  potencjalna_ = Potencjalna(zbior, teraz, {});
  energiaMechaniczna_ = kinetyczna_ + potencjalna_;
}

template <typename T, int D>
auto TBilansEnergii<T, D>::Potencjalna(const Zbior& zbior, const TChwila<T, D>& c,
                                       TWyborPunktow wybor) -> Suma {
  Suma suma = Suma(0);
  zbior.Sily().DlaKazdej([&](const auto& s) {
    if (!s.zewnetrzna) suma += s.template EnergiaPotencjalna<Suma>(c, wybor);
  });
  return suma;
}

template <typename T, int D>
auto TBilansEnergii<T, D>::ObliczMoce(const Zbior& zbior, const TChwila<T, D>& c) const -> Moce {
  Moce moce;
  zbior.Sily().DlaKazdejZIndeksem([&](std::size_t k, const auto& s) {
    if (s.Aktywna()) moce[k] = s.template Moc<Suma>(c, Wolne());
  });
  return moce;
}

template <typename T, int D>
auto TBilansEnergii<T, D>::StrataNiejawna(const Zbior& zbior, const TChwila<T, D>& poczatek,
                                          Suma dt) -> Suma {
  const Macierz& v = zbior.Predkosci();
  kv_.setZero(D, v.cols());
  zbior.Sily().DlaKazdej([&](const auto& s) {
    if (s.Aktywna()) s.DodajIloczynSztywnosci(poczatek, v, kv_);
  });
  Suma strata = Suma(0);
  for (Eigen::Index i = 0; i < v.cols(); ++i) {
    if (przypiety_[std::size_t(i)]) continue;
    const Wektor dv = v.col(i) - predkosc_.col(i);
    strata += Suma(zbior.Masa(std::size_t(i))) * Suma(dv.squaredNorm()) +
              dt * dt * Suma(v.col(i).dot(kv_.col(i)));
  }
  return strata / Suma(2);
}

template <typename T, int D>
auto TBilansEnergii<T, D>::EnergiaZabranaPrzezKontakty(const Zbior& zbior) -> Suma {
  const auto& kontakty = zbior.Kontakty();
  if (kontakty.empty()) return Suma(0);
  const Macierz& v = zbior.Predkosci();
  przed_ = zbior.Polozenia();
  predkoscPrzed_ = v;
  dotknal_.assign(zbior.LiczbaPunktow(), 0);
  for (const TKontakt<T, D>& k : kontakty) {
    dotknal_[k.punkt] = 1;
    przed_.col(Eigen::Index(k.punkt)) -= k.skokPolozenia;
    predkoscPrzed_.col(Eigen::Index(k.punkt)) -= k.skokPredkosci;
  }
  Suma zmiana = Suma(0);
  for (Eigen::Index i = 0; i < v.cols(); ++i)
    if (dotknal_[std::size_t(i)])
      zmiana += Suma(zbior.Masa(std::size_t(i))) *
                (Suma(v.col(i).squaredNorm()) - Suma(predkoscPrzed_.col(i).squaredNorm())) /
                Suma(2);
  const TWyborPunktow dotkniete{dotknal_.data(), false};
  const TChwila<T, D> po{zbior.Polozenia(), v, zbior.Czas(), zbior.Masy()};
  const TChwila<T, D> przed{przed_, v, zbior.Czas(), zbior.Masy()};
  zmiana += Potencjalna(zbior, po, dotkniete) - Potencjalna(zbior, przed, dotkniete);
  // The contacts came before the breaks: a broken spring's energy changed with them.
  if (zerwane_.Aktywna())
    zmiana += zerwane_.template EnergiaPotencjalna<Suma>(po, dotkniete) -
              zerwane_.template EnergiaPotencjalna<Suma>(przed, dotkniete);
  return -zmiana;
}

template <typename T, int D>
void TBilansEnergii<T, D>::SilyZachowawczePrzypietych(const Zbior& zbior, const TChwila<T, D>& c,
                                                      Macierz& sila) const {
  sila.setZero(D, c.polozenie.cols());
  if (przypiete_.empty()) return;
  const TWyborPunktow przypiete{przypiety_.data(), false};
  zbior.Sily().DlaKazdej([&](const auto& s) {
    if (!s.zewnetrzna && s.Aktywna()) s.DodajSileZachowawcza(c, przypiete, sila);
  });
}

template <typename T, int D>
auto TBilansEnergii<T, D>::PracaPrzypiec(const Zbior& zbior) -> Suma {
  if (przypiete_.empty()) return Suma(0);
  const Macierz& r = zbior.Polozenia();
  const Macierz& v = zbior.Predkosci();
  const TChwila<T, D> koniec{r, v, zbior.Czas(), zbior.Masy()};
  SilyZachowawczePrzypietych(zbior, koniec, silaNowa_);
  if (zerwane_.Aktywna()) {
    silaZerwanych_.setZero(D, r.cols());
    zerwane_.DodajSileZachowawcza(koniec, {przypiety_.data(), false}, silaZerwanych_);
  }
  Suma praca = Suma(0);
  if (sila_.cols() == r.cols()) {
    for (std::size_t i : przypiete_) {
      const Eigen::Index c = Eigen::Index(i);
      const Suma dK = Suma(zbior.Masa(i)) *
                      (Suma(v.col(c).squaredNorm()) - Suma(predkosc_.col(c).squaredNorm())) /
                      Suma(2);
      const Wektor przesuniecie = r.col(c) - polozenie_.col(c);
      Wektor sila = sila_.col(c) + silaNowa_.col(c);
      if (zerwane_.Aktywna()) sila += silaZerwanych_.col(c);
      praca += dK - Suma(sila.dot(przesuniecie)) / Suma(2);
    }
  }
  sila_.swap(silaNowa_);
  return praca;
}

template <typename T, int D>
void TBilansEnergii<T, D>::Zerwane(const Zbior& zbior, const TChwila<T, D>& poczatek,
                                   const TChwila<T, D>& koniec, Moce& mocePoczatku,
                                   Moce& moceKonca) {
  zerwane_ = {};
  if (zbior.Zerwane().empty()) return;
  for (const TZerwanaSprezyna<T>& z : zbior.Zerwane())
    zerwane_.Dodaj(z.opis.a, z.opis.b, z.opis.material);
  constexpr std::size_t sprezyny = Sily::template kIndeks<TSprezyny<T, D>>;
  mocePoczatku[sprezyny].rozproszona += zerwane_.template Moc<Suma>(poczatek, Wolne()).rozproszona;
  moceKonca[sprezyny].rozproszona += zerwane_.template Moc<Suma>(koniec, Wolne()).rozproszona;
  zabranaZerwaniem_ += zerwane_.template EnergiaPotencjalna<Suma>(koniec, {});
}

template <typename T, int D>
auto TBilansEnergii<T, D>::NiedomkniecieSumy() const -> Suma {
  Suma suma = energiaMechaniczna_ + rozproszonaKontaktami_ + rozproszonaNumerycznie_ +
              zabranaZerwaniem_ - pracaZewnetrzna_ - pracaKinematyczna_ - pracaZmian_ -
              energiaPoczatkowa_;
  for (std::size_t k = 0; k < Sily::kLiczba; ++k) suma += rozproszona_[k] - praca_[k];
  return suma;
}

template <typename T, int D>
void TBilansEnergii<T, D>::Odswiez() {
  skladniki_.kinetyczna = T(kinetyczna_);
  skladniki_.potencjalna = T(potencjalna_);
  for (std::size_t k = 0; k < Sily::kLiczba; ++k) {
    skladniki_.rozproszonaSilami[k] = T(rozproszona_[k]);
    skladniki_.pracaSil[k] = T(praca_[k]);
  }
  skladniki_.rozproszonaKontaktami = T(rozproszonaKontaktami_);
  skladniki_.rozproszonaNumerycznie = T(rozproszonaNumerycznie_);
  skladniki_.zabranaZerwaniem = T(zabranaZerwaniem_);
  skladniki_.pracaZewnetrzna = T(pracaZewnetrzna_);
  skladniki_.pracaKinematyczna = T(pracaKinematyczna_);
  skladniki_.pracaZmian = T(pracaZmian_);
}

}  // namespace pointmass
