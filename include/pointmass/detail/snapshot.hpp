#pragma once
/// \file
/// The byte format of a set's snapshot (TZbiorPunktowMaterialnych::ZapiszStan, PrzywrocStan;
/// docs/snapshots.md): a fixed header, then the fields in the order the set's PolaStanu visits
/// them. Two archives walk the same visit, one writing (TPisarzStanu), one reading
/// (TCzytelnikStanu), so that the format is written down once. Every number is little-endian,
/// floating point as its IEEE 754 bits: a snapshot reads back on any machine with the same T.

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "../algorithm.hpp"
#include "../colliders/collider.hpp"
#include "../error.hpp"
#include "../forces/forces.hpp"
#include "../implicit_euler.hpp"
#include "../pins.hpp"
#include "../point_collisions.hpp"
#include "hash.hpp"
#include "validation.hpp"

namespace pointmass::detail {

/// Bytes of an unsigned integer field: its width, but 8 for std::size_t on every platform.
template <typename U>
constexpr std::size_t SzerokoscCalkowitej() {
  if constexpr (std::is_enum_v<U>) {
    return 1;
  } else {
    return std::is_same_v<U, std::size_t> ? 8 : sizeof(U);
  }
}

/// Names the set type a buffer is read for.
template <typename T, int D>
struct TTypStanu {};

/// "PMSS", the format version, sizeof(T), D, then the payload's length and its FNV-1a checksum.
struct TNaglowekStanu {
  static constexpr std::uint8_t kZnak[4] = {'P', 'M', 'S', 'S'};
  static constexpr std::uint32_t kWersja = 6;
  static constexpr std::size_t kRozmiar = 4 + 4 + 1 + 1 + 2 + 8 + 8;
};

/// Writes a field as bytes; a(pole) for each field of the visit.
class TPisarzStanu {
 public:
  static constexpr bool kCzyta = false;

  /// An unsigned integer in its own width (std::size_t in 8 bytes), an enum in one byte.
  template <typename U, typename = std::enable_if_t<std::is_unsigned_v<U> || std::is_enum_v<U>>>
  void operator()(U x) {
    Bajty(std::uint64_t(x), SzerokoscCalkowitej<U>());
  }
  void operator()(bool x) { Bajty(x ? 1 : 0, 1); }
  void operator()(float x) { Liczba(x); }
  void operator()(double x) { Liczba(x); }
  /// A matrix (a vector, a row): its column count, then its coefficients column by column.
  template <typename M>
  void operator()(const Eigen::PlainObjectBase<M>& m) {
    if (M::ColsAtCompileTime == Eigen::Dynamic) (*this)(std::uint64_t(m.cols()));
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) Liczba(m(i, j));
  }
  /// A list of structs with a static Pola(a, element), or of bytes: its length, then each.
  template <typename E>
  void operator()(const std::vector<E>& lista) {
    (*this)(std::uint64_t(lista.size()));
    for (const E& e : lista) Element(e);
  }
  template <typename E>
  void operator()(const std::optional<E>& x) {
    (*this)(x.has_value());
    if (x) E::Pola(*this, *x);
  }
  /// One of several structs (a collider's shape): the alternative's index in a byte, then it.
  template <typename... E>
  void operator()(const std::variant<E...>& x) {
    (*this)(std::uint8_t(x.index()));
    std::visit([&](const auto& e) { std::decay_t<decltype(e)>::Pola(*this, e); }, x);
  }

  /// The whole buffer: the header, then the payload.
  template <typename T, int D>
  std::vector<std::uint8_t> Zamknij() const {
    TPisarzStanu naglowek;
    for (std::uint8_t z : TNaglowekStanu::kZnak) naglowek(z);
    naglowek(TNaglowekStanu::kWersja);
    naglowek(std::uint8_t(sizeof(T)));
    naglowek(std::uint8_t(D));
    naglowek(std::uint16_t(0));
    naglowek(std::uint64_t(bajty_.size()));
    TSkrot skrot;
    skrot.DodajBajty(bajty_.data(), bajty_.size());
    naglowek(skrot.Wartosc());
    naglowek.bajty_.insert(naglowek.bajty_.end(), bajty_.begin(), bajty_.end());
    return naglowek.bajty_;
  }

 private:
  template <typename E>
  void Element(const E& e) {
    if constexpr (std::is_arithmetic_v<E>) {
      (*this)(e);
    } else {
      E::Pola(*this, e);
    }
  }
  template <typename T>
  void Liczba(T x) {
    using Bity = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
    Bity bity;
    std::memcpy(&bity, &x, sizeof x);
    Bajty(bity, sizeof x);
  }
  void Bajty(std::uint64_t x, std::size_t liczba) {
    for (std::size_t i = 0; i < liczba; ++i) bajty_.push_back(std::uint8_t(x >> (8 * i)));
  }

  std::vector<std::uint8_t> bajty_;
};

/// Reads the fields of the same visit back, never past the end; the first failure is kept in
/// Blad() and every later read does nothing.
class TCzytelnikStanu {
 public:
  static constexpr bool kCzyta = true;

  /// Checks the header of a buffer of `rozmiar` bytes against T and D, and the checksum.
  template <typename T, int D>
  TCzytelnikStanu(const std::uint8_t* dane, std::size_t rozmiar, TTypStanu<T, D> typ)
      : dane_(dane), koniec_(rozmiar) {
    CzytajNaglowek(typ);
  }
  bool Dobry() const { return blad_.empty(); }
  const std::string& Blad() const { return blad_; }
  /// After the visit: every byte was read.
  bool Zakoncz() {
    if (Dobry() && pozycja_ != koniec_)
      Zle(std::to_string(koniec_ - pozycja_) + " bytes left over after the last field");
    return Dobry();
  }
  void Zle(const std::string& blad) {
    if (blad_.empty()) blad_ = blad;
    pozycja_ = koniec_;
  }

  template <typename U, typename = std::enable_if_t<std::is_unsigned_v<U> || std::is_enum_v<U>>>
  void operator()(U& x) {
    std::uint64_t y = 0;
    Bajty(y, SzerokoscCalkowitej<U>());
    x = U(y);
    if (std::uint64_t(x) != y) Zle("an index does not fit std::size_t");
  }
  void operator()(bool& x) {
    std::uint8_t b = 0;
    (*this)(b);
    if (b > 1) Zle("a flag reads " + std::to_string(b) + ", not 0 or 1");
    x = b == 1;
  }
  void operator()(float& x) { Liczba(x); }
  void operator()(double& x) { Liczba(x); }
  template <typename M>
  void operator()(Eigen::PlainObjectBase<M>& m) {
    using T = typename M::Scalar;
    Eigen::Index kolumny = M::ColsAtCompileTime;
    if (M::ColsAtCompileTime == Eigen::Dynamic) {
      std::uint64_t n = 0;
      (*this)(n);
      if (!Zmiesci(n, std::uint64_t(m.rows()) * sizeof(T))) return;
      kolumny = Eigen::Index(n);
    }
    m.resize(m.rows(), kolumny);
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) Liczba(m(i, j));
  }
  template <typename E>
  void operator()(std::vector<E>& lista) {
    std::uint64_t n = 0;
    (*this)(n);
    if (!Zmiesci(n, 1)) return;
    lista.assign(std::size_t(n), E{});
    for (E& e : lista) {
      if constexpr (std::is_arithmetic_v<E>) {
        (*this)(e);
      } else {
        E::Pola(*this, e);
      }
    }
  }
  template <typename E>
  void operator()(std::optional<E>& x) {
    bool jest = false;
    (*this)(jest);
    x.reset();
    if (!jest) return;
    x.emplace();
    E::Pola(*this, *x);
  }
  template <typename... E>
  void operator()(std::variant<E...>& x) {
    std::uint8_t indeks = 0;
    (*this)(indeks);
    if (indeks >= sizeof...(E))
      return Zle("a variant's index reads " + std::to_string(indeks) + ", it has " +
                 std::to_string(sizeof...(E)) + " alternatives");
    Wybierz<0>(x, indeks);
  }

 private:
  template <typename T, int D>
  void CzytajNaglowek(TTypStanu<T, D>) {
    if (koniec_ < TNaglowekStanu::kRozmiar)
      return Zle("truncated: " + std::to_string(koniec_) + " bytes, the header alone has " +
                 std::to_string(TNaglowekStanu::kRozmiar));
    if (std::memcmp(dane_, TNaglowekStanu::kZnak, 4) != 0)
      return Zle("not a pointmass snapshot (it does not start with \"PMSS\")");
    pozycja_ = 4;
    std::uint32_t wersja = 0;
    std::uint8_t rozmiarLiczby = 0, wymiar = 0;
    std::uint16_t zarezerwowane = 0;
    std::uint64_t dlugosc = 0, suma = 0;
    (*this)(wersja);
    (*this)(rozmiarLiczby);
    (*this)(wymiar);
    (*this)(zarezerwowane);
    (*this)(dlugosc);
    (*this)(suma);
    if (zarezerwowane != 0) return Zle("its reserved header bytes are not zero");
    if (wersja != TNaglowekStanu::kWersja)
      return Zle("format version " + std::to_string(wersja) + ", this library reads version " +
                 std::to_string(TNaglowekStanu::kWersja));
    if (rozmiarLiczby != sizeof(T) || wymiar != D)
      return Zle("saved from a set of " + std::to_string(rozmiarLiczby) + "-byte numbers in " +
                 std::to_string(wymiar) + "-D, this one has " + std::to_string(sizeof(T)) +
                 "-byte numbers in " + std::to_string(D) + "-D");
    if (dlugosc != koniec_ - pozycja_)
      return Zle("truncated or padded: the header announces " + std::to_string(dlugosc) +
                 " bytes of fields, the buffer holds " + std::to_string(koniec_ - pozycja_));
    TSkrot skrot;
    skrot.DodajBajty(dane_ + pozycja_, koniec_ - pozycja_);
    if (skrot.Wartosc() != suma) return Zle("corrupted: its checksum does not match its bytes");
  }

  template <std::size_t I, typename... E>
  void Wybierz(std::variant<E...>& x, std::size_t indeks) {
    if constexpr (I < sizeof...(E)) {
      if (indeks != I) return Wybierz<I + 1>(x, indeks);
      auto& e = x.template emplace<I>();
      std::decay_t<decltype(e)>::Pola(*this, e);
    }
  }

  /// n elements of at least `bajtow` bytes each can still be in the buffer (a corrupt length
  /// must not allocate gigabytes).
  bool Zmiesci(std::uint64_t n, std::uint64_t bajtow) {
    if (n <= (koniec_ - pozycja_) / bajtow) return true;
    Zle("a list of " + std::to_string(n) + " elements does not fit in the bytes left");
    return false;
  }
  template <typename T>
  void Liczba(T& x) {
    using Bity = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
    std::uint64_t bity = 0;
    Bajty(bity, sizeof x);
    const Bity b = Bity(bity);
    std::memcpy(&x, &b, sizeof x);
  }
  void Bajty(std::uint64_t& x, std::size_t liczba) {
    x = 0;
    if (koniec_ - pozycja_ < liczba) return Zle("truncated: a field runs past the end");
    for (std::size_t i = 0; i < liczba; ++i) x |= std::uint64_t(dane_[pozycja_ + i]) << (8 * i);
    pozycja_ += liczba;
  }

  const std::uint8_t* dane_;
  std::size_t koniec_, pozycja_ = 0;
  std::string blad_;
};

/// A set's snapshot: its fields in order (Pola, for writing and reading alike), and the checks a
/// read one passes before it replaces the set's state. Zbior is TZbiorPunktowMaterialnych, of
/// which this is a friend.
template <typename Zbior>
struct TMigawka {
  using T = typename Zbior::Skalar;
  static constexpr int D = Zbior::Wymiar;

  /// The scalars of a set's state.
  struct TSkalary {
    T czas = T(0), krokPoprzedni = T(0), krokHistorii = T(0), pracaZewnetrzna = T(0);
    T granicaPredkosci = T(0);
    std::size_t numerKroku = 0, liczbaKontaktow = 0;
    std::size_t krokNieskonczony = 0, punktNieskonczony = 0, krokPonadGranica = 0,
                punktPonadGranica = 0, krokNiezbiezny = 0, iteracjeNiejawne = 0;
    double residuumNiejawne = 0;
    TUstawieniaNiejawnegoEulera<T> niejawne;
    TRozrywanie<T> rozrywanie;
    Algorytm ostatniAlgorytm = Algorytm::EulerCromer;
    bool historiaVerleta = false, silaAktualna = false, przyrostAktualny = false;

    template <typename A, typename Ja>
    static void Pola(A& a, Ja& ja) {
      for (auto* x : {&ja.czas, &ja.krokPoprzedni, &ja.krokHistorii, &ja.pracaZewnetrzna,
                      &ja.granicaPredkosci})
        a(*x);
      for (auto* x :
           {&ja.numerKroku, &ja.liczbaKontaktow, &ja.krokNieskonczony, &ja.punktNieskonczony,
            &ja.krokPonadGranica, &ja.punktPonadGranica, &ja.krokNiezbiezny, &ja.iteracjeNiejawne})
        a(*x);
      a(ja.residuumNiejawne);
      TUstawieniaNiejawnegoEulera<T>::Pola(a, ja.niejawne);
      TRozrywanie<T>::Pola(a, ja.rozrywanie);
      a(ja.ostatniAlgorytm);
      a(ja.historiaVerleta);
      a(ja.silaAktualna);
      a(ja.przyrostAktualny);
    }
  };

  /// The format (docs/snapshots.md): the scalars, the points (Verlet's history, the cached
  /// force and implicit Euler's last dv only when the set holds them), every registered force, the
  /// one-step forces, the pins, the colliders, the points' radii.
  template <typename A, typename Punkty, typename Sily, typename Zewnetrzna, typename Przypiecia,
            typename Zderzacze, typename Promienie, typename Zderzenia, typename Ciala,
            typename Impulsy>
  static void Pola(A& a, TSkalary& skalary, Punkty& p, Sily& sily, Zewnetrzna& zewnetrzna,
                   Przypiecia& przypiecia, Zderzacze& zderzacze, Promienie& promienie,
                   Zderzenia& zderzenia, Ciala& ciala, Impulsy& impulsy) {
    TSkalary::Pola(a, skalary);
    a(p.masa);
    a(p.polozenie);
    a(p.predkosc);
    if (skalary.historiaVerleta) a(p.poprzedniePolozenie);
    if (skalary.silaAktualna) a(p.sila);
    if (skalary.przyrostAktualny) a(p.przyrostPredkosci);
    a(p.kontakt);
    sily.DlaKazdej([&](auto& s) { std::decay_t<decltype(s)>::Pola(a, s); });
    std::decay_t<Zewnetrzna>::Pola(a, zewnetrzna);
    a(przypiecia);
    a(zderzacze);
    a(promienie);
    TZderzeniaPunktow<T>::Pola(a, zderzenia);
    a(ciala);
    a(impulsy);
  }

  static std::vector<std::uint8_t> Zapisz(const Zbior& z) {
    TSkalary s;
    s.czas = z.czas_;
    s.krokPoprzedni = z.krokPoprzedni_;
    s.krokHistorii = z.krokHistorii_;
    s.pracaZewnetrzna = z.pracaZewnetrznaKroku_;
    s.granicaPredkosci = z.granicaPredkosci_;
    s.numerKroku = z.numerKroku_;
    s.liczbaKontaktow = z.liczbaKontaktow_;
    s.krokNieskonczony = z.status_.krokNieskonczony;
    s.punktNieskonczony = z.status_.punktNieskonczony;
    s.krokPonadGranica = z.status_.krokPonadGranica;
    s.punktPonadGranica = z.status_.punktPonadGranica;
    s.krokNiezbiezny = z.status_.krokNiezbiezny;
    s.iteracjeNiejawne = z.status_.iteracjeNiejawne;
    s.residuumNiejawne = z.status_.residuumNiejawne;
    s.niejawne = z.ustawieniaNiejawne_;
    s.rozrywanie = z.rozrywanie_;
    s.ostatniAlgorytm = z.ostatniAlgorytm_;
    s.historiaVerleta = z.historiaVerleta_;
    s.silaAktualna = z.silaAktualna_;
    s.przyrostAktualny = z.przyrostAktualny_;
    const auto przypiecia = z.przypiecia_.Zapis();
    const auto& p = z.P();  // merges points added aside, and sizes the one-step forces
    const auto& zewnetrzna = z.zewnetrzna_;
    TPisarzStanu a;
    Pola(a, s, p, z.sily_, zewnetrzna, przypiecia, z.zderzacze_, z.promienie_, z.zderzeniaPunktow_,
         z.ciala_, z.siatka_.Pamiec());
    return a.template Zamknij<T, D>();
  }

  /// Reads everything aside, checks it, then swaps it in: the set is untouched on any failure.
  static bool Przywroc(Zbior& z, const std::uint8_t* dane, std::size_t rozmiar) {
    constexpr const char* gdzie = "TZbiorPunktowMaterialnych::PrzywrocStan";
    TCzytelnikStanu a(dane, rozmiar, TTypStanu<T, D>{});
    TSkalary s;
    std::decay_t<decltype(z.P())> p;
    auto sily = z.sily_;  // keeps the user's functions and the wind's field
    decltype(z.zewnetrzna_) zewnetrzna;
    decltype(z.przypiecia_.Zapis()) zapisPrzypiec;
    decltype(z.zderzacze_) zderzacze;
    decltype(z.promienie_) promienie;
    decltype(z.zderzeniaPunktow_) zderzenia;
    decltype(z.ciala_) ciala;
    std::decay_t<decltype(z.siatka_.Pamiec())> impulsy;
    if (a.Dobry())
      Pola(a, s, p, sily, zewnetrzna, zapisPrzypiec, zderzacze, promienie, zderzenia, ciala,
           impulsy);
    if (!a.Zakoncz()) {
      Odrzuc(std::string("pointmass: ") + gdzie + ": the snapshot is rejected: " + a.Blad());
      return false;
    }
    const std::size_t n = std::size_t(p.masa.size());
    if (!s.historiaVerleta) p.poprzedniePolozenie = p.polozenie;
    if (!s.silaAktualna) p.sila.setZero(D, Eigen::Index(n));
    if (!s.przyrostAktualny) p.przyrostPredkosci.setZero(D, Eigen::Index(n));
    decltype(z.przypiecia_) przypiecia;
    if (!SprawdzPunkty(gdzie, p, n) || !SprawdzSkalary(gdzie, s, n) ||
        !zewnetrzna.Sprawdz(gdzie, n) || !SprawdzSily(gdzie, sily, n) ||
        !przypiecia.Odtworz(gdzie, zapisPrzypiec, n, z.przypiecia_))
      return false;
    for (const auto& zderzacz : zderzacze)
      if (!zderzacz.Sprawdz(gdzie)) return false;
    if (promienie.size() > n)
      return Odrzucono(gdzie, "radii", promienie.size(), "exceed the points");
    if (ciala.size() > n) return Odrzucono(gdzie, "bodies", ciala.size(), "exceed the points");
    if (!zderzenia.Sprawdz(gdzie)) return false;
    for (const auto& impuls : impulsy)
      if (!(impuls.i < impuls.j && impuls.j < n))
        return Odrzucono(gdzie, "collision impulse's pair", impuls.j,
                         "is not two points i < j of the set");
      else if (!WymagajSkonczonej(gdzie, "impuls.normalny", impuls.normalny) ||
               !WymagajNieujemnej(gdzie, "impuls.normalny", impuls.normalny) ||
               !WymagajSkonczonej(gdzie, "impuls.styczny", impuls.styczny))
        return false;
    for (const T promien : promienie)
      if (!WymagajSkonczonej(gdzie, "promien", promien) ||
          !WymagajNieujemnej(gdzie, "promien", promien))
        return false;
    p.odwrotnaMasa = p.masa.cwiseInverse();
    for (std::size_t i = 0; i < n; ++i)
      if (przypiecia.CzyPrzypiety(i)) p.odwrotnaMasa(Eigen::Index(i)) = T(0);
    for (auto* m : {&p.nastepnePolozenie, &p.nastepnaPredkosc, &p.predkoscPrzewidywana,
                    &p.nastepnaSila, &p.silaKroku})
      m->resize(D, Eigen::Index(n));
    const auto& sprezyny = sily.template Pobierz<TSprezyny<T, D>>();
    z.przemiatanie_.Rezerwuj(sprezyny.Liczba(), n, sprezyny.Materialy().size());
    // Nothing below allocates or fails.
    z.punkty_.Zastap(std::move(p));
    z.sily_ = std::move(sily);
    z.zewnetrzna_ = std::move(zewnetrzna);
    z.przypiecia_ = std::move(przypiecia);
    z.zderzacze_ = std::move(zderzacze);
    z.promienie_ = std::move(promienie);
    z.zderzeniaPunktow_ = zderzenia;
    z.ciala_ = std::move(ciala);
    z.siatka_.UstawPamiec(std::move(impulsy));
    z.czas_ = s.czas;
    z.krokPoprzedni_ = s.krokPoprzedni;
    z.krokHistorii_ = s.krokHistorii;
    z.pracaZewnetrznaKroku_ = s.pracaZewnetrzna;
    z.granicaPredkosci_ = s.granicaPredkosci;
    z.numerKroku_ = s.numerKroku;
    z.liczbaKontaktow_ = s.liczbaKontaktow;
    z.status_ = {s.krokNieskonczony, s.punktNieskonczony, s.krokPonadGranica, s.punktPonadGranica,
                 s.krokNiezbiezny,   s.iteracjeNiejawne,  s.residuumNiejawne};
    z.ustawieniaNiejawne_ = s.niejawne;
    z.rozrywanie_ = s.rozrywanie;
    z.zerwane_.clear();
    z.kontakty_.clear();  // they name the points of the state replaced
    z.przyrostAktualny_ = s.przyrostAktualny;
    z.ostatniAlgorytm_ = s.ostatniAlgorytm;
    z.historiaVerleta_ = s.historiaVerleta;
    z.silaAktualna_ = s.silaAktualna;
    z.przygotowany_ = false;
    z.przemiatanie_.Zmieniono();
    return true;
  }

 private:
  template <typename Punkty>
  static bool SprawdzPunkty(const char* gdzie, const Punkty& p, std::size_t n) {
    for (const auto* m :
         {&p.polozenie, &p.predkosc, &p.poprzedniePolozenie, &p.sila, &p.przyrostPredkosci})
      if (std::size_t(m->cols()) != n)
        return Odrzucono(gdzie, "columns of a point matrix", m->cols(),
                         "must equal the number of masses");
    if (p.kontakt.size() != n)
      return Odrzucono(gdzie, "contact flags", p.kontakt.size(), "must be one a point");
    for (std::size_t i = 0; i < n; ++i)
      if (!WymagajMasy(gdzie, "masa", p.masa(Eigen::Index(i)))) return false;
    // The cached force and implicit Euler's dv are not checked: a force may overflow at a finite
    // state (k |d| past the range of T), and the set's own snapshot of it restores, to report in
    // Status() the step that uses it, as the saved set would.
    return WymagajSkonczonej(gdzie, "polozenie", p.polozenie) &&
           WymagajSkonczonej(gdzie, "predkosc", p.predkosc) &&
           WymagajSkonczonej(gdzie, "poprzedniePolozenie", p.poprzedniePolozenie);
  }
  static bool SprawdzSkalary(const char* gdzie, const TSkalary& s, std::size_t n) {
    return WymagajSkonczonej(gdzie, "czas", s.czas) &&
           WymagajNieujemnej(gdzie, "krokPoprzedni", s.krokPoprzedni) &&
           WymagajNieujemnej(gdzie, "krokHistorii", s.krokHistorii) &&
           WymagajSkonczonej(gdzie, "pracaZewnetrzna", s.pracaZewnetrzna) &&
           (s.granicaPredkosci == std::numeric_limits<T>::infinity() ||
            WymagajDodatniej(gdzie, "granicaPredkosci", s.granicaPredkosci)) &&
           WymagajAlgorytmu(gdzie, s.ostatniAlgorytm) && s.niejawne.Sprawdz(gdzie) &&
           s.rozrywanie.Sprawdz(gdzie) &&
           (s.liczbaKontaktow <= n ||
            !Odrzucono(gdzie, "liczbaKontaktow", s.liczbaKontaktow, "exceeds the points"));
  }
  template <typename Sily>
  static bool SprawdzSily(const char* gdzie, const Sily& sily, std::size_t n) {
    bool dobre = true;
    sily.DlaKazdej([&](const auto& sila) { dobre = dobre && sila.Sprawdz(gdzie, n); });
    return dobre;
  }
};

}  // namespace pointmass::detail
