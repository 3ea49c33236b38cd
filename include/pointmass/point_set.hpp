#pragma once
/// \file
/// TZbiorPunktowMaterialnych: a set of point masses joined by damped springs (the article's elastic
/// cube), stored as structure-of-arrays Eigen matrices and stepped with whole-array expressions of
/// the same formulas that TPunktMaterialny uses.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "algorithm.hpp"
#include "integrators.hpp"
#include "plane_contact.hpp"
#include "spring.hpp"
#include "types.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "detail/validation.hpp"
#include "detail/stability.hpp"
#include "detail/parallel.hpp"

namespace pointmass {

/// Description of one spring of a set, as returned by TZbiorPunktowMaterialnych::Sprezyna.
template <typename T>
struct TOpisSprezyny {
  std::size_t a = 0;             ///< First end (point index).
  std::size_t b = 0;             ///< Second end (point index).
  TMaterialSprezyny<T> material;  ///< k [N/m], c [N s/m], L [m].
};

/// Description of the grab spring, as returned by TZbiorPunktowMaterialnych::OpisChwytu.
template <typename T, int D = 3>
struct TOpisChwytu {
  std::size_t indeks = 0;                           ///< Grabbed point.
  TWektor<T, D> cel = TWektor<T, D>::Zero();          ///< Target [m].
  TWektor<T, D> predkoscCelu = TWektor<T, D>::Zero();  ///< Target velocity [m/s].
  T sztywnosc = T(0);                               ///< k [N/m].
  T tlumienie = T(0);                               ///< c [N s/m].
};

/// Description of one anchor, F = -k (r - r0), as returned by TZbiorPunktowMaterialnych::OpisKotwicy.
template <typename T, int D = 3>
struct TOpisKotwicy {
  std::size_t indeks = 0;                         ///< Anchored point.
  T sztywnosc = T(0);                             ///< k [N/m].
  TWektor<T, D> polozenie = TWektor<T, D>::Zero();  ///< Anchor r0 [m].
};

/// What the contact resolution of the last step did to one point (recorded only when asked by
/// UstawZapisKontaktow, for the energy ledger): position and velocity after minus before [m, m/s].
template <typename T, int D = 3>
struct TSkokKontaktu {
  std::size_t indeks = 0;
  TWektor<T, D> skokPolozenia = TWektor<T, D>::Zero();
  TWektor<T, D> skokPredkosci = TWektor<T, D>::Zero();
};

/// What the set can tell about its own health without throwing (MuJoCo-style warnings).
struct TDiagnoza {
  bool stanSkonczony = true;         ///< Every position and velocity is finite.
  bool krokWGranicyStabilnosci = true;  ///< The last dt is within MaksymalnyStabilnyKrok(its algorithm).
};

/// How the springs of a set are laid out for its sweep (TZbiorPunktowMaterialnych::UkladSprezyn).
/// Springs in bands are evaluated as whole SIMD packets straight from the state; the others are
/// gathered one by one, several times slower. Number the points of a lattice row by row (as
/// scenes.hpp does) and nearly every spring lands in a band.
struct TUkladSprezyn {
  std::size_t pasma = 0;  ///< Bands: a 64-point block's springs of one offset and material.
  std::size_t sprezynyWPasmach = 0;   ///< Springs evaluated in bands.
  std::size_t sprezynyPozostale = 0;  ///< Springs gathered one by one.
  std::size_t bajtySprezyn = 0;  ///< Bytes of the layout a sweep reads (bands, list, offsets) [B].
};

/// A set of point masses (the article's TZbiorPunktowMaterialnych<T>) in D dimensions.
///
/// Forces: uniform gravity, harmonic anchors F = -k (r - r0) (eq. 5), linear drag -gamma v, damped
/// springs (spring.hpp), one grab spring to a moving target (the article's mouse), external forces
/// for the next step, and a user force function F(i, r, v, t). Pinned points follow a fixed position
/// or a path. Planes resolve contact with restitution and friction.
///
/// Instants. After every WykonajRuch(), positions, velocities and time belong to one instant for
/// all four algorithms, so energies and momenta are always of one instant. Verlet carries the
/// previous position and reports v(t) = (r(t) - r(t-dt))/dt + a(t) dt/2, its central difference
/// evaluated as soon as a(t) is known (integrators.hpp).
///
/// Velocity-dependent forces (damping, drag) at the end of a second-order step are evaluated with
/// the predicted velocity v(t+dt/2) + a(t) dt/2 (Groot and Warren's lambda = 1/2).
template <typename T, int D = 3>
class TZbiorPunktowMaterialnych {
  static_assert(D == 2 || D == 3, "pointmass supports 2-D and 3-D");

 public:
  using Skalar = T;
  using Wektor = TWektor<T, D>;
  using Macierz = TMacierz<T, D>;
  using SilaUzytkownika = std::function<Wektor(std::size_t indeks, const Wektor& polozenie,
                                               const Wektor& predkosc, T czas)>;
  using Sciezka = std::function<Wektor(T czas)>;
  static constexpr int Wymiar = D;
  /// Returned by DodajPunkt and DodajSprezyne when the call was rejected (only possible when a
  /// -fno-exceptions handler returns).
  static constexpr std::size_t NiepoprawnyIndeks = std::numeric_limits<std::size_t>::max();

  // ---- Building -------------------------------------------------------------------------------

  /// Adds a point of masa [kg] > 0 at polozenie [m] moving at predkosc [m/s]; returns its index.
  std::size_t DodajPunkt(T masa, const Wektor& polozenie, const Wektor& predkosc = Wektor::Zero()) {
    constexpr const char* gdzie = "TZbiorPunktowMaterialnych::DodajPunkt";
    if (!detail::WymagajDodatniej(gdzie, "masa", masa) ||
        !detail::WymagajSkonczonej(gdzie, "polozenie", polozenie) ||
        !detail::WymagajSkonczonej(gdzie, "predkosc", predkosc))
      return NiepoprawnyIndeks;
    const Eigen::Index n = polozenie_.cols();
    for (Macierz* m : {&polozenie_, &predkosc_, &poprzedniePolozenie_}) m->conservativeResize(D, n + 1);
    polozenie_.col(n) = polozenie;
    predkosc_.col(n) = predkosc;
    poprzedniePolozenie_.col(n) = polozenie;
    masa_.conservativeResize(n + 1);
    odwrotnaMasa_.conservativeResize(n + 1);
    masa_(n) = masa;
    odwrotnaMasa_(n) = T(1) / masa;
    silaZewnetrzna_.conservativeResize(D, n + 1);
    silaZewnetrzna_.col(n).setZero();
    for (Macierz* m : {&sila_, &nastepnaSila_, &silaKroku_, &nastepnePolozenie_, &nastepnaPredkosc_,
                       &predkoscPrzewidywana_})
      m->resize(D, n + 1);
    kontakt_.push_back(0);
    pierwszaSprezyna_.push_back(0);  // capacity for the spring layout, so a step never allocates
    RezerwujBloki();
    ulozone_ = false;
    Zmieniono();
    return static_cast<std::size_t>(n);
  }

  /// Adds many points at once: masy [kg] > 0, one column of polozenia [m] and of predkosci [m/s]
  /// per point. The same as DodajPunkt for each column in turn, but with one allocation per array
  /// instead of one per point (adding N points one by one copies O(N^2) bytes). All or none are
  /// added; returns the index of the first.
  std::size_t DodajPunkty(const TWiersz<T>& masy, const Macierz& polozenia, const Macierz& predkosci) {
    constexpr const char* gdzie = "TZbiorPunktowMaterialnych::DodajPunkty";
    if (polozenia.cols() != masy.size() || predkosci.cols() != masy.size()) {
      detail::Odrzucono(gdzie, "polozenia.cols(), predkosci.cols()", polozenia.cols() + predkosci.cols(),
                        "must both equal masy.size()");
      return NiepoprawnyIndeks;
    }
    for (Eigen::Index i = 0; i < masy.size(); ++i)
      if (!detail::WymagajDodatniej(gdzie, "masy(i)", masy(i))) return NiepoprawnyIndeks;
    if (!detail::WymagajSkonczonej(gdzie, "polozenia", polozenia) ||
        !detail::WymagajSkonczonej(gdzie, "predkosci", predkosci))
      return NiepoprawnyIndeks;
    const Eigen::Index n = polozenie_.cols(), k = masy.size();
    for (Macierz* m : {&polozenie_, &predkosc_, &poprzedniePolozenie_, &silaZewnetrzna_})
      m->conservativeResize(D, n + k);
    polozenie_.rightCols(k) = polozenia;
    predkosc_.rightCols(k) = predkosci;
    poprzedniePolozenie_.rightCols(k) = polozenia;
    silaZewnetrzna_.rightCols(k).setZero();
    masa_.conservativeResize(n + k);
    odwrotnaMasa_.conservativeResize(n + k);
    masa_.tail(k) = masy;
    odwrotnaMasa_.tail(k) = masy.inverse();
    for (Macierz* m : {&sila_, &nastepnaSila_, &silaKroku_, &nastepnePolozenie_, &nastepnaPredkosc_,
                       &predkoscPrzewidywana_})
      m->resize(D, n + k);
    kontakt_.resize(std::size_t(n + k), 0);
    pierwszaSprezyna_.resize(std::size_t(n + k) + 1, 0);
    RezerwujBloki();
    ulozone_ = false;
    Zmieniono();
    return static_cast<std::size_t>(n);
  }

  /// Joins points a and b with a damped spring whose rest length is their current distance.
  std::size_t DodajSprezyne(std::size_t a, std::size_t b, T sztywnosc, T tlumienie) {
    if (!SprawdzKonce("TZbiorPunktowMaterialnych::DodajSprezyne", a, b)) return NiepoprawnyIndeks;
    return DodajSprezyne(a, b, sztywnosc, tlumienie, (polozenie_.col(b) - polozenie_.col(a)).norm());
  }

  /// Joins a and b with a damped spring: sztywnosc k [N/m] >= 0, tlumienie c [N s/m] >= 0,
  /// dlugoscSwobodna L [m] >= 0. Returns the spring's index.
  std::size_t DodajSprezyne(std::size_t a, std::size_t b, T sztywnosc, T tlumienie,
                            T dlugoscSwobodna) {
    constexpr const char* gdzie = "TZbiorPunktowMaterialnych::DodajSprezyne";
    if (!SprawdzKonce(gdzie, a, b) || !detail::WymagajNieujemnej(gdzie, "sztywnosc", sztywnosc) ||
        !detail::WymagajNieujemnej(gdzie, "tlumienie", tlumienie) ||
        !detail::WymagajNieujemnej(gdzie, "dlugoscSwobodna", dlugoscSwobodna))
      return NiepoprawnyIndeks;
    const auto klucz = std::make_tuple(sztywnosc, tlumienie, dlugoscSwobodna);
    auto [pozycja, nowy] = indeksMaterialu_.try_emplace(klucz, std::uint32_t(materialy_.size()));
    if (nowy) materialy_.push_back({sztywnosc, tlumienie, dlugoscSwobodna});
    sprezyny_.push_back({std::uint32_t(a), std::uint32_t(b), pozycja->second});
    drugiKoniec_.push_back(0);  // capacity for the spring layout (see UlozSprezyny)
    if (sprezyny_.size() % std::size_t(kPas) == 1) pasma_.emplace_back();
    if (materialy_.size() <= kMaterialyWaskie) {
      materialWaski_.push_back(0);
    } else {
      materialSzeroki_.resize(sprezyny_.size());
    }
    ulozone_ = false;
    Zmieniono();
    return sprezyny_.size() - 1;
  }

  /// Uniform gravitational acceleration g [m/s^2], eq. (4): F = m g on every point. Default 0.
  void UstawGrawitacje(const Wektor& grawitacja) {
    if (!detail::WymagajSkonczonej("TZbiorPunktowMaterialnych::UstawGrawitacje", "grawitacja",
                                   grawitacja))
      return;
    grawitacja_ = grawitacja;
    Zmieniono();
  }

  /// Linear drag coefficient gamma [N s/m] >= 0: F = -gamma v on every point. Default 0.
  void UstawOporLiniowy(T gamma) {
    if (!detail::WymagajNieujemnej("TZbiorPunktowMaterialnych::UstawOporLiniowy", "gamma", gamma))
      return;
    opor_ = gamma;
    Zmieniono();
  }

  /// The article's harmonic force, eq. (5), towards an anchor: F = -k (r_i - r0) [N].
  void DodajKotwice(std::size_t indeks, T sztywnosc, const Wektor& polozenieKotwicy) {
    constexpr const char* gdzie = "TZbiorPunktowMaterialnych::DodajKotwice";
    if (!detail::WymagajIndeksu(gdzie, "indeks", indeks, LiczbaPunktow()) ||
        !detail::WymagajNieujemnej(gdzie, "sztywnosc", sztywnosc) ||
        !detail::WymagajSkonczonej(gdzie, "polozenieKotwicy", polozenieKotwicy))
      return;
    kotwice_.push_back({std::uint32_t(indeks), sztywnosc, polozenieKotwicy});
    Zmieniono();
  }

  /// Adds sila [N] to point indeks for the next step only (constant over it), then it is cleared.
  void DodajSileZewnetrzna(std::size_t indeks, const Wektor& sila) {
    constexpr const char* gdzie = "TZbiorPunktowMaterialnych::DodajSileZewnetrzna";
    if (!detail::WymagajIndeksu(gdzie, "indeks", indeks, LiczbaPunktow()) ||
        !detail::WymagajSkonczonej(gdzie, "sila", sila))
      return;
    silaZewnetrzna_.col(indeks) += sila;
    maSileZewnetrzna_ = true;
    przygotowany_ = false;
  }

  /// A force F(i, r, v, t) [N] added on every point at every force evaluation; an empty function
  /// removes it. It must return finite values.
  void UstawSileUzytkownika(SilaUzytkownika sila) {
    silaUzytkownika_ = std::move(sila);
    Zmieniono();
  }

  /// The article's mouse: joins point indeks to a target through a strongly damped zero-length
  /// spring, F = -k (r_i - cel) - c (v_i - v_cel) [N]. One grab at a time; a new one replaces it.
  void ChwycPunkt(std::size_t indeks, const Wektor& cel, T sztywnosc, T tlumienie) {
    constexpr const char* gdzie = "TZbiorPunktowMaterialnych::ChwycPunkt";
    if (!detail::WymagajIndeksu(gdzie, "indeks", indeks, LiczbaPunktow()) ||
        !detail::WymagajSkonczonej(gdzie, "cel", cel) ||
        !detail::WymagajNieujemnej(gdzie, "sztywnosc", sztywnosc) ||
        !detail::WymagajNieujemnej(gdzie, "tlumienie", tlumienie))
      return;
    chwyt_ = Chwyt{std::uint32_t(indeks), cel, Wektor::Zero(), sztywnosc, tlumienie};
    Zmieniono();
  }

  /// Moves the grab target to cel [m], moving at predkoscCelu [m/s] (damping is relative to it).
  void PrzesunCelChwytu(const Wektor& cel, const Wektor& predkoscCelu = Wektor::Zero()) {
    constexpr const char* gdzie = "TZbiorPunktowMaterialnych::PrzesunCelChwytu";
    if (!chwyt_) {
      detail::Odrzuc(std::string("pointmass: ") + gdzie + ": no point is grabbed");
      return;
    }
    if (!detail::WymagajSkonczonej(gdzie, "cel", cel) ||
        !detail::WymagajSkonczonej(gdzie, "predkoscCelu", predkoscCelu))
      return;
    chwyt_->cel = cel;
    chwyt_->predkoscCelu = predkoscCelu;
    Zmieniono();
  }

  /// Releases the grabbed point (nothing happens when none is grabbed).
  void PuscPunkt() {
    chwyt_.reset();
    Zmieniono();
  }

  bool CzyChwycony() const { return chwyt_.has_value(); }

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
    std::size_t zostaje = 0;
    for (auto& p : przypiecia_) {
      if (p.indeks != indeks) przypiecia_[zostaje++] = std::move(p);
    }
    przypiecia_.resize(zostaje);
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
    TPlaszczyzna<T, D> p = plaszczyzna;
    p.normalna.normalize();
    plaszczyzny_.push_back(p);
    przygotowany_ = false;
  }

  /// Teleports point indeks to polozenie [m]; Verlet restarts from (r, v) at the next step.
  void UstawPolozenie(std::size_t indeks, const Wektor& polozenie) {
    constexpr const char* gdzie = "TZbiorPunktowMaterialnych::UstawPolozenie";
    if (!detail::WymagajIndeksu(gdzie, "indeks", indeks, LiczbaPunktow()) ||
        !detail::WymagajSkonczonej(gdzie, "polozenie", polozenie))
      return;
    polozenie_.col(indeks) = polozenie;
    Zmieniono();
  }

  /// Sets the velocity [m/s] of point indeks at the current instant.
  void UstawPredkosc(std::size_t indeks, const Wektor& predkosc) {
    constexpr const char* gdzie = "TZbiorPunktowMaterialnych::UstawPredkosc";
    if (!detail::WymagajIndeksu(gdzie, "indeks", indeks, LiczbaPunktow()) ||
        !detail::WymagajSkonczonej(gdzie, "predkosc", predkosc))
      return;
    predkosc_.col(indeks) = predkosc;
    Zmieniono();
  }

  // ---- Stepping -------------------------------------------------------------------------------

  /// Computes the next state of every point from one consistent current state (all forces first),
  /// over krokCzasowy [s] > 0. The current state is unchanged until WykonajRuch().
  void PrzygotujRuch(T krokCzasowy, Algorytm algorytm) {
    constexpr const char* gdzie = "TZbiorPunktowMaterialnych::PrzygotujRuch";
    if (!detail::WymagajDodatniej(gdzie, "krokCzasowy", krokCzasowy) ||
        !detail::WymagajAlgorytmu(gdzie, algorytm))
      return;
    if (CzyDrugiegoRzedu(algorytm)) {
      PrzygotujDrugiegoRzedu(krokCzasowy, algorytm);
    } else {
      PrzygotujPierwszegoRzedu(krokCzasowy, algorytm);
    }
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
    pracaZewnetrznaKroku_ = maSileZewnetrzna_ ? PracaZewnetrznaPrzygotowana() : T(0);
    poprzedniePolozenie_.swap(polozenie_);
    polozenie_.swap(nastepnePolozenie_);
    predkosc_.swap(nastepnaPredkosc_);
    const bool drugiegoRzedu = CzyDrugiegoRzedu(przygotowanyAlgorytm_);
    if (drugiegoRzedu) sila_.swap(nastepnaSila_);
    silaAktualna_ = drugiegoRzedu;
    historiaVerleta_ = przygotowanyAlgorytm_ == Algorytm::Verlet;
    if (historiaVerleta_ && (liczbaKontaktow_ > 0 || maSileZewnetrzna_)) OdnowHistorieVerleta();
    if (maSileZewnetrzna_) silaZewnetrzna_.setZero();
    maSileZewnetrzna_ = false;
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
  /// at most 64). The result is bit-identical for every thread count: each thread owns a
  /// contiguous range of points and adds onto them the forces of every spring touching them, in
  /// the set's one fixed spring order, computing a spring that crosses two ranges on both sides
  /// (docs/performance.md). Sets with a user force (the function may not be thread-safe) and small
  /// sets (fewer than about 30,000 springs and points, where waking a thread costs more than it
  /// saves) step on the caller's thread. Starts or stops the threads here, never during a step.
  void UstawLiczbeWatkow(std::size_t liczba) {
    if (!detail::WymagajPrzedzialu("TZbiorPunktowMaterialnych::UstawLiczbeWatkow", "liczba",
                                   double(liczba), 1.0, double(kMaksymalnieWatkow)))
      return;
    pula_.Ustaw(liczba);
  }
  std::size_t LiczbaWatkow() const { return pula_.Liczba(); }  ///< Set by UstawLiczbeWatkow.

  // ---- State ----------------------------------------------------------------------------------

  std::size_t LiczbaPunktow() const { return static_cast<std::size_t>(polozenie_.cols()); }
  std::size_t LiczbaSprezyn() const { return sprezyny_.size(); }
  Wektor Polozenie(std::size_t i) const { return polozenie_.col(Sprawdzony(i)); }  ///< [m]
  Wektor Predkosc(std::size_t i) const { return predkosc_.col(Sprawdzony(i)); }    ///< [m/s]
  T Masa(std::size_t i) const { return masa_(Sprawdzony(i)); }                     ///< [kg]
  const Macierz& Polozenia() const { return polozenie_; }  ///< All positions, a column each [m].
  const Macierz& Predkosci() const { return predkosc_; }   ///< All velocities [m/s].
  const TWiersz<T>& Masy() const { return masa_; }          ///< All masses [kg].
  T Czas() const { return czas_; }                          ///< Sum of committed steps [s].
  std::size_t NumerKroku() const { return numerKroku_; }
  const Wektor& Grawitacja() const { return grawitacja_; }
  std::size_t LiczbaKontaktow() const { return liczbaKontaktow_; }  ///< Points that touched a plane in the last step.

  // Read-only views of the forces, for diagnostics such as the energy ledger (energy_ledger.hpp).
  T OporLiniowy() const { return opor_; }  ///< Drag coefficient gamma [N s/m].
  const SilaUzytkownika& FunkcjaSilyUzytkownika() const { return silaUzytkownika_; }
  /// The grab spring, or nullopt when nothing is grabbed.
  std::optional<TOpisChwytu<T, D>> OpisChwytu() const {
    if (!chwyt_) return std::nullopt;
    return TOpisChwytu<T, D>{chwyt_->indeks, chwyt_->cel, chwyt_->predkoscCelu, chwyt_->sztywnosc,
                             chwyt_->tlumienie};
  }
  std::size_t LiczbaKotwic() const { return kotwice_.size(); }
  TOpisKotwicy<T, D> OpisKotwicy(std::size_t k) const {
    if (k >= kotwice_.size()) {
      detail::Odrzucono("TZbiorPunktowMaterialnych::OpisKotwicy", "k", k, "is out of range");
      return {};
    }
    return {kotwice_[k].indeks, kotwice_[k].sztywnosc, kotwice_[k].polozenie};
  }
  /// Indices of the pinned points (fixed or on a path).
  std::vector<std::size_t> PunktyPrzypiete() const {
    std::vector<std::size_t> indeksy;
    for (const Przypiecie& p : przypiecia_) indeksy.push_back(p.indeks);
    return indeksy;
  }
  /// Work [J] of the one-step external forces (DodajSileZewnetrzna) on the free points over the
  /// last committed step, F . (r(t+dt) - r(t)) (exact for a force constant over the step). A force
  /// on a pinned point does no work on the set: its pin takes it.
  T PracaSilZewnetrznychKroku() const { return pracaZewnetrznaKroku_; }
  /// Turns on (or off) the record of what contact resolution does to each touching point, read by
  /// SkokiKontaktow(). Off by default: then a step does no extra work.
  void UstawZapisKontaktow(bool zapisuj) {
    zapisKontaktow_ = zapisuj;
    skokiKontaktow_.clear();
  }
  /// Contact jumps of the last prepared step (empty unless UstawZapisKontaktow(true)); entries of
  /// points that a pin then moved are included and must be ignored by the reader.
  const std::vector<TSkokKontaktu<T, D>>& SkokiKontaktow() const { return skokiKontaktow_; }

  TOpisSprezyny<T> Sprezyna(std::size_t s) const {
    if (s >= sprezyny_.size()) {
      detail::Odrzucono("TZbiorPunktowMaterialnych::Sprezyna", "s", s, "is out of range");
      return {};
    }
    return {sprezyny_[s].a, sprezyny_[s].b, materialy_[sprezyny_[s].material]};
  }

  /// Current length |r_b - r_a| of spring s [m].
  T DlugoscSprezyny(std::size_t s) const {
    const TOpisSprezyny<T> opis = Sprezyna(s);
    return (polozenie_.col(opis.b) - polozenie_.col(opis.a)).norm();
  }

  // ---- Diagnostics (all at the instant Czas()) ------------------------------------------------

  /// K = sum m v^2 / 2 [J].
  T EnergiaKinetyczna() const {
    return (predkosc_.colwise().squaredNorm().array() * masa_).sum() / T(2);
  }
  /// Sum over springs of k (|d| - L)^2 / 2 [J].
  T EnergiaPotencjalnaSprezyn() const {
    T suma = T(0);
    for (const Sprezyna_& s : sprezyny_)
      suma += EnergiaSprezyny(polozenie_.col(s.b) - polozenie_.col(s.a), materialy_[s.material]);
    return suma;
  }
  /// -sum m g . r [J] (zero at the origin).
  T EnergiaPotencjalnaGrawitacji() const {
    return -(grawitacja_.transpose() * polozenie_ * masa_.matrix().transpose())(0);
  }
  /// Sum over anchors of k |r - r0|^2 / 2 [J].
  T EnergiaPotencjalnaKotwic() const {
    T suma = T(0);
    for (const Kotwica& k : kotwice_)
      suma += k.sztywnosc * (polozenie_.col(k.indeks) - k.polozenie).squaredNorm() / T(2);
    return suma;
  }
  /// k |r - cel|^2 / 2 of the grab spring [J], 0 when nothing is grabbed.
  T EnergiaPotencjalnaChwytu() const {
    if (!chwyt_) return T(0);
    return chwyt_->sztywnosc * (polozenie_.col(chwyt_->indeks) - chwyt_->cel).squaredNorm() / T(2);
  }
  /// Springs + gravity + anchors + grab [J]; a user force has no potential known to the set.
  T EnergiaPotencjalna() const {
    return EnergiaPotencjalnaSprezyn() + EnergiaPotencjalnaGrawitacji() +
           EnergiaPotencjalnaKotwic() + EnergiaPotencjalnaChwytu();
  }
  T EnergiaCalkowita() const { return EnergiaKinetyczna() + EnergiaPotencjalna(); }  ///< [J]
  /// Momentum p = sum m v [kg m/s].
  Wektor Ped() const { return predkosc_ * masa_.matrix().transpose(); }
  /// Angular momentum about the origin, L = sum m r x v [kg m^2/s] (z only in 2-D).
  TMomentPedu<T, D> MomentPedu() const {
    TMomentPedu<T, D> suma = TMomentPedu<T, D>::Zero();
    for (Eigen::Index i = 0; i < polozenie_.cols(); ++i)
      suma += masa_(i) * Iloczyn<T, D>(polozenie_.col(i), predkosc_.col(i));
    return suma;
  }
  /// Centre of mass [m].
  Wektor SrodekMasy() const {
    return polozenie_ * masa_.matrix().transpose() / masa_.sum();
  }

  /// Largest time step [s] at which Euler-Cromer, Verlet and velocity Verlet stay bounded on the
  /// undamped springs and anchors: dt < 2 / w_max, with the Gershgorin bound on M^-1 K,
  /// w_max^2 <= max_i (2 sum_springs k + sum_anchors k + k_grab) / m_i. Conservative without
  /// damping (exact for one spring or one anchor); damping lowers the Verlets' limit, which the
  /// overload with an Algorytm takes into account. Infinite for a set without stiffness.
  T MaksymalnyStabilnyKrok() const {
    const T omega2 = GershgorinNaPunkt(SumaNaPunktach(true));
    return omega2 > T(0) ? T(2) / std::sqrt(omega2) : std::numeric_limits<T>::infinity();
  }

  /// Largest stable time step [s] of `algorytm` with damping: the exact limit of the damped
  /// oscillator x'' = -w^2 x - gamma x' (detail/stability.hpp) for w^2 as above and gamma the same
  /// Gershgorin bound on M^-1 C, max_i (2 sum_springs c + c_grab + gamma_drag) / m_i. The stiffest
  /// point's stiffness and damping are taken as one mode: exact for one damped spring or anchor, a
  /// lower bound for Euler-Cromer and the Verlets, whose limit falls as either grows. Explicit
  /// Euler's limit grows with damping (dt < gamma / w^2), so for it this is an estimate; without
  /// damping it is 0.
  T MaksymalnyStabilnyKrok(Algorytm algorytm) const {
    if (!detail::WymagajAlgorytmu("TZbiorPunktowMaterialnych::MaksymalnyStabilnyKrok", algorytm))
      return T(0);
    TWiersz<T> tlumienie = SumaNaPunktach(false);
    if (masa_.size()) tlumienie += opor_;
    return detail::KrokStabilnyOscylatora(algorytm, GershgorinNaPunkt(SumaNaPunktach(true)),
                                          GershgorinNaPunkt(tlumienie));
  }

  /// Health of the state and of the last step (computed on request, never during a step).
  TDiagnoza Diagnoza() const {
    TDiagnoza d;
    d.stanSkonczony = polozenie_.allFinite() && predkosc_.allFinite();
    d.krokWGranicyStabilnosci = krokPoprzedni_ <= MaksymalnyStabilnyKrok(ostatniAlgorytm_);
    return d;
  }

  /// The sweep's spring layout (built on first use after springs or points were added).
  TUkladSprezyn UkladSprezyn() const {
    UlozSprezyny();
    TUkladSprezyn u;
    const std::size_t bloki = LiczbaBlokow();
    u.pasma = pasmoBloku_[bloki];
    u.sprezynyPozostale = pierwszaSprezyna_[LiczbaPunktow()];
    u.sprezynyWPasmach = sprezyny_.size() - u.sprezynyPozostale;
    const std::size_t materialu = materialy_.size() <= kMaterialyWaskie ? 1 : 4;
    u.bajtySprezyn = u.pasma * sizeof(Pasmo) + u.sprezynyPozostale * (4 + materialu) +
                     (LiczbaPunktow() + 1) * 4 + (bloki + 1) * 4;
    return u;
  }

  /// All forces [N] on every point at state (r, v, t), without the one-step external forces.
  /// The set's only force routine: stepping, tests and benchmarks all call it.
  /// Per point, in this order: gravity m g, drag -gamma v, anchors, the springs (spring.hpp's
  /// force, each spring once, in the set's fixed spring order: by block of 64 lower ends, in a
  /// block its bands, then its other springs by lower end and as added), the grab, the user force.
  /// Stepping evaluates exactly this, fused with the integrator, so that each point is finished
  /// while it is still in cache. The first call after springs or points were
  /// added builds the spring layout (UlozSprezyny), so do not call it from two threads at once
  /// before the set has stepped or computed forces once.
  void ObliczSily(const Macierz& r, const Macierz& v, T t, Macierz& sila) const {
    UlozSprezyny();
    sila.resize(D, r.cols());
    Przemiataj(r, v, t, sila, 0, LiczbaPunktow(), [](Eigen::Index, Eigen::Index) {});
  }

 private:
  struct Sprezyna_ {
    std::uint32_t a, b, material;
  };
  struct Kotwica {
    std::uint32_t indeks;
    T sztywnosc;
    Wektor polozenie;
  };
  struct Chwyt {
    std::uint32_t indeks;
    Wektor cel, predkoscCelu;
    T sztywnosc, tlumienie;
  };
  struct Przypiecie {
    std::uint32_t indeks;
    Sciezka sciezka;  ///< Empty: fixed at polozenie.
    Wektor polozenie;
    Wektor PolozenieW(T t) const { return sciezka ? sciezka(t) : polozenie; }
  };

  /// Capacity of the per-block layout for the points added so far (UlozSprezyny never allocates).
  void RezerwujBloki() {
    if (pasmoBloku_.size() < LiczbaBlokow() + 1) {
      pasmoBloku_.resize(LiczbaBlokow() + 1);
      sprezynyPrzedBlokiem_.resize(LiczbaBlokow() + 1);
    }
  }

  bool SprawdzKonce(const char* gdzie, std::size_t a, std::size_t b) const {
    if (!detail::WymagajIndeksu(gdzie, "a", a, LiczbaPunktow()) ||
        !detail::WymagajIndeksu(gdzie, "b", b, LiczbaPunktow()))
      return false;
    return a != b || detail::Odrzucono(gdzie, "b", b, "must differ from a (a spring needs two points)");
  }

  /// Per point: 2 sum of the springs' k (or c), plus the anchors' k and the grab's k (or c).
  TWiersz<T> SumaNaPunktach(bool sztywnosc) const {
    TWiersz<T> suma = TWiersz<T>::Zero(masa_.size());
    for (const Sprezyna_& s : sprezyny_) {
      const TMaterialSprezyny<T>& m = materialy_[s.material];
      const T wartosc = T(2) * (sztywnosc ? m.sztywnosc : m.tlumienie);
      suma(s.a) += wartosc;
      suma(s.b) += wartosc;
    }
    if (sztywnosc)
      for (const Kotwica& k : kotwice_) suma(k.indeks) += k.sztywnosc;
    if (chwyt_) suma(chwyt_->indeks) += sztywnosc ? chwyt_->sztywnosc : chwyt_->tlumienie;
    return suma;
  }

  /// Gershgorin's bound on the largest eigenvalue of M^-1 X from the per-point sums of X [1/s^2, 1/s].
  T GershgorinNaPunkt(const TWiersz<T>& suma) const {
    return masa_.size() ? (suma * odwrotnaMasa_).maxCoeff() : T(0);
  }

  std::size_t Sprawdzony(std::size_t i) const {
    return detail::WymagajIndeksu("TZbiorPunktowMaterialnych", "indeks", i, LiczbaPunktow()) ? i : 0;
  }

  /// Energy-ledger hook: work of this step's external forces on the free points over the
  /// prepared displacement, sum F . (r(t+dt) - r(t)) [J]; called only when there are any.
  T PracaZewnetrznaPrzygotowana() const {
    T praca = (silaZewnetrzna_.array() * (nastepnePolozenie_ - polozenie_).array()).sum();
    for (const Przypiecie& p : przypiecia_)
      praca -= silaZewnetrzna_.col(p.indeks).dot(nastepnePolozenie_.col(p.indeks) - polozenie_.col(p.indeks));
    return praca;
  }

  void Przypnij(std::size_t indeks, Sciezka sciezka) {
    constexpr const char* gdzie = "TZbiorPunktowMaterialnych::PrzypnijPunkt";
    if (!detail::WymagajIndeksu(gdzie, "indeks", indeks, LiczbaPunktow())) return;
    const Wektor start = sciezka ? Wektor(sciezka(czas_)) : Wektor(polozenie_.col(indeks));
    if (!detail::WymagajSkonczonej(gdzie, "sciezka(Czas())", start)) return;
    OdepnijPunkt(indeks);
    przypiecia_.push_back({std::uint32_t(indeks), std::move(sciezka), start});
    polozenie_.col(indeks) = start;
    predkosc_.col(indeks).setZero();
    Zmieniono();
  }

  /// Any change of state or forces: the cached force and Verlet's history no longer hold.
  void Zmieniono() {
    silaAktualna_ = false;
    historiaVerleta_ = false;
    przygotowany_ = false;
  }

  /// The force over the step: the state's force plus this step's external forces.
  const Macierz& SilaKroku(const Macierz& silaStanu) {
    if (!maSileZewnetrzna_) return silaStanu;
    silaKroku_ = silaStanu + silaZewnetrzna_;
    return silaKroku_;
  }

  /// a = F / m as an unevaluated expression, fused into the integrator's loop.
  auto Przyspieszenie(const Macierz& sila) const {
    return (sila.array().rowwise() * odwrotnaMasa_).matrix();
  }

  // ---- The spring sweep (the hot loop) --------------------------------------------------------
  //
  // Layout. The springs are kept twice: sprezyny_ as added (what Sprezyna(s) reports) and, for the
  // sweep, oriented from their lower end a to their higher end b (exact: d -> -d flips f bit for
  // bit) and grouped by the block of kBlok = 64 lower ends they start in. In a block, the springs
  // that share their index offset b - a and their material form a band (Pasmo): a 64-bit mask of
  // the lower ends that have such a spring, 16 bytes for up to 64 springs. A lattice numbered row by
  // row (rope, cloth, jelly cube) is almost all bands: the cube has 13 a block, a quarter of a byte
  // a spring. A band is evaluated kPas lower ends at a time straight from the rows of r and v (the
  // matrices are row-major), as whole SIMD packets: no gather, no index. The springs that form no
  // band (fewer than kPas alike in a block, duplicates, packets reaching past the last point) stay
  // in a CSR list by lower end (32-bit higher end, 8-bit material while there are at most 256
  // materials, else 32), gathered kPaczka at a time. The sweep touches points in a window of
  // zasieg_ = max(b - a) behind its front, which stays in cache (the cube: n^2 + n + 1 points).
  //
  // Determinism. A part of the work is a contiguous range of points [p0, p1) on the kBlok grid. It
  // initialises the forces of its points, then walks the blocks of lower ends from p0 - zasieg_ to
  // p1 in the one fixed order (per block: its bands packet by packet, then its CSR springs) and adds
  // each spring onto those of its ends that it owns (a spring across two ranges is computed by
  // both). Each spring's force is the same whatever packet lane it takes, so every point receives
  // the same terms in the same order whatever the number of parts: the same bits on 1, 2 or 64
  // threads.

  static constexpr std::size_t kMaterialyWaskie = 256;  ///< Up to this many: 8-bit material index.
  static constexpr Eigen::Index kBlok = 64;  ///< Points finished together; ranges lie on this grid.
  static constexpr int kPas = 16;            ///< Lower ends of a band evaluated together in SIMD.
  static constexpr int kPaczka = 64;         ///< CSR springs gathered for one SIMD evaluation.
  static constexpr int kKandydaci = 32;  ///< Distinct (offset, material) pairs a block may band.
  static constexpr std::size_t kMaksymalnieWatkow = 64;
  /// Below this many springs plus points one thread steps: waking a second one costs more.
  static constexpr std::size_t kProgWatkow = 30000;

  /// The springs of one block that share offset and material: bit j of maska is lower end q0 + j.
  struct Pasmo {
    std::uint64_t maska;
    std::uint32_t przesuniecie;  ///< b - a.
    std::uint32_t material;
  };
  using Pas = Eigen::Array<T, kPas, 1>;
  using MapaPasa = Eigen::Map<Pas>;
  using StalaMapaPasa = Eigen::Map<const Pas>;

  using Osemka = Eigen::Array<T, 8, 1>;
  /// Row m of the table is 1 in the lanes whose bit is set in m: which of 8 lanes are springs.
  static const std::array<std::array<T, 8>, 256>& MaskiPasm() {
    static const std::array<std::array<T, 8>, 256> tabela = [] {
      std::array<std::array<T, 8>, 256> t{};
      for (unsigned m = 0; m < 256; ++m)
        for (unsigned j = 0; j < 8; ++j) t[m][j] = T((m >> j) & 1u);
      return t;
    }();
    return tabela;
  }
  static constexpr std::uint64_t kBityPasa =
      kPas == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << kPas) - 1;

  std::size_t LiczbaBlokow() const {
    return (LiczbaPunktow() + std::size_t(kBlok) - 1) / std::size_t(kBlok);
  }

  /// Builds the sweep's spring layout after springs or points were added: a stable counting sort
  /// by lower end, then per block the bands and the rest compacted in place; O(springs + points),
  /// in storage reserved while building.
  void UlozSprezyny() const {
    if (ulozone_) return;
    const std::size_t n = LiczbaPunktow();
    const bool waskie = materialy_.size() <= kMaterialyWaskie;
    pierwszaSprezyna_.assign(n + 1, 0);
    std::uint32_t* pierwsza = pierwszaSprezyna_.data();
    for (const Sprezyna_& s : sprezyny_) ++pierwsza[std::min(s.a, s.b)];
    std::uint32_t suma = 0;
    for (std::size_t p = 0; p < n; ++p) {
      suma += pierwsza[p];
      pierwsza[p] = suma;  // end of group p; the pass below turns it into its start
    }
    pierwsza[n] = suma;
    zasieg_ = 0;
    for (std::size_t i = sprezyny_.size(); i-- > 0;) {
      const Sprezyna_& s = sprezyny_[i];
      const std::uint32_t dolny = std::min(s.a, s.b), gorny = std::max(s.a, s.b);
      const std::uint32_t pozycja = --pierwsza[dolny];
      drugiKoniec_[pozycja] = gorny;
      UstawMaterial(waskie, pozycja, s.material);
      zasieg_ = std::max<std::size_t>(zasieg_, gorny - dolny);
    }
    std::size_t liczbaPasm = 0, zapis = 0;
    for (std::size_t blok = 0, bloki = LiczbaBlokow(); blok <= bloki; ++blok) {
      pasmoBloku_[blok] = std::uint32_t(liczbaPasm);
      sprezynyPrzedBlokiem_[blok] = pierwsza[std::min(n, blok * std::size_t(kBlok))];
      if (blok < bloki) UlozBlok(blok, waskie, liczbaPasm, zapis);
    }
    pierwsza[n] = std::uint32_t(zapis);
    ulozone_ = true;
  }

  void UstawMaterial(bool waskie, std::size_t pozycja, std::uint32_t material) const {
    if (waskie) {
      materialWaski_[pozycja] = static_cast<std::uint8_t>(material);
    } else {
      materialSzeroki_[pozycja] = material;
    }
  }

  /// One block of UlozSprezyny: finds its bands (at least kPas springs alike whose packets stay
  /// inside the set) and moves its other springs down to zapis in the CSR list.
  void UlozBlok(std::size_t blok, bool waskie, std::size_t& liczbaPasm, std::size_t& zapis) const {
    struct Kandydat {
      std::uint32_t przesuniecie, material;
      std::uint64_t maska, wolne;  ///< wolne: bits not yet claimed by a spring.
    };
    std::array<Kandydat, kKandydaci> kandydaci;
    int liczba = 0;
    const std::size_t n = LiczbaPunktow(), q0 = blok * std::size_t(kBlok);
    const std::size_t q1 = std::min(n, q0 + std::size_t(kBlok));
    std::uint32_t* pierwsza = pierwszaSprezyna_.data();
    const auto material = [&](std::size_t s) {
      return waskie ? std::uint32_t(materialWaski_[s]) : materialSzeroki_[s];
    };
    const auto znajdz = [&](std::uint32_t przesuniecie, std::uint32_t m) -> Kandydat* {
      for (int i = 0; i < liczba; ++i) {
        Kandydat& k = kandydaci[std::size_t(i)];
        if (k.przesuniecie == przesuniecie && k.material == m) return &k;
      }
      return nullptr;
    };
    for (std::size_t a = q0; a < q1; ++a) {
      for (std::uint32_t s = pierwsza[a]; s < pierwsza[a + 1]; ++s) {
        const std::uint32_t przesuniecie = drugiKoniec_[s] - std::uint32_t(a), m = material(s);
        Kandydat* k = znajdz(przesuniecie, m);
        if (!k && liczba < kKandydaci)
          k = &(kandydaci[std::size_t(liczba++)] = {przesuniecie, m, 0, 0});
        if (k) k->maska |= std::uint64_t(1) << (a - q0);
      }
    }
    for (int i = 0; i < liczba; ++i) {
      Kandydat& k = kandydaci[std::size_t(i)];
      for (std::size_t c = 0; c < std::size_t(kBlok); c += std::size_t(kPas))
        if (q0 + c + std::size_t(kPas) + k.przesuniecie > n) k.maska &= ~(kBityPasa << c);
      if (Bity(k.maska) < kPas) k.maska = 0;
      k.wolne = k.maska;
      if (k.maska) pasma_[liczbaPasm++] = {k.maska, k.przesuniecie, k.material};
    }
    for (std::size_t a = q0; a < q1; ++a) {
      const std::uint32_t od = pierwsza[a], doS = pierwsza[a + 1];
      pierwsza[a] = std::uint32_t(zapis);
      for (std::uint32_t s = od; s < doS; ++s) {
        const std::uint32_t m = material(s);
        Kandydat* k = znajdz(drugiKoniec_[s] - std::uint32_t(a), m);
        const std::uint64_t bit = std::uint64_t(1) << (a - q0);
        if (k && (k->wolne & bit)) {
          k->wolne &= ~bit;  // this spring is the band's; a duplicate stays in the list
          continue;
        }
        drugiKoniec_[zapis] = drugiKoniec_[s];
        UstawMaterial(waskie, zapis, m);
        ++zapis;
      }
    }
  }

  static int Bity(std::uint64_t x) {
    int liczba = 0;
    for (; x; x &= x - 1) ++liczba;
    return liczba;
  }

  /// Runs praca(p0, p1) on every part of the points, on the set's threads when they pay.
  template <typename Praca>
  void NaWatkach(Praca&& praca) {
    const std::size_t n = LiczbaPunktow();
    detail::TPulaWatkow* pula = pula_.Pula();
    if (!pula || silaUzytkownika_ || n + sprezyny_.size() < kProgWatkow) {
      praca(std::size_t(0), n);
      return;
    }
    const std::size_t czesci = pula->Liczba();
    auto zadanie = [&](std::size_t czesc) {
      praca(GranicaCzesci(czesc, czesci), GranicaCzesci(czesc + 1, czesci));
    };
    pula->Wykonaj(zadanie);
  }

  /// First point of part czesc of czesci: equal shares of springs plus points, on the kBlok grid.
  std::size_t GranicaCzesci(std::size_t czesc, std::size_t czesci) const {
    const std::size_t n = LiczbaPunktow();
    if (czesc == 0) return 0;
    if (czesc >= czesci) return n;
    const std::size_t praca = n + sprezyny_.size();
    const std::size_t cel = praca / czesci * czesc + praca % czesci * czesc / czesci;
    std::size_t od = 0, doB = LiczbaBlokow();  // first block k with k kBlok + springs before >= cel
    while (od < doB) {
      const std::size_t srodek = od + (doB - od) / 2;
      if (srodek * std::size_t(kBlok) + sprezynyPrzedBlokiem_[srodek] < cel) {
        od = srodek + 1;
      } else {
        doB = srodek;
      }
    }
    return std::min(n, od * std::size_t(kBlok));
  }

  /// The forces of ObliczSily at (r, v, t) on points [p0, p1) into sila; koniec(q0, n) is called
  /// on each block [q0, q0 + n) of those points as soon as its forces are final.
  template <typename Koniec>
  void Przemiataj(const Macierz& r, const Macierz& v, T t, Macierz& sila, std::size_t p0,
                  std::size_t p1, Koniec&& koniec) const {
    if (materialy_.size() <= kMaterialyWaskie) {
      PrzemiatajZ(materialWaski_.data(), r, v, t, sila, p0, p1, koniec);
    } else {
      PrzemiatajZ(materialSzeroki_.data(), r, v, t, sila, p0, p1, koniec);
    }
  }

  /// CSR springs gathered for one SIMD evaluation: end indices, d = r_b - r_a, dv = v_b - v_a and
  /// the material of each lane; after Oblicz(), d holds the force f on the lower end.
  struct Paczka {
    using Tablica = Eigen::Array<T, kPaczka, 1>;
    std::array<std::uint32_t, kPaczka> dolny, gorny;
    Tablica d[D], dv[D], k, kL, c;
    int liczba = 0;

    /// spring.hpp's MnoznikSilySprezyny on all lanes at once (unused lanes are padded so that
    /// every spring takes the same vector path, whatever its lane: part of the determinism).
    void Oblicz() {
      for (int j = liczba; j < kPaczka; ++j) {
        for (int w = 0; w < D; ++w) d[w](j) = dv[w](j) = T(w == 0);
        k(j) = kL(j) = c(j) = T(0);
      }
      const Tablica s = MnoznikSilySprezyny(d, dv, k, kL, c);
      for (int w = 0; w < D; ++w) d[w] *= s;
    }
  };

  /// Rows of a D x N row-major matrix: row w of coordinate w of every point.
  template <typename Wsk, typename M>
  static std::array<Wsk, D> Wiersze(M& m) {
    std::array<Wsk, D> wiersze;
    for (int w = 0; w < D; ++w) wiersze[std::size_t(w)] = m.data() + Eigen::Index(w) * m.cols();
    return wiersze;
  }

  /// The bands of the block at q0 on the forces rows fw, packet by packet. wlasny: its lower ends
  /// are this part's [p0, p1); otherwise only its higher ends there are updated. One compiled copy
  /// serves every sweep (not inlined): one arithmetic path for every spring, and a small build.
  EIGEN_DONT_INLINE void PasmaBloku(const std::array<const T*, D>& rw,
                                    const std::array<const T*, D>& vw, const std::array<T*, D>& fw,
                                    std::size_t q0, std::size_t p0, std::size_t p1,
                                    bool wlasny) const {
    const TMaterialSprezyny<T>* tabela = materialy_.data();
    const auto& maski = MaskiPasm();
    const std::size_t blok = q0 / std::size_t(kBlok);
    const Pasmo* pierwszePasmo = pasma_.data() + pasmoBloku_[blok];
    const Pasmo* ostatniePasmo = pasma_.data() + pasmoBloku_[blok + 1];
    if (pierwszePasmo == ostatniePasmo) return;
    for (std::size_t c = 0; c < std::size_t(kBlok); c += std::size_t(kPas)) {
      const std::size_t a = q0 + c;
      Pas sumaDolnych[D];
      for (Pas& s : sumaDolnych) s.setZero();
      bool sa = false;
      for (const Pasmo* e = pierwszePasmo; e != ostatniePasmo; ++e) {
        const std::uint64_t bity = (e->maska >> c) & kBityPasa;
        const std::size_t b = a + e->przesuniecie;
        if (!bity || b + std::size_t(kPas) <= p0) continue;
        Pas d[D], dv[D];
        for (std::size_t w = 0; w < std::size_t(D); ++w) {
          d[w] = StalaMapaPasa(rw[w] + b) - StalaMapaPasa(rw[w] + a);
          dv[w] = StalaMapaPasa(vw[w] + b) - StalaMapaPasa(vw[w] + a);
        }
        const TMaterialSprezyny<T>& m = tabela[e->material];
        const T kL = m.sztywnosc * m.dlugoscSwobodna;
        // Lanes without a spring get s = 0 by a product (Eigen 3.4's select is not vectorised):
        // exact, as s is finite for every finite state.
        Pas s = MnoznikSilySprezyny(d, dv, m.sztywnosc, kL, m.tlumienie);
        if (bity != kBityPasa) {
          Pas maska;
          for (int g = 0; g < kPas / 8; ++g)
            maska.template segment<8>(8 * g) =
                Eigen::Map<const Osemka>(maski[(bity >> (8 * g)) & 0xffu].data());
          s *= maska;
        }
        // Higher ends: a partly owned packet goes through a copy. The products and their two
        // sums sit in one basic block on both paths, so that a compiler contracting them into
        // FMAs (GCC's default) does so on both alike: the same bits on any number of threads.
        const bool cale = b >= p0 && b + std::size_t(kPas) <= p1;
        for (std::size_t w = 0; w < std::size_t(D); ++w) {
          Pas wyzsze;
          if (cale) {
            wyzsze = StalaMapaPasa(fw[w] + b);
          } else {
            for (std::size_t j = 0; j < std::size_t(kPas); ++j)
              wyzsze(Eigen::Index(j)) = b + j >= p0 && b + j < p1 ? fw[w][b + j] : T(0);
          }
          const Pas f = s * d[w];
          sumaDolnych[w] += f;
          wyzsze -= f;
          if (cale) {
            MapaPasa(fw[w] + b) = wyzsze;
          } else {
            for (std::size_t j = 0; j < std::size_t(kPas); ++j)
              if (b + j >= p0 && b + j < p1) fw[w][b + j] = wyzsze(Eigen::Index(j));
          }
        }
        sa = true;
      }
      if (wlasny && sa)
        for (std::size_t w = 0; w < std::size_t(D); ++w) MapaPasa(fw[w] + a) += sumaDolnych[w];
    }
  }

  template <typename M, typename Koniec>
  void PrzemiatajZ(const M* material, const Macierz& r, const Macierz& v, T t, Macierz& sila,
                   std::size_t p0, std::size_t p1, Koniec& koniec) const {
    if (p0 >= p1) return;
    const std::uint32_t* pierwsza = pierwszaSprezyna_.data();
    const std::uint32_t* drugi = drugiKoniec_.data();
    const TMaterialSprezyny<T>* tabela = materialy_.data();
    const std::array<const T*, D> rw = Wiersze<const T*>(r), vw = Wiersze<const T*>(v);
    const std::array<T*, D> fw = Wiersze<T*>(sila);
    const std::size_t zasieg = zasieg_;
    std::size_t zainicjowane = p0;  // forces of [p0, zainicjowane) are initialised
    Paczka paczka;

    // Adds the evaluated CSR springs onto the ends this part owns (all of them for a single part).
    const auto dodaj = [&](bool sprawdzaj) {
      paczka.Oblicz();
      for (int j = 0; j < paczka.liczba; ++j) {
        const std::size_t a = paczka.dolny[std::size_t(j)], b = paczka.gorny[std::size_t(j)];
        if (!sprawdzaj || a >= p0) {
          for (int w = 0; w < D; ++w) fw[std::size_t(w)][a] += paczka.d[w](j);
        }
        if (!sprawdzaj || (b >= p0 && b < p1)) {
          for (int w = 0; w < D; ++w) fw[std::size_t(w)][b] -= paczka.d[w](j);
        }
      }
      paczka.liczba = 0;
    };
    // Gathers the CSR springs of lower ends [q0, q1) (only those reaching p0 or beyond).
    const auto zbierz = [&](std::size_t q0, std::size_t q1, bool sprawdzaj) {
      for (std::size_t a = q0; a < q1; ++a) {
        for (std::uint32_t s = pierwsza[a]; s < pierwsza[a + 1]; ++s) {
          const std::uint32_t b = drugi[s];
          if (sprawdzaj && b < p0) continue;
          const int j = paczka.liczba++;
          paczka.dolny[std::size_t(j)] = std::uint32_t(a);
          paczka.gorny[std::size_t(j)] = b;
          for (std::size_t w = 0; w < std::size_t(D); ++w) {
            paczka.d[w](j) = rw[w][b] - rw[w][a];
            paczka.dv[w](j) = vw[w][b] - vw[w][a];
          }
          const TMaterialSprezyny<T>& m = tabela[material[s]];
          paczka.k(j) = m.sztywnosc;
          paczka.kL(j) = m.sztywnosc * m.dlugoscSwobodna;
          paczka.c(j) = m.tlumienie;
          if (paczka.liczba == kPaczka) dodaj(sprawdzaj);
        }
      }
    };
    // Forces that come before the springs: gravity, drag, anchors.
    const auto inicjuj = [&](std::size_t q1) {
      if (q1 <= zainicjowane) return;
      const Eigen::Index q0 = Eigen::Index(zainicjowane), n = Eigen::Index(q1 - zainicjowane);
      sila.middleCols(q0, n).noalias() = grawitacja_ * masa_.segment(q0, n).matrix();
      if (opor_ > T(0)) sila.middleCols(q0, n) -= opor_ * v.middleCols(q0, n);
      for (const Kotwica& k : kotwice_) {
        if (k.indeks >= zainicjowane && k.indeks < q1)
          sila.col(k.indeks) -= k.sztywnosc * (r.col(k.indeks) - k.polozenie);
      }
      zainicjowane = q1;
    };

    // Blocks of lower ends below p0 whose springs reach into this part.
    const std::size_t poczatek = p0 > zasieg ? p0 - zasieg : 0;
    inicjuj(std::min(p1, p0 + zasieg));
    const std::size_t blok = std::size_t(kBlok);
    for (std::size_t q0 = poczatek / blok * blok; q0 < p0; q0 += blok) {
      PasmaBloku(rw, vw, fw, q0, p0, p1, false);
      zbierz(std::max(q0, poczatek), q0 + std::size_t(kBlok), true);
      dodaj(true);
    }
    const std::size_t n = LiczbaPunktow();
    for (std::size_t q0 = p0; q0 < p1; q0 += std::size_t(kBlok)) {
      const std::size_t q1 = std::min(p1, q0 + std::size_t(kBlok));
      inicjuj(std::min(p1, q1 + zasieg));
      PasmaBloku(rw, vw, fw, q0, p0, p1, true);
      // Here a >= p0 and b > a: only a b beyond a part's end needs a check.
      const bool sprawdzaj = p1 < n && q1 + zasieg > p1;
      zbierz(q0, q1, sprawdzaj);
      dodaj(sprawdzaj);
      // Forces after the springs: the grab, the user force. Then the block is final.
      if (chwyt_ && chwyt_->indeks >= q0 && chwyt_->indeks < q1) {
        const Chwyt& c = *chwyt_;
        sila.col(c.indeks) -= c.sztywnosc * (r.col(c.indeks) - c.cel) +
                              c.tlumienie * (v.col(c.indeks) - c.predkoscCelu);
      }
      if (silaUzytkownika_) {
        for (std::size_t i = q0; i < q1; ++i)
          sila.col(Eigen::Index(i)) += silaUzytkownika_(i, r.col(Eigen::Index(i)), v.col(Eigen::Index(i)), t);
      }
      koniec(Eigen::Index(q0), Eigen::Index(q1 - q0));
    }
  }

  /// a = (F + this step's external forces) / m on block [q0, q0 + n), handed to formula as an
  /// expression.
  template <typename Formula>
  void PrzyspieszenieBloku(const Macierz& sila, Eigen::Index q0, Eigen::Index n, Formula&& formula) {
    if (maSileZewnetrzna_) {
      silaKroku_.middleCols(q0, n) = sila.middleCols(q0, n) + silaZewnetrzna_.middleCols(q0, n);
      formula((silaKroku_.middleCols(q0, n).array().rowwise() * odwrotnaMasa_.segment(q0, n)).matrix());
    } else {
      formula((sila.middleCols(q0, n).array().rowwise() * odwrotnaMasa_.segment(q0, n)).matrix());
    }
  }

  void PrzygotujPierwszegoRzedu(T dt, Algorytm algorytm) {
    UlozSprezyny();
    const bool euler = algorytm == Algorytm::Euler;
    // One fused sweep: the forces of a block of points, then at once its Euler (-Cromer) step.
    NaWatkach([&](std::size_t p0, std::size_t p1) {
      Przemiataj(polozenie_, predkosc_, czas_, sila_, p0, p1, [&](Eigen::Index q0, Eigen::Index n) {
        PrzyspieszenieBloku(sila_, q0, n, [&](const auto& a) {
          typename Macierz::ColsBlockXpr rN = nastepnePolozenie_.middleCols(q0, n);
          typename Macierz::ColsBlockXpr vN = nastepnaPredkosc_.middleCols(q0, n);
          if (euler) {
            calkowanie::Euler(polozenie_.middleCols(q0, n), predkosc_.middleCols(q0, n), a, dt, rN, vN);
          } else {
            calkowanie::EulerCromer(polozenie_.middleCols(q0, n), predkosc_.middleCols(q0, n), a,
                                    dt, rN, vN);
          }
        });
      });
    });
    RozwiazKontakty();
    PrzypnijNastepne(dt, &nastepnaPredkosc_);
  }

  /// Verlet and velocity Verlet: position from a(t), then a(t+dt) at the new position, closing
  /// the velocity at t+dt. a(t+dt) is kept for the next step, so one force evaluation a step.
  void PrzygotujDrugiegoRzedu(T dt, Algorytm algorytm) {
    UlozSprezyny();
    if (!silaAktualna_) {
      NaWatkach([&](std::size_t p0, std::size_t p1) {
        Przemiataj(polozenie_, predkosc_, czas_, sila_, p0, p1, [](Eigen::Index, Eigen::Index) {});
      });
      silaAktualna_ = true;
    }
    const Macierz& silaTeraz = SilaKroku(sila_);
    const auto a = Przyspieszenie(silaTeraz);
    if (algorytm == Algorytm::Verlet) {
      // Verlet's history holds a(t) of the state only; a one-step external force acts over this
      // step alone, so it moves the point by its drift (F/m) dt^2/2, not by (F/m) dt^2.
      const auto aStanu = Przyspieszenie(sila_);
      if (historiaVerleta_) {
        calkowanie::VerletPolozenie(polozenie_, poprzedniePolozenie_, aStanu, dt, krokPoprzedni_,
                                    nastepnePolozenie_);
      } else {
        calkowanie::VerletPoczatek(polozenie_, predkosc_, aStanu, dt, predkoscPrzewidywana_);
        calkowanie::VerletPolozenie(polozenie_, predkoscPrzewidywana_, aStanu, dt, dt,
                                    nastepnePolozenie_);
      }
      if (maSileZewnetrzna_) nastepnePolozenie_ += Przyspieszenie(silaZewnetrzna_) * (dt * dt / T(2));
      nastepnaPredkosc_ = (nastepnePolozenie_ - polozenie_) / dt;  // v(t + dt/2)
    } else {
      calkowanie::PolKopniecie(predkosc_, a, dt, nastepnaPredkosc_);
      calkowanie::Dryf(polozenie_, nastepnaPredkosc_, dt, nastepnePolozenie_);
    }
    RozwiazKontakty();
    PrzypnijNastepne(dt, nullptr);
    calkowanie::PolKopniecie(nastepnaPredkosc_, a, dt, predkoscPrzewidywana_);
    PrzypnijNastepne(dt, &predkoscPrzewidywana_);  // damping sees the pins' path velocity
    // One fused sweep: a(t+dt) of a block of points, then at once its closing half kick.
    NaWatkach([&](std::size_t p0, std::size_t p1) {
      Przemiataj(nastepnePolozenie_, predkoscPrzewidywana_, czas_ + dt, nastepnaSila_, p0, p1,
                 [&](Eigen::Index q0, Eigen::Index n) {
                   PrzyspieszenieBloku(nastepnaSila_, q0, n, [&](const auto& aNastepne) {
                     typename Macierz::ColsBlockXpr vN = nastepnaPredkosc_.middleCols(q0, n);
                     calkowanie::PolKopniecie(vN, aNastepne, dt, vN);
                   });
                 });
    });
    PrzypnijNastepne(dt, &nastepnaPredkosc_);
  }

  /// Contact of the prepared state with every plane; marks the points that touched.
  void RozwiazKontakty() {
    liczbaKontaktow_ = 0;
    if (zapisKontaktow_) skokiKontaktow_.clear();
    if (plaszczyzny_.empty()) return;
    for (Eigen::Index i = 0; i < nastepnePolozenie_.cols(); ++i) {
      Wektor r = nastepnePolozenie_.col(i), v = nastepnaPredkosc_.col(i);
      bool dotyka = false;
      for (const TPlaszczyzna<T, D>& p : plaszczyzny_) dotyka = RozwiazKontakt(p, r, v) || dotyka;
      kontakt_[i] = dotyka;
      if (!dotyka) continue;
      ++liczbaKontaktow_;
      if (zapisKontaktow_)
        skokiKontaktow_.push_back({std::size_t(i), r - nastepnePolozenie_.col(i),
                                   v - nastepnaPredkosc_.col(i)});
      nastepnePolozenie_.col(i) = r;
      nastepnaPredkosc_.col(i) = v;
    }
  }

  /// Pinned points take their path: position at t+dt, velocity its mean over the step.
  void PrzypnijNastepne(T dt, Macierz* predkosc) {
    for (const Przypiecie& p : przypiecia_) {
      const Wektor cel = p.PolozenieW(czas_ + dt);
      nastepnePolozenie_.col(p.indeks) = cel;
      if (predkosc) predkosc->col(p.indeks) = (cel - polozenie_.col(p.indeks)) / dt;
      if (kontakt_[p.indeks]) --liczbaKontaktow_;  // a pin overrides its contact
      kontakt_[p.indeks] = 0;
    }
  }

  /// A contact or an external force changed velocity apart from the positions (a bounce, the
  /// second half-kick of an impulse): rebuild Verlet's previous position of those points from the
  /// new (r, v, a), the second-order start, so that the next step carries the change.
  void OdnowHistorieVerleta() {
    for (Eigen::Index i = 0; i < polozenie_.cols(); ++i) {
      const bool zewnetrzna = maSileZewnetrzna_ && !silaZewnetrzna_.col(i).isZero(T(0));
      if (!kontakt_[i] && !zewnetrzna) continue;
      Wektor start;
      calkowanie::VerletPoczatek(Wektor(polozenie_.col(i)), Wektor(predkosc_.col(i)),
                                 Wektor(sila_.col(i) * odwrotnaMasa_(i)), krokPoprzedni_, start);
      poprzedniePolozenie_.col(i) = start;
    }
  }

  // State, one column per point.
  Macierz polozenie_, predkosc_, poprzedniePolozenie_;
  TWiersz<T> masa_, odwrotnaMasa_;
  // Prepared state and scratch, sized with the points so that a step never allocates.
  Macierz nastepnePolozenie_, nastepnaPredkosc_, predkoscPrzewidywana_;
  Macierz sila_, nastepnaSila_, silaKroku_, silaZewnetrzna_;
  std::vector<unsigned char> kontakt_;
  // Forces and constraints.
  std::vector<Sprezyna_> sprezyny_;
  std::vector<TMaterialSprezyny<T>> materialy_;
  std::map<std::tuple<T, T, T>, std::uint32_t> indeksMaterialu_;
  std::vector<Kotwica> kotwice_;
  std::vector<Przypiecie> przypiecia_;
  std::vector<TPlaszczyzna<T, D>> plaszczyzny_;
  // The sweep's spring layout (UlozSprezyny), rebuilt lazily after springs or points were added;
  // its storage grows while building, so that rebuilding it never allocates.
  mutable std::vector<std::uint32_t> pierwszaSprezyna_{0}, drugiKoniec_, materialSzeroki_;
  mutable std::vector<std::uint8_t> materialWaski_;
  mutable std::vector<Pasmo> pasma_;  ///< Capacity springs / kPas + 1: a band holds at least kPas.
  mutable std::vector<std::uint32_t> pasmoBloku_{0}, sprezynyPrzedBlokiem_{0};  ///< Per block, + 1.
  mutable std::size_t zasieg_ = 0;
  mutable bool ulozone_ = true;
  detail::TUchwytPuli pula_;  ///< Threads of UstawLiczbeWatkow (none by default).
  std::optional<Chwyt> chwyt_;
  SilaUzytkownika silaUzytkownika_;
  Wektor grawitacja_ = Wektor::Zero();
  T opor_ = T(0);
  // Time and step bookkeeping.
  T czas_ = T(0), krokPoprzedni_ = T(0), przygotowanyKrok_ = T(0);
  std::size_t numerKroku_ = 0, liczbaKontaktow_ = 0;
  Algorytm przygotowanyAlgorytm_ = Algorytm::EulerCromer, ostatniAlgorytm_ = Algorytm::EulerCromer;
  bool silaAktualna_ = false, historiaVerleta_ = false, przygotowany_ = false;
  bool maSileZewnetrzna_ = false;
  // Energy-ledger hooks: read by diagnostics, never by the step itself.
  T pracaZewnetrznaKroku_ = T(0);
  bool zapisKontaktow_ = false;
  std::vector<TSkokKontaktu<T, D>> skokiKontaktow_;
};

}  // namespace pointmass
