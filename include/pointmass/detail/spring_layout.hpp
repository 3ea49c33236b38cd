#pragma once
/// \file
/// TPasmaSprezyn: how the springs of a set are laid out for its sweep, an object that owns its
/// data, built explicitly from the springs, the number of materials and the number of points.
///
/// Each spring is oriented from its lower end a to its higher end b (exact: d -> -d flips the
/// force bit for bit) and grouped by the block of kPunktyBloku = 64 lower ends it starts in. In a
/// block, the springs that share the offset b - a and the stiffness and damping (k, c) form a band
/// (pasmo): a 64-bit mask of the lower ends that have such a spring, 24 bytes for up to 64
/// springs. When they share the rest length L as well (one material: a lattice of sceny::Kostka)
/// that is all; when L differs (rest lengths a mesh loader computes from coordinates differ in
/// the last bit), the band also has a lane per lower end of the block with its spring's k L, read
/// as packets: 64 sizeof(T) bytes more. A lattice numbered row by row (rope, cloth, jelly cube) is
/// almost all bands: the cube has 13 a block, a third of a byte a spring. The springs that form
/// no band (fewer than kNajmniejWPasmie alike in a block, duplicates, packets that would reach past
/// the last point) stay in a list by lower end (CSR: a 32-bit higher end and an 8-bit material
/// while there are at most 256 materials, else 32 bits), which the sweep reads as packets of
/// columns (spring_columns.hpp). zasieg = max(b - a) is how far behind its front the sweep
/// touches points.

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "../forces/spring.hpp"
#include "../spring_layout_report.hpp"
#include "spring_columns.hpp"

namespace pointmass {
namespace detail {

template <typename T>
class TPasmaSprezyn {
 public:
  /// Lower ends finished together: the block its listed springs' packets are sorted in too.
  static constexpr std::size_t kPunktyBloku = TKolumnySprezyn<T>::kPunktyBloku;
  /// Lanes of a band's SIMD packet: 128 bytes, two AVX-512 registers (16 doubles, 32 floats), so
  /// that float runs the instructions of double on twice the springs.
  static constexpr int kTory = int(128 / sizeof(T));
  static_assert(kTory >= 16 && kTory <= 64 && 64 % kTory == 0, "a packet divides a block");
  /// Springs of one offset and (k, c) a block needs to form a band, whatever the packet's width.
  static constexpr int kNajmniejWPasmie = 16;
  static constexpr std::size_t kMaterialyWaskie = 256;  ///< Up to this many: 8-bit indices.
  static constexpr int kKandydaci = 32;  ///< Distinct (offset, k and c) a block may band.

  static constexpr std::uint32_t kJednolite = (std::numeric_limits<std::uint32_t>::max)();

  /// The springs of one block that share offset, k and c: bit j of maska is lower end q0 + j.
  struct TPasmo {
    std::uint64_t maska;
    std::uint32_t przesuniecie;  ///< b - a.
    std::uint32_t material;      ///< Its k and c; and its L when tory is kJednolite.
    std::uint32_t tory;  ///< kJednolite (one material), or its lanes' first index in KLTorow().
  };

  TPasmaSprezyn() = default;
  /// A copy keeps the room reserved for its source, so that a copied set's first step does not
  /// allocate either.
  TPasmaSprezyn(const TPasmaSprezyn& inny) : TPasmaSprezyn() { *this = inny; }
  TPasmaSprezyn& operator=(const TPasmaSprezyn& inny) {
    if (this == &inny) return *this;
    TPasmaSprezyn kopia;
    kopia.Rezerwuj(inny.rezerwa_[0], inny.rezerwa_[1], inny.rezerwa_[2]);
    kopia.Kopiuj(inny);
    return *this = std::move(kopia);
  }
  TPasmaSprezyn(TPasmaSprezyn&&) noexcept = default;
  TPasmaSprezyn& operator=(TPasmaSprezyn&&) noexcept = default;

  /// Room for the layout of this many springs, points and materials: Zbuduj then allocates
  /// nothing (the set reserves while building, so that no step allocates).
  void Rezerwuj(std::size_t sprezyny, std::size_t punkty, std::size_t materialy) {
    rezerwa_ = {(std::max)(rezerwa_[0], sprezyny), (std::max)(rezerwa_[1], punkty),
                (std::max)(rezerwa_[2], materialy)};
    const std::size_t bloki = (punkty + kPunktyBloku - 1) / kPunktyBloku;
    detail::Rezerwuj(pierwsza_, punkty + 1);
    detail::Rezerwuj(drugiKoniec_, sprezyny);
    detail::Rezerwuj(pasma_, sprezyny / std::size_t(kNajmniejWPasmie) + 1);
    // A band of lanes holds at least kNajmniejWPasmie springs: at most 64 / 16 lanes a spring.
    detail::Rezerwuj(kLTorow_, sprezyny / std::size_t(kNajmniejWPasmie) * kPunktyBloku);
    detail::Rezerwuj(klasa_, materialy);
    detail::Rezerwuj(pasmoBloku_, bloki + 1);
    detail::Rezerwuj(sprezynyPrzedBlokiem_, bloki + 1);
    detail::Rezerwuj(sprezynyPrzezGranice_, bloki + 2);
    kolumny_.Rezerwuj(sprezyny, punkty);
    if (materialy <= kMaterialyWaskie) {
      detail::Rezerwuj(materialWaski_, sprezyny);
    } else {
      detail::Rezerwuj(materialSzeroki_, sprezyny);
    }
  }

  /// Builds the layout of `sprezyny` (ends a, b and a material index into `materialy`; klasy(v)
  /// writes the (k, c) class of each material into v: TSprezyny::Klasy): a stable counting sort
  /// by lower end, then per block the bands and the rest compacted in place;
  /// O(springs + points + materials).
  template <typename Sprezyna, typename Klasy>
  void Zbuduj(const std::vector<Sprezyna>& sprezyny,
              const std::vector<TMaterialSprezyny<T>>& materialy, Klasy&& klasy,
              std::size_t liczbaPunktow) {
    const std::size_t liczbaMaterialow = materialy.size();
    Rezerwuj(sprezyny.size(), liczbaPunktow, liczbaMaterialow);
    klasy(klasa_);
    kLTorow_.clear();
    n_ = liczbaPunktow;
    waskie_ = liczbaMaterialow <= kMaterialyWaskie;
    pierwsza_.assign(n_ + 1, 0);
    drugiKoniec_.resize(sprezyny.size());
    if (waskie_) {
      materialWaski_.resize(sprezyny.size());
    } else {
      materialSzeroki_.resize(sprezyny.size());
    }
    pasma_.resize(sprezyny.size() / std::size_t(kNajmniejWPasmie) + 1);
    pasmoBloku_.resize(LiczbaBlokow() + 1);
    sprezynyPrzedBlokiem_.resize(LiczbaBlokow() + 1);
    sprezynyPrzezGranice_.assign(LiczbaBlokow() + 2, 0);
    std::uint32_t* pierwsza = pierwsza_.data();
    for (const Sprezyna& s : sprezyny) ++pierwsza[(std::min)(s.a, s.b)];
    std::uint32_t suma = 0;
    for (std::size_t p = 0; p < n_; ++p) {
      suma += pierwsza[p];
      pierwsza[p] = suma;  // end of group p; the pass below turns it into its start
    }
    pierwsza[n_] = suma;
    zasieg_ = 0;
    for (std::size_t i = sprezyny.size(); i-- > 0;) {
      const Sprezyna& s = sprezyny[i];
      const std::uint32_t dolny = (std::min)(s.a, s.b), gorny = (std::max)(s.a, s.b);
      const std::uint32_t pozycja = --pierwsza[dolny];
      drugiKoniec_[pozycja] = gorny;
      UstawMaterial(pozycja, s.material);
      zasieg_ = std::max<std::size_t>(zasieg_, gorny - dolny);
      // Across the boundaries of blocks dolny / 64 + 1 .. gorny / 64 (summed below).
      ++sprezynyPrzezGranice_[dolny / kPunktyBloku + 1];
      --sprezynyPrzezGranice_[gorny / kPunktyBloku + 1];
    }
    for (std::size_t k = 1; k < sprezynyPrzezGranice_.size(); ++k)
      sprezynyPrzezGranice_[k] += sprezynyPrzezGranice_[k - 1];
    std::size_t liczbaPasm = 0, zapis = 0;
    zaKoncem_ = 0;
    for (std::size_t blok = 0, bloki = LiczbaBlokow(); blok <= bloki; ++blok) {
      pasmoBloku_[blok] = std::uint32_t(liczbaPasm);
      sprezynyPrzedBlokiem_[blok] = pierwsza[(std::min)(n_, blok * kPunktyBloku)];
      if (blok < bloki) UlozBlok(blok, materialy.data(), liczbaPasm, zapis);
    }
    pierwsza[n_] = std::uint32_t(zapis);
    liczbaSprezyn_ = sprezyny.size();
    kolumny_.Zbuduj(
        pierwsza, drugiKoniec_.data(), [this](std::size_t s) { return Material(s); }, materialy,
        n_);
  }

  std::size_t LiczbaPunktow() const { return n_; }
  std::size_t LiczbaBlokow() const { return (n_ + kPunktyBloku - 1) / kPunktyBloku; }
  std::size_t Zasieg() const { return zasieg_; }
  /// Listed springs whose band's packet would read past the last point: no numbering bands them.
  std::size_t SprezynyZaKoncem() const { return zaKoncem_; }
  bool Waskie() const { return waskie_; }
  /// The bands of block `blok`: [Pasma(blok), Pasma(blok + 1)).
  const TPasmo* Pasma(std::size_t blok) const { return pasma_.data() + pasmoBloku_[blok]; }
  /// The listed springs of lower end a: higher ends DrugiKoniec()[s] for s in
  /// [Pierwsza()[a], Pierwsza()[a + 1]), materials MaterialyWaskie() or MaterialySzerokie().
  const std::uint32_t* Pierwsza() const { return pierwsza_.data(); }
  const std::uint32_t* DrugiKoniec() const { return drugiKoniec_.data(); }
  const std::uint8_t* MaterialyWaskie() const { return materialWaski_.data(); }
  /// k L [N] of each lane of the bands whose springs differ in L (TPasmo::tory).
  const T* KLTorow() const { return kLTorow_.data(); }
  const std::uint32_t* MaterialySzerokie() const { return materialSzeroki_.data(); }
  /// The listed springs as packets of columns, for the sweep (spring_columns.hpp).
  const TKolumnySprezyn<T>& Kolumny() const { return kolumny_; }
  /// Springs whose lower end lies before block `blok` (the thread partition's work measure).
  std::size_t SprezynyPrzedBlokiem(std::size_t blok) const { return sprezynyPrzedBlokiem_[blok]; }
  /// Springs from before block `blok` to it or beyond: those a part starting there recomputes.
  std::size_t SprezynyPrzezGranice(std::size_t blok) const { return sprezynyPrzezGranice_[blok]; }

  TUkladSprezyn Opis() const {
    TUkladSprezyn u;
    const std::size_t bloki = LiczbaBlokow();
    u.pasma = pasmoBloku_.empty() ? 0 : pasmoBloku_[bloki];
    u.sprezynyPozostale = pierwsza_.empty() ? 0 : pierwsza_[n_];
    u.sprezynyWPasmach = liczbaSprezyn_ - u.sprezynyPozostale;
    const std::size_t materialu = waskie_ ? 1 : 4;
    u.bajtySprezyn = u.pasma * sizeof(TPasmo) + kLTorow_.size() * sizeof(T) +
                     u.sprezynyPozostale * (4 + materialu) + (n_ + 1) * 4 + (bloki + 1) * 4 +
                     kolumny_.Bajty();
    return u;
  }

 private:
  void Kopiuj(const TPasmaSprezyn& inny) {
    n_ = inny.n_, zasieg_ = inny.zasieg_, liczbaSprezyn_ = inny.liczbaSprezyn_;
    zaKoncem_ = inny.zaKoncem_;
    waskie_ = inny.waskie_;
    pierwsza_.assign(inny.pierwsza_.begin(), inny.pierwsza_.end());
    drugiKoniec_.assign(inny.drugiKoniec_.begin(), inny.drugiKoniec_.end());
    materialSzeroki_.assign(inny.materialSzeroki_.begin(), inny.materialSzeroki_.end());
    materialWaski_.assign(inny.materialWaski_.begin(), inny.materialWaski_.end());
    pasma_.assign(inny.pasma_.begin(), inny.pasma_.end());
    kLTorow_.assign(inny.kLTorow_.begin(), inny.kLTorow_.end());
    klasa_.assign(inny.klasa_.begin(), inny.klasa_.end());
    pasmoBloku_.assign(inny.pasmoBloku_.begin(), inny.pasmoBloku_.end());
    sprezynyPrzedBlokiem_.assign(inny.sprezynyPrzedBlokiem_.begin(),
                                 inny.sprezynyPrzedBlokiem_.end());
    sprezynyPrzezGranice_.assign(inny.sprezynyPrzezGranice_.begin(),
                                 inny.sprezynyPrzezGranice_.end());
    kolumny_ = inny.kolumny_;  // into the room Rezerwuj made: vector assignment keeps it
  }

  void UstawMaterial(std::size_t pozycja, std::uint32_t material) {
    if (waskie_) {
      materialWaski_[pozycja] = static_cast<std::uint8_t>(material);
    } else {
      materialSzeroki_[pozycja] = material;
    }
  }
  std::uint32_t Material(std::size_t s) const {
    return waskie_ ? std::uint32_t(materialWaski_[s]) : materialSzeroki_[s];
  }

  static int Bity(std::uint64_t x) {
    int liczba = 0;
    for (; x; x &= x - 1) ++liczba;
    return liczba;
  }

  /// One block of Zbuduj: finds its bands (at least kNajmniejWPasmie springs of one offset and (k,
  /// c) whose packets stay inside the set) and moves its other springs down to zapis in the list.
  void UlozBlok(std::size_t blok, const TMaterialSprezyny<T>* materialy, std::size_t& liczbaPasm,
                std::size_t& zapis) {
    struct Kandydat {
      std::uint32_t przesuniecie, klasa, material;
      bool jednolity;              ///< Every spring of it has `material`.
      std::uint64_t maska, wolne;  ///< wolne: bits not yet claimed by a spring.
      std::uint32_t tory;
    };
    const auto kL = [materialy](std::uint32_t m) {
      return materialy[m].sztywnosc * materialy[m].dlugoscSwobodna;
    };
    constexpr std::uint64_t kBityPakietu =
        kTory == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << kTory) - 1;
    std::array<Kandydat, kKandydaci> kandydaci;
    int liczba = 0;
    const std::size_t q0 = blok * kPunktyBloku, q1 = (std::min)(n_, q0 + kPunktyBloku);
    std::uint32_t* pierwsza = pierwsza_.data();
    const auto znajdz = [&](std::uint32_t przesuniecie, std::uint32_t klasa) -> Kandydat* {
      for (int i = 0; i < liczba; ++i) {
        Kandydat& k = kandydaci[std::size_t(i)];
        if (k.przesuniecie == przesuniecie && k.klasa == klasa) return &k;
      }
      return nullptr;
    };
    for (std::size_t a = q0; a < q1; ++a) {
      for (std::uint32_t s = pierwsza[a]; s < pierwsza[a + 1]; ++s) {
        const std::uint32_t przesuniecie = drugiKoniec_[s] - std::uint32_t(a), m = Material(s);
        Kandydat* k = znajdz(przesuniecie, klasa_[m]);
        if (!k && liczba < kKandydaci)
          k = &(kandydaci[std::size_t(liczba++)] = {przesuniecie, klasa_[m], m, true, 0, 0, 0});
        if (!k) continue;
        k->maska |= std::uint64_t(1) << (a - q0);
        k->jednolity = k->jednolity && k->material == m;
      }
    }
    for (int i = 0; i < liczba; ++i) {
      Kandydat& k = kandydaci[std::size_t(i)];
      for (std::size_t c = 0; c < kPunktyBloku; c += std::size_t(kTory))
        if (q0 + c + std::size_t(kTory) + k.przesuniecie > n_) {
          zaKoncem_ += std::size_t(Bity(k.maska & (kBityPakietu << c)));
          k.maska &= ~(kBityPakietu << c);
        }
      if (Bity(k.maska) < kNajmniejWPasmie) k.maska = 0;
      k.wolne = k.maska;
      if (!k.maska) continue;
      k.tory = k.jednolity ? kJednolite : std::uint32_t(kLTorow_.size());
      // Lanes without a spring keep the first spring's k L: finite, and their force is masked.
      if (!k.jednolity) kLTorow_.resize(kLTorow_.size() + kPunktyBloku, kL(k.material));
      pasma_[liczbaPasm++] = {k.maska, k.przesuniecie, k.material, k.tory};
    }
    for (std::size_t a = q0; a < q1; ++a) {
      const std::uint32_t od = pierwsza[a], doS = pierwsza[a + 1];
      pierwsza[a] = std::uint32_t(zapis);
      for (std::uint32_t s = od; s < doS; ++s) {
        const std::uint32_t m = Material(s);
        Kandydat* k = znajdz(drugiKoniec_[s] - std::uint32_t(a), klasa_[m]);
        const std::uint64_t bit = std::uint64_t(1) << (a - q0);
        if (k && (k->wolne & bit)) {
          k->wolne &= ~bit;  // this spring is the band's; a duplicate stays in the list
          if (k->tory != kJednolite) kLTorow_[k->tory + (a - q0)] = kL(m);
          continue;
        }
        drugiKoniec_[zapis] = drugiKoniec_[s];
        UstawMaterial(zapis, m);
        ++zapis;
      }
    }
  }

  std::array<std::size_t, 3> rezerwa_{};  ///< Springs, points, materials reserved for.
  std::size_t n_ = 0, zasieg_ = 0, liczbaSprezyn_ = 0, zaKoncem_ = 0;
  bool waskie_ = true;
  std::vector<std::uint32_t> pierwsza_{0}, drugiKoniec_, materialSzeroki_;
  std::vector<std::uint8_t> materialWaski_;
  std::vector<TPasmo> pasma_;         ///< Capacity springs / 16 + 1: a band holds at least 16.
  std::vector<T> kLTorow_;            ///< kPunktyBloku lanes for each band of differing L.
  std::vector<std::uint32_t> klasa_;  ///< The (k, c) class of each material.
  std::vector<std::uint32_t> pasmoBloku_{0}, sprezynyPrzedBlokiem_{0};  ///< Per block, + 1.
  std::vector<std::uint32_t> sprezynyPrzezGranice_{0, 0};  ///< Per block, + 2 (a difference
                                                           ///< array while building).
  TKolumnySprezyn<T> kolumny_;
};

}  // namespace detail
}  // namespace pointmass
