#pragma once
/// \file
/// TBilansEnergii: the energy ledger of a set of point masses. A damped, grabbed, bouncing jelly
/// cube does not conserve its mechanical energy, but it must account for it:
///
///   K + U + D - W = E0,
///
/// K the kinetic energy, U the potential (springs, gravity, anchors), D the energy taken by
/// dampers (spring dashpots, linear drag, contacts), W the work done on the set from outside (the
/// one-step external forces, the grab spring, the user force function, the pins moving along their
/// paths, edits accepted by UwzglednijZmiane). The difference of the two sides, Niedomkniecie(), is
/// the integrator's own error: it shrinks with dt at the algorithm's order (contact impacts, which
/// no fixed-step integrator resolves in time, make it first order). One number to watch.

#include <cmath>
#include <cstddef>
#include <optional>
#include <type_traits>
#include <vector>

#include "point_set.hpp"
#include "spring.hpp"
#include "types.hpp"

namespace pointmass {

/// The terms of the ledger at one instant, all in joules.
template <typename T>
struct TSkladnikiBilansu {
  T kinetyczna = T(0);             ///< K = sum m v^2 / 2 at the instant [J].
  T potencjalna = T(0);            ///< U = springs + gravity + anchors at the instant [J].
  T rozproszonaSprezyny = T(0);    ///< Taken by spring dashpots, int c ((v_b - v_a) . u)^2 dt [J].
  T rozproszonaOporem = T(0);      ///< Taken by linear drag, int gamma |v|^2 dt [J].
  T rozproszonaKontaktami = T(0);  ///< Taken by contact impulses and projections [J].
  T pracaZewnetrzna = T(0);        ///< Done by one-step external forces, sum F . dr [J].
  T pracaChwytu = T(0);            ///< Done by the grab spring (the mouse), int F . v dt [J].
  T pracaUzytkownika = T(0);       ///< Done by the user force function, int F . v dt [J].
  T pracaKinematyczna = T(0);      ///< Done by the pins on their paths [J].
  T pracaZmian = T(0);             ///< Jumps of K + U at edits accepted by UwzglednijZmiane [J].
  T energiaPoczatkowa = T(0);      ///< E0 = K + U when the ledger started [J].

  /// D: everything the dampers took [J].
  T Rozproszona() const { return rozproszonaSprezyny + rozproszonaOporem + rozproszonaKontaktami; }
  /// W: everything done on the set from outside [J].
  T Praca() const {
    return pracaZewnetrzna + pracaChwytu + pracaUzytkownika + pracaKinematyczna + pracaZmian;
  }
  /// K + U + D - W - E0 [J]: zero up to the integrator's error.
  T Niedomkniecie() const {
    return kinetyczna + potencjalna + Rozproszona() - Praca() - energiaPoczatkowa;
  }
};

/// The energy ledger of a TZbiorPunktowMaterialnych<T, D>. Create it on the set (it turns on the
/// set's record of contact jumps), then call Aktualizuj(zbior) after every committed step.
///
/// Instants. All four algorithms report r and v at one instant after each step, so K and U are
/// exact functions of the reported state, and every power below is evaluated on the reported
/// states at the ends of the step, t and t + dt.
///
/// Quadrature. Each power P(t) of a damper or an outside force is integrated over the step by the
/// trapezoid rule, int P dt ~ (P(t) + P(t + dt)) dt / 2: the only rule that uses just the two
/// states of one instant the step provides (the midpoint rule would need r(t + dt/2), which no
/// algorithm reports), second order (local error O(dt^3)) like Verlet and velocity Verlet, so the
/// quadrature never hides the integrator's error behind its own, and symmetric in time like them,
/// so it adds no drift of its own to a periodic power. Exceptions, each exact or second order:
///  - one-step external forces are constant over their step: their work is exactly F . dr, taken
///    by the set itself (PracaSilZewnetrznychKroku);
///  - a pinned point's velocity is its mean over the step, not a velocity of one instant, so the
///    work of the pins is dK_pinned - (F(t) + F(t + dt))/2 . dr (the trapezoid on the force times
///    the exact displacement), F the conservative forces (springs' elastic part, gravity, anchors)
///    on the pinned point: the energy the pins put into K + U. The other terms count only the free
///    points: a dashpot with a pinned end counts its power on the free end (negative while a
///    moving pin drags through it), and drag, grab or user force on a pinned point exchange energy
///    with the pin alone, never with K + U;
///  - contact resolution is instantaneous: the set records each jump (dr, dv), and the ledger books
///    -(dK + dU), with dU exact (springs, gravity, anchors at the positions before and after the
///    projection) and dK = m (|v|^2 - |v - dv|^2) / 2 exact for Euler and Euler-Cromer, second
///    order for the Verlets, whose contact acts on the half-step velocity.
/// The grab spring is an outside force (the mouse), not a potential: its power is evaluated at both
/// ends of the step with the target the step used, so moving the target every frame is exact.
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
  /// The type of the running sums: at least double.
  using Suma = std::conditional_t<(sizeof(T) < sizeof(double)), double, T>;

  /// Starts the ledger at the current state of zbior: E0 = K + U, every other term zero. Turns on
  /// the set's record of contact jumps (UstawZapisKontaktow), which costs a step nothing more
  /// unless a point touches a plane.
  explicit TBilansEnergii(Zbior& zbior) {
    zbior.UstawZapisKontaktow(true);
    Rozpocznij(zbior);
    skladniki_.energiaPoczatkowa = T(energiaMechaniczna_);
    energiaPoczatkowa_ = energiaMechaniczna_;
  }

  /// Books the step(s) committed since the last call. Call it after every WykonajRuch (or Krok);
  /// a call without a new step does nothing.
  void Aktualizuj(const Zbior& zbior) {
    const std::size_t krok = zbior.NumerKroku();
    if (krok == numerKroku_) return;
    if (krok != numerKroku_ + 1 || zbior.LiczbaPunktow() != liczbaPunktow_) ciagly_ = false;
    if (zbior.LiczbaPunktow() != liczbaPunktow_) {
      UwzglednijZmiane(zbior);  // the set was rebuilt: nothing to integrate over
      return;
    }
    const Suma dt = Suma(zbior.Czas()) - Suma(czas_);
    OznaczPrzypiete(zbior);

    // Grab at the start of the step, with the grab (target, k, c) that this step used.
    const Suma mocChwytuNaPoczatku = MocChwytu(zbior, polozenie_, predkosc_);
    const Moce teraz = ObliczMoce(zbior);
    rozproszonaSprezyny_ += (moce_.sprezyny + teraz.sprezyny) * dt / Suma(2);
    rozproszonaOporem_ += (moce_.opor + teraz.opor) * dt / Suma(2);
    pracaChwytu_ += (mocChwytuNaPoczatku + teraz.chwyt) * dt / Suma(2);
    pracaUzytkownika_ += (moce_.uzytkownika + teraz.uzytkownika) * dt / Suma(2);
    pracaZewnetrzna_ += Suma(zbior.PracaSilZewnetrznychKroku());
    rozproszonaKontaktami_ += EnergiaZabranaPrzezKontakty(zbior);
    pracaKinematyczna_ += PracaPrzypiec(zbior);  // leaves the force of the new state in sila_

    moce_ = teraz;
    Zapamietaj(zbior, false);
    numerKroku_ = krok;
    Odswiez();
  }

  /// Accepts an edit made between steps (a teleport, a new pin, a changed spring, drag or user
  /// force): the jump of K + U is booked as pracaZmian and the powers are taken afresh.
  void UwzglednijZmiane(const Zbior& zbior) {
    const Suma przed = energiaMechaniczna_;
    Rozpocznij(zbior);
    pracaZmian_ += energiaMechaniczna_ - przed;
    Odswiez();
  }

  /// The terms at the instant of the last Aktualizuj [J].
  const TSkladnikiBilansu<T>& Skladniki() const { return skladniki_; }
  /// K + U + D - W - E0 [J], from the running sums at full precision.
  T Niedomkniecie() const { return T(NiedomkniecieSumy()); }
  /// False when Aktualizuj missed a step (the ledger is then approximate).
  bool CzyCiagly() const { return ciagly_; }

 private:
  /// Rates [W] at one state: dissipated (>= 0 for springs and drag) and supplied (grab, user).
  struct Moce {
    Suma sprezyny = Suma(0), opor = Suma(0), chwyt = Suma(0), uzytkownika = Suma(0);
  };

  void Rozpocznij(const Zbior& zbior) {
    liczbaPunktow_ = zbior.LiczbaPunktow();
    numerKroku_ = zbior.NumerKroku();
    OznaczPrzypiete(zbior);
    moce_ = ObliczMoce(zbior);
    Zapamietaj(zbior, true);
    Odswiez();
  }

  void OznaczPrzypiete(const Zbior& zbior) {
    przypiety_.assign(zbior.LiczbaPunktow(), 0);
    przypiete_ = zbior.PunktyPrzypiete();
    for (std::size_t i : przypiete_) przypiety_[i] = 1;
  }

  /// State of the instant, kept for the next step's start.
  void Zapamietaj(const Zbior& zbior, bool policzSile) {
    polozenie_ = zbior.Polozenia();
    predkosc_ = zbior.Predkosci();
    czas_ = zbior.Czas();
    if (policzSile) SilyZachowawczePrzypietych(zbior, sila_);
    kinetyczna_ = Suma(zbior.EnergiaKinetyczna());
    potencjalna_ = Potencjalna(zbior);
    energiaMechaniczna_ = kinetyczna_ + potencjalna_;
  }

  static Suma Potencjalna(const Zbior& zbior) {
    return Suma(zbior.EnergiaPotencjalnaSprezyn()) + Suma(zbior.EnergiaPotencjalnaGrawitacji()) +
           Suma(zbior.EnergiaPotencjalnaKotwic());
  }

  /// Power of the grab force on its point, F . v with F = -k (r - cel) - c (v - v_cel) [W].
  Suma MocChwytu(const Zbior& zbior, const Macierz& r, const Macierz& v) const {
    const std::optional<TOpisChwytu<T, D>> chwyt = zbior.OpisChwytu();
    if (!chwyt || przypiety_[chwyt->indeks]) return Suma(0);
    const Wektor ri = r.col(chwyt->indeks), vi = v.col(chwyt->indeks);
    const Wektor sila = -chwyt->sztywnosc * (ri - chwyt->cel) -
                        chwyt->tlumienie * (vi - chwyt->predkoscCelu);
    return Suma(sila.dot(vi));
  }

  Moce ObliczMoce(const Zbior& zbior) const {
    Moce m;
    const Macierz& r = zbior.Polozenia();
    const Macierz& v = zbior.Predkosci();
    for (std::size_t s = 0; s < zbior.LiczbaSprezyn(); ++s) {
      const TOpisSprezyny<T> opis = zbior.Sprezyna(s);
      if (!(opis.material.tlumienie > T(0))) continue;
      const Wektor d = r.col(opis.b) - r.col(opis.a);
      const T dlugosc = d.norm();
      if (!(dlugosc > T(0))) continue;
      const Wektor os = d / dlugosc;
      // Dashpot force on a: c ((v_b - v_a) . u) u; on b the opposite. Power taken = -(F . v).
      const T sila = opis.material.tlumienie * (v.col(opis.b) - v.col(opis.a)).dot(os);
      if (!przypiety_[opis.a]) m.sprezyny -= Suma(sila * os.dot(v.col(opis.a)));
      if (!przypiety_[opis.b]) m.sprezyny += Suma(sila * os.dot(v.col(opis.b)));
    }
    const T gamma = zbior.OporLiniowy();
    const auto& uzytkownika = zbior.FunkcjaSilyUzytkownika();
    for (Eigen::Index i = 0; i < r.cols(); ++i) {
      if (przypiety_[std::size_t(i)]) continue;
      if (gamma > T(0)) m.opor += Suma(gamma * v.col(i).squaredNorm());
      if (uzytkownika) {
        const Wektor sila = uzytkownika(std::size_t(i), Wektor(r.col(i)), Wektor(v.col(i)),
                                        zbior.Czas());
        m.uzytkownika += Suma(sila.dot(v.col(i)));
      }
    }
    m.chwyt = MocChwytu(zbior, r, v);
    return m;
  }

  /// -(dK + dU) of the contact jumps of the last step, over the free points [J].
  Suma EnergiaZabranaPrzezKontakty(const Zbior& zbior) {
    const auto& skoki = zbior.SkokiKontaktow();
    if (skoki.empty()) return Suma(0);
    const Macierz& r = zbior.Polozenia();
    const Macierz& v = zbior.Predkosci();
    skok_.setZero(D, r.cols());
    dotknal_.assign(std::size_t(r.cols()), 0);
    Suma zmiana = Suma(0);
    for (const TSkokKontaktu<T, D>& s : skoki) {
      if (przypiety_[s.indeks]) continue;  // the pin overrode the contact
      const Eigen::Index i = Eigen::Index(s.indeks);
      dotknal_[s.indeks] = 1;
      skok_.col(i) += s.skokPolozenia;
      const Wektor przed = v.col(i) - s.skokPredkosci;
      zmiana += Suma(zbior.Masa(s.indeks)) *
                (Suma(v.col(i).squaredNorm()) - Suma(przed.squaredNorm())) / Suma(2);
      zmiana -= Suma(zbior.Masa(s.indeks) * zbior.Grawitacja().dot(s.skokPolozenia));
    }
    for (std::size_t s = 0; s < zbior.LiczbaSprezyn(); ++s) {
      const TOpisSprezyny<T> opis = zbior.Sprezyna(s);
      if (!dotknal_[opis.a] && !dotknal_[opis.b]) continue;
      const Wektor d = r.col(opis.b) - r.col(opis.a);
      const Wektor dPrzed = d - (skok_.col(Eigen::Index(opis.b)) - skok_.col(Eigen::Index(opis.a)));
      zmiana += Suma(EnergiaSprezyny(d, opis.material)) - Suma(EnergiaSprezyny(dPrzed, opis.material));
    }
    for (std::size_t k = 0; k < zbior.LiczbaKotwic(); ++k) {
      const TOpisKotwicy<T, D> kotwica = zbior.OpisKotwicy(k);
      if (!dotknal_[kotwica.indeks]) continue;
      const Wektor po = r.col(Eigen::Index(kotwica.indeks)) - kotwica.polozenie;
      const Wektor przed = po - skok_.col(Eigen::Index(kotwica.indeks));
      zmiana += Suma(kotwica.sztywnosc) *
                (Suma(po.squaredNorm()) - Suma(przed.squaredNorm())) / Suma(2);
    }
    return -zmiana;
  }

  /// Conservative forces (springs' elastic part, gravity, anchors) on every point, zero for
  /// points that are not pinned [N]: only pinned columns are filled.
  void SilyZachowawczePrzypietych(const Zbior& zbior, Macierz& sila) const {
    const Macierz& r = zbior.Polozenia();
    sila.setZero(D, r.cols());
    if (przypiete_.empty()) return;
    for (std::size_t i : przypiete_) sila.col(Eigen::Index(i)) = zbior.Masa(i) * zbior.Grawitacja();
    for (std::size_t s = 0; s < zbior.LiczbaSprezyn(); ++s) {
      const TOpisSprezyny<T> opis = zbior.Sprezyna(s);
      if (!przypiety_[opis.a] && !przypiety_[opis.b]) continue;
      const Wektor f = SilaSprezyny(Wektor(r.col(opis.b) - r.col(opis.a)), Wektor::Zero(),
                                    opis.material);
      if (przypiety_[opis.a]) sila.col(Eigen::Index(opis.a)) += f;
      if (przypiety_[opis.b]) sila.col(Eigen::Index(opis.b)) -= f;
    }
    for (std::size_t k = 0; k < zbior.LiczbaKotwic(); ++k) {
      const TOpisKotwicy<T, D> kotwica = zbior.OpisKotwicy(k);
      if (!przypiety_[kotwica.indeks]) continue;
      sila.col(Eigen::Index(kotwica.indeks)) -=
          kotwica.sztywnosc * (r.col(Eigen::Index(kotwica.indeks)) - kotwica.polozenie);
    }
  }

  /// Work of the pins over the last step: dK of the pinned points minus the work of the
  /// conservative forces on them, (F(t) + F(t + dt))/2 . dr [J]: the energy that the pins put
  /// into K + U. Non-conservative forces on a pinned point (its dashpot ends, drag, grab, user
  /// force) exchange energy with the pin only and appear in no term. Uses sila_ of the start and
  /// refreshes it.
  Suma PracaPrzypiec(const Zbior& zbior) {
    if (przypiete_.empty()) return Suma(0);
    const Macierz& r = zbior.Polozenia();
    const Macierz& v = zbior.Predkosci();
    SilyZachowawczePrzypietych(zbior, silaNowa_);
    Suma praca = Suma(0);
    if (sila_.cols() == r.cols()) {
      for (std::size_t i : przypiete_) {
        const Eigen::Index c = Eigen::Index(i);
        const Suma dK = Suma(zbior.Masa(i)) *
                        (Suma(v.col(c).squaredNorm()) - Suma(predkosc_.col(c).squaredNorm())) / Suma(2);
        const Wektor przesuniecie = r.col(c) - polozenie_.col(c);
        praca += dK - Suma((sila_.col(c) + silaNowa_.col(c)).dot(przesuniecie)) / Suma(2);
      }
    }
    sila_.swap(silaNowa_);
    return praca;
  }

  Suma NiedomkniecieSumy() const {
    return energiaMechaniczna_ + rozproszonaSprezyny_ + rozproszonaOporem_ + rozproszonaKontaktami_ -
           pracaZewnetrzna_ - pracaChwytu_ - pracaUzytkownika_ - pracaKinematyczna_ - pracaZmian_ -
           energiaPoczatkowa_;
  }

  void Odswiez() {
    skladniki_.kinetyczna = T(kinetyczna_);
    skladniki_.potencjalna = T(potencjalna_);
    skladniki_.rozproszonaSprezyny = T(rozproszonaSprezyny_);
    skladniki_.rozproszonaOporem = T(rozproszonaOporem_);
    skladniki_.rozproszonaKontaktami = T(rozproszonaKontaktami_);
    skladniki_.pracaZewnetrzna = T(pracaZewnetrzna_);
    skladniki_.pracaChwytu = T(pracaChwytu_);
    skladniki_.pracaUzytkownika = T(pracaUzytkownika_);
    skladniki_.pracaKinematyczna = T(pracaKinematyczna_);
    skladniki_.pracaZmian = T(pracaZmian_);
  }

  TSkladnikiBilansu<T> skladniki_;
  Suma energiaPoczatkowa_ = Suma(0), energiaMechaniczna_ = Suma(0);
  Suma kinetyczna_ = Suma(0), potencjalna_ = Suma(0);
  Suma rozproszonaSprezyny_ = Suma(0), rozproszonaOporem_ = Suma(0), rozproszonaKontaktami_ = Suma(0);
  Suma pracaZewnetrzna_ = Suma(0), pracaChwytu_ = Suma(0), pracaUzytkownika_ = Suma(0);
  Suma pracaKinematyczna_ = Suma(0), pracaZmian_ = Suma(0);
  Moce moce_;
  Macierz polozenie_, predkosc_, sila_, silaNowa_, skok_;
  T czas_ = T(0);
  std::size_t numerKroku_ = 0, liczbaPunktow_ = 0;
  std::vector<unsigned char> przypiety_, dotknal_;
  std::vector<std::size_t> przypiete_;
  bool ciagly_ = true;
};

}  // namespace pointmass
