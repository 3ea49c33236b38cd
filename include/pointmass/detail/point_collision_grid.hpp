#pragma once
/// \file
/// The resolution of point-point collisions (point_collisions.hpp) on a step's prepared state.
/// Broadphase: every point with a radius goes into the cell floor(r / h) of a uniform grid,
/// h = 2.2 times the largest radius, so that two points within a tenth of the largest diameter
/// of touching lie in the same or adjacent cells; the cells are hashed into a table of a power of
/// two >= 2 N slots and the points sorted by slot with a counting sort (Teschner et al., "Optimized
/// spatial hashing for collision detection of deformable objects", 2003). O(N) a step and no
/// allocation once the arrays have grown to the points. Narrowphase and response: the pairs in a
/// fixed order (the same bits on any thread count), relaxed by TZderzeniaPunktow::iteracje
/// Gauss-Seidel passes, each followed by the colliders' (TZbiorPunktowMaterialnych's Kontakty) on
/// the points it moved.

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "../colliders/collider.hpp"
#include "../point_collisions.hpp"
#include "../types.hpp"
#include "finite.hpp"

namespace pointmass::detail {

/// A pair's accumulated impulse at the end of a committed step, which warm-starts the next step's
/// (and is kept in a snapshot): points i < j, normal part [N s] >= 0, tangential part [N s].
template <typename T, int D>
struct TImpulsPary {
  std::uint32_t i = 0, j = 0;
  T normalny = T(0);
  TWektor<T, D> styczny = TWektor<T, D>::Zero();

  template <typename A, typename Ja>
  static void Pola(A& a, Ja& ja) {
    a(ja.i);
    a(ja.j);
    a(ja.normalny);
    a(ja.styczny);
  }
};

template <typename T, int D>
class TSiatkaZderzen {
 public:
  /// The broadphase of a step: lists, in a fixed order, every pair of points whose spheres lie
  /// within a margin (a tenth of the largest diameter) of touching, unless `pomin(i, j)` (joined
  /// by a spring, or one body's when those do not collide), each with the impulse it had at the
  /// end of the last committed step.
  template <typename Pomin>
  void Znajdz(const std::vector<T>& promienie, const TWiersz<T>& w, const TMacierz<T, D>& r,
              Pomin&& pomin) {
    pary_.clear();
    nowaPamiec_.clear();
    if (!Posortuj(promienie, r)) return;
    IndeksujPamiec();
    // In the order of the slots, so that the next point's neighbours are mostly this one's.
    for (const std::uint32_t a : kolejnosc_) {
      const std::uint32_t i = punkty_[a];
      // The own cell and the half of the neighbours that follow it (offsets (kSasiednich - 1) / 2
      // to kSasiednich - 1 in base 3, the own cell first): each pair of cells once.
      for (int sasiad = (kSasiednich - 1) / 2; sasiad < kSasiednich; ++sasiad) {
        Komorki c = komorka_[a];
        for (int d = 0, reszta = sasiad; d < D; ++d, reszta /= 3) c(d) += reszta % 3 - 1;
        const bool wlasna = sasiad == (kSasiednich - 1) / 2;
        const std::size_t s = Slot(c);
        // A slot holds the points of every cell hashed to it: only cell c's are its neighbours,
        // whatever collides in the table; in the own cell, each pair from its first point.
        for (std::uint32_t k = poczatek_[s]; k < poczatek_[s + 1]; ++k) {
          const std::uint32_t b = kolejnosc_[k], j = punkty_[b];
          if ((wlasna && b <= a) || komorka_[b] != c) continue;
          const T suma = promienie[i] + promienie[j], zasieg = suma + zapas_;
          if (!((r.col(i) - r.col(j)).squaredNorm() < zasieg * zasieg) || pomin(i, j)) continue;
          const T W = w(i) + w(j);
          if (!(W > T(0))) continue;  // two pinned points
          TPara para;
          para.i = (std::min)(i, j);
          para.j = (std::max)(i, j);
          para.suma = suma;
          para.odwrotnaW = T(1) / W;
          if (const TImpulsPary<T, D>* z = Zapamietany(para.i, para.j)) {
            para.cieplyNormalny = z->normalny;
            para.cieplyStyczny = z->styczny;
          }
          pary_.push_back(para);
        }
      }
    }
  }

  /// Before the passes: each listed pair that touched at the end of the last committed step and
  /// is still within the margin of touching starts from that step's impulse (warm start), its
  /// tangential part turned into the plane of the new normal and kept within the Coulomb cone, so
  /// that a stack's weight is carried from the first pass. Each takes its bounce target from the
  /// relative velocity before any of them is applied. Marks kontakt; returns the points newly
  /// marked; Ruszone() then lists them.
  std::size_t Rozgrzej(const TZderzeniaPunktow<T>& u, const TWiersz<T>& w, const TMacierz<T, D>& r,
                       TMacierz<T, D>& v, std::vector<unsigned char>& kontakt, bool zapisuj) {
    Wyczysc(std::size_t(r.cols()));
    if (zapisuj) zapisPar_.assign(pary_.size(), TZapisPary{});
    const auto ciepla = [&](const TPara& para, TWektor<T, D>& n) {
      const TWektor<T, D> d = r.col(para.i) - r.col(para.j);
      const T odleglosc = d.norm();
      n = Normalna(d, odleglosc);
      return para.cieplyNormalny > T(0) && odleglosc - para.suma < zapas_;
    };
    TWektor<T, D> n;
    for (TPara& para : pary_)
      if (ciepla(para, n)) para.odbicie = Odbicie(u, n, v.col(para.i) - v.col(para.j));
    std::size_t liczba = 0;
    for (std::size_t p = 0; p < pary_.size(); ++p) {
      TPara& para = pary_[p];
      if (!ciepla(para, n)) continue;
      para.czynna = para.zmienil = true;
      para.normalny = para.cieplyNormalny;
      para.styczny = Styczna(para.cieplyStyczny, n, u.tarcie * para.normalny);
      const TWektor<T, D> impuls = para.normalny * n + para.styczny;
      v.col(para.i) += w(para.i) * impuls;
      v.col(para.j) -= w(para.j) * impuls;
      Zapisz(zapisuj ? &zapisPar_[p] : nullptr, n, T(0), impuls, TWektor<T, D>::Zero(),
             TWektor<T, D>::Zero(), w(para.i), w(para.j));
      Rusz(para.i);
      Rusz(para.j);
      liczba += std::size_t(!kontakt[para.i]) + std::size_t(!kontakt[para.j]);
      kontakt[para.i] = kontakt[para.j] = 1;
    }
    return liczba;
  }

  /// Relaxation pass `przebieg` (0, 1, ...) over the listed pairs, forwards on even passes and
  /// backwards on odd ones, so that a push travels through a stack both ways. Positions: a pair
  /// whose spheres overlap is pushed apart along the normal n, each point by its share
  /// w_i / (w_i + w_j) of the overlap (w = 1/m, 0 for a pinned point), which keeps the pair's
  /// centre of mass. Velocities: sequential impulses with accumulated clamping (Catto, "Iterative
  /// dynamics with temporal coherence", GDC 2005) on the reduced mass 1 / (w_i + w_j): the normal
  /// impulse, >= 0 in sum, brings the relative normal velocity to -e times the approach the pair
  /// came in with (to a closing speed of gap / dt for a pair still apart), the tangential one
  /// stops the sliding within the Coulomb cone mu times the normal one. A pair Rozgrzej did not
  /// start takes part once its spheres overlap. Equal and opposite, so momentum is kept. Marks
  /// kontakt for the points it changes; returns the points newly marked. Ruszone() then lists them.
  std::size_t Przebieg(const TZderzeniaPunktow<T>& u, std::size_t przebieg, T dt,
                       const TWiersz<T>& w, TMacierz<T, D>& r, TMacierz<T, D>& v,
                       std::vector<unsigned char>& kontakt, bool zapisuj) {
    Wyczysc(std::size_t(r.cols()));
    std::size_t liczba = 0;
    for (std::size_t k = 0; k < pary_.size(); ++k) {
      const std::size_t p = przebieg % 2 == 0 ? k : pary_.size() - 1 - k;
      liczba += Para(pary_[p], u, dt, w, r, v, kontakt, zapisuj ? &zapisPar_[p] : nullptr);
    }
    return liczba;
  }
  const std::vector<std::uint32_t>& Ruszone() const { return ruszone_; }

  /// After the step's last pass: appends, for each pair that changed its points, a record for
  /// each point (the passes' pushes and impulses added up, the deepest overlap, the last normal)
  /// when `zapis` is given, and keeps the pairs' impulses for Zatwierdz.
  void Zakoncz(std::vector<TKontakt<T, D>>* zapis) {
    for (std::size_t p = 0; p < pary_.size(); ++p) {
      const TPara& para = pary_[p];
      if (para.normalny > T(0))
        nowaPamiec_.push_back({para.i, para.j, para.normalny, para.styczny});
      if (!zapis || !para.zmienil) continue;
      const TZapisPary& z = zapisPar_[p];
      zapis->push_back(
          {para.i, kZadnego, z.normalna, z.glebokosc, z.impuls, z.skokI, z.skokPredkosciI, para.j});
      zapis->push_back({para.j, kZadnego, TWektor<T, D>(-z.normalna), z.glebokosc,
                        TWektor<T, D>(-z.impuls), z.skokJ, z.skokPredkosciJ, para.i});
    }
  }

  /// How near a collider a point's sphere is, in radii, for RozwiazKontakty to note it before the
  /// passes (Bliskie), and how far a relaxation pass's speculative contact reaches.
  static constexpr double kBliskie = 1.2, kSpekulacja = 0.2;
  /// Each point's colliders within kBliskie radii, filled by the colliders' pass before the
  /// passes; then ZapamietajPolozenia.
  std::vector<std::uint64_t>* Bliskie() { return &bliskie_; }
  void ZapamietajPolozenia(const TMacierz<T, D>& r) { polozenia_ = r; }
  /// The colliders point i (radius `promien`) is resolved against after a pass: those near it
  /// before the passes while it has moved less than a radius since (a collider beyond kBliskie
  /// radii is then still beyond kSpekulacja: signed distances are 1-Lipschitz), or all.
  TWyborZderzaczy Wybor(std::uint32_t i, const TMacierz<T, D>& r, T promien) const {
    TWyborZderzaczy wybor;
    if (i < bliskie_.size() && Eigen::Index(i) < polozenia_.cols() &&
        (r.col(i) - polozenia_.col(i)).squaredNorm() < promien * promien)
      wybor.sprawdzane = bliskie_[i];
    return wybor;
  }

  /// A step without collisions between points: it keeps no impulse.
  void BezZderzen() {
    pary_.clear();
    nowaPamiec_.clear();
  }
  /// The step is committed: its pairs' impulses warm-start the next.
  void Zatwierdz() {
    pamiec_.swap(nowaPamiec_);
    nowaPamiec_.clear();
  }
  /// The points were renumbered or replaced: no impulse is kept.
  void Zapomnij() {
    pamiec_.clear();
    nowaPamiec_.clear();
  }
  const std::vector<TImpulsPary<T, D>>& Pamiec() const { return pamiec_; }
  void UstawPamiec(std::vector<TImpulsPary<T, D>> pamiec) {
    pamiec_ = std::move(pamiec);
    nowaPamiec_.clear();
  }

 private:
  static constexpr int kSasiednich = D == 1 ? 3 : D == 2 ? 9 : 27;
  using Komorki = Eigen::Matrix<std::int64_t, D, 1, Eigen::DontAlign>;
  struct TPara {
    std::uint32_t i = 0, j = 0;
    T suma = T(0);       ///< r_i + r_j [m].
    T odwrotnaW = T(0);  ///< The reduced mass 1 / (w_i + w_j) [kg].
    /// The last committed step's impulse [N s], applied when the pair first takes part.
    T cieplyNormalny = T(0);
    TWektor<T, D> cieplyStyczny = TWektor<T, D>::Zero();
    T normalny = T(0);  ///< Accumulated impulse on i this step [N s] (on j: minus it).
    TWektor<T, D> styczny = TWektor<T, D>::Zero();
    T odbicie = T(0);       ///< Target relative normal velocity of a touching pair [m/s].
    bool czynna = false;    ///< Takes part in this step's passes.
    bool dotknela = false;  ///< Its spheres overlapped in one of this step's passes.
    bool zmienil = false;   ///< Changed a position or a velocity in this step.
  };
  /// A pair's part of the contact records, summed over the passes.
  struct TZapisPary {
    TWektor<T, D> normalna = TWektor<T, D>::Zero();
    T glebokosc = T(0);
    TWektor<T, D> impuls = TWektor<T, D>::Zero();  ///< On i [N s].
    TWektor<T, D> skokI = TWektor<T, D>::Zero(), skokJ = TWektor<T, D>::Zero();
    TWektor<T, D> skokPredkosciI = TWektor<T, D>::Zero(), skokPredkosciJ = TWektor<T, D>::Zero();
  };

  /// Lists the points with a radius and a finite cell, and sorts them by slot; false when fewer
  /// than two.
  bool Posortuj(const std::vector<T>& promienie, const TMacierz<T, D>& r) {
    punkty_.clear();
    T najwiekszy = T(0);
    for (std::size_t i = 0; i < promienie.size() && i < std::size_t(r.cols()); ++i)
      if (promienie[i] > T(0) && WszystkieSkonczone(r.col(Eigen::Index(i)))) {
        punkty_.push_back(std::uint32_t(i));
        najwiekszy = (std::max)(najwiekszy, promienie[i]);
      }
    if (punkty_.size() < 2) return false;
    zapas_ = T(0.2) * najwiekszy;
    bok_ = T(2) * najwiekszy + zapas_;
    // A cell index must fit in 62 bits: points beyond that collide with nothing.
    const T granica = T(std::int64_t(1) << 62);
    std::size_t zostaje = 0;
    for (const std::uint32_t i : punkty_)
      if ((r.col(i).array().abs() / bok_ < granica).all()) punkty_[zostaje++] = i;
    punkty_.resize(zostaje);
    if (punkty_.size() < 2) return false;
    std::size_t sloty = 1;
    while (sloty < 2 * punkty_.size()) sloty *= 2;
    maska_ = std::uint64_t(sloty - 1);
    poczatek_.assign(sloty + 1, 0);
    slot_.resize(punkty_.size());
    komorka_.resize(punkty_.size());
    kolejnosc_.resize(punkty_.size());
    // Counts, their running sums (the end of each slot), then a backward fill that leaves each
    // slot's start: stable, so the pairs come in a fixed order.
    for (std::size_t a = 0; a < punkty_.size(); ++a) {
      komorka_[a] = Komorka(r.col(punkty_[a]));
      slot_[a] = Slot(komorka_[a]);
      ++poczatek_[slot_[a]];
    }
    for (std::size_t s = 1; s < sloty; ++s) poczatek_[s] += poczatek_[s - 1];
    poczatek_[sloty] = std::uint32_t(punkty_.size());
    for (std::size_t a = punkty_.size(); a-- > 0;)
      kolejnosc_[--poczatek_[slot_[a]]] = std::uint32_t(a);
    return true;
  }

  template <typename R>
  Komorki Komorka(const R& r) const {
    return (r.array() / bok_).floor().template cast<std::int64_t>().matrix();
  }
  std::size_t Slot(const Komorki& c) const {
    // Teschner's primes, on 64 bits.
    constexpr std::uint64_t kPierwsze[3] = {73856093u, 19349663u, 83492791u};
    std::uint64_t h = 0;
    for (int d = 0; d < D; ++d) h ^= std::uint64_t(c(d)) * kPierwsze[d];
    return std::size_t(h & maska_);
  }
  /// One pair in one pass; returns how many of its points were newly marked.
  std::size_t Para(TPara& para, const TZderzeniaPunktow<T>& u, T dt, const TWiersz<T>& w,
                   TMacierz<T, D>& r, TMacierz<T, D>& v, std::vector<unsigned char>& kontakt,
                   TZapisPary* zapis) {
    const std::uint32_t i = para.i, j = para.j;
    const TWektor<T, D> d = r.col(i) - r.col(j);
    const T kwadrat = d.squaredNorm();
    if (!para.czynna && !(kwadrat < para.suma * para.suma)) return 0;
    const T odleglosc = std::sqrt(kwadrat), szczelina = odleglosc - para.suma;
    const bool nachodza = szczelina < T(0);
    const TWektor<T, D> n = Normalna(d, odleglosc);
    const TWektor<T, D> vWzgledna = v.col(i) - v.col(j);
    if (!para.czynna) {
      para.czynna = true;
      para.odbicie = Odbicie(u, n, vWzgledna);
    }
    const T nachodzenie = nachodza ? -szczelina : T(0);
    const TWektor<T, D> skok = n * (nachodzenie * para.odwrotnaW);
    const TWektor<T, D> skokI = skok * w(i), skokJ = skok * w(j);
    r.col(i) += skokI;
    r.col(j) -= skokJ;
    // The normal impulse to the target velocity: the bounce for a pair that has touched in this
    // step, a closing speed of the gap over the step for a warm-started one still apart.
    para.dotknela = para.dotknela || nachodza;
    const T cel = para.dotknela ? para.odbicie : -szczelina / dt;
    const T vn = vWzgledna.dot(n);
    const T normalny = (std::max)(T(0), para.normalny + (cel - vn) * para.odwrotnaW);
    const T przyrost = normalny - para.normalny;
    para.normalny = normalny;
    // The sliding, stopped within the cone.
    const TWektor<T, D> vStyczna = vWzgledna - vn * n;
    const TWektor<T, D> styczny =
        Styczna(TWektor<T, D>(para.styczny - vStyczna * para.odwrotnaW), n, u.tarcie * normalny);
    const TWektor<T, D> impuls = przyrost * n + (styczny - para.styczny);  // on i [N s]
    para.styczny = styczny;
    v.col(i) += w(i) * impuls;
    v.col(j) -= w(j) * impuls;
    if (!nachodza && impuls == TWektor<T, D>::Zero()) return 0;
    para.zmienil = true;
    Rusz(i);
    Rusz(j);
    Zapisz(zapis, n, nachodzenie, impuls, skokI, skokJ, w(i), w(j));
    const std::size_t nowe = std::size_t(!kontakt[i]) + std::size_t(!kontakt[j]);
    kontakt[i] = kontakt[j] = 1;
    return nowe;
  }
  static T Odbicie(const TZderzeniaPunktow<T>& u, const TWektor<T, D>& n,
                   const TWektor<T, D>& vWzgledna) {
    return u.restytucja * (std::max)(T(0), -vWzgledna.dot(n));
  }
  static TWektor<T, D> Normalna(const TWektor<T, D>& d, T odleglosc) {
    // Coincident centres have no normal: any fixed axis separates them, the same on every run.
    return odleglosc > T(0) ? TWektor<T, D>(d * (T(1) / odleglosc)) : TWektor<T, D>::Unit(D >= 2);
  }
  void Zapisz(TZapisPary* zapis, const TWektor<T, D>& n, T nachodzenie, const TWektor<T, D>& impuls,
              const TWektor<T, D>& skokI, const TWektor<T, D>& skokJ, T wi, T wj) {
    if (!zapis) return;
    zapis->normalna = n;
    zapis->glebokosc = (std::max)(zapis->glebokosc, nachodzenie);
    zapis->impuls += impuls;
    zapis->skokI += skokI;
    zapis->skokJ -= skokJ;
    zapis->skokPredkosciI += wi * impuls;
    zapis->skokPredkosciJ -= wj * impuls;
  }
  /// The part of `styczny` in the plane normal to n, at most `granica` long (Coulomb's cone).
  static TWektor<T, D> Styczna(const TWektor<T, D>& styczny, const TWektor<T, D>& n, T granica) {
    const TWektor<T, D> t = styczny - styczny.dot(n) * n;
    const T kwadrat = t.squaredNorm();
    return kwadrat > granica * granica ? TWektor<T, D>(t * (granica / std::sqrt(kwadrat))) : t;
  }
  /// pamiec_'s pairs hashed by (i, j) into indeksPamieci_, a table of a power of two >= 2 |pamiec_|
  /// slots (kPusty: empty), probed linearly.
  void IndeksujPamiec() {
    std::size_t sloty = 1;
    while (sloty < 2 * pamiec_.size()) sloty *= 2;
    indeksPamieci_.assign(sloty, kPusty);
    for (std::size_t k = 0; k < pamiec_.size(); ++k) {
      std::size_t s = KluczPary(pamiec_[k].i, pamiec_[k].j) & (sloty - 1);
      while (indeksPamieci_[s] != kPusty) s = (s + 1) & (sloty - 1);
      indeksPamieci_[s] = std::uint32_t(k);
    }
  }
  const TImpulsPary<T, D>* Zapamietany(std::uint32_t i, std::uint32_t j) const {
    if (pamiec_.empty()) return nullptr;
    const std::size_t maska = indeksPamieci_.size() - 1;
    for (std::size_t s = KluczPary(i, j) & maska; indeksPamieci_[s] != kPusty;
         s = (s + 1) & maska) {
      const TImpulsPary<T, D>& z = pamiec_[indeksPamieci_[s]];
      if (z.i == i && z.j == j) return &z;
    }
    return nullptr;
  }
  static std::size_t KluczPary(std::uint32_t i, std::uint32_t j) {
    return std::size_t((std::uint64_t(i) * 73856093u) ^ (std::uint64_t(j) * 19349663u));
  }
  /// Empties Ruszone().
  void Wyczysc(std::size_t punkty) {
    for (const std::uint32_t i : ruszone_) ruszony_[i] = 0;
    ruszone_.clear();
    ruszony_.resize(punkty, 0);
  }
  void Rusz(std::uint32_t i) {
    if (ruszony_[i]) return;
    ruszony_[i] = 1;
    ruszone_.push_back(i);
  }

  static constexpr std::size_t kZadnego = TKontakt<T, D>::kZadnego;
  static constexpr std::uint32_t kPusty = (std::numeric_limits<std::uint32_t>::max)();
  T bok_ = T(1), zapas_ = T(0);
  std::uint64_t maska_ = 0;
  std::vector<std::uint32_t> punkty_;  ///< The points with a radius.
  std::vector<std::size_t> slot_;      ///< Of each listed point.
  std::vector<Komorki> komorka_;       ///< Of each listed point.
  std::vector<std::uint32_t>
      poczatek_;  ///< The listed points of slot s: kolejnosc_[poczatek_[s] ..
  std::vector<std::uint32_t> kolejnosc_;       ///< .. poczatek_[s + 1]), as indices into punkty_.
  std::vector<TPara> pary_;                    ///< The step's pairs, in the broadphase's order.
  std::vector<TZapisPary> zapisPar_;           ///< Of each pair, when contacts are recorded.
  std::vector<std::uint32_t> ruszone_;         ///< The points the last pass moved.
  std::vector<unsigned char> ruszony_;         ///< Of each point: listed in ruszone_.
  std::vector<TImpulsPary<T, D>> pamiec_;      ///< The last committed step's pairs' impulses.
  std::vector<TImpulsPary<T, D>> nowaPamiec_;  ///< The prepared step's, for Zatwierdz.
  std::vector<std::uint32_t> indeksPamieci_;   ///< pamiec_ hashed by pair.
  std::vector<std::uint64_t> bliskie_;         ///< Of each point: the colliders near it.
  TMacierz<T, D> polozenia_;                   ///< The positions bliskie_ was taken at.
};

}  // namespace pointmass::detail
