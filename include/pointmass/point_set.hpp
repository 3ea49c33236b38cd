#pragma once
/// \file
/// TZbiorPunktowMaterialnych: a set of point masses joined by damped springs (the article's elastic
/// cube), stored as structure-of-arrays Eigen matrices and stepped with whole-array expressions of
/// the same formulas that TPunktMaterialny uses.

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

namespace pointmass {

/// Description of one spring of a set, as returned by TZbiorPunktowMaterialnych::Sprezyna.
template <typename T>
struct TOpisSprezyny {
  std::size_t a = 0;             ///< First end (point index).
  std::size_t b = 0;             ///< Second end (point index).
  TMaterialSprezyny<T> material;  ///< k [N/m], c [N s/m], L [m].
};

/// What the set can tell about its own health without throwing (MuJoCo-style warnings).
struct TDiagnoza {
  bool stanSkonczony = true;         ///< Every position and velocity is finite.
  bool krokWGranicyStabilnosci = true;  ///< The last dt is below MaksymalnyStabilnyKrok().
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
    poprzedniePolozenie_.swap(polozenie_);
    polozenie_.swap(nastepnePolozenie_);
    predkosc_.swap(nastepnaPredkosc_);
    const bool drugiegoRzedu = CzyDrugiegoRzedu(przygotowanyAlgorytm_);
    if (drugiegoRzedu) sila_.swap(nastepnaSila_);
    silaAktualna_ = drugiegoRzedu;
    historiaVerleta_ = przygotowanyAlgorytm_ == Algorytm::Verlet;
    if (historiaVerleta_ && liczbaKontaktow_ > 0) OdnowHistorieKontaktow();
    if (maSileZewnetrzna_) silaZewnetrzna_.setZero();
    maSileZewnetrzna_ = false;
    krokPoprzedni_ = przygotowanyKrok_;
    czas_ += przygotowanyKrok_;
    ++numerKroku_;
    przygotowany_ = false;
  }

  /// PrzygotujRuch then WykonajRuch.
  void Krok(T krokCzasowy, Algorytm algorytm) {
    PrzygotujRuch(krokCzasowy, algorytm);
    if (przygotowany_) WykonajRuch();
  }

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
  /// w_max^2 <= max_i (2 sum_springs k + sum_anchors k + k_grab) / m_i. Conservative: the true
  /// limit is at or above it. Infinite for a set without stiffness.
  T MaksymalnyStabilnyKrok() const {
    TWiersz<T> sumaSztywnosci = TWiersz<T>::Zero(masa_.size());
    for (const Sprezyna_& s : sprezyny_) {
      sumaSztywnosci(s.a) += T(2) * materialy_[s.material].sztywnosc;
      sumaSztywnosci(s.b) += T(2) * materialy_[s.material].sztywnosc;
    }
    for (const Kotwica& k : kotwice_) sumaSztywnosci(k.indeks) += k.sztywnosc;
    if (chwyt_) sumaSztywnosci(chwyt_->indeks) += chwyt_->sztywnosc;
    const T omega2 = masa_.size() ? (sumaSztywnosci * odwrotnaMasa_).maxCoeff() : T(0);
    return omega2 > T(0) ? T(2) / std::sqrt(omega2) : std::numeric_limits<T>::infinity();
  }

  /// Health of the state and of the last step (computed on request, never during a step).
  TDiagnoza Diagnoza() const {
    TDiagnoza d;
    d.stanSkonczony = polozenie_.allFinite() && predkosc_.allFinite();
    d.krokWGranicyStabilnosci = krokPoprzedni_ <= MaksymalnyStabilnyKrok();
    return d;
  }

  /// All forces [N] on every point at state (r, v, t), without the one-step external forces.
  /// The set's only force routine: stepping, tests and benchmarks all call it.
  void ObliczSily(const Macierz& r, const Macierz& v, T t, Macierz& sila) const {
    sila.noalias() = grawitacja_ * masa_.matrix();
    if (opor_ > T(0)) sila -= opor_ * v;
    for (const Kotwica& k : kotwice_) sila.col(k.indeks) -= k.sztywnosc * (r.col(k.indeks) - k.polozenie);
    for (const Sprezyna_& s : sprezyny_) {
      const Wektor f = SilaSprezyny(Wektor(r.col(s.b) - r.col(s.a)),
                                    Wektor(v.col(s.b) - v.col(s.a)), materialy_[s.material]);
      sila.col(s.a) += f;
      sila.col(s.b) -= f;
    }
    if (chwyt_) {
      const Chwyt& c = *chwyt_;
      sila.col(c.indeks) -= c.sztywnosc * (r.col(c.indeks) - c.cel) +
                            c.tlumienie * (v.col(c.indeks) - c.predkoscCelu);
    }
    if (silaUzytkownika_) {
      for (Eigen::Index i = 0; i < r.cols(); ++i)
        sila.col(i) += silaUzytkownika_(std::size_t(i), r.col(i), v.col(i), t);
    }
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

  bool SprawdzKonce(const char* gdzie, std::size_t a, std::size_t b) const {
    if (!detail::WymagajIndeksu(gdzie, "a", a, LiczbaPunktow()) ||
        !detail::WymagajIndeksu(gdzie, "b", b, LiczbaPunktow()))
      return false;
    return a != b || detail::Odrzucono(gdzie, "b", b, "must differ from a (a spring needs two points)");
  }

  std::size_t Sprawdzony(std::size_t i) const {
    return detail::WymagajIndeksu("TZbiorPunktowMaterialnych", "indeks", i, LiczbaPunktow()) ? i : 0;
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

  void PrzygotujPierwszegoRzedu(T dt, Algorytm algorytm) {
    ObliczSily(polozenie_, predkosc_, czas_, sila_);
    const auto a = Przyspieszenie(SilaKroku(sila_));
    if (algorytm == Algorytm::Euler) {
      calkowanie::Euler(polozenie_, predkosc_, a, dt, nastepnePolozenie_, nastepnaPredkosc_);
    } else {
      calkowanie::EulerCromer(polozenie_, predkosc_, a, dt, nastepnePolozenie_, nastepnaPredkosc_);
    }
    RozwiazKontakty();
    PrzypnijNastepne(dt, true);
  }

  /// Verlet and velocity Verlet: position from a(t), then a(t+dt) at the new position, closing
  /// the velocity at t+dt. a(t+dt) is kept for the next step, so one force evaluation a step.
  void PrzygotujDrugiegoRzedu(T dt, Algorytm algorytm) {
    if (!silaAktualna_) {
      ObliczSily(polozenie_, predkosc_, czas_, sila_);
      silaAktualna_ = true;
    }
    const Macierz& silaTeraz = SilaKroku(sila_);
    const auto a = Przyspieszenie(silaTeraz);
    if (algorytm == Algorytm::Verlet) {
      if (historiaVerleta_) {
        calkowanie::VerletPolozenie(polozenie_, poprzedniePolozenie_, a, dt, krokPoprzedni_,
                                    nastepnePolozenie_);
      } else {
        calkowanie::VerletPoczatek(polozenie_, predkosc_, a, dt, predkoscPrzewidywana_);
        calkowanie::VerletPolozenie(polozenie_, predkoscPrzewidywana_, a, dt, dt,
                                    nastepnePolozenie_);
      }
      nastepnaPredkosc_ = (nastepnePolozenie_ - polozenie_) / dt;  // v(t + dt/2)
    } else {
      calkowanie::PolKopniecie(predkosc_, a, dt, nastepnaPredkosc_);
      calkowanie::Dryf(polozenie_, nastepnaPredkosc_, dt, nastepnePolozenie_);
    }
    RozwiazKontakty();
    PrzypnijNastepne(dt, false);
    calkowanie::PolKopniecie(nastepnaPredkosc_, a, dt, predkoscPrzewidywana_);
    ObliczSily(nastepnePolozenie_, predkoscPrzewidywana_, czas_ + dt, nastepnaSila_);
    calkowanie::PolKopniecie(nastepnaPredkosc_, Przyspieszenie(SilaKroku(nastepnaSila_)), dt,
                             nastepnaPredkosc_);
    PrzypnijNastepne(dt, true);
  }

  /// Contact of the prepared state with every plane; marks the points that touched.
  void RozwiazKontakty() {
    liczbaKontaktow_ = 0;
    if (plaszczyzny_.empty()) return;
    for (Eigen::Index i = 0; i < nastepnePolozenie_.cols(); ++i) {
      Wektor r = nastepnePolozenie_.col(i), v = nastepnaPredkosc_.col(i);
      bool dotyka = false;
      for (const TPlaszczyzna<T, D>& p : plaszczyzny_) dotyka = RozwiazKontakt(p, r, v) || dotyka;
      kontakt_[i] = dotyka;
      if (!dotyka) continue;
      ++liczbaKontaktow_;
      nastepnePolozenie_.col(i) = r;
      nastepnaPredkosc_.col(i) = v;
    }
  }

  /// Pinned points take their path: position at t+dt, velocity its mean over the step.
  void PrzypnijNastepne(T dt, bool predkosc) {
    for (const Przypiecie& p : przypiecia_) {
      const Wektor cel = p.PolozenieW(czas_ + dt);
      nastepnePolozenie_.col(p.indeks) = cel;
      if (predkosc) nastepnaPredkosc_.col(p.indeks) = (cel - polozenie_.col(p.indeks)) / dt;
      kontakt_[p.indeks] = 0;
    }
  }

  /// A contact changed position and velocity apart: rebuild Verlet's previous position of those
  /// points from the new (r, v, a), the second-order start, so the next step carries the bounce.
  void OdnowHistorieKontaktow() {
    for (Eigen::Index i = 0; i < polozenie_.cols(); ++i) {
      if (!kontakt_[i]) continue;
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
  std::optional<Chwyt> chwyt_;
  SilaUzytkownika silaUzytkownika_;
  Wektor grawitacja_ = Wektor::Zero();
  T opor_ = T(0);
  // Time and step bookkeeping.
  T czas_ = T(0), krokPoprzedni_ = T(0), przygotowanyKrok_ = T(0);
  std::size_t numerKroku_ = 0, liczbaKontaktow_ = 0;
  Algorytm przygotowanyAlgorytm_ = Algorytm::EulerCromer;
  bool silaAktualna_ = false, historiaVerleta_ = false, przygotowany_ = false;
  bool maSileZewnetrzna_ = false;
};

}  // namespace pointmass
