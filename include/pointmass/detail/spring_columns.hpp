#pragma once
/// \file
/// TKolumnySprezyn: the listed springs of a layout (those in no band, spring_layout.hpp) as
/// packets of columns for the sweep's SIMD evaluation: sliced ELLPACK with its rows sorted by
/// length, the SELL-C-sigma format of sparse matrix products (Kreutzer et al., "A unified sparse
/// matrix data format for efficient general sparse matrix-vector multiplication on modern
/// processors with wide SIMD units", SIAM J. Sci. Comput. 36(5), 2014), with C = kTory and sigma
/// a block of 64 lower ends.
///
/// A lane is a lower end and a run of at most kTory of its listed springs; lane j of column k
/// holds the k-th spring of its run: the higher end and the spring's k, k L and c, read as
/// packets. A block's runs are sorted by length, longest first, and taken kTory to a packet, so
/// that a packet's runs differ little in length; the lanes a shorter run leaves empty are
/// padding (the higher end is the lower end and k = k L = c = 0: exactly zero force). Per
/// packet the lower ends are gathered once and their forces summed in the lanes; in each column
/// only the higher ends are gathered and scattered. Unlike a band, a column needs no common
/// offset or material: an irregular mesh (a cloud, a tetrahedral mesh, a cloth from triangles)
/// and any numbering go this way.
///
/// Sizes: a lane (padding included) has a 4-byte higher end and 3 sizeof(T) of coefficients, a
/// packet 16 bytes and kTory 4-byte lower ends. Sorted by length, a block's packets have at most
/// its springs plus kTory^2 lanes.

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "../forces/spring.hpp"

namespace pointmass::detail {

/// Grows v's capacity to at least n, geometrically (so that repeated calls cost O(1) amortised).
template <typename W>
void Rezerwuj(W& v, std::size_t n) {
  if (v.capacity() < n) v.reserve((std::max)(n, 2 * v.capacity()));
}

template <typename T>
class TKolumnySprezyn {
 public:
  /// Lanes of a packet: one AVX-512 register of float, two of double.
  static constexpr int kTory = 16;
  /// Lower ends whose runs are sorted together: the layout's block (TPasmaSprezyn::kPunktyBloku
  /// is this one), which the sweep walks.
  static constexpr std::size_t kPunktyBloku = 64;

  struct TPakietKolumn {
    std::uint32_t pierwszaKolumna;  ///< Column k's lanes: from kTory k.
    std::uint32_t kolumny;          ///< The length of its longest run.
    std::uint32_t tory;             ///< Lanes that hold a run (the rest are padding).
    std::uint32_t najdalszy;        ///< The farthest higher end of its springs.
  };

  /// Room for the columns of this many listed springs and points: then Zbuduj allocates nothing.
  void Rezerwuj(std::size_t sprezyny, std::size_t punkty) {
    const std::size_t bloki = (punkty + kPunktyBloku - 1) / kPunktyBloku;
    const std::size_t tory = sprezyny + bloki * std::size_t(kTory) * std::size_t(kTory);
    const std::size_t pakiety = sprezyny / std::size_t(kTory) + bloki;
    detail::Rezerwuj(pakietBloku_, bloki + 1);
    detail::Rezerwuj(pakiety_, pakiety);
    detail::Rezerwuj(dolne_, pakiety * std::size_t(kTory));
    detail::Rezerwuj(gorne_, tory);
    detail::Rezerwuj(wspolczynniki_, 3 * tory);
  }

  /// The packets of the list pierwsza / drugi of n points: lower end a's springs have higher ends
  /// drugi[s] and materials materialy[material(s)] for s in [pierwsza[a], pierwsza[a + 1]).
  /// A block's runs are emitted by length, kTory down to 1 (a counting sort: kTory passes over
  /// its lower ends), in lower-end order within a length. O(kTory points + listed springs).
  template <typename Material>
  void Zbuduj(const std::uint32_t* pierwsza, const std::uint32_t* drugi, Material&& material,
              const std::vector<TMaterialSprezyny<T>>& materialy, std::size_t n) {
    const std::size_t bloki = (n + kPunktyBloku - 1) / kPunktyBloku;
    pakietBloku_.assign(bloki + 1, 0);
    pakiety_.clear();
    dolne_.clear();
    gorne_.clear();
    wspolczynniki_.clear();
    for (std::size_t blok = 0; blok < bloki; ++blok) {
      const std::size_t q0 = blok * kPunktyBloku, q1 = (std::min)(n, q0 + kPunktyBloku);
      TBiegi biegi;
      for (std::uint32_t dlugosc = kTory; dlugosc > 0; --dlugosc) {
        for (std::size_t a = q0; a < q1; ++a) {
          const std::uint32_t od = pierwsza[a], liczba = pierwsza[a + 1] - od;
          if (dlugosc == std::uint32_t(kTory)) {
            for (std::uint32_t s = 0; s + dlugosc <= liczba; s += dlugosc)
              Dodaj(biegi, std::uint32_t(a), od + s, dlugosc, drugi, material, materialy);
          } else if (liczba % std::uint32_t(kTory) == dlugosc) {
            Dodaj(biegi, std::uint32_t(a), pierwsza[a + 1] - dlugosc, dlugosc, drugi, material,
                  materialy);
          }
        }
      }
      if (biegi.liczba > 0) Wypisz(biegi, std::uint32_t(q0), drugi, material, materialy);
      pakietBloku_[blok + 1] = std::uint32_t(pakiety_.size());
    }
  }

  /// The packets of block `blok`: [Pakiety(blok), Pakiety(blok + 1)).
  const TPakietKolumn* Pakiety(std::size_t blok) const {
    return pakiety_.data() + pakietBloku_[blok];
  }
  /// The lower ends of packet p's kTory lanes (padding lanes: the block's first point).
  const std::uint32_t* Dolne(const TPakietKolumn* p) const {
    return dolne_.data() + std::size_t(p - pakiety_.data()) * std::size_t(kTory);
  }
  /// Column k's kTory higher ends, and k [N/m], k L [N] and c [N s/m] of its springs.
  const std::uint32_t* Gorne(std::size_t k) const { return gorne_.data() + k * std::size_t(kTory); }
  const T* Sztywnosci(std::size_t k) const { return Wspolczynniki(k); }
  const T* SztywnosciRazyDlugosci(std::size_t k) const {
    return Wspolczynniki(k) + std::size_t(kTory);
  }
  const T* Tlumienia(std::size_t k) const { return Wspolczynniki(k) + 2 * std::size_t(kTory); }
  std::size_t Bajty() const {
    return pakietBloku_.size() * sizeof(std::uint32_t) + pakiety_.size() * sizeof(TPakietKolumn) +
           (dolne_.size() + gorne_.size()) * sizeof(std::uint32_t) +
           wspolczynniki_.size() * sizeof(T);
  }

 private:
  const T* Wspolczynniki(std::size_t k) const {
    return wspolczynniki_.data() + 3 * k * std::size_t(kTory);
  }

  /// The runs of the packet being filled: lower end, first spring in the list, length.
  struct TBiegi {
    std::array<std::uint32_t, std::size_t(kTory)> dolny{}, od{}, dlugosc{};
    int liczba = 0;
  };

  template <typename Material>
  void Dodaj(TBiegi& biegi, std::uint32_t a, std::uint32_t od, std::uint32_t dlugosc,
             const std::uint32_t* drugi, Material& material,
             const std::vector<TMaterialSprezyny<T>>& materialy) {
    const std::size_t j = std::size_t(biegi.liczba++);
    biegi.dolny[j] = a;
    biegi.od[j] = od;
    biegi.dlugosc[j] = dlugosc;
    if (biegi.liczba == kTory) Wypisz(biegi, a, drugi, material, materialy);
  }

  /// Writes the packet of `biegi` (its padding lanes at lower end `wypelnienie`) and empties it.
  template <typename Material>
  void Wypisz(TBiegi& biegi, std::uint32_t wypelnienie, const std::uint32_t* drugi,
              Material& material, const std::vector<TMaterialSprezyny<T>>& materialy) {
    const std::uint32_t kolumny = biegi.dlugosc[0];  // the runs come longest first
    TPakietKolumn p{std::uint32_t(gorne_.size() / std::size_t(kTory)), kolumny,
                    std::uint32_t(biegi.liczba), 0};
    for (int j = 0; j < kTory; ++j)
      dolne_.push_back(j < biegi.liczba ? biegi.dolny[std::size_t(j)] : wypelnienie);
    for (std::uint32_t k = 0; k < kolumny; ++k) {
      const std::size_t kolumna = wspolczynniki_.size();
      wspolczynniki_.resize(kolumna + 3 * std::size_t(kTory), T(0));  // padding: k = k L = c = 0
      T* wspolczynniki = wspolczynniki_.data() + kolumna;
      for (std::size_t j = 0; j < std::size_t(kTory); ++j) {
        if (int(j) >= biegi.liczba || k >= biegi.dlugosc[j]) {
          gorne_.push_back(dolne_[dolne_.size() - std::size_t(kTory) + j]);
          continue;
        }
        const std::uint32_t s = biegi.od[j] + k;
        const TMaterialSprezyny<T>& m = materialy[material(s)];
        gorne_.push_back(drugi[s]);
        wspolczynniki[j] = m.sztywnosc;
        wspolczynniki[std::size_t(kTory) + j] = m.sztywnosc * m.dlugoscSwobodna;
        wspolczynniki[2 * std::size_t(kTory) + j] = m.tlumienie;
        p.najdalszy = (std::max)(p.najdalszy, drugi[s]);
      }
    }
    pakiety_.push_back(p);
    biegi.liczba = 0;
  }

  std::vector<std::uint32_t> pakietBloku_{0};  ///< Per block, + 1.
  std::vector<TPakietKolumn> pakiety_;
  std::vector<std::uint32_t> dolne_, gorne_;
  std::vector<T> wspolczynniki_;  ///< Per column: k, k L and c, kTory lanes each.
};

}  // namespace pointmass::detail
