#pragma once
/// \file
/// TStanZbioru: the state of a set of point masses and everything that can be read of it
/// (positions, velocities, its forces, energies, momenta, stability limits).
/// TZbiorPunktowMaterialnych (point_set.hpp) derives from it and adds what changes the state:
/// building and stepping. Every member here is const (but the energy ledger's record switch) and
/// safe to call from several threads at once.

#include <atomic>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "algorithm.hpp"
#include "colliders/collider.hpp"
#include "forces/forces.hpp"
#include "implicit_euler.hpp"
#include "pins.hpp"
#include "point_collisions.hpp"
#include "stability.hpp"
#include "tearing.hpp"
#include "types.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "detail/hash.hpp"
#include "detail/implicit_solver.hpp"
#include "detail/point_collision_grid.hpp"
#include "detail/set_points.hpp"
#include "detail/sweep.hpp"
#include "detail/validation.hpp"

namespace pointmass {

/// What the set can tell about its own health without throwing (MuJoCo-style warnings).
struct TDiagnoza {
  bool stanSkonczony = true;  ///< Every position and velocity is finite.
  bool krokWGranicyStabilnosci =
      true;  ///< The last dt is within GranicaStabilnosci(its algorithm).
};

/// What the steps found as they ran, at no extra pass over the state (MuJoCo's warnings): the
/// first step, by its NumerKroku, after which a point was not finite, or faster than
/// GranicaPredkosci, and one such point. Kept until ZerujStatus(); the caller decides to stop,
/// roll back (ZapiszStan / PrzywrocStan) or take smaller steps.
struct TStatus {
  std::size_t krokNieskonczony = 0;   ///< 0: every step left a finite state.
  std::size_t punktNieskonczony = 0;  ///< A point with a non-finite position or velocity.
  std::size_t krokPonadGranica = 0;   ///< 0: no point passed the speed bound.
  std::size_t punktPonadGranica = 0;  ///< A point faster than the bound.
  std::size_t krokNiezbiezny = 0;     ///< 0: every implicit Euler solve met its tolerance.
  std::size_t iteracjeNiejawne = 0;   ///< Conjugate-gradient iterations of the last implicit step.
  double residuumNiejawne = 0;        ///< Its final relative residual (implicit_euler.hpp).
};

/// The state of a set of point masses in D dimensions, and its queries (the article's
/// TZbiorPunktowMaterialnych<T> is this plus building and stepping).
template <typename T, int D = 3>
class TStanZbioru : private detail::TScalPrzedKopia<TStanZbioru<T, D>> {
  friend detail::TScalPrzedKopia<TStanZbioru>;

  static_assert(D == 2 || D == 3, "pointmass supports 2-D and 3-D");

 public:
  using Skalar = T;
  using Wektor = TWektor<T, D>;
  using Macierz = TMacierz<T, D>;
  using SilaUzytkownika = typename TSilaUzytkownika<T, D>::Funkcja;
  /// Called after each committed step that had contacts, with Kontakty().
  using ObslugaKontaktow = std::function<void(const std::vector<TKontakt<T, D>>&)>;
  static constexpr int Wymiar = D;

  // ---- State --------------------------------------------------------------------------------

  std::size_t LiczbaPunktow() const { return punkty_.Liczba(); }
  std::size_t LiczbaSprezyn() const { return Sprezyny().Liczba(); }
  /// Of point i [m], [m/s], [kg]. A bad i is rejected; under -fno-exceptions with a handler that
  /// returns, the result is then NaN.
  Wektor Polozenie(std::size_t i) const {
    return Poprawny(i) ? punkty_.Polozenie(i) : Wektor::Constant(Nan());
  }
  Wektor Predkosc(std::size_t i) const {
    return Poprawny(i) ? punkty_.Predkosc(i) : Wektor::Constant(Nan());
  }
  T Masa(std::size_t i) const { return Poprawny(i) ? punkty_.Masa(i) : Nan(); }
  const Macierz& Polozenia() const { return P().polozenie; }  ///< All positions, a column each [m].
  const Macierz& Predkosci() const { return P().predkosc; }   ///< All velocities [m/s].
  const TWiersz<T>& Masy() const { return P().masa; }         ///< All masses [kg].
  T Czas() const { return czas_; }                            ///< Sum of committed steps [s].
  /// The algorithm of the last committed step (Euler-Cromer before the first).
  Algorytm OstatniAlgorytm() const { return ostatniAlgorytm_; }
  std::size_t NumerKroku() const { return numerKroku_; }
  /// A 64-bit hash (FNV-1a, detail/hash.hpp) of the state the next step starts from: the number
  /// of points, every position and velocity, Czas(), NumerKroku(), the dt of Verlet's last
  /// history, and while the set holds them Verlet's previous positions with its last dt and the
  /// velocity Verlets' kept force F(t), and after an implicit Euler step its dv (the next warm
  /// start).
  /// Equal states hash equal on every machine and byte order, whatever the thread count; a
  /// changed bit changes it (but for a chance of 2^-64). -0.0 and +0.0 differ; every NaN hashes
  /// alike. Parameters (masses, springs, forces, pins, planes) are not in it: it compares runs of
  /// one scene (docs/determinism.md). O(N): 48 to 96 bytes a point in 3-D double, about 1.7 ns
  /// a byte (1.3 ms for 10 648 points, the time of 4 or 5 of their steps).
  std::uint64_t SkrotStanu() const;
  const Wektor& Grawitacja() const { return Sila<TGrawitacja>().przyspieszenie; }  ///< [m/s^2]
  T OporLiniowy() const { return Sila<TOporLiniowy>().wspolczynnik; }  ///< gamma [N s/m].
  const SilaUzytkownika& FunkcjaSilyUzytkownika() const { return Sila<TSilaUzytkownika>().funkcja; }
  std::size_t LiczbaKotwic() const { return Sila<TKotwice>().kotwice.size(); }
  TKotwica<T, D> OpisKotwicy(std::size_t k) const;
  /// Points that touched a collider or another point in the last committed step (a step that
  /// failed part way leaves the count, and Kontakty(), of the one before).
  std::size_t LiczbaKontaktow() const { return liczbaKontaktow_; }
  /// Indices of the pinned points (fixed or on a path).
  std::vector<std::size_t> PunktyPrzypiete() const { return przypiecia_.Indeksy(); }
  /// Work [J] of the one-step external forces on the free points over the last committed step,
  /// F . (r(t+dt) - r(t)) (exact for a force constant over the step).
  T PracaSilZewnetrznychKroku() const { return pracaZewnetrznaKroku_; }
  /// Turns on (or off) the record of the contacts of each step, read by Kontakty(). Off by
  /// default: then a step does no extra work. On, a step allocates only when it has more
  /// contacts than any step before.
  void UstawZapisKontaktow(bool zapisuj);
  /// The contacts of the last committed step (when recorded): one record a point and collider
  /// that touched, and one for each point of a colliding pair, each summed over the step's
  /// passes: the colliders' by point and collider, then the pairs' in the order they took part
  /// (an implicit Euler step sorts them all by point).
  const std::vector<TKontakt<T, D>>& Kontakty() const { return kontakty_; }
  /// The colliders, in the order added (their positions as of Czas()).
  const std::vector<TZderzacz<T, D>>& Zderzacze() const { return zderzacze_; }
  /// The settings of collisions between points.
  const TZderzeniaPunktow<T>& ZderzeniaPunktow() const { return zderzeniaPunktow_; }
  /// The body of point indeks (0 unless set by UstawCialo).
  std::uint32_t Cialo(std::size_t indeks) const;
  /// Point indeks's radius [m] for contact (0 unless set by UstawPromien).
  T Promien(std::size_t indeks) const;

  /// When springs break (UstawRozrywanie).
  const TRozrywanie<T>& Rozrywanie() const { return rozrywanie_; }
  /// The springs that broke at the end of the last step, by their index before it (increasing).
  const std::vector<TZerwanaSprezyna<T>>& Zerwane() const { return zerwane_; }

  TOpisSprezyny<T> Sprezyna(std::size_t s) const;
  /// Current length |r_b - r_a| of spring s [m].
  T DlugoscSprezyny(std::size_t s) const;
  /// The sweep's spring layout: of the last step, or what the next step will build.
  TUkladSprezyn UkladSprezyn() const { return przemiatanie_.Opis(Sprezyny(), P().polozenie); }

  // ---- Diagnostics (all at the instant Czas(); const, safe to call from several threads) ----

  /// K = sum m v^2 / 2 [J].
  T EnergiaKinetyczna() const;
  T EnergiaPotencjalnaSprezyn() const;  ///< sum k (|d| - L)^2 / 2 [J]
  T EnergiaPotencjalnaGrawitacji() const { return Energia<TGrawitacja>(); }  ///< -sum m g . r [J]
  T EnergiaPotencjalnaKotwic() const { return Energia<TKotwice>(); }  ///< sum k |r - r0|^2 / 2 [J]
  T EnergiaPotencjalnaChwytu() const { return Energia<TChwyt>(); }    ///< k |r - cel|^2 / 2 [J]
  /// The potential energy of every force that has one [J]; a user force has none known to the set.
  T EnergiaPotencjalna() const;
  T EnergiaCalkowita() const { return EnergiaKinetyczna() + EnergiaPotencjalna(); }  ///< [J]
  /// Momentum p = sum m v [kg m/s].
  Wektor Ped() const;
  /// Angular momentum about the origin, L = sum m r x v [kg m^2/s] (z only in 2-D).
  TMomentPedu<T, D> MomentPedu() const;
  /// Centre of mass [m]; the origin for an empty set.
  Wektor SrodekMasy() const;

  /// Largest time step [s] at which Euler-Cromer, Verlet and velocity Verlet stay bounded when
  /// nothing is damped: dt < 2 / w_max with Gershgorin's bound w_max^2 <= max_i k_i / m_i, k_i the
  /// forces' stiffness row sums (2 sum_springs k + anchors + grab). Conservative without damping
  /// (exact for one spring or one anchor); damping lowers the Verlets' limit below it, which
  /// GranicaStabilnosci takes into account. Infinite for a set without stiffness.
  T MaksymalnyStabilnyKrokBezTlumienia() const;
  /// The sharp stability limit of `algorytm` at the current state, with damping (stability.hpp).
  TGranicaStabilnosci<T> GranicaStabilnosci(Algorytm algorytm) const;
  /// GranicaStabilnosci(algorytm).krok [s].
  T MaksymalnyStabilnyKrok(Algorytm algorytm) const { return GranicaStabilnosci(algorytm).krok; }

  /// What the steps found since the last ZerujStatus() (TStatus).
  const TStatus& Status() const { return status_; }
  /// The settings of implicit Euler's solve (UstawNiejawnyEuler).
  const TUstawieniaNiejawnegoEulera<T>& UstawieniaNiejawnegoEulera() const;
  /// The speed above which a point is reported in Status() [m/s]; infinite (none) by default.
  T GranicaPredkosci() const { return granicaPredkosci_; }

  /// Health of the state and of the last step (computed on request, never during a step).
  TDiagnoza Diagnoza() const;

  /// Every registered force [N] on every point at state (r, v, t), without the one-step external
  /// forces: the forces a step evaluates (with the layout of the last step, or the reference loop
  /// before the first step after building). For a set the sweep numbers its own way
  /// (UkladSprezyn().przenumerowany) it allocates r, v and the forces in that numbering.
  void ObliczSily(const Macierz& r, const Macierz& v, T t, Macierz& sila) const;
  /// A registered force as it is now, e.g. zbior.Sila<TGrawitacja>().przyspieszenie.
  template <template <typename, int> class S>
  const S<T, D>& Sila() const {
    return sily_.template Pobierz<S<T, D>>();
  }
  /// Every registered force, for code that loops over them (the energy ledger).
  const TSilyZbioru<T, D>& Sily() const { return sily_; }

  bool CzyChwycony() const { return Sila<TChwyt>().opis.has_value(); }
  /// The grab spring, or nullopt when nothing is grabbed.
  const std::optional<TOpisChwytu<T, D>>& OpisChwytu() const { return Sila<TChwyt>().opis; }

  /// The parts a parallel sweep is cut into: UstawLiczbeWatkow's threads, or the liczbaCzesci of
  /// UstawWykonawceZadan's executor; 1 by default.
  std::size_t LiczbaWatkow() const { return przemiatanie_.LiczbaWatkow(); }

 protected:
  const TSprezyny<T, D>& Sprezyny() const { return Sila<TSprezyny>(); }
  TChwila<T, D> Teraz() const {
    const auto& p = P();
    return {p.polozenie, p.predkosc, czas_, p.masa};
  }
  template <template <typename, int> class S>
  T Energia() const {
    return Sila<S>().template EnergiaPotencjalna<T>(Teraz(), {});
  }

  /// False, after reporting it, while a step runs: a user force or a path may read the set, but
  /// changing it then would pull the state from under the step (Box2D locks its world likewise).
  bool Wolny(const char* gdzie) const;

  bool Poprawny(std::size_t i) const {
    return detail::WymagajIndeksu("TZbiorPunktowMaterialnych", "indeks", i, LiczbaPunktow());
  }
  static T Nan() { return std::numeric_limits<T>::quiet_NaN(); }

  /// The points' columns: the first read after points were added merges them (set_points.hpp),
  /// and grows the one-step forces with them.
  const detail::TPunktyZbioru<T, D>& P() const {
    return punkty_.Kolumny(przypiecia_.Maska(),
                           [this](Eigen::Index n) { zewnetrzna_.ZmienLiczbePunktow(n); });
  }
  detail::TPunktyZbioru<T, D>& P() {
    return punkty_.Kolumny(przypiecia_.Maska(),
                           [this](Eigen::Index n) { zewnetrzna_.ZmienLiczbePunktow(n); });
  }

  detail::TPunktyRosnace<T, D> punkty_;
  TSilyZbioru<T, D> sily_;
  /// Sized with the points' columns, by their merge, which a const read may do (under its lock).
  mutable TSilaZewnetrzna<T, D> zewnetrzna_;
  TPrzypiecia<T, D> przypiecia_;
  std::vector<TZderzacz<T, D>> zderzacze_;
  std::vector<T> promienie_;          ///< The points' radii [m]; 0 past its end (none set: empty).
  std::vector<std::uint32_t> ciala_;  ///< The points' bodies; 0 past its end.
  TZderzeniaPunktow<T> zderzeniaPunktow_;
  detail::TSiatkaZderzen<T, D> siatka_;  ///< Point-point collisions' scratch.
  TRozrywanie<T> rozrywanie_;
  /// The springs the prepared step breaks, and those the last committed step broke.
  std::vector<TZerwanaSprezyna<T>> zrywane_, zerwane_;
  detail::TPrzemiatanie<T, D> przemiatanie_;  ///< Layout, threads, fast or reference sweep.
  T czas_ = T(0), krokPoprzedni_ = T(0), przygotowanyKrok_ = T(0);
  T krokHistorii_ = T(0);  ///< dt of the step that made Verlet's last history [s].
  /// Points in contact in the last committed step, and in the prepared one.
  std::size_t numerKroku_ = 0, liczbaKontaktow_ = 0, liczbaKontaktowPrzygotowana_ = 0;
  Algorytm przygotowanyAlgorytm_ = Algorytm::EulerCromer, ostatniAlgorytm_ = Algorytm::EulerCromer;
  bool silaAktualna_ = false, historiaVerleta_ = false, przygotowany_ = false;
  bool przyrostAktualny_ = false;  ///< P().przyrostPredkosci holds an implicit step's dv.
  TUstawieniaNiejawnegoEulera<T> ustawieniaNiejawne_;
  detail::TNiejawnyEuler<T, D> niejawny_;  ///< Implicit Euler's storage; scratch between steps.
  TRaportNiejawny raportPrzygotowany_;     ///< Of the prepared implicit step.
  bool niejawnyKontakt_ = false;           ///< The step solved implicitly: its contacts to resolve.
  /// A point index + 1 written by the step's blocks (from several threads: atomic), 0 when none.
  struct TZnacznik {
    std::atomic<std::size_t> punkt{0};
    /// Notes point i, keeping the least noted: the same point on any number of threads.
    void Zglos(std::size_t i) noexcept {
      std::size_t byl = punkt.load(std::memory_order_relaxed);
      while ((byl == 0 || i + 1 < byl) &&
             !punkt.compare_exchange_weak(byl, i + 1, std::memory_order_relaxed)) {
      }
    }
    TZnacznik() = default;
    TZnacznik(const TZnacznik& z) noexcept : punkt(z.punkt.load()) {}
    TZnacznik& operator=(const TZnacznik& z) noexcept {
      punkt = z.punkt.load();
      return *this;
    }
  };
  TStatus status_;
  TZnacznik nieskonczonyPrzygotowany_, ponadGranicaPrzygotowany_;  ///< Of the prepared state.
  T granicaPredkosci_ = std::numeric_limits<T>::infinity();
  /// A step is running: changes are rejected (Wolny). Never copied: a copy is not stepping.
  struct TWKroku {
    bool tak = false;
    TWKroku() = default;
    TWKroku(const TWKroku&) noexcept {}
    TWKroku& operator=(const TWKroku&) noexcept { return *this; }
  } wKroku_;
  // The energy ledger's hooks: read by diagnostics, never by the step itself.
  T pracaZewnetrznaKroku_ = T(0);
  bool zapisKontaktow_ = false;
  /// The contact records of the last committed step, and of the prepared one (so that a step
  /// that fails part way leaves the last step's).
  std::vector<TKontakt<T, D>> kontakty_, kontaktyPrzygotowane_;
  ObslugaKontaktow obslugaKontaktow_;  ///< Empty: none.
};

// Defined out of the class body, so that a configuration declared extern (instances.hpp)
// compiles none of these.

template <typename T, int D>
auto TStanZbioru<T, D>::SkrotStanu() const -> std::uint64_t {
  detail::TSkrot skrot;
  skrot.DodajCalkowita(LiczbaPunktow());
  const auto& p = P();
  skrot.DodajMacierz(p.polozenie);
  skrot.DodajMacierz(p.predkosc);
  skrot.DodajLiczbe(czas_);
  skrot.DodajCalkowita(numerKroku_);
  skrot.DodajLiczbe(krokHistorii_);
  skrot.DodajCalkowita(historiaVerleta_);
  if (historiaVerleta_) {
    skrot.DodajMacierz(p.poprzedniePolozenie);
    skrot.DodajLiczbe(krokPoprzedni_);
  }
  skrot.DodajCalkowita(silaAktualna_);
  if (silaAktualna_) skrot.DodajMacierz(p.sila);
  if (przyrostAktualny_) skrot.DodajMacierz(p.przyrostPredkosci);
  return skrot.Wartosc();
}

template <typename T, int D>
auto TStanZbioru<T, D>::OpisKotwicy(std::size_t k) const -> TKotwica<T, D> {
  if (!detail::WymagajIndeksu("TZbiorPunktowMaterialnych::OpisKotwicy", "k", k, LiczbaKotwic()))
    return {};
  return Sila<TKotwice>().kotwice[k];
}

template <typename T, int D>
void TStanZbioru<T, D>::UstawZapisKontaktow(bool zapisuj) {
  if (!Wolny("TZbiorPunktowMaterialnych::UstawZapisKontaktow")) return;
  zapisKontaktow_ = zapisuj;
  kontakty_.clear();
}

template <typename T, int D>
std::uint32_t TStanZbioru<T, D>::Cialo(std::size_t indeks) const {
  if (!detail::WymagajIndeksu("TZbiorPunktowMaterialnych::Cialo", "indeks", indeks,
                              LiczbaPunktow()))
    return 0;
  return indeks < ciala_.size() ? ciala_[indeks] : 0;
}

template <typename T, int D>
T TStanZbioru<T, D>::Promien(std::size_t indeks) const {
  if (!detail::WymagajIndeksu("TZbiorPunktowMaterialnych::Promien", "indeks", indeks,
                              LiczbaPunktow()))
    return Nan();
  return indeks < promienie_.size() ? promienie_[indeks] : T(0);
}

template <typename T, int D>
auto TStanZbioru<T, D>::Sprezyna(std::size_t s) const -> TOpisSprezyny<T> {
  if (!detail::WymagajIndeksu("TZbiorPunktowMaterialnych::Sprezyna", "s", s, LiczbaSprezyn()))
    return {};
  return Sprezyny().Opis(s);
}

template <typename T, int D>
T TStanZbioru<T, D>::DlugoscSprezyny(std::size_t s) const {
  if (!detail::WymagajIndeksu("TZbiorPunktowMaterialnych::DlugoscSprezyny", "s", s,
                              LiczbaSprezyn()))
    return Nan();
  const TOpisSprezyny<T> opis = Sprezyny().Opis(s);
  return Dlugosc(Wektor(punkty_.Polozenie(opis.b) - punkty_.Polozenie(opis.a)));
}

template <typename T, int D>
T TStanZbioru<T, D>::EnergiaKinetyczna() const {
  const auto& p = P();
  return (p.predkosc.colwise().squaredNorm().array() * p.masa).sum() / T(2);
}

template <typename T, int D>
T TStanZbioru<T, D>::EnergiaPotencjalnaSprezyn() const {
  return Energia<TSprezyny>();
}

template <typename T, int D>
T TStanZbioru<T, D>::EnergiaPotencjalna() const {
  T suma = T(0);
  sily_.DlaKazdej([&](const auto& s) { suma += s.template EnergiaPotencjalna<T>(Teraz(), {}); });
  return suma;
}

template <typename T, int D>
auto TStanZbioru<T, D>::Ped() const -> Wektor {
  const auto& p = P();
  return p.predkosc * p.masa.matrix().transpose();
}

template <typename T, int D>
auto TStanZbioru<T, D>::MomentPedu() const -> TMomentPedu<T, D> {
  TMomentPedu<T, D> suma = TMomentPedu<T, D>::Zero();
  const auto& p = P();
  for (Eigen::Index i = 0; i < p.polozenie.cols(); ++i)
    suma += p.masa(i) * Iloczyn<T, D>(p.polozenie.col(i), p.predkosc.col(i));
  return suma;
}

template <typename T, int D>
auto TStanZbioru<T, D>::SrodekMasy() const -> Wektor {
  const auto& p = P();
  if (p.masa.size() == 0) return Wektor::Zero();
  return p.polozenie * p.masa.matrix().transpose() / p.masa.sum();
}

template <typename T, int D>
auto TStanZbioru<T, D>::UstawieniaNiejawnegoEulera() const
    -> const TUstawieniaNiejawnegoEulera<T>& {
  return ustawieniaNiejawne_;
}

template <typename T, int D>
auto TStanZbioru<T, D>::Diagnoza() const -> TDiagnoza {
  TDiagnoza d;
  d.stanSkonczony =
      detail::WszystkieSkonczone(P().polozenie) && detail::WszystkieSkonczone(P().predkosc);
  d.krokWGranicyStabilnosci =
      numerKroku_ == 0 || krokPoprzedni_ <= MaksymalnyStabilnyKrok(ostatniAlgorytm_);
  return d;
}

template <typename T, int D>
bool TStanZbioru<T, D>::Wolny(const char* gdzie) const {
  if (!wKroku_.tak) return true;
  detail::Odrzuc(std::string("pointmass: ") + gdzie +
                 ": the set is in the middle of a step (called from a user force or a path?); "
                 "change it between steps");
  return false;
}

template <typename T, int D>
TGranicaStabilnosci<T> TStanZbioru<T, D>::GranicaStabilnosci(Algorytm algorytm) const {
  if (!detail::WymagajAlgorytmu("TZbiorPunktowMaterialnych::GranicaStabilnosci", algorytm))
    return {};
  return detail::GranicaStabilnosci(algorytm, sily_, Teraz(), P().odwrotnaMasa);
}

template <typename T, int D>
void TStanZbioru<T, D>::ObliczSily(const Macierz& r, const Macierz& v, T t, Macierz& sila) const {
  constexpr const char* gdzie = "TZbiorPunktowMaterialnych::ObliczSily";
  if (std::size_t(r.cols()) != LiczbaPunktow() || v.cols() != r.cols()) {
    detail::Odrzucono(gdzie, "r.cols(), v.cols()", r.cols() + v.cols(),
                      "must both equal LiczbaPunktow()");
    return;
  }
  sila.resize(D, r.cols());
  przemiatanie_.ObliczNaMiejscu(sily_, TChwila<T, D>{r, v, t, P().masa}, sila);
}

template <typename T, int D>
T TStanZbioru<T, D>::MaksymalnyStabilnyKrokBezTlumienia() const {
  return detail::KrokBezTlumienia(sily_, P().odwrotnaMasa);
}

}  // namespace pointmass
