#pragma once
/// \file
/// The fast force sweep of a set: the springs of a TPasmaSprezyn layout as SIMD packets (bands)
/// and gathered packets (the list), fused with the point forces, block by block. Its plain twin,
/// which the tests hold it to, is reference_sweep.hpp.
///
/// A band is evaluated kTory lower ends at a time straight from the rows of r and v (the state is
/// row-major): no gather, no index. Listed springs are gathered kZebrane at a time.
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
/// 2, exact in float.
template <typename T>
TPakiet<T> TorySprezyn(std::uint64_t bity) {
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

/// Listed springs gathered for one SIMD evaluation: end indices, d = r_b - r_a, dv = v_b - v_a
/// and the material of each lane; after Oblicz(), d holds the force f on the lower end.
template <typename T, int D>
struct TZebraneSprezyny {
  static constexpr int kZebrane = 64;
  using Tablica = Eigen::Array<T, kZebrane, 1>;
  std::array<std::uint32_t, kZebrane> dolny, gorny;
  Tablica d[std::size_t(D)], dv[std::size_t(D)], k, kL, c;
  int liczba = 0;

  /// spring.hpp's MnoznikSilySprezyny on all lanes at once (unused lanes are padded so that every
  /// spring takes the same vector path, whatever its lane: part of the determinism).
  void Oblicz() {
    for (int j = liczba; j < kZebrane; ++j) {
      for (int w = 0; w < D; ++w) d[w](j) = dv[w](j) = T(w == 0);
      k(j) = kL(j) = c(j) = T(0);
    }
    const Tablica s = MnoznikSilySprezyny(d, dv, k, kL, c);
    for (int w = 0; w < D; ++w) d[w] *= s;
  }
};

/// The sweep over points [p0, p1) with the list's materials of type M (8 or 32 bits).
template <typename M, typename T, int D, typename Sily, typename Koniec>
void PrzemiatajZ(const M* material, const TPasmaSprezyn<T>& uklad, const Sily& sily,
                 const TChwila<T, D>& chwila, TMacierz<T, D>& sila, std::size_t p0, std::size_t p1,
                 Koniec& koniec) {
  if (p0 >= p1) return;
  using Sprezyny = TSprezyny<T, D>;
  const std::uint32_t* pierwsza = uklad.Pierwsza();
  const std::uint32_t* drugi = uklad.DrugiKoniec();
  const TMaterialSprezyny<T>* tabela = sily.template Pobierz<Sprezyny>().Materialy().data();
  const TWiersze<const T*, D> rw = Wiersze<const T*, D>(chwila.polozenie);
  const TWiersze<const T*, D> vw = Wiersze<const T*, D>(chwila.predkosc);
  const TWiersze<T*, D> fw = Wiersze<T*, D>(sila);
  const std::size_t zasieg = uklad.Zasieg(), n = uklad.LiczbaPunktow();
  std::size_t zaczete = p0;  // the forces of [p0, zaczete) are started
  TZebraneSprezyny<T, D> zebrane;

  // Adds the evaluated listed springs onto the ends this part owns (all of them for one part).
  const auto dodaj = [&](bool sprawdzaj) {
    zebrane.Oblicz();
    for (int j = 0; j < zebrane.liczba; ++j) {
      const std::size_t a = zebrane.dolny[std::size_t(j)], b = zebrane.gorny[std::size_t(j)];
      if (!sprawdzaj || a >= p0) {
        for (int w = 0; w < D; ++w) fw[std::size_t(w)][a] += zebrane.d[w](j);
      }
      if (!sprawdzaj || (b >= p0 && b < p1)) {
        for (int w = 0; w < D; ++w) fw[std::size_t(w)][b] -= zebrane.d[w](j);
      }
    }
    zebrane.liczba = 0;
  };
  // Gathers the listed springs of lower ends [q0, q1) (only those reaching p0 or beyond).
  const auto zbierz = [&](std::size_t q0, std::size_t q1, bool sprawdzaj) {
    for (std::size_t a = q0; a < q1; ++a) {
      for (std::uint32_t s = pierwsza[a]; s < pierwsza[a + 1]; ++s) {
        const std::uint32_t b = drugi[s];
        if (sprawdzaj && b < p0) continue;
        const int j = zebrane.liczba++;
        zebrane.dolny[std::size_t(j)] = std::uint32_t(a);
        zebrane.gorny[std::size_t(j)] = b;
        for (std::size_t w = 0; w < std::size_t(D); ++w) {
          zebrane.d[w](j) = rw[w][b] - rw[w][a];
          zebrane.dv[w](j) = vw[w][b] - vw[w][a];
        }
        const TMaterialSprezyny<T>& m = tabela[material[s]];
        zebrane.k(j) = m.sztywnosc;
        zebrane.kL(j) = m.sztywnosc * m.dlugoscSwobodna;
        zebrane.c(j) = m.tlumienie;
        if (zebrane.liczba == TZebraneSprezyny<T, D>::kZebrane) dodaj(sprawdzaj);
      }
    }
  };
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
    zbierz((std::max)(q0, poczatek), q0 + kPunktyBloku, true);
    dodaj(true);
  }
  for (std::size_t q0 = p0; q0 < p1; q0 += kPunktyBloku) {
    const std::size_t q1 = (std::min)(p1, q0 + kPunktyBloku);
    zacznij((std::min)(p1, q1 + zasieg));
    PasmaBloku<T, D>(uklad, tabela, rw, vw, fw, q0, p0, p1, true);
    // Here a >= p0 and b > a: only a b beyond a part's end needs a check.
    const bool sprawdzaj = p1 < n && q1 + zasieg > p1;
    zbierz(q0, q1, sprawdzaj);
    dodaj(sprawdzaj);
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

/// Every force of `sily` at `chwila` on points [p0, p1) into sila, with the springs laid out by
/// `uklad`; koniec(q0, n) is called on each block [q0, q0 + n) as soon as its forces are final.
template <typename T, int D, typename Sily, typename Koniec>
void Przemiataj(const TPasmaSprezyn<T>& uklad, const Sily& sily, const TChwila<T, D>& chwila,
                TMacierz<T, D>& sila, std::size_t p0, std::size_t p1, Koniec&& koniec) {
  if (uklad.Waskie()) {
    PrzemiatajZ(uklad.MaterialyWaskie(), uklad, sily, chwila, sila, p0, p1, koniec);
  } else {
    PrzemiatajZ(uklad.MaterialySzerokie(), uklad, sily, chwila, sila, p0, p1, koniec);
  }
}

}  // namespace pointmass::detail
