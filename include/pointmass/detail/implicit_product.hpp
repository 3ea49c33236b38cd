#pragma once
/// \file
/// TBlokiPasmowe: the springs' part of implicit Euler's matrix, w_K K + w_C C, in the layout of
/// the force sweep (TPasmaSprezyn, spring_layout.hpp), for the conjugate gradients' products
/// (implicit_solver.hpp). A band's blocks are kept as packets, kTory lanes of its lower ends at a
/// time, and multiplied straight from the rows of x and y (no index, no gather); the listed
/// springs' blocks a spring at a time, in the list's order. Its plain twin, which the tests hold
/// it to, is TSprezyny::Bloki with DodajIloczynBlokow (a block a spring, in the order added).
///
/// A block a I + b u u^T (BlokiPakietu; b >= 0) is kept as a and w = sqrt(b) u, a I + w w^T:
/// (D + 1) kTory values for each packet of a band and D + 1 for each listed spring; sized by
/// Przygotuj, which allocates only when the layout grew.
///
/// A layout in a numbering of the sweep's own (point_numbering.hpp) works on x and r scattered
/// into it, and y gathers its products back.
///
/// The energy gate's spring terms (SkladnikiBramki: the Bregman divergence of the springs'
/// energy and their dashpots' power) come from the same packets, with a lane whose |d|^2 is not a
/// normal number sent to the plain forms; their twin is TSprezyny::DywergencjaBregmana and Moc.

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <Eigen/Core>
#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <utility>
#include <vector>

#include "../forces/force.hpp"
#include "../forces/spring.hpp"
#include "../types.hpp"
#include "exact_sqrt.hpp"
#include "point_numbering.hpp"
#include "spring_layout.hpp"
#include "spring_sweep.hpp"

namespace pointmass::detail {

template <typename T, int D>
class TBlokiPasmowe {
 public:
  TBlokiPasmowe() = default;
  /// A copy or a move keeps the coefficients but not the layout, which belongs to the source's
  /// set: the copy's next Przygotuj gives it its own (no pointer into another set survives).
  TBlokiPasmowe(const TBlokiPasmowe& inne) : pasma_(inne.pasma_), lista_(inne.lista_) {}
  TBlokiPasmowe(TBlokiPasmowe&& inne) noexcept
      : pasma_(std::move(inne.pasma_)), lista_(std::move(inne.lista_)) {}
  TBlokiPasmowe& operator=(const TBlokiPasmowe& inne) {
    if (this != &inne) *this = TBlokiPasmowe(inne);
    return *this;
  }
  TBlokiPasmowe& operator=(TBlokiPasmowe&& inne) noexcept {
    pasma_ = std::move(inne.pasma_);
    lista_ = std::move(inne.lista_);
    uklad_ = nullptr;
    numeracja_ = nullptr;
    return *this;
  }
  ~TBlokiPasmowe() = default;

  /// Every spring's block of w_K K + w_C C at positions r (BlokiPakietu), laid out by `uklad`
  /// in `numeracja` (null: the user's numbering; both must outlive the products), with the
  /// materials of `tabela`.
  void Przygotuj(const TPasmaSprezyn<T>& uklad, const TNumeracja* numeracja,
                 const TMaterialSprezyny<T>* tabela, const TMacierz<T, D>& rUzytkownika, T wK,
                 T wC) {
    uklad_ = &uklad;
    numeracja_ = numeracja;
    const TMacierz<T, D>& r = WNumeracji(rUzytkownika, xN_);
    const std::size_t pakiety = std::size_t(uklad.Pasma(uklad.LiczbaBlokow()) - uklad.Pasma(0)) *
                                (kPunktyBloku / std::size_t(kTory));
    pasma_.resize(pakiety * kWspolczynniki * std::size_t(kTory));
    lista_.resize(kWspolczynniki, Eigen::Index(uklad.Pierwsza()[uklad.LiczbaPunktow()]));
    const TWiersze<const T*, D> rw = Wiersze<const T*, D>(r);
    DlaPakietow(
        [&](const TPasmo& e, std::size_t a, std::size_t b, std::uint64_t bity, std::size_t pakiet) {
          T* w = pasma_.data() + Poczatek(pakiet);
          Pakiet d[std::size_t(D)], os[std::size_t(D)], izotropowy, osiowy;
          for (std::size_t k = 0; k < std::size_t(D); ++k)
            d[k] = StalaMapa(rw[k] + b) - StalaMapa(rw[k] + a);
          const TMaterialSprezyny<T>& m = tabela[e.material];
          if (e.tory == TPasmaSprezyn<T>::kJednolite) {
            BlokiPakietu(d, m.sztywnosc, T(m.sztywnosc * m.dlugoscSwobodna), m.tlumienie, wK, wC,
                         os, izotropowy, osiowy);
          } else {
            BlokiPakietu(d, m.sztywnosc, StalaMapa(uklad.KLTorow() + e.tory + (a % kPunktyBloku)),
                         m.tlumienie, wK, wC, os, izotropowy, osiowy);
          }
          // A lane without a spring gets a zero block (by assignment: a non-finite point's NaN
          // stays off it).
          for (int j = 0; j < kTory; ++j) {
            if ((bity >> j) & 1u) continue;
            izotropowy(j) = osiowy(j) = T(0);
            for (Pakiet& o : os) o(j) = T(0);
          }
          const Pakiet pierwiastek = Pierwiastki(osiowy);
          for (std::size_t k = 0; k < std::size_t(D); ++k)
            Mapa(w + k * std::size_t(kTory)) = pierwiastek * os[k];
          Mapa(w + std::size_t(D) * std::size_t(kTory)) = izotropowy;
        });
    if (uklad.Waskie()) {
      PrzygotujListe(uklad.MaterialyWaskie(), tabela, rw, wK, wC);
    } else {
      PrzygotujListe(uklad.MaterialySzerokie(), tabela, rw, wK, wC);
    }
  }

  /// y += (w_K K + w_C C) x over the springs: f = a dx + b u (u . dx), dx = x_a - x_b, onto a
  /// and -f onto b; the bands packet by packet, then the listed springs, in one fixed order.
  void Dodaj(const TMacierz<T, D>& x, TMacierz<T, D>& y) const {
    if (!numeracja_) {
      DodajW(x, y);
      return;
    }
    const std::size_t n = uklad_->LiczbaPunktow();
    yN_.setZero(D, Eigen::Index(n));
    DodajW(WNumeracji(x, xN_), yN_);
    Zbierz<true>(numeracja_->nowy.data(), yN_, y, 0, n);
  }

  /// bloki.col(i) += the sum of point i's springs' blocks a I + w w^T (the user's indices; its
  /// coefficient (r, c) in row r D + c): block Jacobi's diagonal blocks, the bands packet by
  /// packet (a lane without a spring adds its zero block).
  template <typename Bloki>
  void DodajPrzekatne(Bloki& bloki) const {
    if (!numeracja_) {
      DodajPrzekatneW(bloki);
      return;
    }
    blokiN_.setZero(D * D, bloki.cols());
    DodajPrzekatneW(blokiN_);
    Zbierz<true>(numeracja_->nowy.data(), blokiN_, bloki, 0, std::size_t(bloki.cols()));
  }

  /// The springs' terms of implicit Euler's energy gate (TZbiorPunktowMaterialnych::
  /// KrokBezZyskuEnergii) in the layout of the last Przygotuj: their energy's Bregman divergence
  /// from r0 to r1, the sum of DywergencjaBregmanaSprezyny [J], and their dashpots' power at
  /// (r1, v1) on the ends that `wolne` counts, the sum of MocTlumikaSprezyny [W]; the bands
  /// packet by packet, a spring whose |d|^2 is not a normal number at either end by the plain
  /// forms, then the listed springs. The plain twin: TSprezyny::DywergencjaBregmana and Moc.
  template <typename S>
  std::pair<S, S> SkladnikiBramki(const TMaterialSprezyny<T>* tabela, const TMacierz<T, D>& r0U,
                                  const TMacierz<T, D>& r1U, const TMacierz<T, D>& v1U,
                                  TWyborPunktow wolneU) const {
    const std::size_t n = uklad_->LiczbaPunktow();
    wolne_.resize(Eigen::Index(n));
    for (std::size_t i = 0; i < n; ++i)
      wolne_(Eigen::Index(numeracja_ ? numeracja_->nowy[i] : i)) = T(wolneU(i));
    const TMacierz<T, D>& r0 = WNumeracji(r0U, xN_);
    const TMacierz<T, D>& r1 = WNumeracji(r1U, yN_);
    const TMacierz<T, D>& v1 = WNumeracji(v1U, vN_);
    const TWiersze<const T*, D> r0w = Wiersze<const T*, D>(r0), r1w = Wiersze<const T*, D>(r1),
                                v1w = Wiersze<const T*, D>(v1);
    const auto plaskie = [&](std::size_t a, std::size_t b, const TMaterialSprezyny<T>& m) {
      const TWektor<T, D> d0 = r0.col(Eigen::Index(b)) - r0.col(Eigen::Index(a)),
                          d1 = r1.col(Eigen::Index(b)) - r1.col(Eigen::Index(a));
      const T moc =
          m.tlumienie > T(0)
              ? MocTlumikaSprezyny(d1, TWektor<T, D>(v1.col(Eigen::Index(a))),
                                   TWektor<T, D>(v1.col(Eigen::Index(b))), m.tlumienie,
                                   wolne_(Eigen::Index(a)) > T(0), wolne_(Eigen::Index(b)) > T(0))
              : T(0);
      return std::pair<T, T>(DywergencjaBregmanaSprezyny(d0, d1, m), moc);
    };
    using Sumy = Eigen::Array<S, kTory, 1>;
    Sumy sumaB = Sumy::Zero(), sumaP = Sumy::Zero();
    DlaPakietow([&](const TPasmo& e, std::size_t a, std::size_t b, std::uint64_t bity,
                    std::size_t) {
      const TMaterialSprezyny<T>& m = tabela[e.material];
      Pakiet d0[std::size_t(D)], d1[std::size_t(D)];
      for (std::size_t k = 0; k < std::size_t(D); ++k) {
        d0[k] = StalaMapa(r0w[k] + b) - StalaMapa(r0w[k] + a);
        d1[k] = StalaMapa(r1w[k] + b) - StalaMapa(r1w[k] + a);
      }
      Pakiet q0 = d0[0].square(), q1 = d1[0].square();
      for (std::size_t k = 1; k < std::size_t(D); ++k) {
        q0 += d0[k].square();
        q1 += d1[k].square();
      }
      const Pakiet l0 = q0.sqrt(), l1 = q1.sqrt(), o1 = l1.inverse();
      const Pakiet kL = e.tory == TPasmaSprezyn<T>::kJednolite
                            ? Pakiet::Constant(m.sztywnosc * m.dlugoscSwobodna)
                            : Pakiet(StalaMapa(uklad_->KLTorow() + e.tory + (a % kPunktyBloku)));
      // k (|d0| - |d1|)^2 / 2 + (k |d1| - k L) |d0| |u0 - u1|^2 / 2: DywergencjaBregmanaSprezyny.
      const Pakiet o0 = l0.inverse();
      Pakiet skret = (d0[0] * o0 - d1[0] * o1).square();
      for (std::size_t k = 1; k < std::size_t(D); ++k) skret += (d0[k] * o0 - d1[k] * o1).square();
      Pakiet dywergencja =
          (m.sztywnosc * (l0 - l1).square() + (m.sztywnosc * l1 - kL) * l0 * skret) / T(2);
      Pakiet moc = Pakiet::Zero();
      if (m.tlumienie > T(0)) {
        Pakiet wzdluz = Pakiet::Zero(), naA = Pakiet::Zero(), naB = Pakiet::Zero();
        for (std::size_t k = 0; k < std::size_t(D); ++k) {
          const Pakiet os = d1[k] * o1, va = StalaMapa(v1w[k] + a), vb = StalaMapa(v1w[k] + b);
          wzdluz += (vb - va) * os;
          naA += va * os;
          naB += vb * os;
        }
        const Pakiet sila = m.tlumienie * wzdluz;
        // By select: an end not counted (pinned) may move at any speed.
        moc = (StalaMapa(wolne_.data() + b) > T(0)).select(sila * naB, T(0)) -
              (StalaMapa(wolne_.data() + a) > T(0)).select(sila * naA, T(0));
      }
      for (int j = 0; j < kTory; ++j) {
        if (!((bity >> j) & 1u)) {
          dywergencja(j) = moc(j) = T(0);
        } else if (!(KwadratNormalny(q0(j)) && KwadratNormalny(q1(j)))) {
          std::tie(dywergencja(j), moc(j)) = plaskie(a + std::size_t(j), b + std::size_t(j), m);
        }
      }
      sumaB += dywergencja.template cast<S>();
      sumaP += moc.template cast<S>();
    });
    S dywergencja = S(0), moc = S(0);
    for (int j = 0; j < kTory; ++j) {
      dywergencja += sumaB(j);
      moc += sumaP(j);
    }
    DlaListy([&](std::size_t a, std::size_t b, std::uint32_t s) {
      const auto [d, p] = plaskie(
          a, b,
          tabela[uklad_->Waskie() ? uklad_->MaterialyWaskie()[s] : uklad_->MaterialySzerokie()[s]]);
      dywergencja += S(d);
      moc += S(p);
    });
    return {dywergencja, moc};
  }

  /// f(a, b, w, w_a) for every spring's block w_a I + w w^T between points a and b (the user's
  /// indices).
  template <typename F>
  void DlaKazdego(F&& f) const {
    if (!numeracja_) {
      DlaKazdegoW(f);
      return;
    }
    const std::uint32_t* stary = numeracja_->stary.data();
    DlaKazdegoW([&](std::size_t a, std::size_t b, const TWektor<T, D>& os, T izotropowy) {
      f(std::size_t(stary[a]), std::size_t(stary[b]), os, izotropowy);
    });
  }

 private:
  /// z in the layout's numbering: itself, or scattered into kopia.
  const TMacierz<T, D>& WNumeracji(const TMacierz<T, D>& z, TMacierz<T, D>& kopia) const {
    if (!numeracja_) return z;
    kopia.resize(D, z.cols());
    Rozrzuc(numeracja_->nowy.data(), z, kopia, 0, std::size_t(z.cols()));
    return kopia;
  }

  /// Dodaj in the layout's numbering.
  void DodajW(const TMacierz<T, D>& x, TMacierz<T, D>& y) const {
    const TWiersze<const T*, D> xw = Wiersze<const T*, D>(x);
    const TWiersze<T*, D> yw = Wiersze<T*, D>(y);
    Pakiet sumaDolnych[std::size_t(D)];
    std::size_t dolny = kBrak;
    const auto oddaj = [&] {
      if (dolny == kBrak) return;
      for (std::size_t k = 0; k < std::size_t(D); ++k) Mapa(yw[k] + dolny) += sumaDolnych[k];
      dolny = kBrak;
    };
    DlaPakietow(
        [&](const TPasmo&, std::size_t a, std::size_t b, std::uint64_t, std::size_t pakiet) {
          const T* w = pasma_.data() + Poczatek(pakiet);
          if (a != dolny) {
            oddaj();
            for (Pakiet& s : sumaDolnych) s.setZero();
            dolny = a;
          }
          Pakiet dx[std::size_t(D)];
          for (std::size_t k = 0; k < std::size_t(D); ++k)
            dx[k] = StalaMapa(xw[k] + a) - StalaMapa(xw[k] + b);
          Pakiet rzut = StalaMapa(w) * dx[0];
          for (std::size_t k = 1; k < std::size_t(D); ++k)
            rzut += StalaMapa(w + k * std::size_t(kTory)) * dx[k];
          const StalaMapa izotropowy(w + std::size_t(D) * std::size_t(kTory));
          for (std::size_t k = 0; k < std::size_t(D); ++k) {
            const Pakiet f = izotropowy * dx[k] + rzut * StalaMapa(w + k * std::size_t(kTory));
            sumaDolnych[k] += f;
            Mapa(yw[k] + b) -= f;
          }
        });
    oddaj();
    DlaListy([&](std::size_t a, std::size_t b, std::uint32_t s) {
      const Eigen::Index i = Eigen::Index(a), j = Eigen::Index(b);
      const auto w = lista_.col(Eigen::Index(s));
      const TWektor<T, D> os = w.template head<D>();
      const TWektor<T, D> dx = x.col(i) - x.col(j);
      const TWektor<T, D> f = w(D) * dx + os.dot(dx) * os;
      y.col(i) += f;
      y.col(j) -= f;
    });
  }

  /// DodajPrzekatne in the layout's numbering.
  template <typename Bloki>
  void DodajPrzekatneW(Bloki& bloki) const {
    constexpr std::size_t kWiersze = std::size_t(D) * std::size_t(D);
    if (bloki.cols() == 0) return;
    T* wiersze[kWiersze];
    for (std::size_t r = 0; r < kWiersze; ++r) wiersze[r] = &bloki(Eigen::Index(r), 0);
    DlaPakietow(
        [&](const TPasmo&, std::size_t a, std::size_t b, std::uint64_t, std::size_t pakiet) {
          const T* w = pasma_.data() + Poczatek(pakiet);
          const StalaMapa izotropowy(w + std::size_t(D) * std::size_t(kTory));
          for (std::size_t r = 0; r < std::size_t(D); ++r)
            for (std::size_t c = 0; c < std::size_t(D); ++c) {
              Pakiet wspolczynnik =
                  StalaMapa(w + r * std::size_t(kTory)) * StalaMapa(w + c * std::size_t(kTory));
              if (r == c) wspolczynnik += izotropowy;
              Mapa(wiersze[r * std::size_t(D) + c] + a) += wspolczynnik;
              Mapa(wiersze[r * std::size_t(D) + c] + b) += wspolczynnik;
            }
        });
    DlaListy([&](std::size_t a, std::size_t b, std::uint32_t s) {
      const auto w = lista_.col(Eigen::Index(s));
      for (std::size_t r = 0; r < std::size_t(D); ++r)
        for (std::size_t c = 0; c < std::size_t(D); ++c) {
          const T wspolczynnik = w(Eigen::Index(r)) * w(Eigen::Index(c)) + (r == c ? w(D) : T(0));
          wiersze[r * std::size_t(D) + c][a] += wspolczynnik;
          wiersze[r * std::size_t(D) + c][b] += wspolczynnik;
        }
    });
  }

  /// DlaKazdego in the layout's numbering.
  template <typename F>
  void DlaKazdegoW(F&& f) const {
    DlaPakietow(
        [&](const TPasmo&, std::size_t a, std::size_t b, std::uint64_t bity, std::size_t pakiet) {
          const T* w = pasma_.data() + Poczatek(pakiet);
          for (int j = 0; j < kTory; ++j) {
            if (!((bity >> j) & 1u)) continue;
            TWektor<T, D> os;
            for (int k = 0; k < D; ++k) os(k) = w[std::size_t(k * kTory + j)];
            f(a + std::size_t(j), b + std::size_t(j), os, w[std::size_t(D * kTory + j)]);
          }
        });
    DlaListy([&](std::size_t a, std::size_t b, std::uint32_t s) {
      const auto w = lista_.col(Eigen::Index(s));
      f(a, b, TWektor<T, D>(w.template head<D>()), w(D));
    });
  }

  using Pakiet = TPakiet<T>;
  static constexpr int kTory = TPasmaSprezyn<T>::kTory;
  using Mapa = Eigen::Map<Pakiet>;
  using StalaMapa = Eigen::Map<const Pakiet>;
  using TPasmo = typename TPasmaSprezyn<T>::TPasmo;
  static constexpr std::size_t kWspolczynniki = std::size_t(D) + 1;  ///< w, a.
  static constexpr std::size_t kBrak = ~std::size_t(0);

  /// f(band, a, b, bits, its index) for each packet of kTory lower ends a.. of a band
  /// that holds a spring (the others are never read, as in the sweep: their reads could pass the
  /// last point), block by block, packet by packet, band by band.
  template <typename F>
  void DlaPakietow(F&& f) const {
    constexpr std::uint64_t kBityPakietu =
        kTory == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << kTory) - 1;
    assert(uklad_ != nullptr && "TBlokiPasmowe: Przygotuj before the products");
    const TPasmo* zero = uklad_->Pasma(0);
    for (std::size_t blok = 0; blok < uklad_->LiczbaBlokow(); ++blok) {
      const TPasmo* pierwsze = uklad_->Pasma(blok);
      const TPasmo* ostatnie = uklad_->Pasma(blok + 1);
      for (std::size_t c = 0; c < kPunktyBloku; c += std::size_t(kTory)) {
        const std::size_t a = blok * kPunktyBloku + c;
        for (const TPasmo* e = pierwsze; e != ostatnie; ++e) {
          const std::uint64_t bity = (e->maska >> c) & kBityPakietu;
          if (!bity) continue;
          const std::size_t pakiet =
              std::size_t(e - zero) * (kPunktyBloku / std::size_t(kTory)) + c / std::size_t(kTory);
          f(*e, a, a + e->przesuniecie, bity, pakiet);
        }
      }
    }
  }
  /// f(a, b, s) for each listed spring s (the CSR list of the layout) from a to b, in order.
  template <typename F>
  void DlaListy(F&& f) const {
    const std::uint32_t* pierwsza = uklad_->Pierwsza();
    const std::uint32_t* drugi = uklad_->DrugiKoniec();
    for (std::size_t a = 0; a < uklad_->LiczbaPunktow(); ++a)
      for (std::uint32_t s = pierwsza[a]; s < pierwsza[a + 1]; ++s) f(a, std::size_t(drugi[s]), s);
  }
  /// Where packet `pakiet`'s coefficients start in pasma_.
  static std::size_t Poczatek(std::size_t pakiet) {
    return pakiet * kWspolczynniki * std::size_t(kTory);
  }

  /// The listed springs' blocks, kZebrane at a time through BlokiPakietu (materials of type M).
  template <typename M>
  void PrzygotujListe(const M* material, const TMaterialSprezyny<T>* tabela,
                      const TWiersze<const T*, D>& rw, T wK, T wC) {
    constexpr int kZebrane = 64;
    using Tablica = Eigen::Array<T, kZebrane, 1>;
    Tablica d[std::size_t(D)], os[std::size_t(D)], k, kL, c, izotropowy, osiowy;
    std::uint32_t pierwszy = 0;
    int liczba = 0;
    const auto oblicz = [&] {
      for (int j = liczba; j < kZebrane; ++j) {
        for (int w = 0; w < D; ++w) d[w](j) = T(w == 0);
        k(j) = kL(j) = c(j) = T(0);
      }
      BlokiPakietu(d, k, kL, c, wK, wC, os, izotropowy, osiowy);
      for (int j = 0; j < liczba; ++j) {
        auto w = lista_.col(Eigen::Index(pierwszy) + j);
        const T pierwiastek = std::sqrt(osiowy(j));
        for (int r = 0; r < D; ++r) w(r) = pierwiastek * os[r](j);
        w(D) = izotropowy(j);
      }
      pierwszy += std::uint32_t(liczba);
      liczba = 0;
    };
    DlaListy([&](std::size_t a, std::size_t b, std::uint32_t s) {
      for (std::size_t w = 0; w < std::size_t(D); ++w) d[w](liczba) = rw[w][b] - rw[w][a];
      const TMaterialSprezyny<T>& m = tabela[material[s]];
      k(liczba) = m.sztywnosc;
      kL(liczba) = m.sztywnosc * m.dlugoscSwobodna;
      c(liczba) = m.tlumienie;
      if (++liczba == kZebrane) oblicz();
    });
    if (liczba > 0) oblicz();
  }

  const TPasmaSprezyn<T>* uklad_ = nullptr;
  const TNumeracja* numeracja_ = nullptr;
  mutable TMacierz<T, D> xN_, yN_, vN_;  ///< x (or r), y and v in numeracja_; sized once.
  mutable TWiersz<T> wolne_;  ///< SkladnikiBramki's ends counted (1) in numeracja_; sized once.
  mutable Eigen::Array<T, D * D, Eigen::Dynamic, Eigen::RowMajor> blokiN_;  ///< Likewise, blocks.
  std::vector<T> pasma_;                          ///< Per packet of a band: w (D rows of kTory), a.
  Eigen::Array<T, D + 1, Eigen::Dynamic> lista_;  ///< Per listed spring: w, a.
};

}  // namespace pointmass::detail
