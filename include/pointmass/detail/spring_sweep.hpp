#pragma once
/// \file
/// The fast force sweep of a set: the springs of a TPasmaSprezyn layout as SIMD packets (bands)
/// and packets of gathered columns (the listed springs), fused with the point forces, block by
/// block. Its plain twin, which the tests hold it to, is reference_sweep.hpp.
///
/// A band is evaluated kTory lower ends at a time straight from the rows of r and v (the state is
/// row-major): no gather, no index. A packet of listed springs (spring_columns.hpp) gathers its
/// 16 lower ends once and then the higher ends of one column at a time.
///
/// Determinism. A part of the work is a contiguous range of points [p0, p1) on the block grid. It
/// starts the forces of its points, then walks the blocks of lower ends from p0 - zasieg to p1 in
/// the one fixed order (per block: its bands packet by packet, then its listed springs) and adds
/// each spring onto those of its ends that it owns (a spring across two ranges is computed by
/// both). Each spring's force is the same whatever lane it takes, so every point receives the same
/// terms in the same order whatever the number of parts: the same bits on 1, 2 or 64 threads.

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "../forces/force.hpp"
#include "../forces/spring.hpp"
#include "point_numbering.hpp"
#include "spring_columns.hpp"
#include "spring_layout.hpp"

namespace pointmass::detail {

constexpr std::size_t kPunktyBloku = TPasmaSprezyn<double>::kPunktyBloku;

/// The lanes of one coordinate of a band's packet (TPasmaSprezyn<T>::kTory of them).
template <typename T>
using TPakiet = Eigen::Array<T, TPasmaSprezyn<T>::kTory, 1>;

/// Row m of the table is 1 in the lanes whose bit is set in m: which of 8 lanes hold a spring.
template <typename T>
const std::array<std::array<T, 8>, 256>& TablicaTorow() {
  static const std::array<std::array<T, 8>, 256> tabela = [] {
    std::array<std::array<T, 8>, 256> t{};
    for (unsigned m = 0; m < 256; ++m)
      for (unsigned j = 0; j < 8; ++j) t[m][j] = T((m >> j) & 1u);
    return t;
  }();
  return tabela;
}

/// 1 in the lanes whose bit is set in bity, 0 elsewhere. Where a SIMD register holds at most 8
/// lanes (double on AVX-512, anything on AVX2 or SSE) each register is one row of TablicaTorow.
/// A wider register (float on AVX-512: 16 lanes) would be assembled from two rows through the
/// stack, whose load then stalls (store-to-load forwarding fails: 27 % of a float n = 10 cube's
/// profile samples sat after it), so it is computed: bit j of a 16-bit chunk h is floor(h 2^-j) mod
/// 2, exact in float. Always inlined: GCC 12 made the float one a call returning its 32 lanes
/// through memory (a float step of the n = 22 lattice took 128 us with it, 108 us inlined; double
/// within noise).
template <typename T>
EIGEN_ALWAYS_INLINE TPakiet<T> TorySprezyn(std::uint64_t bity) {
  constexpr int kTory = TPasmaSprezyn<T>::kTory;
  TPakiet<T> tory;
  if constexpr (EIGEN_IDEAL_MAX_ALIGN_BYTES / int(sizeof(T)) <= 8) {
    const auto& tabela = TablicaTorow<T>();
    for (int g = 0; g < kTory / 8; ++g)
      tory.template segment<8>(8 * g) =
          Eigen::Map<const Eigen::Array<T, 8, 1>>(tabela[(bity >> (8 * g)) & 0xffu].data());
  } else {
    using Szesnascie = Eigen::Array<T, 16, 1>;
    alignas(64) static constexpr T kWagi[16] = {T(1),       T(0x1p-1),  T(0x1p-2),  T(0x1p-3),
                                                T(0x1p-4),  T(0x1p-5),  T(0x1p-6),  T(0x1p-7),
                                                T(0x1p-8),  T(0x1p-9),  T(0x1p-10), T(0x1p-11),
                                                T(0x1p-12), T(0x1p-13), T(0x1p-14), T(0x1p-15)};
    const Eigen::Map<const Szesnascie, Eigen::Aligned64> wagi(kWagi);
    for (int g = 0; g < kTory / 16; ++g)
      tory.template segment<16>(16 * g) =
          (Szesnascie::Constant(T((bity >> (16 * g)) & 0xffffu)) * wagi).floor();
    tory -= T(2) * (tory * T(0.5)).floor();
  }
  return tory;
}

/// One pointer a coordinate row (the size as std::size_t: D is an int, as in Eigen).
template <typename Wsk, int D>
using TWiersze = std::array<Wsk, std::size_t(D)>;

/// Rows of a D x N row-major matrix: row w holds coordinate w of every point.
template <typename Wsk, int D, typename M>
TWiersze<Wsk, D> Wiersze(M& m) {
  TWiersze<Wsk, D> wiersze;
  for (int w = 0; w < D; ++w) wiersze[std::size_t(w)] = m.data() + Eigen::Index(w) * m.cols();
  return wiersze;
}

/// The bands of the block at q0 on the force rows fw, packet by packet. wlasny: its lower ends
/// are this part's [p0, p1); otherwise only its higher ends there are updated. One compiled copy
/// serves every sweep (not inlined): one arithmetic path for every spring, and a small build.
template <typename T, int D>
EIGEN_DONT_INLINE void PasmaBloku(const TPasmaSprezyn<T>& uklad, const TMaterialSprezyny<T>* tabela,
                                  const TWiersze<const T*, D>& rw, const TWiersze<const T*, D>& vw,
                                  const TWiersze<T*, D>& fw, std::size_t q0, std::size_t p0,
                                  std::size_t p1, bool wlasny) {
  using Pakiet = TPakiet<T>;
  using Mapa = Eigen::Map<Pakiet>;
  using StalaMapa = Eigen::Map<const Pakiet>;
  constexpr int kTory = TPasmaSprezyn<T>::kTory;
  constexpr std::uint64_t kBityPakietu =
      kTory == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << kTory) - 1;
  const std::size_t blok = q0 / kPunktyBloku;
  using TPasmo = typename TPasmaSprezyn<T>::TPasmo;
  const TPasmo* pierwszePasmo = uklad.Pasma(blok);
  const TPasmo* ostatniePasmo = uklad.Pasma(blok + 1);
  if (pierwszePasmo == ostatniePasmo) return;
  alignas(64) T kopia[std::size_t(D)][std::size_t(kTory)];  // a partly owned packet's higher ends
  for (std::size_t c = 0; c < kPunktyBloku; c += std::size_t(kTory)) {
    const std::size_t a = q0 + c;
    Pakiet sumaDolnych[std::size_t(D)];
    for (Pakiet& s : sumaDolnych) s.setZero();
    bool sa = false;
    for (const TPasmo* e = pierwszePasmo; e != ostatniePasmo; ++e) {
      const std::uint64_t bity = (e->maska >> c) & kBityPakietu;
      const std::size_t b = a + e->przesuniecie;
      if (!bity || b + std::size_t(kTory) <= p0) continue;
      Pakiet d[std::size_t(D)], dv[std::size_t(D)];
      for (std::size_t w = 0; w < std::size_t(D); ++w) {
        d[w] = StalaMapa(rw[w] + b) - StalaMapa(rw[w] + a);
        dv[w] = StalaMapa(vw[w] + b) - StalaMapa(vw[w] + a);
      }
      const TMaterialSprezyny<T>& m = tabela[e->material];
      // One k L for the band, or one a lane (springs of one k and c but their own L).
      Pakiet s =
          e->tory == TPasmaSprezyn<T>::kJednolite
              ? Pakiet(MnoznikSilySprezyny(d, dv, m.sztywnosc, T(m.sztywnosc * m.dlugoscSwobodna),
                                           m.tlumienie))
              : Pakiet(MnoznikSilySprezyny(d, dv, m.sztywnosc,
                                           StalaMapa(uklad.KLTorow() + e->tory + c), m.tlumienie));
      // Lanes without a spring get s = 0 by a product (Eigen 3.4's select is not vectorised):
      // exact, as s is finite for every finite state.
      if (bity != kBityPakietu) s *= TorySprezyn<T>(bity);
      // Higher ends: a partly owned packet goes through a copy, and one arithmetic path serves
      // both (so a compiler contracting the products and their sums into FMAs, GCC's default,
      // does so alike: the same bits on any number of threads). Branch-free, the coordinate loop
      // unrolls and d and s stay in registers (GCC 12 still keeps the lower ends' sums on the
      // stack, a forwarded load and store a band).
      const bool cale = b >= p0 && b + std::size_t(kTory) <= p1;
      T* cel[std::size_t(D)];
      for (std::size_t w = 0; w < std::size_t(D); ++w) cel[w] = cale ? fw[w] + b : kopia[w];
      if (!cale) {
        for (std::size_t w = 0; w < std::size_t(D); ++w)
          for (std::size_t j = 0; j < std::size_t(kTory); ++j)
            kopia[w][j] = b + j >= p0 && b + j < p1 ? fw[w][b + j] : T(0);
      }
      for (std::size_t w = 0; w < std::size_t(D); ++w) {
        const Pakiet f = s * d[w];
        sumaDolnych[w] += f;
        Mapa(cel[w]) -= f;
      }
      if (!cale) {
        for (std::size_t w = 0; w < std::size_t(D); ++w)
          for (std::size_t j = 0; j < std::size_t(kTory); ++j)
            if (b + j >= p0 && b + j < p1) fw[w][b + j] = kopia[w][j];
      }
      sa = true;
    }
    if (wlasny && sa)
      for (std::size_t w = 0; w < std::size_t(D); ++w) Mapa(fw[w] + a) += sumaDolnych[w];
  }
}

/// The listed springs' packets (spring_columns.hpp) of the block at q0 on the force rows fw: per
/// packet the lower ends gathered once and their forces summed in the lanes, per column the
/// higher ends gathered and their forces added lane by lane (onto those in [p0, p1) when
/// sprawdzaj). wlasny: the lower ends are this part's; otherwise their sums are dropped and a
/// packet whose springs all end before p0 skipped. One compiled copy, as PasmaBloku.
template <typename T, int D>
EIGEN_DONT_INLINE void KolumnyBloku(const TKolumnySprezyn<T>& kolumny,
                                    const TWiersze<const T*, D>& rw,
                                    const TWiersze<const T*, D>& vw, const TWiersze<T*, D>& fw,
                                    std::size_t q0, std::size_t p0, std::size_t p1, bool wlasny,
                                    bool sprawdzaj) {
  constexpr std::size_t kTory = std::size_t(TKolumnySprezyn<T>::kTory);
  using Pakiet = Eigen::Array<T, int(kTory), 1>;
  using StalaMapa = Eigen::Map<const Pakiet>;
  using TPakietKolumn = typename TKolumnySprezyn<T>::TPakietKolumn;
  const std::size_t blok = q0 / kPunktyBloku;
  const TWiersze<T*, D> wiersze = fw;  // a copy the compiler need not reload after each store
  for (const TPakietKolumn* p = kolumny.Pakiety(blok); p != kolumny.Pakiety(blok + 1); ++p) {
    if (!wlasny && p->najdalszy < p0) continue;
    const std::uint32_t* dolne = kolumny.Dolne(p);
    Pakiet ra[std::size_t(D)], va[std::size_t(D)], sumaDolnych[std::size_t(D)];
    for (std::size_t w = 0; w < std::size_t(D); ++w) {
      for (std::size_t j = 0; j < kTory; ++j) {
        ra[w](Eigen::Index(j)) = rw[w][dolne[j]];
        va[w](Eigen::Index(j)) = vw[w][dolne[j]];
      }
      sumaDolnych[w].setZero();
    }
    for (std::size_t k = p->pierwszaKolumna; k < p->pierwszaKolumna + p->kolumny; ++k) {
      const std::uint32_t* gorne = kolumny.Gorne(k);
      Pakiet d[std::size_t(D)], dv[std::size_t(D)];
      for (std::size_t w = 0; w < std::size_t(D); ++w) {
        for (std::size_t j = 0; j < kTory; ++j) {
          d[w](Eigen::Index(j)) = rw[w][gorne[j]];
          dv[w](Eigen::Index(j)) = vw[w][gorne[j]];
        }
        d[w] -= ra[w];
        dv[w] -= va[w];
      }
      const Pakiet s = MnoznikSilySprezyny(d, dv, StalaMapa(kolumny.Sztywnosci(k)),
                                           StalaMapa(kolumny.SztywnosciRazyDlugosci(k)),
                                           StalaMapa(kolumny.Tlumienia(k)));
      for (std::size_t w = 0; w < std::size_t(D); ++w) {
        d[w] *= s;  // now the force on the lower end
        sumaDolnych[w] += d[w];
      }
      for (std::size_t j = 0; j < p->tory; ++j) {
        const std::size_t b = gorne[j];
        if (b == dolne[j] || (sprawdzaj && (b < p0 || b >= p1))) continue;  // padding, not ours
        for (std::size_t w = 0; w < std::size_t(D); ++w) wiersze[w][b] -= d[w](Eigen::Index(j));
      }
    }
    if (wlasny)
      for (std::size_t j = 0; j < p->tory; ++j)
        for (std::size_t w = 0; w < std::size_t(D); ++w)
          wiersze[w][dolne[j]] += sumaDolnych[w](Eigen::Index(j));
  }
}

/// The sweep over points [p0, p1): per block of lower ends its bands, then its listed springs'
/// packets, onto the forces of the ends this part owns.
template <typename T, int D, typename Sily, typename Koniec>
void Przemiataj(const TPasmaSprezyn<T>& uklad, const Sily& sily, const TChwila<T, D>& chwila,
                TMacierz<T, D>& sila, std::size_t p0, std::size_t p1, Koniec&& koniec) {
  if (p0 >= p1) return;
  using Sprezyny = TSprezyny<T, D>;
  const TMaterialSprezyny<T>* tabela = sily.template Pobierz<Sprezyny>().Materialy().data();
  const TKolumnySprezyn<T>& kolumny = uklad.Kolumny();
  const TWiersze<const T*, D> rw = Wiersze<const T*, D>(chwila.polozenie);
  const TWiersze<const T*, D> vw = Wiersze<const T*, D>(chwila.predkosc);
  const TWiersze<T*, D> fw = Wiersze<T*, D>(sila);
  const std::size_t zasieg = uklad.Zasieg(), n = uklad.LiczbaPunktow();
  std::size_t zaczete = p0;  // the forces of [p0, zaczete) are started

  // Starts the forces of points up to q1: zero, then the point forces before the springs.
  const auto zacznij = [&](std::size_t q1) {
    if (q1 <= zaczete) return;
    const Eigen::Index q0 = Eigen::Index(zaczete), liczba = Eigen::Index(q1 - zaczete);
    for (int d = 0; d < D; ++d) sila.row(d).segment(q0, liczba).setZero();
    sily.template DlaPrzed<Sprezyny>([&](const auto& s) {
      if (s.Aktywna()) s.DodajSily(chwila, q0, liczba, sila);
    });
    zaczete = q1;
  };

  // Blocks of lower ends below p0 whose springs reach into this part.
  const std::size_t poczatek = p0 > zasieg ? p0 - zasieg : 0;
  zacznij((std::min)(p1, p0 + zasieg));
  for (std::size_t q0 = poczatek / kPunktyBloku * kPunktyBloku; q0 < p0; q0 += kPunktyBloku) {
    PasmaBloku<T, D>(uklad, tabela, rw, vw, fw, q0, p0, p1, false);
    KolumnyBloku<T, D>(kolumny, rw, vw, fw, q0, p0, p1, false, true);
  }
  for (std::size_t q0 = p0; q0 < p1; q0 += kPunktyBloku) {
    const std::size_t q1 = (std::min)(p1, q0 + kPunktyBloku);
    zacznij((std::min)(p1, q1 + zasieg));
    PasmaBloku<T, D>(uklad, tabela, rw, vw, fw, q0, p0, p1, true);
    // Here a >= p0 and b > a: only a b beyond a part's end needs a check.
    KolumnyBloku<T, D>(kolumny, rw, vw, fw, q0, p0, p1, true, p1 < n && q1 + zasieg > p1);
    // The point forces after the springs; then the block is final.
    sily.template DlaPo<Sprezyny>([&](const auto& s) {
      if (s.Aktywna()) s.DodajSily(chwila, Eigen::Index(q0), Eigen::Index(q1 - q0), sila);
    });
    koniec(Eigen::Index(q0), Eigen::Index(q1 - q0));
  }
}

/// The springs of a force list without its point forces: what the sweep runs in a numbering of
/// its own (sweep.hpp), where the point forces, which index points the user's way, cannot.
template <typename Sily>
struct TTylkoSprezyny {
  const Sily& sily;
  template <typename S>
  const S& Pobierz() const {
    return sily.template Pobierz<S>();
  }
  template <typename Granica, typename F>
  void DlaPrzed(F&&) const {}
  template <typename Granica, typename F>
  void DlaPo(F&&) const {}
};

/// The forces of the user's points [p0, p1) once the springs were swept into silaSprezyn in a
/// numbering of the sweep's own: each point's springs' sum (column nowy[i]) gathered, then block
/// by block the point forces before the springs and after them added and koniec called. The
/// gather is a pass of its own: interleaved with the integrator, block by block, a shuffled
/// 10^5-point cube stepped 1.2x to 1.4x slower.
template <typename T, int D, typename Sily, typename Koniec>
void DokonczWNumeracji(const std::uint32_t* nowy, const TMacierz<T, D>& silaSprezyn,
                       const Sily& sily, const TChwila<T, D>& chwila, TMacierz<T, D>& sila,
                       std::size_t p0, std::size_t p1, Koniec& koniec) {
  Zbierz(nowy, silaSprezyn, sila, p0, p1);
  for (std::size_t q0 = p0; q0 < p1; q0 += kPunktyBloku) {
    const Eigen::Index od = Eigen::Index(q0),
                       liczba = Eigen::Index((std::min)(p1, q0 + kPunktyBloku) - q0);
    const auto dodaj = [&](const auto& s) {
      if (s.Aktywna()) s.DodajSily(chwila, od, liczba, sila);
    };
    sily.template DlaPrzed<TSprezyny<T, D>>(dodaj);
    sily.template DlaPo<TSprezyny<T, D>>(dodaj);
    koniec(od, liczba);
  }
}

}  // namespace pointmass::detail
