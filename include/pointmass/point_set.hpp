#pragma once
/// \file
/// TZbiorPunktowMaterialnych: a set of point masses joined by damped springs (the article's elastic
/// cube): what builds and steps it. Its state and queries are TStanZbioru (set_state.hpp), its
/// forces the registered ones (forces/forces.hpp), its step the one of steppers.hpp, evaluated by
/// its sweep (detail/sweep.hpp); docs/architecture.md follows one step through the layers.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "algorithm.hpp"
#include "colliders/collider.hpp"
#include "forces/forces.hpp"
#include "job_system.hpp"
#include "pins.hpp"
#include "set_state.hpp"
#include "steppers.hpp"
#include "types.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "detail/set_points.hpp"
#include "detail/snapshot.hpp"
#include "detail/validation.hpp"

namespace pointmass {

/// A set of point masses (the article's TZbiorPunktowMaterialnych<T>) in D dimensions.
///
/// Forces: those of forces/forces.hpp (gravity, drag, anchors, damped springs, the grab spring of
/// the article's mouse, a user force), plus one-step external forces. Pinned points follow a fixed
/// position or a path (pins.hpp). Colliders (colliders/collider.hpp: planes, spheres, capsules,
/// boxes, static or moving) resolve contact with restitution and friction.
///
/// Instants. After every WykonajRuch(), positions, velocities and time belong to one instant for
/// all four algorithms, so energies and momenta are always of one instant.
template <typename T, int D = 3>
class TZbiorPunktowMaterialnych : public TStanZbioru<T, D> {
  using Stan = TStanZbioru<T, D>;
  using Stan::ciala_, Stan::zderzeniaPunktow_, Stan::siatka_;
  using Stan::krokHistorii_;
  using Stan::nieskonczonyPrzygotowany_, Stan::ponadGranicaPrzygotowany_, Stan::granicaPredkosci_;
  using Stan::numerKroku_, Stan::liczbaKontaktow_, Stan::przygotowanyAlgorytm_;
  using Stan::ostatniAlgorytm_, Stan::silaAktualna_, Stan::historiaVerleta_, Stan::przygotowany_;
  using Stan::P, Stan::punkty_, Stan::sily_, Stan::zewnetrzna_, Stan::przypiecia_, Stan::zderzacze_,
      Stan::promienie_;
  using Stan::pracaZewnetrznaKroku_, Stan::zapisKontaktow_, Stan::kontakty_,
      Stan::kontaktyPrzygotowane_, Stan::liczbaKontaktowPrzygotowana_, Stan::obslugaKontaktow_;
  using Stan::przemiatanie_, Stan::czas_, Stan::krokPoprzedni_, Stan::przygotowanyKrok_;
  using Stan::przyrostAktualny_, Stan::ustawieniaNiejawne_, Stan::niejawny_;
  using Stan::raportPrzygotowany_, Stan::niejawnyKontakt_;
  using Stan::rozrywanie_, Stan::zrywane_, Stan::zerwane_;
  using Stan::Sprezyny, Stan::Teraz, Stan::Wolny, Stan::wKroku_, Stan::status_;

 public:
  using typename Stan::Wektor, typename Stan::Macierz, typename Stan::SilaUzytkownika,
      typename Stan::ObslugaKontaktow;
  using Sciezka = typename TPrzypiecia<T, D>::Sciezka;
  using Stan::LiczbaPunktow, Stan::LiczbaSprezyn, Stan::Sila, Stan::OpisChwytu, Stan::Cialo;
  /// Returned by DodajPunkt and DodajSprezyne when the call was rejected (only possible when a
  /// -fno-exceptions handler returns).
  static constexpr std::size_t NiepoprawnyIndeks = (std::numeric_limits<std::size_t>::max)();
  /// The most points, and springs, a set holds: the spring layout indexes both in 32 bits.
  static constexpr std::size_t NajwiecejElementow = (std::numeric_limits<std::uint32_t>::max)();

  // ---- Building: each call is checked, and a rejected one changes nothing ---------------------

  /// Adds a point of masa [kg] > 0 at polozenie [m] moving at predkosc [m/s]; returns its index.
  /// O(1) amortised: the point waits aside until a read of the whole set (Polozenia(), a step,
  /// UlozSprezyny, ...) merges every point waiting, in O(N) once; reading or editing one point,
  /// pinning it and joining it by springs do not merge (detail/set_points.hpp).
  std::size_t DodajPunkt(T masa, const Wektor& polozenie, const Wektor& predkosc = Wektor::Zero());
  /// Adds many points: masy [kg] > 0, one column of polozenia [m] and of predkosci [m/s] each.
  /// All or none are added, also when memory runs out; returns the index of the first.
  std::size_t DodajPunkty(const TWiersz<T>& masy, const Macierz& polozenia,
                          const Macierz& predkosci);

  /// Joins points a and b with a damped spring whose rest length is their current distance.
  std::size_t DodajSprezyne(std::size_t a, std::size_t b, T sztywnosc, T tlumienie);

  /// Joins a and b with a damped spring: sztywnosc k [N/m] >= 0, tlumienie c [N s/m] >= 0,
  /// dlugoscSwobodna L [m] >= 0. Returns the spring's index.
  std::size_t DodajSprezyne(std::size_t a, std::size_t b, T sztywnosc, T tlumienie,
                            T dlugoscSwobodna);

  // ---- Topology at run time: removal and tearing ---------------------------------------------

  /// Removes spring s (a rope cut by a sword). The springs after it keep their order and move
  /// down one index (s + 1 becomes s, ...); points keep theirs. Its force leaves a kept F(t)
  /// (the velocity Verlets'), so the next step still evaluates the forces once. O(springs).
  void UsunSprezyne(std::size_t s);
  /// Removes point indeks and every spring on it (UsunPunkty).
  void UsunPunkt(std::size_t indeks) { UsunPunkty({indeks}); }
  /// Removes the points `indeksy` lists (any order; a repeat counts once), every spring on them,
  /// their pins, anchors, one-step forces, radii and bodies, and the grab if it held one. The
  /// points and springs that stay keep their order: each moves down by the number removed before
  /// it (old index i becomes i minus the removed indices below i). Contacts and Zerwane() of the
  /// last step are cleared (they name old indices). A user force (UstawSileUzytkownika) is called
  /// with the new indices from now on. All or nothing, also when memory runs out; O(points +
  /// springs). The energy ledger books what leaves with them as an edit (UwzglednijZmiane).
  void UsunPunkty(const std::vector<std::size_t>& indeksy);
  /// Springs break when stretched or pulled beyond `rozrywanie`'s limits (tearing.hpp): at the
  /// end of each step, the prepared state is checked (one pass over the springs, only while a
  /// limit is finite) and the springs beyond a limit are removed as the step commits, as
  /// UsunSprezyne would, listed in Zerwane(). A rejected setting changes nothing.
  void UstawRozrywanie(const TRozrywanie<T>& rozrywanie);

  /// Replaces a registered force (forces/forces.hpp) after checking it, e.g. after
  /// TOporLiniowy<double> opor; opor.wspolczynnik = 0.1; zbior.UstawSile(opor). A rejected force
  /// changes nothing. Springs are added with DodajSprezyne.
  template <template <typename, int> class S>
  void UstawSile(S<T, D> sila) {
    UstawSileZ("TZbiorPunktowMaterialnych::UstawSile", std::move(sila));
  }
  /// Uniform gravitational acceleration g [m/s^2], eq. (4): F = m g on every point. Default 0.
  void UstawGrawitacje(const Wektor& grawitacja);
  /// Linear drag coefficient gamma [N s/m] >= 0: F = -gamma v on every point. Default 0.
  void UstawOporLiniowy(T gamma);
  /// The article's harmonic force, eq. (5), towards an anchor: F = -k (r_i - r0) [N].
  void DodajKotwice(std::size_t indeks, T sztywnosc, const Wektor& polozenieKotwicy);
  /// A force F(i, r, v, t) [N] added on every point at every force evaluation; an empty function
  /// removes it. It must return finite values.
  void UstawSileUzytkownika(SilaUzytkownika sila);
  /// The article's mouse: joins point indeks to a target through a strongly damped zero-length
  /// spring, F = -k (r_i - cel) - c (v_i - v_cel) [N]. One grab at a time; a new one replaces it.
  void ChwycPunkt(std::size_t indeks, const Wektor& cel, T sztywnosc, T tlumienie);
  /// Moves the grab target to cel [m], moving at predkoscCelu [m/s] (damping is relative to it).
  void PrzesunCelChwytu(const Wektor& cel, const Wektor& predkoscCelu = Wektor::Zero());
  /// Releases the grabbed point (nothing happens when none is grabbed).
  void PuscPunkt() { UstawSileZ("TZbiorPunktowMaterialnych::PuscPunkt", TChwyt<T, D>{}); }
  /// Adds sila [N] to point indeks for the next step only (constant over it), then it is cleared.
  void DodajSileZewnetrzna(std::size_t indeks, const Wektor& sila);

  /// Pins point indeks where it is: it no longer moves, whatever the forces.
  void PrzypnijPunkt(std::size_t indeks) { Przypnij(indeks, Sciezka{}); }
  /// Moves point indeks kinematically along sciezka(t) [m] from now on (a hand, a hook).
  void PrzypnijPunkt(std::size_t indeks, Sciezka sciezka);
  /// Frees a pinned point (nothing happens when it is not pinned).
  void OdepnijPunkt(std::size_t indeks);
  /// Adds a collider (colliders/collider.hpp), e.g. DodajZderzacz({TKula<double>{srodek, 0.5}});
  /// a plane's normal is normalised here. Returns its index (Zderzacze()).
  std::size_t DodajZderzacz(const TZderzacz<T, D>& zderzacz);
  /// Replaces collider indeks: a game moves a kinematic one (its shape, velocity or surface)
  /// between steps. The points it now overlaps are pushed out at the next step.
  void UstawZderzacz(std::size_t indeks, const TZderzacz<T, D>& zderzacz);
  /// Calls obsluga(Kontakty()) after each committed step that had contacts (which it records,
  /// as UstawZapisKontaktow(true) does): a game's sounds, damage, particles. During the call the
  /// set can be read, not changed; a throw leaves the step committed and reaches the caller of
  /// WykonajRuch. An empty function removes it.
  void UstawObslugeKontaktow(ObslugaKontaktow obsluga);
  /// Turns collisions between points on or off and sets their restitution and friction
  /// (point_collisions.hpp). Only points with a radius collide.
  void UstawZderzeniaPunktow(const TZderzeniaPunktow<T>& zderzenia);
  /// Puts point indeks in body `cialo` (0 by default): with TZderzeniaPunktow::wCiele off, points
  /// collide only with other bodies' (two jelly cubes, not each cube with itself).
  void UstawCialo(std::size_t indeks, std::uint32_t cialo);
  /// Gives point indeks a radius [m] >= 0 for contact: its sphere, not its centre, touches the
  /// colliders. 0 by default.
  void UstawPromien(std::size_t indeks, T promien);
  /// Teleports point indeks to polozenie [m]; Verlet restarts from (r, v) at the next step. A
  /// force the set keeps (the velocity Verlets' F(t)) is brought up to date at the cost of the
  /// point's own forces and springs, so the next step still evaluates the forces once.
  /// A point pinned where it is (PrzypnijPunkt(i)) is not teleported: its pin moves to polozenie,
  /// and the next step takes the point there with the velocity that does it, (r' - r) / dt, as a
  /// kinematic target a game sets each frame. A point on a path is rejected: its path moves it.
  void UstawPolozenie(std::size_t indeks, const Wektor& polozenie);
  /// Sets the velocity [m/s] of point indeks at the current instant (the kept force as above).
  /// Rejected for a pinned point: its pin sets its velocity.
  void UstawPredkosc(std::size_t indeks, const Wektor& predkosc);
  /// Sets every position [m] at once, a column a point (the next step evaluates F afresh).
  void UstawPolozenia(const Macierz& polozenia);
  /// Sets every velocity [m/s] at once, a column a point.
  void UstawPredkosci(const Macierz& predkosci);

  // ---- Stepping ------------------------------------------------------------------------------

  /// Computes the next state of every point from one consistent current state (all forces first),
  /// over krokCzasowy [s] > 0. The current state is unchanged until WykonajRuch(). Returns
  /// whether a motion was prepared (false only when a -fno-exceptions handler returns).
  bool PrzygotujRuch(T krokCzasowy, Algorytm algorytm);
  /// The same with the algorithm known at compile time, PrzygotujRuch<Algorytm::Verlet>(dt): a TU
  /// that steps only explicit algorithms this way does not compile implicit Euler's solver (about
  /// 28 % of a TU that steps a set: docs/compile_time.md). The same bits as PrzygotujRuch(dt, A).
  template <Algorytm A>
  bool PrzygotujRuch(T krokCzasowy);

  /// Commits the prepared state of every point. Rejected when nothing is prepared, or when the
  /// set was changed after PrzygotujRuch.
  void WykonajRuch();

  /// The settings of implicit Euler's linear solve (implicit_euler.hpp); rejected ones change
  /// nothing.
  void UstawNiejawnyEuler(const TUstawieniaNiejawnegoEulera<T>& ustawienia);

  /// Forgets what Status() reports.
  void ZerujStatus();
  /// Points faster than vmax [m/s] > 0 are reported in Status() (infinity: none, the default).
  void UstawGranicePredkosci(T vmax);

  // ---- Snapshots: the whole state to bytes and back (docs/snapshots.md) -----------------------

  /// The state as a versioned, checksummed byte buffer: points, springs and materials, every
  /// force's settings, pins, planes, one-step forces, Verlet's history and the cached force, step
  /// counter, time, status. Not in it: code (a user force, paths, a wind field), the thread
  /// count, a prepared step.
  std::vector<std::uint8_t> ZapiszStan() const { return Migawka::Zapisz(*this); }
  /// Replaces the state by a ZapiszStan buffer of a set of the same T and D; the user's functions
  /// and paths stay this set's (a pin that followed a path needs this set's path on that point).
  /// Stepping on from it gives the same bits as the saved set would. A truncated, corrupted,
  /// wrong-version or invalid buffer is rejected, naming what is wrong, and changes nothing;
  /// returns whether the state was restored (false only when a -fno-exceptions handler returns).
  bool PrzywrocStan(const std::vector<std::uint8_t>& bajty);
  bool PrzywrocStan(const std::uint8_t* dane, std::size_t rozmiar);

  /// PrzygotujRuch then WykonajRuch.
  void Krok(T krokCzasowy, Algorytm algorytm);
  /// PrzygotujRuch<A> then WykonajRuch: Krok<Algorytm::VelocityVerlet>(dt).
  template <Algorytm A>
  void Krok(T krokCzasowy) {
    if (PrzygotujRuch<A>(krokCzasowy)) WykonajRuch();
  }

  /// Builds the sweep's spring layout and merges the points added one by one into the set's
  /// columns now (otherwise the first step or read after springs or points were added does): a
  /// game can pay for it while loading a level rather than in its first frame.
  void UlozSprezyny();
  /// Room for `punkty` points and `sprezyny` springs in all: adding up to that many allocates
  /// nothing until the points are merged (UlozSprezyny, the first step or read). Building is
  /// linear without it too (the room grows geometrically); this saves the regrowth.
  void Rezerwuj(std::size_t punkty, std::size_t sprezyny);

  /// Opt-in parallel stepping on liczba threads in all (1, the default: the caller's thread only;
  /// at most 64). The result is bit-identical for every thread count (detail/spring_sweep.hpp).
  /// Sets whose forces call the user's code and small sets (detail/partition.hpp) step on the
  /// caller's thread. Starts or stops the threads here, never during a step.
  void UstawLiczbeWatkow(std::size_t liczba);
  /// Hands the parallel sweeps to the engine's job system (job_system.hpp) in place of the
  /// built-in pool, whose threads stop; wykonaj null: back to the caller's thread.
  /// liczbaCzesci in [1, 64]. UstawLiczbeWatkow replaces it again. The same rules as the pool's
  /// hold (small sets and user forces on the caller's thread), and the same bits result.
  void UstawWykonawceZadan(const TWykonawcaZadan& wykonawca);
  /// Evaluates every force with the plain reference loop (detail/reference_sweep.hpp): several
  /// times slower, equal to rounding; a debugging aid. On by default when POINTMASS_REFERENCE_SWEEP
  /// is defined.
  void UstawPrzemiatanieReferencyjne(bool referencyjne);

 private:
  /// Unlocks the set (wKroku_) when a step or an edit that calls the user ends, also by a throw.
  struct Odblokuj {
    bool& wKroku;
    ~Odblokuj() { wKroku = false; }
  };
  using Migawka = detail::TMigawka<TZbiorPunktowMaterialnych>;
  using Punkty = detail::TPunktyZbioru<T, D>;
  friend Migawka;

  template <typename S>
  void UstawSileZ(const char* gdzie, S sila) {
    static_assert(!std::is_same_v<S, TSprezyny<T, D>>, "add springs with DodajSprezyne");
    if (!Wolny(gdzie) || !sila.Sprawdz(gdzie, LiczbaPunktow())) return;
    sily_.template Pobierz<S>() = std::move(sila);
    Zmieniono();
  }

  /// Appends points (masy: k entries, polozenia and predkosci: D x k expressions). All or
  /// nothing; O(k) amortised: the columns merge them at their next read (set_points.hpp).
  template <typename Masy, typename R, typename V>
  std::size_t DodajPunktyZ(const char* gdzie, const Masy& masy, const R& polozenia,
                           const V& predkosci) {
    if (!Wolny(gdzie)) return NiepoprawnyIndeks;
    if (polozenia.cols() != masy.size() || predkosci.cols() != masy.size()) {
      detail::Odrzucono(gdzie, "polozenia.cols(), predkosci.cols()",
                        polozenia.cols() + predkosci.cols(), "must both equal masy.size()");
      return NiepoprawnyIndeks;
    }
    for (Eigen::Index i = 0; i < masy.size(); ++i)
      if (!detail::WymagajMasy(gdzie, "masa", masy(i))) return NiepoprawnyIndeks;
    if (!detail::WymagajSkonczonej(gdzie, "polozenie", polozenia) ||
        !detail::WymagajSkonczonej(gdzie, "predkosc", predkosci))
      return NiepoprawnyIndeks;
    const std::size_t n = LiczbaPunktow(), k = std::size_t(masy.size());
    if (!detail::WymagajPrzedzialu(gdzie, "LiczbaPunktow() + masy.size()", double(n + k), 0.0,
                                   double(NajwiecejElementow)))
      return NiepoprawnyIndeks;
    // All or nothing: what allocates first, each with the strong guarantee. The one-step forces
    // grow with the columns, when they merge (P()).
    przemiatanie_.Rezerwuj(LiczbaSprezyn(), n + k, Sprezyny().Materialy().size());
    punkty_.Rezerwuj(n + k);
    przypiecia_.ZmienLiczbePunktow(n + k);
    punkty_.Dodaj(masy, polozenia, predkosci);
    przemiatanie_.Zmieniono();
    Zmieniono();
    return n;
  }

  /// What kroki::PrzygotujKrok drives (steppers.hpp describes each member).
  struct UkladKroku {
    TZbiorPunktowMaterialnych& z;
    kroki::TStanKroku<Macierz> Stan() {
      return {z.P().polozenie,         z.P().predkosc,         z.P().poprzedniePolozenie,
              z.P().nastepnePolozenie, z.P().nastepnaPredkosc, z.P().predkoscPrzewidywana};
    }
    T KrokPoprzedni() const { return z.krokPoprzedni_; }
    bool HistoriaVerleta() const { return z.historiaVerleta_; }
    template <typename Dalej>
    void PrzyspieszeniaTeraz(Dalej&& dalej) {
      // Into nastepnaSila: a discarded first-order step leaves the Verlets' F(t) untouched.
      // Each block checked while in cache, on its thread: a pass over the whole state after
      // the sweep was serial (on two threads it took a 10^5-point cube's gain from 1.96x to
      // 1.24x, reading the other core's half). SprawdzPoKinematyceIKontaktach completes it.
      z.przemiatanie_.Oblicz(z.sily_, z.Teraz(), z.P().nastepnaSila,
                             [&](Eigen::Index q0, Eigen::Index n) {
                               z.PrzyspieszenieBloku(z.P().nastepnaSila, q0, n, dalej);
                               z.SprawdzBlok(q0, n);
                             });
    }
    void PrzygotujPrzyspieszenieTeraz() {
      if (!z.silaAktualna_) {
        z.przemiatanie_.Oblicz(z.sily_, z.Teraz(), z.P().sila, [](Eigen::Index, Eigen::Index) {});
        z.silaAktualna_ = true;
      }
      if (z.zewnetrzna_.Aktywna()) z.P().silaKroku = z.P().sila + z.zewnetrzna_.Sily();
    }
    auto PrzyspieszenieTeraz() const {
      return z.Przyspieszenie(z.zewnetrzna_.Aktywna() ? z.P().silaKroku : z.P().sila);
    }
    auto PrzyspieszenieStanuTeraz() const { return z.Przyspieszenie(z.P().sila); }
    void DodajDryfZewnetrzny(Macierz& r, Macierz& v, T dt) const {
      if (!z.zewnetrzna_.Aktywna()) return;
      r += z.Przyspieszenie(z.zewnetrzna_.Sily()) * (dt * dt / T(2));
      v += z.Przyspieszenie(z.zewnetrzna_.Sily()) * (dt / T(2));
    }
    template <typename Dalej>
    void PrzyspieszeniaPotem(const Macierz& r, const Macierz& v, T dt, Dalej&& dalej) {
      const TChwila<T, D> potem{r, v, z.czas_ + dt, z.P().masa};
      z.przemiatanie_.Oblicz(z.sily_, potem, z.P().nastepnaSila,
                             [&](Eigen::Index q0, Eigen::Index n) {
                               z.PrzyspieszenieBloku(z.P().nastepnaSila, q0, n, dalej);
                               z.SprawdzBlok(q0, n);
                             });
    }
    void Kinematyka(T dt) {
      z.przypiecia_.UstawNastepne(z.czas_ + dt, dt, z.P().polozenie, z.P().nastepnePolozenie,
                                  z.P().nastepnaPredkosc);
    }
    void PredkosciKinematyczne(Macierz& v, T dt) {
      z.przypiecia_.UstawPredkosci(dt, z.P().polozenie, z.P().nastepnePolozenie, v);
    }
    void KrokNiejawny(T dt) {
      z.przemiatanie_.Oblicz(z.sily_, z.Teraz(), z.P().nastepnaSila,
                             [](Eigen::Index, Eigen::Index) {});
      z.raportPrzygotowany_ = z.niejawny_.Rozwiaz(
          z.sily_, z.przemiatanie_.UkladIloczynow(), z.przemiatanie_.NumeracjaIloczynow(),
          z.Teraz(), z.P().odwrotnaMasa, SilaKroku(), z.P().nastepnaPredkosc,
          z.P().przyrostPredkosci, z.zderzacze_, z.promienie_, dt, z.ustawieniaNiejawne_);
      Przesun(dt);
      // Newton iterations while the iterate would gain energy; one: Baraff and Witkin's step.
      const std::size_t newtona = z.ustawieniaNiejawne_.iteracjeNewtona;
      for (std::size_t k = 1; newtona > 1; ++k) {
        const TChwila<T, D> potem{z.P().nastepnePolozenie, z.P().nastepnaPredkosc, z.czas_ + dt,
                                  z.P().masa};
        z.przemiatanie_.Oblicz(z.sily_, potem, z.P().nastepnaSila,
                               [](Eigen::Index, Eigen::Index) {});
        if (z.KrokBezZyskuEnergii(potem, SilaKroku(), dt)) break;
        if (k == newtona) {
          z.raportPrzygotowany_.zbiezny = false;
          break;
        }
        const TRaportNiejawny raport = z.niejawny_.Popraw(
            z.sily_, z.przemiatanie_.UkladIloczynow(), z.przemiatanie_.NumeracjaIloczynow(),
            z.Teraz(), potem, SilaKroku(), z.zderzacze_, z.promienie_, dt, z.ustawieniaNiejawne_);
        z.raportPrzygotowany_.iteracje += raport.iteracje;
        z.raportPrzygotowany_.residuum = raport.residuum;
        z.raportPrzygotowany_.zbiezny = z.raportPrzygotowany_.zbiezny && raport.zbiezny;
        Przesun(dt);
      }
      z.niejawnyKontakt_ = true;
    }
    /// nastepnaSila plus this step's one-step forces.
    const Macierz& SilaKroku() {
      if (!z.zewnetrzna_.Aktywna()) return z.P().nastepnaSila;
      z.P().silaKroku = z.P().nastepnaSila + z.zewnetrzna_.Sily();
      return z.P().silaKroku;
    }
    /// The free points' r(t + dt) and v(t + dt) from the solved dv.
    void Przesun(T dt) {
      const Macierz& dv = z.niejawny_.Przyrost();
      for (Eigen::Index i = 0; i < dv.cols(); ++i) {
        if (!(z.P().odwrotnaMasa(i) > T(0))) continue;
        auto rN = z.P().nastepnePolozenie.col(i);
        auto vN = z.P().nastepnaPredkosc.col(i);
        calkowanie::NiejawnyEuler(z.P().polozenie.col(i), z.P().predkosc.col(i), dv.col(i), dt, rN,
                                  vN);
      }
    }
    void Kontakty(T dt) {
      std::vector<TKontakt<T, D>>* zapis =
          z.zapisKontaktow_ || z.obslugaKontaktow_ ? &z.kontaktyPrzygotowane_ : nullptr;
      if (zapis) zapis->clear();
      std::fill(z.P().kontakt.begin(), z.P().kontakt.end(), 0);
      // The colliders bounce what arrives at them; then each pass of collisions between points
      // is followed by the colliders on the points it moved: no point is left inside one.
      const bool punkty = z.zderzeniaPunktow_.wlaczone;
      z.liczbaKontaktowPrzygotowana_ = RozwiazKontakty(
          z.zderzacze_, z.promienie_, z.przypiecia_.Maska(), z.P().masa, dt,
          z.P().nastepnePolozenie, z.P().nastepnaPredkosc, z.P().kontakt, zapis,
          punkty ? z.siatka_.Bliskie() : nullptr, detail::TSiatkaZderzen<T, D>::kBliskie);
      if (punkty)
        z.liczbaKontaktowPrzygotowana_ += z.ZderzeniaPunktowKroku(dt, zapis);
      else
        z.siatka_.BezZderzen();
      if (z.niejawnyKontakt_) {
        z.niejawnyKontakt_ = false;
        const std::size_t przedNiejawnymi = zapis ? zapis->size() : 0;
        z.liczbaKontaktowPrzygotowana_ += z.niejawny_.Kontakty(
            z.zderzacze_, z.P().masa, z.P().nastepnaPredkosc, z.P().kontakt, zapis);
        if (zapis) ScalKontakty(*zapis, przedNiejawnymi);
      }
    }
  };

  /// The broadphase of point-point collisions on the prepared state, skipping the ends of each
  /// spring, and one body's points when they do not collide.
  void ZnajdzZderzeniaPunktow();
  /// The relaxation passes of point-point collisions (TZderzeniaPunktow::iteracje), each followed
  /// by the colliders (without bounce, speculative within a fifth of the radius) on the points it
  /// moved, those near the point (TSiatkaZderzen::Wybor), until one moves nothing; then the pairs'
  /// records, and the colliders' of several passes added up into one a point and collider. Returns
  /// the points newly marked.
  std::size_t ZderzeniaPunktowKroku(T dt, std::vector<TKontakt<T, D>>* zapis);
  /// Orders the records by point and collider and adds up those of one pair (the first pass's
  /// and the ones appended from `od`: later passes', implicit Euler's) into one. std::sort
  /// allocates nothing.
  static void ScalKontakty(std::vector<TKontakt<T, D>>& zapis, std::size_t od);

  /// a = F / m as an unevaluated expression, fused into the formula's loop.
  auto Przyspieszenie(const Macierz& sila) const {
    return (sila.array().rowwise() * P().odwrotnaMasa).matrix();
  }
  /// a = (F + this step's external forces) / m on block [q0, q0 + n), handed to dalej(q0, n, a).
  template <typename Dalej>
  void PrzyspieszenieBloku(const Macierz& sila, Eigen::Index q0, Eigen::Index n, Dalej& dalej) {
    const auto w = P().odwrotnaMasa.segment(q0, n);
    if (zewnetrzna_.Aktywna()) {
      P().silaKroku.middleCols(q0, n) =
          sila.middleCols(q0, n) + zewnetrzna_.Sily().middleCols(q0, n);
      dalej(q0, n, (P().silaKroku.middleCols(q0, n).array().rowwise() * w).matrix());
    } else {
      dalej(q0, n, (sila.middleCols(q0, n).array().rowwise() * w).matrix());
    }
  }

  /// Implicit Euler's energy gate on a Newton iterate (the prepared state: v+ = v + dv,
  /// r+ = r + dt v+, in `koniec`), F+ = sila the forces at its end. Over the free points K + U
  /// changes by exactly G + dt v+ . F_nc(koniec) plus the pins' and the contacts' work, with
  ///   G = v+ . S (M dv - dt F+) - dv^T M dv / 2 - B,
  /// S the solve's filter (TNiejawnyEuler::ZyskPunktow), F_nc the forces that U does not account
  /// for and B the springs' Bregman divergence
  /// (TSprezyny::DywergencjaBregmana; the other forces' U is linear or convex, and leaving out
  /// their B >= 0 only overstates G). True when G <= dt P_d + e (K+ + dv^T M dv / 2),
  /// P_d the power that the dampers take at the end (each force's Moc), e =
  /// TUstawieniaNiejawnegoEulera::LuzEnergii(): the step then gains no energy beyond the work put
  /// in (docs/physics.md). A non-finite G passes: the state's check reports it.
  bool KrokBezZyskuEnergii(const TChwila<T, D>& koniec, const Macierz& sila, T dt) const;
  /// The fused check of a finished block of the prepared state (from several threads at once):
  /// non-finite coefficients and the speed bound, noted for WykonajRuch.
  void SprawdzBlok(Eigen::Index q0, Eigen::Index n);
  /// After an explicit step, whose blocks SprawdzBlok checked as they were finished: the points
  /// the pins and the contacts set after that (a first-order step's pins and contacts, the
  /// Verlets' pinned velocities), checked again. When a block noted a point, the whole state is
  /// checked again: that point may since have been overwritten.
  void SprawdzPoKinematyceIKontaktach();
  /// The first step a marker was set becomes the status's.
  void Zanotuj(const typename Stan::TZnacznik& znacznik, std::size_t& krok, std::size_t& punkt);

  bool SprawdzKonce(const char* gdzie, std::size_t a, std::size_t b) const;
  /// Sets column indeks of `cel` (the positions or the velocities) to `wartosc`. A kept force
  /// F(t) changes on the point by its own forces' change, and on each of its springs' ends by
  /// that spring's: F_i += P_i(new) - P_i(old), F_a += f_s(new) - f_s(old), F_b -= the same.
  /// A user force that throws leaves everything as it was.
  /// A point added aside (not yet merged: no force is kept then) is set there, at O(1).
  void Edytuj(const char* gdzie, const char* nazwa, std::size_t indeks, const Wektor& wartosc,
              Macierz Punkty::*pole);
  /// Sets every column of `cel` (the positions or the velocities) to `wartosci`.
  void UstawWszystkie(const char* gdzie, const char* nazwa, const Macierz& wartosci, Macierz& cel);
  /// The forces of point i but its springs', at the current state, in F's column i.
  Wektor SilyPunktu(Eigen::Index i);
  void Przypnij(std::size_t indeks, Sciezka sciezka);

  /// F_a -= f_s, F_b += f_s on the kept force F(t): spring e's force at (r, v) leaves it.
  void OdejmijSileSprezyny(const typename TSprezyny<T, D>::TSprezyna& e, const Macierz& r,
                           const Macierz& v);
  /// Springs or points were removed: the layout, the record of breaks and the collision impulses
  /// kept for a warm start no longer hold; the state, Verlet's history and a kept force (updated
  /// by the caller) do.
  void PoZmianieTopologii();
  /// The springs beyond rozrywanie_'s limits at the prepared state, into zrywane_.
  void ZnajdzZerwane();
  /// Removes the springs the committed step broke (zrywane_, now zerwane_) from the state at its
  /// end, and their force from a kept F(t + dt). Allocates nothing.
  void Zerwij();

  /// Any change of state or forces: the cached force and Verlet's history no longer hold.
  /// PrzygotujRuch's checks and bookkeeping around krok(u), the algorithm's step.
  template <typename KrokAlgorytmu>
  bool Przygotuj(T krokCzasowy, Algorytm algorytm, KrokAlgorytmu&& krok);

  void Zmieniono() {
    silaAktualna_ = false;
    historiaVerleta_ = false;
    przygotowany_ = false;
  }
};

// Defined out of the class body, so that a configuration declared extern (instances.hpp)
// compiles none of these.

template <typename T, int D>
std::size_t TZbiorPunktowMaterialnych<T, D>::DodajPunkt(T masa, const Wektor& polozenie,
                                                        const Wektor& predkosc) {
  return DodajPunktyZ("TZbiorPunktowMaterialnych::DodajPunkt", TWiersz<T>::Constant(1, masa),
                      polozenie, predkosc);
}

template <typename T, int D>
std::size_t TZbiorPunktowMaterialnych<T, D>::DodajPunkty(const TWiersz<T>& masy,
                                                         const Macierz& polozenia,
                                                         const Macierz& predkosci) {
  return DodajPunktyZ("TZbiorPunktowMaterialnych::DodajPunkty", masy, polozenia, predkosci);
}

template <typename T, int D>
std::size_t TZbiorPunktowMaterialnych<T, D>::DodajSprezyne(std::size_t a, std::size_t b,
                                                           T sztywnosc, T tlumienie) {
  if (!SprawdzKonce("TZbiorPunktowMaterialnych::DodajSprezyne", a, b)) return NiepoprawnyIndeks;
  return DodajSprezyne(a, b, sztywnosc, tlumienie,
                       Dlugosc(Wektor(punkty_.Polozenie(b) - punkty_.Polozenie(a))));
}

template <typename T, int D>
std::size_t TZbiorPunktowMaterialnych<T, D>::DodajSprezyne(std::size_t a, std::size_t b,
                                                           T sztywnosc, T tlumienie,
                                                           T dlugoscSwobodna) {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::DodajSprezyne";
  const TMaterialSprezyny<T> material{sztywnosc, tlumienie, dlugoscSwobodna};
  if (!Wolny(gdzie) || !SprawdzKonce(gdzie, a, b) || !material.Sprawdz(gdzie) ||
      !detail::WymagajPrzedzialu(gdzie, "LiczbaSprezyn() + 1", double(LiczbaSprezyn() + 1), 0.0,
                                 double(NajwiecejElementow)))
    return NiepoprawnyIndeks;
  przemiatanie_.Rezerwuj(LiczbaSprezyn() + 1, LiczbaPunktow(), Sprezyny().Materialy().size() + 1);
  const std::size_t s = sily_.template Pobierz<TSprezyny<T, D>>().Dodaj(a, b, material);
  przemiatanie_.Zmieniono();
  Zmieniono();
  return s;
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UsunSprezyne(std::size_t s) {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::UsunSprezyne";
  if (!Wolny(gdzie) || !detail::WymagajIndeksu(gdzie, "s", s, LiczbaSprezyn())) return;
  if (silaAktualna_) OdejmijSileSprezyny(Sprezyny().Lista()[s], P().polozenie, P().predkosc);
  sily_.template Pobierz<TSprezyny<T, D>>().UsunJesli([s](std::size_t k) { return k == s; });
  PoZmianieTopologii();
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UsunPunkty(const std::vector<std::size_t>& indeksy) {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::UsunPunkty";
  if (!Wolny(gdzie)) return;
  for (const std::size_t i : indeksy)
    if (!detail::WymagajIndeksu(gdzie, "indeks", i, LiczbaPunktow())) return;
  if (indeksy.empty()) return;
  const Punkty& stare = P();
  // nowy[i]: point i's index after, or kUsuniety.
  std::vector<std::uint32_t> nowy(LiczbaPunktow(), 0), zostaja;
  for (const std::size_t i : indeksy) nowy[i] = kUsuniety;
  zostaja.reserve(nowy.size());
  for (std::size_t i = 0; i < nowy.size(); ++i)
    if (nowy[i] != kUsuniety) {
      nowy[i] = std::uint32_t(zostaja.size());
      zostaja.push_back(std::uint32_t(i));
    }
  // Everything aside first, each with the strong guarantee.
  Punkty p = stare.Wybrane(zostaja);
  TPrzypiecia<T, D> przypiecia = przypiecia_.Przenumerowane(nowy, zostaja);
  decltype(zewnetrzna_) zewnetrzna = zewnetrzna_;
  zewnetrzna.Wybierz(zostaja);
  const auto wybrane = [&](const auto& wartosci) {
    std::decay_t<decltype(wartosci)> wynik;
    for (const std::uint32_t i : zostaja)
      if (i < wartosci.size()) wynik.push_back(wartosci[i]);
    return wynik;
  };
  std::vector<T> promienie = wybrane(promienie_);
  std::vector<std::uint32_t> ciala = wybrane(ciala_);
  // A kept F(t) loses the pull of the removed springs on the points that stay; a user force
  // sees new indices, so F is evaluated afresh.
  const bool silaZostaje =
      silaAktualna_ && !sily_.template Pobierz<TSilaUzytkownika<T, D>>().Aktywna();
  if (silaZostaje)
    for (const auto& e : Sprezyny().Lista())
      if ((nowy[e.a] == kUsuniety) != (nowy[e.b] == kUsuniety)) {
        const Wektor f = SilaSprezyny(Wektor(stare.polozenie.col(e.b) - stare.polozenie.col(e.a)),
                                      Wektor(stare.predkosc.col(e.b) - stare.predkosc.col(e.a)),
                                      Sprezyny().Materialy()[e.material]);
        if (nowy[e.a] != kUsuniety) p.sila.col(nowy[e.a]) -= f;
        if (nowy[e.b] != kUsuniety) p.sila.col(nowy[e.b]) += f;
      }
  // Nothing below allocates or fails.
  sily_.template Pobierz<TSprezyny<T, D>>().Przenumeruj(nowy);
  std::vector<TKotwica<T, D>>& kotwice = sily_.template Pobierz<TKotwice<T, D>>().kotwice;
  std::size_t zostajeKotwic = 0;
  for (const TKotwica<T, D>& k : kotwice)
    if (nowy[k.indeks] != kUsuniety)
      kotwice[zostajeKotwic++] = {nowy[k.indeks], k.sztywnosc, k.polozenie};
  kotwice.resize(zostajeKotwic);
  std::optional<TOpisChwytu<T, D>>& chwyt = sily_.template Pobierz<TChwyt<T, D>>().opis;
  if (chwyt && nowy[chwyt->indeks] == kUsuniety) chwyt.reset();
  if (chwyt) chwyt->indeks = nowy[chwyt->indeks];
  punkty_.Zastap(std::move(p));
  przypiecia_ = std::move(przypiecia);
  zewnetrzna_ = std::move(zewnetrzna);
  promienie_.swap(promienie);
  ciala_.swap(ciala);
  kontakty_.clear();
  liczbaKontaktow_ = 0;
  PoZmianieTopologii();
  silaAktualna_ = silaZostaje;
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawRozrywanie(const TRozrywanie<T>& rozrywanie) {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::UstawRozrywanie";
  if (!Wolny(gdzie) || !rozrywanie.Sprawdz(gdzie)) return;
  rozrywanie_ = rozrywanie;
  przygotowany_ = false;
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawGrawitacje(const Wektor& grawitacja) {
  UstawSileZ("TZbiorPunktowMaterialnych::UstawGrawitacje", TGrawitacja<T, D>{grawitacja});
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawOporLiniowy(T gamma) {
  UstawSileZ("TZbiorPunktowMaterialnych::UstawOporLiniowy", TOporLiniowy<T, D>{gamma});
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::DodajKotwice(std::size_t indeks, T sztywnosc,
                                                   const Wektor& polozenieKotwicy) {
  TKotwice<T, D> kotwice = sily_.template Pobierz<TKotwice<T, D>>();
  kotwice.kotwice.push_back({indeks, sztywnosc, polozenieKotwicy});
  UstawSileZ("TZbiorPunktowMaterialnych::DodajKotwice", std::move(kotwice));
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawSileUzytkownika(SilaUzytkownika sila) {
  UstawSileZ("TZbiorPunktowMaterialnych::UstawSileUzytkownika",
             TSilaUzytkownika<T, D>{std::move(sila)});
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::ChwycPunkt(std::size_t indeks, const Wektor& cel, T sztywnosc,
                                                 T tlumienie) {
  UstawSileZ("TZbiorPunktowMaterialnych::ChwycPunkt",
             TChwyt<T, D>{TOpisChwytu<T, D>{indeks, cel, Wektor::Zero(), sztywnosc, tlumienie}});
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::PrzesunCelChwytu(const Wektor& cel,
                                                       const Wektor& predkoscCelu) {
  std::optional<TOpisChwytu<T, D>> opis = OpisChwytu();
  if (!opis) {
    detail::Odrzuc("pointmass: TZbiorPunktowMaterialnych::PrzesunCelChwytu: no point is grabbed");
    return;
  }
  opis->cel = cel;
  opis->predkoscCelu = predkoscCelu;
  UstawSileZ("TZbiorPunktowMaterialnych::PrzesunCelChwytu", TChwyt<T, D>{opis});
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::DodajSileZewnetrzna(std::size_t indeks, const Wektor& sila) {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::DodajSileZewnetrzna";
  if (!Wolny(gdzie) || !detail::WymagajIndeksu(gdzie, "indeks", indeks, LiczbaPunktow()) ||
      !detail::WymagajSkonczonej(gdzie, "sila", sila))
    return;
  P();  // merges points added aside, and with them the one-step forces
  zewnetrzna_.Dodaj(indeks, sila);
  przygotowany_ = false;
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::PrzypnijPunkt(std::size_t indeks, Sciezka sciezka) {
  if (!sciezka) {
    detail::Odrzuc("pointmass: TZbiorPunktowMaterialnych::PrzypnijPunkt: sciezka is empty");
    return;
  }
  Przypnij(indeks, std::move(sciezka));
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::OdepnijPunkt(std::size_t indeks) {
  if (!Wolny("TZbiorPunktowMaterialnych::OdepnijPunkt") ||
      !detail::WymagajIndeksu("TZbiorPunktowMaterialnych::OdepnijPunkt", "indeks", indeks,
                              LiczbaPunktow()))
    return;
  // A point aside gets 1/m from its merge, which reads the pins; else the merge of the others
  // comes first, as it may fail.
  Punkty* p = punkty_.NaBoku(indeks) ? nullptr : &P();
  przypiecia_.Odepnij(indeks);
  if (p) p->odwrotnaMasa(Eigen::Index(indeks)) = T(1) / p->masa(Eigen::Index(indeks));
  Zmieniono();
}

template <typename T, int D>
std::size_t TZbiorPunktowMaterialnych<T, D>::DodajZderzacz(const TZderzacz<T, D>& zderzacz) {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::DodajZderzacz";
  if (!Wolny(gdzie) || !zderzacz.Sprawdz(gdzie)) return NiepoprawnyIndeks;
  zderzacze_.push_back(zderzacz.Znormalizowany());
  przygotowany_ = false;
  return zderzacze_.size() - 1;
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawZderzacz(std::size_t indeks,
                                                    const TZderzacz<T, D>& zderzacz) {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::UstawZderzacz";
  if (!Wolny(gdzie) || !detail::WymagajIndeksu(gdzie, "indeks", indeks, zderzacze_.size()) ||
      !zderzacz.Sprawdz(gdzie))
    return;
  zderzacze_[indeks] = zderzacz.Znormalizowany();
  przygotowany_ = false;
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawObslugeKontaktow(ObslugaKontaktow obsluga) {
  if (Wolny("TZbiorPunktowMaterialnych::UstawObslugeKontaktow"))
    obslugaKontaktow_ = std::move(obsluga);
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawZderzeniaPunktow(const TZderzeniaPunktow<T>& zderzenia) {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::UstawZderzeniaPunktow";
  if (!Wolny(gdzie) || !zderzenia.Sprawdz(gdzie)) return;
  zderzeniaPunktow_ = zderzenia;
  przygotowany_ = false;
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawCialo(std::size_t indeks, std::uint32_t cialo) {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::UstawCialo";
  if (!Wolny(gdzie) || !detail::WymagajIndeksu(gdzie, "indeks", indeks, LiczbaPunktow())) return;
  if (ciala_.size() <= indeks) ciala_.resize(LiczbaPunktow(), 0);
  ciala_[indeks] = cialo;
  przygotowany_ = false;
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawPromien(std::size_t indeks, T promien) {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::UstawPromien";
  if (!Wolny(gdzie) || !detail::WymagajIndeksu(gdzie, "indeks", indeks, LiczbaPunktow()) ||
      !detail::WymagajSkonczonej(gdzie, "promien", promien) ||
      !detail::WymagajNieujemnej(gdzie, "promien", promien))
    return;
  if (promienie_.size() <= indeks) promienie_.resize(LiczbaPunktow(), T(0));
  promienie_[indeks] = promien;
  przygotowany_ = false;
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawPolozenie(std::size_t indeks, const Wektor& polozenie) {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::UstawPolozenie";
  if (indeks < LiczbaPunktow() && przypiecia_.CzyPrzypiety(indeks)) {
    if (!Wolny(gdzie) || !detail::WymagajSkonczonej(gdzie, "polozenie", polozenie)) return;
    if (przypiecia_.NaSciezce(indeks)) {
      detail::Odrzucono(gdzie, "indeks", indeks,
                        "follows a path, which sets its position (unpin it first)");
      return;
    }
    przypiecia_.PrzesunPrzypiecie(indeks, polozenie);
    przygotowany_ = false;
    return;
  }
  Edytuj(gdzie, "polozenie", indeks, polozenie, &Punkty::polozenie);
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawPredkosc(std::size_t indeks, const Wektor& predkosc) {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::UstawPredkosc";
  if (indeks < LiczbaPunktow() && przypiecia_.CzyPrzypiety(indeks)) {
    detail::Odrzucono(gdzie, "indeks", indeks,
                      "is pinned: its pin sets its velocity (unpin it first)");
    return;
  }
  Edytuj(gdzie, "predkosc", indeks, predkosc, &Punkty::predkosc);
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawPolozenia(const Macierz& polozenia) {
  UstawWszystkie("TZbiorPunktowMaterialnych::UstawPolozenia", "polozenia", polozenia,
                 P().polozenie);
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawPredkosci(const Macierz& predkosci) {
  UstawWszystkie("TZbiorPunktowMaterialnych::UstawPredkosci", "predkosci", predkosci, P().predkosc);
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawNiejawnyEuler(
    const TUstawieniaNiejawnegoEulera<T>& ustawienia) {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::UstawNiejawnyEuler";
  if (Wolny(gdzie) && ustawienia.Sprawdz(gdzie)) {
    ustawieniaNiejawne_ = ustawienia;
    przygotowany_ = false;
  }
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::ZerujStatus() {
  if (Wolny("TZbiorPunktowMaterialnych::ZerujStatus")) status_ = {};
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawGranicePredkosci(T vmax) {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::UstawGranicePredkosci";
  if (Wolny(gdzie) &&
      (vmax == std::numeric_limits<T>::infinity() || detail::WymagajDodatniej(gdzie, "vmax", vmax)))
    granicaPredkosci_ = vmax;
}

template <typename T, int D>
bool TZbiorPunktowMaterialnych<T, D>::PrzywrocStan(const std::vector<std::uint8_t>& bajty) {
  return PrzywrocStan(bajty.data(), bajty.size());
}

template <typename T, int D>
bool TZbiorPunktowMaterialnych<T, D>::PrzywrocStan(const std::uint8_t* dane, std::size_t rozmiar) {
  return Wolny("TZbiorPunktowMaterialnych::PrzywrocStan") &&
         Migawka::Przywroc(*this, dane, rozmiar);
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::Krok(T krokCzasowy, Algorytm algorytm) {
  if (PrzygotujRuch(krokCzasowy, algorytm)) WykonajRuch();
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UlozSprezyny() {
  if (!Wolny("TZbiorPunktowMaterialnych::UlozSprezyny")) return;
  P();
  przemiatanie_.Przygotuj(Sprezyny(), P().polozenie);
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::Rezerwuj(std::size_t punkty, std::size_t sprezyny) {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::Rezerwuj";
  if (!Wolny(gdzie) ||
      !detail::WymagajPrzedzialu(gdzie, "punkty", double(punkty), 0.0,
                                 double(NajwiecejElementow)) ||
      !detail::WymagajPrzedzialu(gdzie, "sprezyny", double(sprezyny), 0.0,
                                 double(NajwiecejElementow)))
    return;
  punkty_.Rezerwuj(punkty);
  przypiecia_.Rezerwuj(punkty);
  sily_.template Pobierz<TSprezyny<T, D>>().Rezerwuj(sprezyny);
  przemiatanie_.Rezerwuj((std::max)(sprezyny, LiczbaSprezyn()), (std::max)(punkty, LiczbaPunktow()),
                         Sprezyny().Materialy().size());
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawLiczbeWatkow(std::size_t liczba) {
  if (!Wolny("TZbiorPunktowMaterialnych::UstawLiczbeWatkow") ||
      !detail::WymagajPrzedzialu("TZbiorPunktowMaterialnych::UstawLiczbeWatkow", "liczba",
                                 double(liczba), 1.0, 64.0))
    return;
  przemiatanie_.UstawLiczbeWatkow(liczba);
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawWykonawceZadan(const TWykonawcaZadan& wykonawca) {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::UstawWykonawceZadan";
  if (!Wolny(gdzie)) return;
  if (!wykonawca.wykonaj) {
    przemiatanie_.UstawLiczbeWatkow(1);
    return;
  }
  if (!detail::WymagajPrzedzialu(gdzie, "liczbaCzesci", double(wykonawca.liczbaCzesci), 1.0, 64.0))
    return;
  przemiatanie_.UstawWykonawceZadan(wykonawca);
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawPrzemiatanieReferencyjne(bool referencyjne) {
  if (Wolny("TZbiorPunktowMaterialnych::UstawPrzemiatanieReferencyjne"))
    przemiatanie_.UstawReferencyjne(referencyjne);
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::ZnajdzZderzeniaPunktow() {
  przemiatanie_.PrzygotujSasiedztwo(Sprezyny(), LiczbaPunktow());
  const std::uint32_t *pierwszy = przemiatanie_.Pierwszy(), *sasiedzi = przemiatanie_.Sasiedzi();
  const auto& lista = Sprezyny().Lista();
  const bool wCiele = zderzeniaPunktow_.wCiele;
  const auto cialo = [&](std::uint32_t i) { return i < ciala_.size() ? ciala_[i] : 0u; };
  siatka_.Znajdz(promienie_, P().odwrotnaMasa, P().nastepnePolozenie,
                 [&](std::uint32_t i, std::uint32_t j) {
                   if (!wCiele && cialo(i) == cialo(j)) return true;
                   for (std::uint32_t k = pierwszy[i]; k < pierwszy[i + 1]; ++k) {
                     const auto& e = lista[sasiedzi[k]];
                     if (e.a == j || e.b == j) return true;
                   }
                   return false;
                 });
}

template <typename T, int D>
std::size_t TZbiorPunktowMaterialnych<T, D>::ZderzeniaPunktowKroku(
    T dt, std::vector<TKontakt<T, D>>* zapis) {
  ZnajdzZderzeniaPunktow();
  const std::size_t poPierwszym = zapis ? zapis->size() : 0;
  const auto& pomin = przypiecia_.Maska();
  if (!zderzacze_.empty()) siatka_.ZapamietajPolozenia(pomin);
  // On the grid's copies of the points (k), of which siatka_.Punkt(k) is the set's.
  const auto zderzacze = [&] {
    std::size_t nowe = 0;
    if (!zderzacze_.empty())
      for (const std::uint32_t k : siatka_.Ruszone()) {
        const TWyborZderzaczy wybor = siatka_.Wybor(k);
        // Most of a pile is far from every collider.
        if (wybor.sprawdzane == 0 && zderzacze_.size() <= 64) continue;
        const std::uint32_t i = siatka_.Punkt(k);
        if (pomin[i]) continue;
        nowe += RozwiazKontaktyPunktu(
            zderzacze_, Eigen::Index(k), i, siatka_.Promien(k), P().masa(i), dt,
            siatka_.Polozenia(), siatka_.Predkosci(), P().kontakt, zapis,
            T(detail::TSiatkaZderzen<T, D>::kSpekulacja) * siatka_.Promien(k), wybor);
      }
    return nowe;
  };
  std::size_t liczba = siatka_.Rozgrzej(zderzeniaPunktow_, P().odwrotnaMasa, P().nastepnaPredkosc,
                                        P().kontakt, zapis != nullptr);
  liczba += zderzacze();
  for (std::size_t k = 0; k < zderzeniaPunktow_.iteracje; ++k) {
    liczba += siatka_.Przebieg(zderzeniaPunktow_, k, dt, P().kontakt, zapis != nullptr);
    if (siatka_.Ruszone().empty()) break;
    liczba += zderzacze();
  }
  if (zapis) ScalKontakty(*zapis, poPierwszym);
  siatka_.Zakoncz(zapis, P().nastepnePolozenie, P().nastepnaPredkosc);
  return liczba;
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::ScalKontakty(std::vector<TKontakt<T, D>>& zapis,
                                                   std::size_t od) {
  if (od == zapis.size()) return;
  std::sort(zapis.begin(), zapis.end(), [](const TKontakt<T, D>& x, const TKontakt<T, D>& y) {
    return std::tie(x.punkt, x.zderzacz, x.innyPunkt) < std::tie(y.punkt, y.zderzacz, y.innyPunkt);
  });
  std::size_t zostaje = 0;
  for (std::size_t k = 0; k < zapis.size(); ++k) {
    TKontakt<T, D>& ostatni = zapis[zostaje - (zostaje > 0)];
    if (zostaje > 0 && ostatni.punkt == zapis[k].punkt && ostatni.zderzacz == zapis[k].zderzacz &&
        ostatni.innyPunkt == zapis[k].innyPunkt) {
      ostatni.impuls += zapis[k].impuls;
      ostatni.skokPolozenia += zapis[k].skokPolozenia;
      ostatni.skokPredkosci += zapis[k].skokPredkosci;
      ostatni.glebokosc = (std::max)(ostatni.glebokosc, zapis[k].glebokosc);
    } else {
      zapis[zostaje++] = zapis[k];
    }
  }
  zapis.resize(zostaje);
}

template <typename T, int D>
bool TZbiorPunktowMaterialnych<T, D>::KrokBezZyskuEnergii(const TChwila<T, D>& koniec,
                                                          const Macierz& sila, T dt) const {
  using Suma = detail::TSumaEnergii<T>;
  auto [zysk, skala] = niejawny_.template ZyskPunktow<Suma>(P().masa, koniec.predkosc, sila, dt);
  const TWyborPunktow wolne{przypiecia_.Maska().data(), true};
  // Not a structured binding: a lambda below adds to it (C++17 lambdas cannot capture those).
  const std::pair<Suma, Suma> sprezyny =
      niejawny_.template SkladnikiSprezyn<Suma>(Sprezyny(), P().polozenie, koniec, wolne);
  zysk -= sprezyny.first;
  Suma rozproszona = sprezyny.second;
  sily_.DlaKazdej([&](const auto& s) {
    if constexpr (!std::is_same_v<std::decay_t<decltype(s)>, TSprezyny<T, D>>) {
      if (s.Aktywna()) rozproszona += s.template Moc<Suma>(koniec, wolne).rozproszona;
    }
  });
  return !(zysk - Suma(dt) * rozproszona >
           Suma(TUstawieniaNiejawnegoEulera<T>::LuzEnergii()) * skala);
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::SprawdzBlok(Eigen::Index q0, Eigen::Index n) {
  Eigen::Index zly = detail::PierwszaNieskonczona(P().nastepnePolozenie, q0, n);
  if (zly < 0) zly = detail::PierwszaNieskonczona(P().nastepnaPredkosc, q0, n);
  if (zly >= 0) nieskonczonyPrzygotowany_.Zglos(std::size_t(zly));
  if (granicaPredkosci_ == std::numeric_limits<T>::infinity()) return;
  const T v2 = granicaPredkosci_ * granicaPredkosci_;
  for (Eigen::Index i = q0; i < q0 + n; ++i)
    if (P().nastepnaPredkosc.col(i).squaredNorm() > v2) {
      ponadGranicaPrzygotowany_.Zglos(std::size_t(i));
      return;
    }
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::SprawdzPoKinematyceIKontaktach() {
  if (przypiecia_.Puste() && liczbaKontaktowPrzygotowana_ == 0) return;
  if (nieskonczonyPrzygotowany_.punkt.load() != 0 || ponadGranicaPrzygotowany_.punkt.load() != 0) {
    nieskonczonyPrzygotowany_.punkt = 0;
    ponadGranicaPrzygotowany_.punkt = 0;
    SprawdzBlok(0, Eigen::Index(LiczbaPunktow()));
    return;
  }
  przypiecia_.DlaKazdego([&](std::size_t i) { SprawdzBlok(Eigen::Index(i), 1); });
  if (liczbaKontaktowPrzygotowana_ == 0) return;
  for (std::size_t i = 0; i < LiczbaPunktow(); ++i)
    if (P().kontakt[i]) SprawdzBlok(Eigen::Index(i), 1);
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::Zanotuj(const typename Stan::TZnacznik& znacznik,
                                              std::size_t& krok, std::size_t& punkt) {
  const std::size_t zapis = znacznik.punkt.load();
  if (zapis == 0 || krok != 0) return;
  krok = numerKroku_;
  punkt = zapis - 1;
}

template <typename T, int D>
bool TZbiorPunktowMaterialnych<T, D>::SprawdzKonce(const char* gdzie, std::size_t a,
                                                   std::size_t b) const {
  if (!detail::WymagajIndeksu(gdzie, "a", a, LiczbaPunktow()) ||
      !detail::WymagajIndeksu(gdzie, "b", b, LiczbaPunktow()))
    return false;
  return a != b ||
         detail::Odrzucono(gdzie, "b", b, "must differ from a (a spring needs two points)");
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::Edytuj(const char* gdzie, const char* nazwa,
                                             std::size_t indeks, const Wektor& wartosc,
                                             Macierz Punkty::*pole) {
  if (!Wolny(gdzie) || !detail::WymagajIndeksu(gdzie, "indeks", indeks, LiczbaPunktow()) ||
      !detail::WymagajSkonczonej(gdzie, nazwa, wartosc))
    return;
  if (punkty_.NaBoku(indeks)) {
    punkty_.Ustaw(indeks, pole, wartosc);
    Zmieniono();
    return;
  }
  Macierz& cel = P().*pole;
  const Eigen::Index i = Eigen::Index(indeks);
  if (!silaAktualna_) {
    cel.col(i) = wartosc;
    Zmieniono();
    return;
  }
  przemiatanie_.PrzygotujSasiedztwo(Sprezyny(), LiczbaPunktow());
  const std::uint32_t* sasiedzi = przemiatanie_.Sasiedzi();
  const std::uint32_t od = przemiatanie_.Pierwszy()[i], doS = przemiatanie_.Pierwszy()[i + 1];
  const Wektor stara = cel.col(i), sila = P().sila.col(i);
  Wektor punktStare, punktNowe;
  {
    wKroku_.tak = true;  // the user's forces may read the set, not change it
    const Odblokuj odblokuj{wKroku_.tak};
    // Puts back the point and its force if a user force throws.
    struct Przywroc {
      Macierz &cel, &sila;
      Eigen::Index i;
      const Wektor &stara, &staraSila;
      bool gotowe = false;
      ~Przywroc() {
        if (gotowe) return;
        cel.col(i) = stara;
        sila.col(i) = staraSila;
      }
    } przywroc{cel, P().sila, i, stara, sila};
    punktStare = SilyPunktu(i);
    cel.col(i) = wartosc;
    punktNowe = SilyPunktu(i);
    przywroc.gotowe = true;
  }
  // Nothing below calls the user or fails.
  P().sila.col(i) = sila + (punktNowe - punktStare);
  const TSprezyny<T, D>& sprezyny = Sprezyny();
  // A spring's force with point i's column of cel read as `zamiast`.
  const auto silaSprezyny = [&](const auto& e, const Wektor& zamiast) {
    const auto kolumna = [&](const Macierz& x, std::uint32_t j) {
      return j == std::uint32_t(indeks) && &x == &cel ? zamiast : Wektor(x.col(j));
    };
    return SilaSprezyny(Wektor(kolumna(P().polozenie, e.b) - kolumna(P().polozenie, e.a)),
                        Wektor(kolumna(P().predkosc, e.b) - kolumna(P().predkosc, e.a)),
                        sprezyny.Materialy()[e.material]);
  };
  for (std::uint32_t k = od; k < doS; ++k) {
    const auto& e = sprezyny.Lista()[sasiedzi[k]];
    const Wektor zmiana = silaSprezyny(e, wartosc) - silaSprezyny(e, stara);
    P().sila.col(e.a) += zmiana;
    P().sila.col(e.b) -= zmiana;
  }
  Zmieniono();
  silaAktualna_ = true;
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::UstawWszystkie(const char* gdzie, const char* nazwa,
                                                     const Macierz& wartosci, Macierz& cel) {
  if (!Wolny(gdzie)) return;
  if (std::size_t(wartosci.cols()) != LiczbaPunktow()) {
    detail::Odrzucono(gdzie, "columns", wartosci.cols(), "must equal LiczbaPunktow()");
    return;
  }
  if (!detail::WymagajSkonczonej(gdzie, nazwa, wartosci)) return;
  cel = wartosci;
  Zmieniono();
}

template <typename T, int D>
auto TZbiorPunktowMaterialnych<T, D>::SilyPunktu(Eigen::Index i) -> Wektor {
  P().sila.col(i).setZero();
  const TChwila<T, D> teraz = Teraz();
  const auto dodaj = [&](const auto& s) {
    if (s.Aktywna()) s.DodajSily(teraz, i, 1, P().sila);
  };
  sily_.template DlaPrzed<TSprezyny<T, D>>(dodaj);
  sily_.template DlaPo<TSprezyny<T, D>>(dodaj);
  return P().sila.col(i);
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::Przypnij(std::size_t indeks, Sciezka sciezka) {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::PrzypnijPunkt";
  if (!Wolny(gdzie) || !detail::WymagajIndeksu(gdzie, "indeks", indeks, LiczbaPunktow())) return;
  // A point aside is pinned there (its merge reads the pins); else the merge of the others
  // comes first, as it may fail.
  const bool naBoku = punkty_.NaBoku(indeks);
  Punkty* p = naBoku ? nullptr : &P();
  const Wektor start = sciezka ? Wektor(sciezka(czas_)) : punkty_.Polozenie(indeks);
  if (!detail::WymagajSkonczonej(gdzie, "sciezka(Czas())", start)) return;
  przypiecia_.Przypnij(indeks, std::move(sciezka), start);
  if (naBoku) {
    punkty_.Ustaw(indeks, &Punkty::polozenie, start);
    punkty_.Ustaw(indeks, &Punkty::predkosc, Wektor::Zero());
  } else {
    const Eigen::Index i = Eigen::Index(indeks);
    p->polozenie.col(i) = start;
    p->predkosc.col(i).setZero();
    p->odwrotnaMasa(i) = T(0);
  }
  Zmieniono();
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::OdejmijSileSprezyny(
    const typename TSprezyny<T, D>::TSprezyna& e, const Macierz& r, const Macierz& v) {
  const Wektor f = SilaSprezyny(Wektor(r.col(e.b) - r.col(e.a)), Wektor(v.col(e.b) - v.col(e.a)),
                                Sprezyny().Materialy()[e.material]);
  P().sila.col(e.a) -= f;
  P().sila.col(e.b) += f;
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::PoZmianieTopologii() {
  przemiatanie_.Zmieniono();
  siatka_.Zapomnij();
  zerwane_.clear();
  przygotowany_ = false;
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::ZnajdzZerwane() {
  const Macierz &r = P().nastepnePolozenie, &v = P().nastepnaPredkosc;
  const auto& lista = Sprezyny().Lista();
  for (std::size_t s = 0; s < lista.size(); ++s) {
    const auto& e = lista[s];
    const TMaterialSprezyny<T>& m = Sprezyny().Materialy()[e.material];
    const Wektor d = r.col(e.b) - r.col(e.a);
    if (!rozrywanie_.MozeZerwac(d, m)) continue;
    T napiecie = T(0);
    if (rozrywanie_.Zrywa(d, Wektor(v.col(e.b) - v.col(e.a)), m, napiecie))
      zrywane_.push_back({s, Sprezyny().Opis(s), napiecie, EnergiaSprezyny(d, m)});
  }
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::Zerwij() {
  if (silaAktualna_)
    for (const TZerwanaSprezyna<T>& z : zerwane_)
      OdejmijSileSprezyny(Sprezyny().Lista()[z.indeks], P().polozenie, P().predkosc);
  std::size_t k = 0;
  sily_.template Pobierz<TSprezyny<T, D>>().UsunJesli([&](std::size_t s) {
    if (k == zerwane_.size() || zerwane_[k].indeks != s) return false;
    ++k;
    return true;
  });
  przemiatanie_.Zmieniono();
}

template <typename T, int D>
bool TZbiorPunktowMaterialnych<T, D>::PrzygotujRuch(T krokCzasowy, Algorytm algorytm) {
  return Przygotuj(krokCzasowy, algorytm,
                   [&](UkladKroku& u) { kroki::PrzygotujKrok(u, algorytm, krokCzasowy); });
}

template <typename T, int D>
template <Algorytm A>
bool TZbiorPunktowMaterialnych<T, D>::PrzygotujRuch(T krokCzasowy) {
  return Przygotuj(krokCzasowy, A, [&](UkladKroku& u) { kroki::PrzygotujKrok<A>(u, krokCzasowy); });
}

template <typename T, int D>
template <typename KrokAlgorytmu>
bool TZbiorPunktowMaterialnych<T, D>::Przygotuj(T krokCzasowy, Algorytm algorytm,
                                                KrokAlgorytmu&& krok) {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::PrzygotujRuch";
  if (!Wolny(gdzie) || !detail::WymagajDodatniej(gdzie, "krokCzasowy", krokCzasowy) ||
      !detail::WymagajAlgorytmu(gdzie, algorytm) ||
      !detail::WymagajSkonczonej(gdzie, "Czas() + krokCzasowy", czas_ + krokCzasowy))
    return false;
  // From here the prepared state is being overwritten: an exception (a user force or a path
  // throwing) leaves nothing prepared, and the set locked against changes until the end.
  przygotowany_ = false;
  P();  // merges points added aside (and sizes the one-step forces) before the threads run
  nieskonczonyPrzygotowany_.punkt = 0;
  ponadGranicaPrzygotowany_.punkt = 0;
  przemiatanie_.Przygotuj(Sprezyny(), P().polozenie);
  wKroku_.tak = true;
  const Odblokuj odblokuj{wKroku_.tak};
  UkladKroku u{*this};
  krok(u);
  // Implicit Euler's solve has no blocks: its state is checked whole. An explicit step checked
  // its blocks as they were finished, then what its pins and contacts set after them.
  if (algorytm == Algorytm::NiejawnyEuler) {
    SprawdzBlok(0, Eigen::Index(LiczbaPunktow()));
  } else {
    SprawdzPoKinematyceIKontaktach();
  }
  zrywane_.clear();
  if (rozrywanie_.Aktywne()) ZnajdzZerwane();
  przygotowany_ = true;
  przygotowanyKrok_ = krokCzasowy;
  przygotowanyAlgorytm_ = algorytm;
  return true;
}

template <typename T, int D>
void TZbiorPunktowMaterialnych<T, D>::WykonajRuch() {
  if (!Wolny("TZbiorPunktowMaterialnych::WykonajRuch")) return;
  if (!przygotowany_) {
    detail::Odrzuc(
        "pointmass: TZbiorPunktowMaterialnych::WykonajRuch: no prepared motion (call "
        "PrzygotujRuch after the last change)");
    return;
  }
  pracaZewnetrznaKroku_ =
      zewnetrzna_.Aktywna()
          ? zewnetrzna_.Praca(P().polozenie, P().nastepnePolozenie, przypiecia_.Przypiete())
          : T(0);
  P().poprzedniePolozenie.swap(P().polozenie);
  P().polozenie.swap(P().nastepnePolozenie);
  P().predkosc.swap(P().nastepnaPredkosc);
  const bool drugiegoRzedu = CzyDrugiegoRzedu(przygotowanyAlgorytm_);
  if (drugiegoRzedu) P().sila.swap(P().nastepnaSila);
  const bool niejawny = przygotowanyAlgorytm_ == Algorytm::NiejawnyEuler;
  if (niejawny) {
    P().przyrostPredkosci.swap(niejawny_.Przyrost());
    przyrostAktualny_ = true;
  }
  silaAktualna_ = drugiegoRzedu;
  historiaVerleta_ = przygotowanyAlgorytm_ == Algorytm::Verlet &&
                     kroki::ZostawiaHistorieVerleta(przygotowanyKrok_, krokHistorii_);
  // Before Verlet's history is rebuilt from F(t + dt), which loses the broken springs.
  zerwane_.swap(zrywane_);
  if (!zerwane_.empty()) Zerwij();
  siatka_.Zatwierdz();
  liczbaKontaktow_ = liczbaKontaktowPrzygotowana_;
  kontakty_.swap(kontaktyPrzygotowane_);
  if (historiaVerleta_ && (liczbaKontaktow_ > 0 || zewnetrzna_.Aktywna()))
    kroki::OdnowHistorieVerleta(P().polozenie, P().predkosc, P().sila, P().odwrotnaMasa,
                                przygotowanyKrok_, P().poprzedniePolozenie, [&](Eigen::Index i) {
                                  return P().kontakt[std::size_t(i)] || zewnetrzna_.NaPunkcie(i);
                                });
  zewnetrzna_.Wyczysc();
  krokPoprzedni_ = przygotowanyKrok_;
  ostatniAlgorytm_ = przygotowanyAlgorytm_;
  czas_ += przygotowanyKrok_;
  for (TZderzacz<T, D>& zderzacz : zderzacze_)
    if (!zderzacz.predkosc.isZero(0)) zderzacz.Przesun(zderzacz.predkosc * przygotowanyKrok_);
  ++numerKroku_;
  przygotowany_ = false;
  Zanotuj(nieskonczonyPrzygotowany_, status_.krokNieskonczony, status_.punktNieskonczony);
  Zanotuj(ponadGranicaPrzygotowany_, status_.krokPonadGranica, status_.punktPonadGranica);
  if (niejawny) {
    status_.iteracjeNiejawne = raportPrzygotowany_.iteracje;
    status_.residuumNiejawne = raportPrzygotowany_.residuum;
    if (!raportPrzygotowany_.zbiezny && status_.krokNiezbiezny == 0)
      status_.krokNiezbiezny = numerKroku_;
  }
  if (obslugaKontaktow_ && !kontakty_.empty()) {
    wKroku_.tak = true;
    const Odblokuj odblokuj{wKroku_.tak};
    obslugaKontaktow_(kontakty_);
  }
}

}  // namespace pointmass
