#pragma once
/// \file
/// TPrzemiatanie: how a set evaluates its forces. It owns the spring layout (TPasmaSprezyn), the
/// sweep's own numbering of the points when it needs one (point_numbering.hpp), the threads and
/// the choice between the fast sweep (spring_sweep.hpp) and its plain reference twin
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
#include "point_numbering.hpp"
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
  /// Builds the layout if springs or points were added since it was built; the points' present
  /// positions choose its numbering. Allocates only for a numbering of its own (the gathered r,
  /// v and spring forces: 3 D sizeof(T) bytes a point, and 8 for the numbering).
  void Przygotuj(const TSprezyny<T, D>& sprezyny, const TMacierz<T, D>& polozenia) {
    if (aktualny_) return;
    Zbuduj(uklad_, numeracja_, sprezyny, polozenia);
    const Eigen::Index kolumny = numeracja_.Aktywna() ? polozenia.cols() : 0;
    for (TMacierz<T, D>* m : {&polozenieW_, &predkoscW_, &silaW_}) m->resize(D, kolumny);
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
    if (numeracja_.Aktywna()) {
      PrzemiatajWNumeracji(pula_.Rownolegle(), sily, chwila, sila, polozenieW_, predkoscW_, silaW_,
                           koniec);
      return;
    }
    NaCzesciach(pula_.Rownolegle(), uklad_, sily.template Pobierz<TSprezyny<T, D>>().Liczba(),
                sily.TylkoJedenWatek(), [&](std::size_t p0, std::size_t p1) {
                  Przemiataj(uklad_, sily, chwila, sila, p0, p1, koniec);
                });
  }
  /// The same forces on the caller's thread, changing nothing: with the layout when it is built,
  /// else with the reference loop.
  template <typename Sily>
  void ObliczNaMiejscu(const Sily& sily, const TChwila<T, D>& chwila, TMacierz<T, D>& sila) const {
    const auto nic = [](Eigen::Index, Eigen::Index) {};
    if (aktualny_ && !referencyjne_ && numeracja_.Aktywna()) {
      TMacierz<T, D> r(D, sila.cols()), v(D, sila.cols()), f(D, sila.cols());
      PrzemiatajWNumeracji(nullptr, sily, chwila, sila, r, v, f, nic);
    } else if (aktualny_ && !referencyjne_) {
      Przemiataj(uklad_, sily, chwila, sila, 0, std::size_t(chwila.polozenie.cols()), nic);
    } else {
      PrzemiatajReferencyjnie(sily, chwila, sila);
    }
  }

  /// The layout for the products of implicit Euler's solve (implicit_product.hpp) once Przygotuj
  /// built it; null under the reference loop, whose twin is a spring at a time.
  const TPasmaSprezyn<T>* UkladIloczynow() const {
    return aktualny_ && !referencyjne_ ? &uklad_ : nullptr;
  }
  /// The numbering of that layout: null in the user's own.
  const TNumeracja* NumeracjaIloczynow() const {
    return numeracja_.Aktywna() ? &numeracja_ : nullptr;
  }

  /// The layout of the last step, or the one the next step will build from these positions.
  TUkladSprezyn Opis(const TSprezyny<T, D>& sprezyny, const TMacierz<T, D>& polozenia) const {
    if (aktualny_) return Opis(uklad_, numeracja_);
    TPasmaSprezyn<T> uklad;
    TNumeracja numeracja;
    Zbuduj(uklad, numeracja, sprezyny, polozenia);
    return Opis(uklad, numeracja);
  }

  void UstawLiczbeWatkow(std::size_t liczba) { pula_.Ustaw(liczba); }
  void UstawWykonawceZadan(const TWykonawcaZadan& wykonawca) { pula_.Ustaw(wykonawca); }
  std::size_t LiczbaWatkow() const { return pula_.Liczba(); }
  void UstawReferencyjne(bool referencyjne) { referencyjne_ = referencyjne; }

 private:
  static TUkladSprezyn Opis(const TPasmaSprezyn<T>& uklad, const TNumeracja& numeracja) {
    TUkladSprezyn opis = uklad.Opis();
    opis.przenumerowany = numeracja.Aktywna();
    if (opis.przenumerowany) opis.bajtySprezyn += 2 * sizeof(std::uint32_t) * uklad.LiczbaPunktow();
    return opis;
  }

  /// The layout in the user's numbering; when that leaves at least a tenth of the springs (and
  /// kNajmniejWPasmie) out of the bands (not counting those a packet past the last point leaves
  /// out: no numbering bands them), also in the grid's numbering (NumeracjaSiatki), which is
  /// kept if it halves the springs left out, or, for sets that step on threads (kProgWatkow
  /// springs plus points), quarters the index distance of the springs (Zasieg): a part computes
  /// again the springs that reach into it from below (a random-order cloud of 10^4 points stepped
  /// 2.3x faster on two threads in the grid's numbering, and 1.1x on one, its gathers nearer).
  static void Zbuduj(TPasmaSprezyn<T>& uklad, TNumeracja& numeracja,
                     const TSprezyny<T, D>& sprezyny, const TMacierz<T, D>& polozenia) {
    const std::size_t n = std::size_t(polozenia.cols());
    const auto klasy = [&](std::vector<std::uint32_t>& klasa) { sprezyny.Klasy(klasa); };
    numeracja.Wylacz();
    uklad.Zbuduj(sprezyny.Lista(), sprezyny.Materialy(), klasy, n);
    const std::size_t poza = uklad.Opis().sprezynyPozostale - uklad.SprezynyZaKoncem();
    if (poza < std::size_t(TPasmaSprezyn<T>::kNajmniejWPasmie) || 10 * poza < sprezyny.Liczba())
      return;
    TNumeracja siatka = NumeracjaSiatki<T, D>(polozenia, sprezyny.Lista());
    if (!siatka.Aktywna()) return;
    TPasmaSprezyn<T> wSiatce;
    wSiatce.Zbuduj(siatka.Przenumeruj(sprezyny.Lista()), sprezyny.Materialy(), klasy, n);
    const bool pasma = 2 * (wSiatce.Opis().sprezynyPozostale - wSiatce.SprezynyZaKoncem()) <= poza;
    const bool blizej =
        sprezyny.Liczba() + n >= kProgWatkow && 4 * wSiatce.Zasieg() <= uklad.Zasieg();
    if (!pasma && !blizej) return;
    uklad = std::move(wSiatce);
    numeracja = std::move(siatka);
  }

  /// Oblicz in the sweep's numbering: r and v scattered into it, the springs swept there into
  /// f, then every point's force in the user's numbering from its column of f and the point
  /// forces. Three passes, each on the threads (each needs the one before complete). r and v are
  /// scattered, not gathered: a shuffled 10^5-point cube stepped 1.5x slower with them gathered
  /// (a scatter's writes wait on nothing); the forces are gathered, as a scatter of them (inside
  /// the sweep, block by block) measured 1.2x to 1.5x slower there.
  template <typename Sily, typename Koniec>
  void PrzemiatajWNumeracji(const TUchwytPuli* pula, const Sily& sily, const TChwila<T, D>& chwila,
                            TMacierz<T, D>& sila, TMacierz<T, D>& r, TMacierz<T, D>& v,
                            TMacierz<T, D>& f, Koniec& koniec) const {
    const std::size_t sprezyny = sily.template Pobierz<TSprezyny<T, D>>().Liczba();
    const bool jeden = sily.TylkoJedenWatek();
    const std::uint32_t* nowy = numeracja_.nowy.data();
    // On one thread r and v are scattered; parts gather them, each into its own range (parts
    // scattering write into each other's cache lines).
    NaCzesciach(pula, uklad_, sprezyny, jeden, [&](std::size_t p0, std::size_t p1) {
      if (p0 == 0 && p1 == uklad_.LiczbaPunktow()) {
        Rozrzuc(nowy, chwila.polozenie, r, p0, p1);
        Rozrzuc(nowy, chwila.predkosc, v, p0, p1);
      } else {
        Zbierz(numeracja_.stary.data(), chwila.polozenie, r, p0, p1);
        Zbierz(numeracja_.stary.data(), chwila.predkosc, v, p0, p1);
      }
    });
    const TChwila<T, D> wNumeracji{r, v, chwila.czas, chwila.masa};
    const TTylkoSprezyny<Sily> tylkoSprezyny{sily};
    const auto nic = [](Eigen::Index, Eigen::Index) {};
    NaCzesciach(pula, uklad_, sprezyny, jeden, [&](std::size_t p0, std::size_t p1) {
      Przemiataj(uklad_, tylkoSprezyny, wNumeracji, f, p0, p1, nic);
    });
    NaCzesciach(pula, uklad_, sprezyny, jeden, [&](std::size_t p0, std::size_t p1) {
      DokonczWNumeracji(nowy, f, sily, chwila, sila, p0, p1, koniec);
    });
  }

  TPasmaSprezyn<T> uklad_;
  TNumeracja numeracja_;  ///< None while the user's numbering bands the springs.
  TMacierz<T, D> polozenieW_, predkoscW_, silaW_;  ///< r, v and spring forces in numeracja_.
  TUchwytPuli pula_;  ///< Threads of UstawLiczbeWatkow or the engine's (none by default).
  bool aktualny_ = true, sasiedztwoAktualne_ = false;
  std::vector<std::uint32_t> pierwszy_, sasiedzi_;
#ifdef POINTMASS_REFERENCE_SWEEP
  bool referencyjne_ = true;
#else
  bool referencyjne_ = false;
#endif
};

}  // namespace pointmass::detail
