#pragma once
/// \file
/// TZbiorPunktowMaterialnych: a set of point masses joined by damped springs (the article's elastic
/// cube), stored as structure-of-arrays Eigen matrices and stepped with the steps of steppers.hpp.
/// Its forces are the registered ones (forces/forces.hpp); its sweep evaluates them
/// (detail/spring_sweep.hpp); docs/architecture.md follows one step through the layers.

#include <cstddef>
#include <limits>
#include <optional>
#include <type_traits>
#include <string>
#include <utility>
#include <vector>

#include "algorithm.hpp"
#include "forces/forces.hpp"
#include "pins.hpp"
#include "plane_contact.hpp"
#include "stability.hpp"
#include "steppers.hpp"
#include "types.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "detail/partition.hpp"
#include "detail/reference_sweep.hpp"
#include "detail/spring_layout.hpp"
#include "detail/spring_sweep.hpp"
#include "detail/thread_pool.hpp"
#include "detail/validation.hpp"

namespace pointmass {

/// What the set can tell about its own health without throwing (MuJoCo-style warnings).
struct TDiagnoza {
  bool stanSkonczony = true;            ///< Every position and velocity is finite.
  bool krokWGranicyStabilnosci = true;  ///< The last dt is within GranicaStabilnosci(its algorithm).
};

/// A set of point masses (the article's TZbiorPunktowMaterialnych<T>) in D dimensions.
///
/// Forces: those of forces/forces.hpp (gravity, drag, anchors, damped springs, the grab spring of
/// the article's mouse, a user force), plus one-step external forces. Pinned points follow a fixed
/// position or a path (pins.hpp). Planes resolve contact with restitution and friction.
///
/// Instants. After every WykonajRuch(), positions, velocities and time belong to one instant for
/// all four algorithms, so energies and momenta are always of one instant.
template <typename T, int D = 3>
class TZbiorPunktowMaterialnych {
  static_assert(D == 2 || D == 3, "pointmass supports 2-D and 3-D");

 public:
  using Skalar = T;
  using Wektor = TWektor<T, D>;
  using Macierz = TMacierz<T, D>;
  using SilaUzytkownika = typename TSilaUzytkownika<T, D>::Funkcja;
  using Sciezka = typename TPrzypiecia<T, D>::Sciezka;
  static constexpr int Wymiar = D;
  /// Returned by DodajPunkt and DodajSprezyne when the call was rejected (only possible when a
  /// -fno-exceptions handler returns).
  static constexpr std::size_t NiepoprawnyIndeks = std::numeric_limits<std::size_t>::max();

  // ---- Building: each call is checked, and a rejected one changes nothing ---------------------

  /// Adds a point of masa [kg] > 0 at polozenie [m] moving at predkosc [m/s]; returns its index.
  std::size_t DodajPunkt(T masa, const Wektor& polozenie, const Wektor& predkosc = Wektor::Zero()) {
    return DodajPunktyZ("TZbiorPunktowMaterialnych::DodajPunkt", TWiersz<T>::Constant(1, masa),
                        Macierz(polozenie), Macierz(predkosc));
  }
  /// Adds many points: masy [kg] > 0, one column of polozenia [m] and of predkosci [m/s] each.
  /// All or none are added, also when memory runs out; returns the index of the first.
  std::size_t DodajPunkty(const TWiersz<T>& masy, const Macierz& polozenia, const Macierz& predkosci) {
    return DodajPunktyZ("TZbiorPunktowMaterialnych::DodajPunkty", masy, polozenia, predkosci);
  }

  /// Joins points a and b with a damped spring whose rest length is their current distance.
  std::size_t DodajSprezyne(std::size_t a, std::size_t b, T sztywnosc, T tlumienie) {
    if (!SprawdzKonce("TZbiorPunktowMaterialnych::DodajSprezyne", a, b)) return NiepoprawnyIndeks;
    return DodajSprezyne(a, b, sztywnosc, tlumienie, (p_.polozenie.col(b) - p_.polozenie.col(a)).norm());
  }

  /// Joins a and b with a damped spring: sztywnosc k [N/m] >= 0, tlumienie c [N s/m] >= 0,
  /// dlugoscSwobodna L [m] >= 0. Returns the spring's index.
  std::size_t DodajSprezyne(std::size_t a, std::size_t b, T sztywnosc, T tlumienie, T dlugoscSwobodna) {
    constexpr const char* gdzie = "TZbiorPunktowMaterialnych::DodajSprezyne";
    if (!SprawdzKonce(gdzie, a, b) || !detail::WymagajNieujemnej(gdzie, "sztywnosc", sztywnosc) ||
        !detail::WymagajNieujemnej(gdzie, "tlumienie", tlumienie) ||
        !detail::WymagajNieujemnej(gdzie, "dlugoscSwobodna", dlugoscSwobodna))
      return NiepoprawnyIndeks;
    uklad_.Rezerwuj(LiczbaSprezyn() + 1, LiczbaPunktow(), Sprezyny().Materialy().size() + 1);
    const std::size_t s = sily_.template Pobierz<TSprezyny<T, D>>().Dodaj(
        a, b, TMaterialSprezyny<T>{sztywnosc, tlumienie, dlugoscSwobodna});
    ukladAktualny_ = false;
    Zmieniono();
    return s;
  }

  /// Replaces a registered force (forces/forces.hpp) after checking it, e.g. a wind:
  /// zbior.UstawSile(TWiatr<double>{0.1, {5, 0, 0}}). Springs are added with DodajSprezyne.
  template <template <typename, int> class S>
  void UstawSile(S<T, D> sila) {
    UstawSileZ("TZbiorPunktowMaterialnych::UstawSile", std::move(sila));
  }
  /// A registered force as it is now, e.g. zbior.Sila<TGrawitacja>().przyspieszenie.
  template <template <typename, int> class S>
  const S<T, D>& Sila() const { return sily_.template Pobierz<S<T, D>>(); }
  /// Every registered force, for code that loops over them (the energy ledger).
  const TSilyZbioru<T, D>& Sily() const { return sily_; }

  /// Uniform gravitational acceleration g [m/s^2], eq. (4): F = m g on every point. Default 0.
  void UstawGrawitacje(const Wektor& grawitacja) {
    UstawSileZ("TZbiorPunktowMaterialnych::UstawGrawitacje", TGrawitacja<T, D>{grawitacja});
  }
  /// Linear drag coefficient gamma [N s/m] >= 0: F = -gamma v on every point. Default 0.
  void UstawOporLiniowy(T gamma) {
    UstawSileZ("TZbiorPunktowMaterialnych::UstawOporLiniowy", TOporLiniowy<T, D>{gamma});
  }
  /// The article's harmonic force, eq. (5), towards an anchor: F = -k (r_i - r0) [N].
  void DodajKotwice(std::size_t indeks, T sztywnosc, const Wektor& polozenieKotwicy) {
    TKotwice<T, D> kotwice = Sila<TKotwice>();
    kotwice.kotwice.push_back({indeks, sztywnosc, polozenieKotwicy});
    UstawSileZ("TZbiorPunktowMaterialnych::DodajKotwice", std::move(kotwice));
  }
  /// A force F(i, r, v, t) [N] added on every point at every force evaluation; an empty function
  /// removes it. It must return finite values.
  void UstawSileUzytkownika(SilaUzytkownika sila) {
    UstawSileZ("TZbiorPunktowMaterialnych::UstawSileUzytkownika", TSilaUzytkownika<T, D>{std::move(sila)});
  }
  /// The article's mouse: joins point indeks to a target through a strongly damped zero-length
  /// spring, F = -k (r_i - cel) - c (v_i - v_cel) [N]. One grab at a time; a new one replaces it.
  void ChwycPunkt(std::size_t indeks, const Wektor& cel, T sztywnosc, T tlumienie) {
    UstawSileZ("TZbiorPunktowMaterialnych::ChwycPunkt",
               TChwyt<T, D>{TOpisChwytu<T, D>{indeks, cel, Wektor::Zero(), sztywnosc, tlumienie}});
  }
  /// Moves the grab target to cel [m], moving at predkoscCelu [m/s] (damping is relative to it).
  void PrzesunCelChwytu(const Wektor& cel, const Wektor& predkoscCelu = Wektor::Zero()) {
    std::optional<TOpisChwytu<T, D>> opis = OpisChwytu();
    if (!opis) {
      detail::Odrzuc("pointmass: TZbiorPunktowMaterialnych::PrzesunCelChwytu: no point is grabbed");
      return;
    }
    opis->cel = cel;
    opis->predkoscCelu = predkoscCelu;
    UstawSileZ("TZbiorPunktowMaterialnych::PrzesunCelChwytu", TChwyt<T, D>{opis});
  }
  /// Releases the grabbed point (nothing happens when none is grabbed).
  void PuscPunkt() { UstawSileZ("TZbiorPunktowMaterialnych::PuscPunkt", TChwyt<T, D>{}); }
  bool CzyChwycony() const { return Sila<TChwyt>().opis.has_value(); }
  /// The grab spring, or nullopt when nothing is grabbed.
  const std::optional<TOpisChwytu<T, D>>& OpisChwytu() const { return Sila<TChwyt>().opis; }

  /// Adds sila [N] to point indeks for the next step only (constant over it), then it is cleared.
  void DodajSileZewnetrzna(std::size_t indeks, const Wektor& sila) {
    constexpr const char* gdzie = "TZbiorPunktowMaterialnych::DodajSileZewnetrzna";
    if (!detail::WymagajIndeksu(gdzie, "indeks", indeks, LiczbaPunktow()) ||
        !detail::WymagajSkonczonej(gdzie, "sila", sila))
      return;
    zewnetrzna_.Dodaj(indeks, sila);
    przygotowany_ = false;
  }

  /// Pins point indeks where it is: it no longer moves, whatever the forces.
  void PrzypnijPunkt(std::size_t indeks) { Przypnij(indeks, Sciezka{}); }
  /// Moves point indeks kinematically along sciezka(t) [m] from now on (a hand, a hook).
  void PrzypnijPunkt(std::size_t indeks, Sciezka sciezka) {
    if (!sciezka) {
      detail::Odrzuc("pointmass: TZbiorPunktowMaterialnych::PrzypnijPunkt: sciezka is empty");
      return;
    }
    Przypnij(indeks, std::move(sciezka));
  }
  /// Frees a pinned point (nothing happens when it is not pinned).
  void OdepnijPunkt(std::size_t indeks) {
    if (!detail::WymagajIndeksu("TZbiorPunktowMaterialnych::OdepnijPunkt", "indeks", indeks,
                                LiczbaPunktow()))
      return;
    przypiecia_.Odepnij(indeks);
    p_.odwrotnaMasa(Eigen::Index(indeks)) = T(1) / p_.masa(Eigen::Index(indeks));
    Zmieniono();
  }
  /// Adds a contact plane (see plane_contact.hpp); its normal is normalised here.
  void DodajPlaszczyzne(const TPlaszczyzna<T, D>& plaszczyzna) {
    constexpr const char* gdzie = "TZbiorPunktowMaterialnych::DodajPlaszczyzne";
    if (!detail::WymagajSkonczonej(gdzie, "punkt", plaszczyzna.punkt) ||
        !detail::WymagajSkonczonej(gdzie, "normalna", plaszczyzna.normalna) ||
        !detail::WymagajDodatniej(gdzie, "|normalna|", plaszczyzna.normalna.norm()) ||
        !detail::WymagajPrzedzialu(gdzie, "restytucja", plaszczyzna.restytucja, T(0), T(1)) ||
        !detail::WymagajNieujemnej(gdzie, "tarcie", plaszczyzna.tarcie))
      return;
    plaszczyzny_.reserve(plaszczyzny_.size() + 1);
    plaszczyzny_.push_back(plaszczyzna);
    plaszczyzny_.back().normalna.normalize();
    przygotowany_ = false;
  }
  /// Teleports point indeks to polozenie [m]; Verlet restarts from (r, v) at the next step.
  void UstawPolozenie(std::size_t indeks, const Wektor& polozenie) {
    if (SprawdzPunkt("TZbiorPunktowMaterialnych::UstawPolozenie", "polozenie", indeks, polozenie))
      p_.polozenie.col(Eigen::Index(indeks)) = polozenie;
  }
  /// Sets the velocity [m/s] of point indeks at the current instant.
  void UstawPredkosc(std::size_t indeks, const Wektor& predkosc) {
    if (SprawdzPunkt("TZbiorPunktowMaterialnych::UstawPredkosc", "predkosc", indeks, predkosc))
      p_.predkosc.col(Eigen::Index(indeks)) = predkosc;
  }

  // ---- Stepping ------------------------------------------------------------------------------

  /// Computes the next state of every point from one consistent current state (all forces first),
  /// over krokCzasowy [s] > 0. The current state is unchanged until WykonajRuch().
  void PrzygotujRuch(T krokCzasowy, Algorytm algorytm) {
    constexpr const char* gdzie = "TZbiorPunktowMaterialnych::PrzygotujRuch";
    przygotowany_ = false;
    if (!detail::WymagajDodatniej(gdzie, "krokCzasowy", krokCzasowy) ||
        !detail::WymagajAlgorytmu(gdzie, algorytm))
      return;
    if (!ukladAktualny_) {
      uklad_.Zbuduj(Sprezyny().Lista(), Sprezyny().Materialy().size(), LiczbaPunktow());
      ukladAktualny_ = true;
    }
    UkladKroku u{*this};
    kroki::PrzygotujKrok(u, algorytm, krokCzasowy);
    przygotowany_ = true;
    przygotowanyKrok_ = krokCzasowy;
    przygotowanyAlgorytm_ = algorytm;
  }

  /// Commits the prepared state of every point. Rejected when nothing is prepared, or when the
  /// set was changed after PrzygotujRuch.
  void WykonajRuch() {
    if (!przygotowany_) {
      detail::Odrzuc("pointmass: TZbiorPunktowMaterialnych::WykonajRuch: no prepared motion (call PrzygotujRuch after the last change)");
      return;
    }
    pracaZewnetrznaKroku_ = zewnetrzna_.Aktywna() ? zewnetrzna_.Praca(p_.polozenie, p_.nastepnePolozenie,
                                                                     przypiecia_.Przypiete())
                                                  : T(0);
    p_.poprzedniePolozenie.swap(p_.polozenie);
    p_.polozenie.swap(p_.nastepnePolozenie);
    p_.predkosc.swap(p_.nastepnaPredkosc);
    const bool drugiegoRzedu = CzyDrugiegoRzedu(przygotowanyAlgorytm_);
    if (drugiegoRzedu) p_.sila.swap(p_.nastepnaSila);
    silaAktualna_ = drugiegoRzedu;
    historiaVerleta_ = przygotowanyAlgorytm_ == Algorytm::Verlet;
    if (historiaVerleta_ && (liczbaKontaktow_ > 0 || zewnetrzna_.Aktywna())) OdnowHistorieVerleta();
    zewnetrzna_.Wyczysc();
    krokPoprzedni_ = przygotowanyKrok_;
    ostatniAlgorytm_ = przygotowanyAlgorytm_;
    czas_ += przygotowanyKrok_;
    ++numerKroku_;
    przygotowany_ = false;
  }

  /// PrzygotujRuch then WykonajRuch.
  void Krok(T krokCzasowy, Algorytm algorytm) {
    PrzygotujRuch(krokCzasowy, algorytm);
    if (przygotowany_) WykonajRuch();
  }

  /// Opt-in parallel stepping on liczba threads in all (1, the default: the caller's thread only;
  /// at most 64). The result is bit-identical for every thread count (detail/spring_sweep.hpp).
  /// Sets whose forces call the user's code and small sets (detail/partition.hpp) step on the
  /// caller's thread. Starts or stops the threads here, never during a step.
  void UstawLiczbeWatkow(std::size_t liczba) {
    if (!detail::WymagajPrzedzialu("TZbiorPunktowMaterialnych::UstawLiczbeWatkow", "liczba",
                                   double(liczba), 1.0, 64.0))
      return;
    pula_.Ustaw(liczba);
  }
  std::size_t LiczbaWatkow() const { return pula_.Liczba(); }  ///< Set by UstawLiczbeWatkow.
  /// Evaluates every force with the plain reference loop (detail/reference_sweep.hpp): several
  /// times slower, equal to rounding; a debugging aid. On by default when POINTMASS_REFERENCE_SWEEP
  /// is defined.
  void UstawPrzemiatanieReferencyjne(bool referencyjne) { referencyjne_ = referencyjne; }

  // ---- State --------------------------------------------------------------------------------

  std::size_t LiczbaPunktow() const { return std::size_t(p_.polozenie.cols()); }
  std::size_t LiczbaSprezyn() const { return Sprezyny().Liczba(); }
  Wektor Polozenie(std::size_t i) const { return p_.polozenie.col(Sprawdzony(i)); }  ///< [m]
  Wektor Predkosc(std::size_t i) const { return p_.predkosc.col(Sprawdzony(i)); }    ///< [m/s]
  T Masa(std::size_t i) const { return p_.masa(Sprawdzony(i)); }                     ///< [kg]
  const Macierz& Polozenia() const { return p_.polozenie; }  ///< All positions, a column each [m].
  const Macierz& Predkosci() const { return p_.predkosc; }   ///< All velocities [m/s].
  const TWiersz<T>& Masy() const { return p_.masa; }         ///< All masses [kg].
  T Czas() const { return czas_; }                           ///< Sum of committed steps [s].
  std::size_t NumerKroku() const { return numerKroku_; }
  const Wektor& Grawitacja() const { return Sila<TGrawitacja>().przyspieszenie; }  ///< [m/s^2]
  T OporLiniowy() const { return Sila<TOporLiniowy>().wspolczynnik; }  ///< gamma [N s/m].
  const SilaUzytkownika& FunkcjaSilyUzytkownika() const { return Sila<TSilaUzytkownika>().funkcja; }
  std::size_t LiczbaKotwic() const { return Sila<TKotwice>().kotwice.size(); }
  TKotwica<T, D> OpisKotwicy(std::size_t k) const {
    if (!detail::WymagajIndeksu("TZbiorPunktowMaterialnych::OpisKotwicy", "k", k, LiczbaKotwic()))
      return {};
    return Sila<TKotwice>().kotwice[k];
  }
  /// Points that touched a plane in the last step.
  std::size_t LiczbaKontaktow() const { return liczbaKontaktow_; }
  /// Indices of the pinned points (fixed or on a path).
  std::vector<std::size_t> PunktyPrzypiete() const { return przypiecia_.Indeksy(); }
  /// Work [J] of the one-step external forces on the free points over the last committed step,
  /// F . (r(t+dt) - r(t)) (exact for a force constant over the step).
  T PracaSilZewnetrznychKroku() const { return pracaZewnetrznaKroku_; }
  /// Turns on (or off) the record of what contact resolution does to each touching free point,
  /// read by SkokiKontaktow() (the energy ledger's). Off by default: then a step does no extra work.
  void UstawZapisKontaktow(bool zapisuj) {
    zapisKontaktow_ = zapisuj;
    skokiKontaktow_.clear();
  }
  const std::vector<TSkokKontaktu<T, D>>& SkokiKontaktow() const { return skokiKontaktow_; }

  TOpisSprezyny<T> Sprezyna(std::size_t s) const {
    if (!detail::WymagajIndeksu("TZbiorPunktowMaterialnych::Sprezyna", "s", s, LiczbaSprezyn()))
      return {};
    return Sprezyny().Opis(s);
  }
  /// Current length |r_b - r_a| of spring s [m].
  T DlugoscSprezyny(std::size_t s) const {
    const TOpisSprezyny<T> opis = Sprezyna(s);
    return (p_.polozenie.col(Eigen::Index(opis.b)) - p_.polozenie.col(Eigen::Index(opis.a))).norm();
  }
  /// The sweep's spring layout: of the last step, or what the next step will build.
  TUkladSprezyn UkladSprezyn() const {
    if (ukladAktualny_) return uklad_.Opis();
    detail::TPasmaSprezyn uklad;
    uklad.Zbuduj(Sprezyny().Lista(), Sprezyny().Materialy().size(), LiczbaPunktow());
    return uklad.Opis();
  }

  // ---- Diagnostics (all at the instant Czas(); const, safe to call from several threads) ----

  /// K = sum m v^2 / 2 [J].
  T EnergiaKinetyczna() const {
    return (p_.predkosc.colwise().squaredNorm().array() * p_.masa).sum() / T(2);
  }
  T EnergiaPotencjalnaSprezyn() const { return Energia<TSprezyny>(); }     ///< sum k (|d| - L)^2 / 2 [J]
  T EnergiaPotencjalnaGrawitacji() const { return Energia<TGrawitacja>(); }  ///< -sum m g . r [J]
  T EnergiaPotencjalnaKotwic() const { return Energia<TKotwice>(); }       ///< sum k |r - r0|^2 / 2 [J]
  T EnergiaPotencjalnaChwytu() const { return Energia<TChwyt>(); }         ///< k |r - cel|^2 / 2 [J]
  /// The potential energy of every force that has one [J]; a user force has none known to the set.
  T EnergiaPotencjalna() const {
    T suma = T(0);
    sily_.DlaKazdej([&](const auto& s) { suma += s.template EnergiaPotencjalna<T>(Teraz(), {}); });
    return suma;
  }
  T EnergiaCalkowita() const { return EnergiaKinetyczna() + EnergiaPotencjalna(); }  ///< [J]
  /// Momentum p = sum m v [kg m/s].
  Wektor Ped() const { return p_.predkosc * p_.masa.matrix().transpose(); }
  /// Angular momentum about the origin, L = sum m r x v [kg m^2/s] (z only in 2-D).
  TMomentPedu<T, D> MomentPedu() const {
    TMomentPedu<T, D> suma = TMomentPedu<T, D>::Zero();
    for (Eigen::Index i = 0; i < p_.polozenie.cols(); ++i)
      suma += p_.masa(i) * Iloczyn<T, D>(p_.polozenie.col(i), p_.predkosc.col(i));
    return suma;
  }
  /// Centre of mass [m].
  Wektor SrodekMasy() const { return p_.polozenie * p_.masa.matrix().transpose() / p_.masa.sum(); }

  /// Largest time step [s] at which Euler-Cromer, Verlet and velocity Verlet stay bounded when
  /// nothing is damped: dt < 2 / w_max with Gershgorin's bound w_max^2 <= max_i k_i / m_i, k_i the
  /// forces' stiffness row sums (2 sum_springs k + anchors + grab). Conservative without damping
  /// (exact for one spring or one anchor); damping lowers the Verlets' limit below it, which
  /// GranicaStabilnosci takes into account. Infinite for a set without stiffness.
  T MaksymalnyStabilnyKrokBezTlumienia() const {
    const T omega2 = Gershgorin(SumyNaPunktach().first);
    return omega2 > T(0) ? T(2) / std::sqrt(omega2) : std::numeric_limits<T>::infinity();
  }
  /// The sharp stability limit of `algorytm` at the current state, with damping (stability.hpp).
  TGranicaStabilnosci<T> GranicaStabilnosci(Algorytm algorytm) const;
  /// GranicaStabilnosci(algorytm).krok [s].
  T MaksymalnyStabilnyKrok(Algorytm algorytm) const { return GranicaStabilnosci(algorytm).krok; }

  /// Health of the state and of the last step (computed on request, never during a step).
  TDiagnoza Diagnoza() const {
    TDiagnoza d;
    d.stanSkonczony = p_.polozenie.allFinite() && p_.predkosc.allFinite();
    d.krokWGranicyStabilnosci =
        numerKroku_ == 0 || krokPoprzedni_ <= MaksymalnyStabilnyKrok(ostatniAlgorytm_);
    return d;
  }

  /// Every registered force [N] on every point at state (r, v, t), without the one-step external
  /// forces: the forces a step evaluates (with the layout of the last step, or the reference loop
  /// before the first step after building).
  void ObliczSily(const Macierz& r, const Macierz& v, T t, Macierz& sila) const {
    constexpr const char* gdzie = "TZbiorPunktowMaterialnych::ObliczSily";
    if (std::size_t(r.cols()) != LiczbaPunktow() || v.cols() != r.cols()) {
      detail::Odrzucono(gdzie, "r.cols(), v.cols()", r.cols() + v.cols(),
                        "must both equal LiczbaPunktow()");
      return;
    }
    sila.resize(D, r.cols());
    const TChwila<T, D> chwila{r, v, t, p_.masa};
    if (ukladAktualny_ && !referencyjne_) {
      detail::Przemiataj(uklad_, sily_, chwila, sila, 0, LiczbaPunktow(), [](Eigen::Index, Eigen::Index) {});
    } else {
      detail::PrzemiatajReferencyjnie(sily_, chwila, sila);
    }
  }

 private:
  template <typename S>
  void UstawSileZ(const char* gdzie, S sila) {
    static_assert(!std::is_same_v<S, TSprezyny<T, D>>, "add springs with DodajSprezyne");
    if (!sila.Sprawdz(gdzie, LiczbaPunktow())) return;
    sily_.template Pobierz<S>() = std::move(sila);
    Zmieniono();
  }

  std::size_t DodajPunktyZ(const char* gdzie, const TWiersz<T>& masy, const Macierz& polozenia,
                           const Macierz& predkosci) {
    if (polozenia.cols() != masy.size() || predkosci.cols() != masy.size()) {
      detail::Odrzucono(gdzie, "polozenia.cols(), predkosci.cols()",
                        polozenia.cols() + predkosci.cols(), "must both equal masy.size()");
      return NiepoprawnyIndeks;
    }
    for (Eigen::Index i = 0; i < masy.size(); ++i)
      if (!detail::WymagajDodatniej(gdzie, "masa", masy(i))) return NiepoprawnyIndeks;
    if (!detail::WymagajSkonczonej(gdzie, "polozenie", polozenia) ||
        !detail::WymagajSkonczonej(gdzie, "predkosc", predkosci))
      return NiepoprawnyIndeks;
    const std::size_t n = LiczbaPunktow(), k = std::size_t(masy.size());
    // All or nothing: everything that allocates is built aside first.
    uklad_.Rezerwuj(LiczbaSprezyn(), n + k, Sprezyny().Materialy().size());
    Punkty nowe = p_.Powiekszone(masy, polozenia, predkosci);
    TSilaZewnetrzna<T, D> zewnetrzna = zewnetrzna_;
    zewnetrzna.ZmienLiczbePunktow(Eigen::Index(n + k));
    TPrzypiecia<T, D> przypiecia = przypiecia_;
    przypiecia.ZmienLiczbePunktow(n + k);
    p_ = std::move(nowe);
    zewnetrzna_ = std::move(zewnetrzna);
    przypiecia_ = std::move(przypiecia);
    ukladAktualny_ = false;
    Zmieniono();
    return n;
  }

  /// Everything the set keeps per point, one column (or entry) each.
  struct Punkty {
    Macierz polozenie, predkosc, poprzedniePolozenie;  ///< The state.
    TWiersz<T> masa, odwrotnaMasa;  ///< odwrotnaMasa is 0 on kinematic points: nothing moves them.
    Macierz nastepnePolozenie, nastepnaPredkosc, predkoscPrzewidywana;  ///< Prepared; scratch.
    Macierz sila, nastepnaSila, silaKroku;  ///< F of the state (kept by the Verlets), of the next.
    std::vector<unsigned char> kontakt;     ///< Touched a plane in the last step.

    /// A copy with the points (masy, r, v) appended.
    Punkty Powiekszone(const TWiersz<T>& masy, const Macierz& r, const Macierz& v) const {
      const Eigen::Index n = polozenie.cols(), k = masy.size();
      Punkty p;
      const auto dolacz = [n, k](Macierz& wynik, const Macierz& stare, const Macierz& nowe) {
        wynik.resize(D, n + k);
        wynik.leftCols(n) = stare;
        wynik.rightCols(k) = nowe;
      };
      dolacz(p.polozenie, polozenie, r);
      dolacz(p.predkosc, predkosc, v);
      dolacz(p.poprzedniePolozenie, poprzedniePolozenie, r);
      p.masa.resize(n + k);
      p.masa.head(n) = masa;
      p.masa.tail(k) = masy;
      p.odwrotnaMasa.resize(n + k);
      p.odwrotnaMasa.head(n) = odwrotnaMasa;
      p.odwrotnaMasa.tail(k) = masy.inverse();
      for (Macierz* m : {&p.nastepnePolozenie, &p.nastepnaPredkosc, &p.predkoscPrzewidywana, &p.sila,
                         &p.nastepnaSila, &p.silaKroku})
        m->resize(D, n + k);
      p.kontakt = kontakt;
      p.kontakt.resize(std::size_t(n + k), 0);
      return p;
    }
  };

  /// What kroki::PrzygotujKrok drives (steppers.hpp describes each member).
  struct UkladKroku {
    TZbiorPunktowMaterialnych& z;
    kroki::TStanKroku<Macierz> Stan() {
      return {z.p_.polozenie, z.p_.predkosc, z.p_.poprzedniePolozenie, z.p_.nastepnePolozenie,
              z.p_.nastepnaPredkosc, z.p_.predkoscPrzewidywana};
    }
    T KrokPoprzedni() const { return z.krokPoprzedni_; }
    bool HistoriaVerleta() const { return z.historiaVerleta_; }
    template <typename Dalej>
    void PrzyspieszeniaTeraz(Dalej&& dalej) {
      // Into nastepnaSila: a discarded first-order step leaves the Verlets' F(t) untouched.
      z.Przemiec(z.p_.polozenie, z.p_.predkosc, z.czas_, z.p_.nastepnaSila,
             [&](Eigen::Index q0, Eigen::Index n) { z.PrzyspieszenieBloku(z.p_.nastepnaSila, q0, n, dalej); });
    }
    void PrzygotujPrzyspieszenieTeraz() {
      if (!z.silaAktualna_) {
        z.Przemiec(z.p_.polozenie, z.p_.predkosc, z.czas_, z.p_.sila, [](Eigen::Index, Eigen::Index) {});
        z.silaAktualna_ = true;
      }
      if (z.zewnetrzna_.Aktywna()) z.p_.silaKroku = z.p_.sila + z.zewnetrzna_.Sily();
    }
    auto PrzyspieszenieTeraz() const {
      return z.Przyspieszenie(z.zewnetrzna_.Aktywna() ? z.p_.silaKroku : z.p_.sila);
    }
    auto PrzyspieszenieStanuTeraz() const { return z.Przyspieszenie(z.p_.sila); }
    void DodajDryfZewnetrzny(Macierz& r, T dt) const {
      if (z.zewnetrzna_.Aktywna()) r += z.Przyspieszenie(z.zewnetrzna_.Sily()) * (dt * dt / T(2));
    }
    template <typename Dalej>
    void PrzyspieszeniaPotem(const Macierz& r, const Macierz& v, T dt, Dalej&& dalej) {
      z.Przemiec(r, v, z.czas_ + dt, z.p_.nastepnaSila,
             [&](Eigen::Index q0, Eigen::Index n) { z.PrzyspieszenieBloku(z.p_.nastepnaSila, q0, n, dalej); });
    }
    void Kinematyka(T dt) {
      z.przypiecia_.UstawNastepne(z.czas_ + dt, dt, z.p_.polozenie, z.p_.nastepnePolozenie,
                                  z.p_.nastepnaPredkosc);
    }
    void Kontakty() {
      z.liczbaKontaktow_ = RozwiazKontakty(z.plaszczyzny_, z.przypiecia_.Maska(), z.p_.nastepnePolozenie,
                                           z.p_.nastepnaPredkosc, z.p_.kontakt,
                                           z.zapisKontaktow_ ? &z.skokiKontaktow_ : nullptr);
    }
  };

  const TSprezyny<T, D>& Sprezyny() const { return Sila<TSprezyny>(); }
  TChwila<T, D> Teraz() const { return {p_.polozenie, p_.predkosc, czas_, p_.masa}; }
  template <template <typename, int> class S>
  T Energia() const { return Sila<S>().template EnergiaPotencjalna<T>(Teraz(), {}); }

  /// The forces at (r, v, t) into sila, then koniec(q0, n) on each block as soon as it is final:
  /// the fast sweep on the set's threads, or the reference loop.
  template <typename Koniec>
  void Przemiec(const Macierz& r, const Macierz& v, T t, Macierz& sila, Koniec&& koniec) {
    const TChwila<T, D> chwila{r, v, t, p_.masa};
    if (referencyjne_) {
      detail::PrzemiatajReferencyjnie(sily_, chwila, sila);
      koniec(Eigen::Index(0), r.cols());
      return;
    }
    detail::NaCzesciach(pula_.Pula(), uklad_, LiczbaSprezyn(), sily_.TylkoJedenWatek(),
                        [&](std::size_t p0, std::size_t p1) {
                          detail::Przemiataj(uklad_, sily_, chwila, sila, p0, p1, koniec);
                        });
  }

  /// a = F / m as an unevaluated expression, fused into the formula's loop.
  auto Przyspieszenie(const Macierz& sila) const {
    return (sila.array().rowwise() * p_.odwrotnaMasa).matrix();
  }
  /// a = (F + this step's external forces) / m on block [q0, q0 + n), handed to dalej(q0, n, a).
  template <typename Dalej>
  void PrzyspieszenieBloku(const Macierz& sila, Eigen::Index q0, Eigen::Index n, Dalej& dalej) {
    const auto w = p_.odwrotnaMasa.segment(q0, n);
    if (zewnetrzna_.Aktywna()) {
      p_.silaKroku.middleCols(q0, n) = sila.middleCols(q0, n) + zewnetrzna_.Sily().middleCols(q0, n);
      dalej(q0, n, (p_.silaKroku.middleCols(q0, n).array().rowwise() * w).matrix());
    } else {
      dalej(q0, n, (sila.middleCols(q0, n).array().rowwise() * w).matrix());
    }
  }

  /// A contact or an external force changed velocity apart from the positions (a bounce, the
  /// second half-kick of an impulse): Verlet's previous position of those points is rebuilt from
  /// the new (r, v, a) by its second-order start, so that the next step carries the change.
  void OdnowHistorieVerleta() {
    for (Eigen::Index i = 0; i < p_.polozenie.cols(); ++i) {
      if (!p_.kontakt[std::size_t(i)] && !zewnetrzna_.NaPunkcie(i)) continue;
      Wektor start;
      calkowanie::VerletPoczatek(Wektor(p_.polozenie.col(i)), Wektor(p_.predkosc.col(i)),
                                 Wektor(p_.sila.col(i) * p_.odwrotnaMasa(i)), krokPoprzedni_, start);
      p_.poprzedniePolozenie.col(i) = start;
    }
  }

  bool SprawdzKonce(const char* gdzie, std::size_t a, std::size_t b) const {
    if (!detail::WymagajIndeksu(gdzie, "a", a, LiczbaPunktow()) ||
        !detail::WymagajIndeksu(gdzie, "b", b, LiczbaPunktow()))
      return false;
    return a != b || detail::Odrzucono(gdzie, "b", b, "must differ from a (a spring needs two points)");
  }
  /// Checks an edit of point indeks to `wartosc`; on success the state is about to change.
  bool SprawdzPunkt(const char* gdzie, const char* nazwa, std::size_t indeks, const Wektor& wartosc) {
    if (!detail::WymagajIndeksu(gdzie, "indeks", indeks, LiczbaPunktow()) ||
        !detail::WymagajSkonczonej(gdzie, nazwa, wartosc))
      return false;
    Zmieniono();
    return true;
  }
  std::size_t Sprawdzony(std::size_t i) const {
    return detail::WymagajIndeksu("TZbiorPunktowMaterialnych", "indeks", i, LiczbaPunktow()) ? i : 0;
  }

  void Przypnij(std::size_t indeks, Sciezka sciezka) {
    constexpr const char* gdzie = "TZbiorPunktowMaterialnych::PrzypnijPunkt";
    if (!detail::WymagajIndeksu(gdzie, "indeks", indeks, LiczbaPunktow())) return;
    const Eigen::Index i = Eigen::Index(indeks);
    const Wektor start = sciezka ? Wektor(sciezka(czas_)) : Wektor(p_.polozenie.col(i));
    if (!detail::WymagajSkonczonej(gdzie, "sciezka(Czas())", start)) return;
    przypiecia_.Przypnij(indeks, std::move(sciezka), start);
    p_.polozenie.col(i) = start;
    p_.predkosc.col(i).setZero();
    p_.odwrotnaMasa(i) = T(0);
    Zmieniono();
  }

  /// Per point, the forces' stiffness and damping row sums (K and C of Gershgorin's bound).
  std::pair<TWiersz<T>, TWiersz<T>> SumyNaPunktach() const {
    std::pair<TWiersz<T>, TWiersz<T>> sumy{TWiersz<T>::Zero(p_.masa.size()), TWiersz<T>::Zero(p_.masa.size())};
    sily_.DlaKazdej([&](const auto& s) { s.DodajSztywnoscPunktow(sumy.first, sumy.second); });
    return sumy;
  }
  /// Gershgorin's bound on the largest eigenvalue of M^-1 X from the per-point sums of X.
  T Gershgorin(const TWiersz<T>& suma) const {
    return p_.masa.size() ? (suma * p_.odwrotnaMasa).maxCoeff() : T(0);
  }

  /// Any change of state or forces: the cached force and Verlet's history no longer hold.
  void Zmieniono() {
    silaAktualna_ = false;
    historiaVerleta_ = false;
    przygotowany_ = false;
  }

  Punkty p_;
  TSilyZbioru<T, D> sily_;
  TSilaZewnetrzna<T, D> zewnetrzna_;
  TPrzypiecia<T, D> przypiecia_;
  std::vector<TPlaszczyzna<T, D>> plaszczyzny_;
  detail::TPasmaSprezyn uklad_;  ///< The sweep's layout, rebuilt by a step after building.
  detail::TUchwytPuli pula_;     ///< Threads of UstawLiczbeWatkow (none by default).
  T czas_ = T(0), krokPoprzedni_ = T(0), przygotowanyKrok_ = T(0);
  std::size_t numerKroku_ = 0, liczbaKontaktow_ = 0;
  Algorytm przygotowanyAlgorytm_ = Algorytm::EulerCromer, ostatniAlgorytm_ = Algorytm::EulerCromer;
  bool silaAktualna_ = false, historiaVerleta_ = false, przygotowany_ = false;
  bool ukladAktualny_ = true;
#ifdef POINTMASS_REFERENCE_SWEEP
  bool referencyjne_ = true;
#else
  bool referencyjne_ = false;
#endif
  // The energy ledger's hooks: read by diagnostics, never by the step itself.
  T pracaZewnetrznaKroku_ = T(0);
  bool zapisKontaktow_ = false;
  std::vector<TSkokKontaktu<T, D>> skokiKontaktow_;
};

template <typename T, int D>
TGranicaStabilnosci<T> TZbiorPunktowMaterialnych<T, D>::GranicaStabilnosci(Algorytm algorytm) const {
  TGranicaStabilnosci<T> g;
  if (!detail::WymagajAlgorytmu("TZbiorPunktowMaterialnych::GranicaStabilnosci", algorytm)) return g;
  const auto [sztywnosc, tlumienie] = SumyNaPunktach();
  const TChwila<T, D> teraz = Teraz();
  const detail::TNajwyzszyMod<T, D> mod = detail::NajwyzszyMod<T, D>(
      p_.odwrotnaMasa, [&](const Macierz& x, Macierz& y) {
        sily_.DlaKazdej([&](const auto& s) { s.DodajIloczynSztywnosci(teraz, x, y); });
      });
  const T omega2 = std::min(mod.omega2, Gershgorin(sztywnosc));
  g.omegaMax = std::sqrt(omega2);
  if (omega2 > T(0)) {
    // The top mode's damping rate x^T C x / x^T M x, with u = W^1/2 x its displacement.
    const Macierz u = (mod.ksztalt.array().rowwise() * p_.odwrotnaMasa.sqrt()).matrix();
    Macierz cu = Macierz::Zero(D, u.cols());
    sily_.DlaKazdej([&](const auto& s) { s.DodajIloczynTlumienia(teraz, u, cu); });
    g.tlumienieNajwyzszej = std::max(T(0), (u.array() * cu.array()).sum() / mod.ksztalt.squaredNorm());
  } else {
    g.tlumienieNajwyzszej = Gershgorin(tlumienie);
  }
  g.krok = detail::KrokStabilnyOscylatora(algorytm, omega2, g.tlumienieNajwyzszej);
  for (Eigen::Index i = 0; i < sztywnosc.size(); ++i)
    if (sztywnosc(i) > T(0) && p_.odwrotnaMasa(i) > T(0))
      g.stosunekTlumienia = std::min(g.stosunekTlumienia, tlumienie(i) / sztywnosc(i));
  if (algorytm == Algorytm::Euler) g.krok = std::min(g.krok, g.stosunekTlumienia);
  return g;
}

}  // namespace pointmass
