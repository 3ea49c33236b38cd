#pragma once
/// \file
/// TPrzemiatanie: how a set evaluates its forces. It owns the spring layout (TPasmaSprezyn), the
/// threads and the choice between the fast sweep (spring_sweep.hpp) and its plain reference twin
/// (reference_sweep.hpp).

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <cstddef>
#include <cstdint>
#include <vector>

#include "../forces/force.hpp"
#include "../forces/spring.hpp"
#include "partition.hpp"
#include "reference_sweep.hpp"
#include "spring_layout.hpp"
#include "spring_sweep.hpp"
#include "thread_pool.hpp"

namespace pointmass::detail {

template <typename T, int D>
class TPrzemiatanie {
 public:
  /// Room for the layout of this many springs, points and materials (so that no step allocates).
  void Rezerwuj(std::size_t sprezyny, std::size_t punkty, std::size_t materialy) {
    uklad_.Rezerwuj(sprezyny, punkty, materialy);
  }
  /// Springs or points were added: the next step rebuilds the layout.
  void Zmieniono() { aktualny_ = sasiedztwoAktualne_ = false; }

  /// The springs of each point (CSR: those of point i are Sasiedzi()[Pierwszy()[i] ..
  /// Pierwszy()[i + 1]), built on first use after a change: 4 (points + 1) + 8 springs bytes.
  /// For the edit of one point, which then costs its own springs, not a sweep.
  void PrzygotujSasiedztwo(const TSprezyny<T, D>& sprezyny, std::size_t liczbaPunktow) {
    if (sasiedztwoAktualne_) return;
    std::vector<std::uint32_t> pierwszy(liczbaPunktow + 1, 0), sasiedzi(2 * sprezyny.Liczba());
    for (const auto& e : sprezyny.Lista()) {
      ++pierwszy[e.a + 1];
      ++pierwszy[e.b + 1];
    }
    for (std::size_t i = 0; i < liczbaPunktow; ++i) pierwszy[i + 1] += pierwszy[i];
    std::vector<std::uint32_t> zapis(pierwszy.begin(), pierwszy.end() - 1);
    for (std::size_t s = 0; s < sprezyny.Liczba(); ++s) {
      const auto& e = sprezyny.Lista()[s];
      sasiedzi[zapis[e.a]++] = std::uint32_t(s);
      sasiedzi[zapis[e.b]++] = std::uint32_t(s);
    }
    pierwszy_.swap(pierwszy);
    sasiedzi_.swap(sasiedzi);
    sasiedztwoAktualne_ = true;
  }
  const std::uint32_t* Pierwszy() const { return pierwszy_.data(); }
  const std::uint32_t* Sasiedzi() const { return sasiedzi_.data(); }
  /// Builds the layout if springs or points were added since it was built.
  void Przygotuj(const TSprezyny<T, D>& sprezyny, std::size_t liczbaPunktow) {
    if (aktualny_) return;
    Zbuduj(uklad_, sprezyny, liczbaPunktow);
    aktualny_ = true;
  }

  /// Every force of `sily` at `chwila` into sila, then koniec(q0, n) on each block [q0, q0 + n) as
  /// soon as it is final (from several threads at once for disjoint blocks): the fast sweep on the
  /// threads, or the reference loop (then one block). Needs Przygotuj first.
  template <typename Sily, typename Koniec>
  void Oblicz(const Sily& sily, const TChwila<T, D>& chwila, TMacierz<T, D>& sila,
              Koniec&& koniec) {
    if (referencyjne_) {
      PrzemiatajReferencyjnie(sily, chwila, sila);
      koniec(Eigen::Index(0), chwila.polozenie.cols());
      return;
    }
    NaCzesciach(pula_.Pula(), uklad_, sily.template Pobierz<TSprezyny<T, D>>().Liczba(),
                sily.TylkoJedenWatek(), [&](std::size_t p0, std::size_t p1) {
                  Przemiataj(uklad_, sily, chwila, sila, p0, p1, koniec);
                });
  }
  /// The same forces on the caller's thread, changing nothing: with the layout when it is built,
  /// else with the reference loop.
  template <typename Sily>
  void ObliczNaMiejscu(const Sily& sily, const TChwila<T, D>& chwila, TMacierz<T, D>& sila) const {
    if (aktualny_ && !referencyjne_) {
      Przemiataj(uklad_, sily, chwila, sila, 0, std::size_t(chwila.polozenie.cols()),
                 [](Eigen::Index, Eigen::Index) {});
    } else {
      PrzemiatajReferencyjnie(sily, chwila, sila);
    }
  }

  /// The layout for the products of implicit Euler's solve (implicit_product.hpp) once Przygotuj
  /// built it; null under the reference loop, whose twin is a spring at a time.
  const TPasmaSprezyn<T>* UkladIloczynow() const {
    return aktualny_ && !referencyjne_ ? &uklad_ : nullptr;
  }

  /// The layout of the last step, or the one the next step will build.
  TUkladSprezyn Opis(const TSprezyny<T, D>& sprezyny, std::size_t liczbaPunktow) const {
    if (aktualny_) return uklad_.Opis();
    TPasmaSprezyn<T> uklad;
    Zbuduj(uklad, sprezyny, liczbaPunktow);
    return uklad.Opis();
  }

  void UstawLiczbeWatkow(std::size_t liczba) { pula_.Ustaw(liczba); }
  std::size_t LiczbaWatkow() const { return pula_.Liczba(); }
  void UstawReferencyjne(bool referencyjne) { referencyjne_ = referencyjne; }

 private:
  static void Zbuduj(TPasmaSprezyn<T>& uklad, const TSprezyny<T, D>& sprezyny,
                     std::size_t liczbaPunktow) {
    uklad.Zbuduj(
        sprezyny.Lista(), sprezyny.Materialy(),
        [&](std::vector<std::uint32_t>& klasa) { sprezyny.Klasy(klasa); }, liczbaPunktow);
  }

  TPasmaSprezyn<T> uklad_;
  TUchwytPuli pula_;  ///< Threads of UstawLiczbeWatkow (none by default).
  bool aktualny_ = true, sasiedztwoAktualne_ = false;
  std::vector<std::uint32_t> pierwszy_, sasiedzi_;
#ifdef POINTMASS_REFERENCE_SWEEP
  bool referencyjne_ = true;
#else
  bool referencyjne_ = false;
#endif
};

}  // namespace pointmass::detail
