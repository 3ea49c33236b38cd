#pragma once
/// \file
/// The resolution of point-point collisions (point_collisions.hpp) on a step's prepared state.
/// Broadphase: sorted uniform grids, one a level of radius (the radii 4^l to 4^(l + 1) times
/// smaller than the largest; a level of few points merges into the next coarser one, Scal), so
/// that one boulder among a pile's grains does not give the grains cells of the boulder's size
/// (hierarchical grids: Ericson, "Real-Time Collision Detection", 2005, 7.2). Every point with a
/// radius goes into the cell floor(r / h) of its level, h = 2.2 times the level's largest radius,
/// so that two of its points within a tenth of that diameter of touching lie in the same or
/// adjacent cells, and a finer point's partners in a coarser level lie in the cells around the
/// one it falls in there. The points are sorted by level and cell, lexicographically
/// with the last axis major (a radix sort of the cells packed into 64 bits, as in Green, "Particle
/// simulation using CUDA", NVIDIA 2010; a comparison sort when they do not fit), and their
/// positions and radii copied in that order. A row of three cells along the first axis is then
/// one contiguous run of the sorted points, and the run that a neighbouring row starts at only
/// moves forward as the sweep does: one cursor a row finds it, with no hash table and no search
/// (a finer level's points are sorted by their cells in the coarser level for the same sweep).
/// O(N) a step and no allocation once the arrays have grown to the points. Narrowphase and
/// response: the pairs in a fixed order (the same bits on any thread count), relaxed by
/// TZderzeniaPunktow::iteracje Gauss-Seidel passes, each followed by the colliders'
/// (TZbiorPunktowMaterialnych's Kontakty) on the points it moved. The passes work on the grid's
/// copies of the points (positions, velocities, inverse masses in its order, which Zakoncz puts
/// back), so that they read memory in the order of space whatever the set's numbering; the pairs
/// that only lie within the margin stay apart from the states of those taking part, which most
/// passes only check.

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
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
  /// within a margin of touching (a tenth of the largest diameter of the coarser of their two
  /// levels, Posortuj), unless `pomin(i, j)` (joined by a spring, or one body's when those do not
  /// collide). A pair that touched at the end of the last committed step starts this one's passes
  /// from the impulse it had then (Rozgrzej).
  template <typename Pomin>
  void Znajdz(const std::vector<T>& promienie, const TWiersz<T>& w, const TMacierz<T, D>& r,
              Pomin&& pomin) {
    BezZderzen();
    if (!Posortuj(promienie, r)) return;
    IndeksujPamiec(std::size_t(r.cols()));
    // A pair within the margin: listed unless skipped, with its warm start.
    const auto dodaj = [&](std::size_t a, std::size_t b) {
      const std::uint32_t i = sPunkty_[a], j = sPunkty_[b];
      if (pomin(i, j)) return;
      const T W = w(i) + w(j);
      if (!(W > T(0))) return;  // two pinned points
      // The grid's copies, in the order of the set's indices.
      TPara para;
      para.i = std::uint32_t(i < j ? a : b);
      para.j = std::uint32_t(i < j ? b : a);
      if (const TImpulsPary<T, D>* z = Zapamietany((std::min)(i, j), (std::max)(i, j))) {
        TStanPary stan = NowyStan(para, W);
        stan.normalny = z->normalny;
        stan.styczny = z->styczny;
        stany_.push_back(stan);
      } else {
        czekajace_.push_back(para);
      }
    };
    for (const TPoziom& poziom : poziomy_) ZnajdzWPoziomie(poziom, dodaj);
    for (std::size_t drobny = 1; drobny < poziomy_.size(); ++drobny)
      for (std::size_t gruby = 0; gruby < drobny; ++gruby)
        ZnajdzMiedzyPoziomami(poziomy_[drobny], poziomy_[gruby], dodaj);
    cieplych_ = stany_.size();
    listowane_ = stany_.size() + czekajace_.size();
  }

  /// Before the passes: each listed pair that touched at the end of the last committed step (all
  /// listed pairs are within the margin of touching) starts from that step's impulse (warm start),
  /// its tangential part turned into the plane of the new normal and kept within the Coulomb
  /// cone, so that a stack's weight is carried from the first pass. Each takes its bounce target
  /// from the relative velocity before any of them is applied. Marks kontakt; returns the points
  /// newly marked; Ruszone() then lists them.
  std::size_t Rozgrzej(const TZderzeniaPunktow<T>& u, const TWiersz<T>& odwrotnaMasa,
                       const TMacierz<T, D>& predkosc, std::vector<unsigned char>& kontakt,
                       bool zapisuj) {
    const std::size_t kopie = sPunkty_.size();
    Rosnij(v_, kopie);
    Rosnij(w_, kopie);
    for (std::size_t k = 0; k < kopie; ++k) {
      v_.col(Eigen::Index(k)) = predkosc.col(sPunkty_[k]);
      w_(Eigen::Index(k)) = odwrotnaMasa(sPunkty_[k]);
    }
    const TMacierz<T, D>& r = r_;
    TMacierz<T, D>& v = v_;
    const TWiersz<T>& w = w_;
    Wyczysc(kopie);
    zapisPar_.clear();
    if (zapisuj) zapisPar_.resize(cieplych_);
    // The normals, kept for the impulses: positions do not change here.
    Rosnij(normalne_, cieplych_);
    for (std::size_t s = 0; s < cieplych_; ++s) {
      const TStanPary& para = stany_[s];
      const TWektor<T, D> d = r.col(para.i) - r.col(para.j);
      normalne_.col(Eigen::Index(s)) = Normalna(d, d.norm());
      stany_[s].odbicie = Odbicie(u, normalne_.col(Eigen::Index(s)), v.col(para.i) - v.col(para.j));
    }
    std::size_t liczba = 0;
    for (std::size_t s = 0; s < cieplych_; ++s) {
      TStanPary& stan = stany_[s];
      const TStanPary& para = stan;
      const TWektor<T, D> n = normalne_.col(Eigen::Index(s));
      stan.zmienil = true;
      stan.styczny = Styczna(stan.styczny, n, u.tarcie * stan.normalny);
      const TWektor<T, D> impuls = stan.normalny * n + stan.styczny;
      v.col(para.i) += w(para.i) * impuls;
      v.col(para.j) -= w(para.j) * impuls;
      Zapisz(zapisuj ? &zapisPar_[s] : nullptr, n, T(0), impuls, TWektor<T, D>::Zero(),
             TWektor<T, D>::Zero(), w(para.i), w(para.j));
      liczba += Oznacz(para.i, kontakt) + Oznacz(para.j, kontakt);
    }
    return liczba;
  }

  /// Relaxation pass `przebieg` (0, 1, ...): first the pairs taking part, in the order they
  /// joined, forwards on even passes and backwards on odd ones, so that a push travels through a
  /// stack both ways; then the listed pairs not taking part yet, of which those whose spheres now
  /// overlap join. Positions: a pair whose spheres overlap is pushed apart along the normal n,
  /// each point by its share w_i / (w_i + w_j) of the overlap (w = 1/m, 0 for a pinned point),
  /// which keeps the pair's centre of mass. Velocities: sequential impulses with accumulated
  /// clamping (Catto, "Iterative dynamics with temporal coherence", GDC 2005) on the reduced mass
  /// 1 / (w_i + w_j): the normal impulse, >= 0 in sum, brings the relative normal velocity to -e
  /// times the approach the pair came in with (to a closing speed of gap / dt for a pair still
  /// apart), the tangential one stops the sliding within the Coulomb cone mu times the normal
  /// one. Equal and opposite, so momentum is kept. Marks kontakt for the points it changes;
  /// returns the points newly marked. Ruszone() then lists them. With `zapisuj` (as given to
  /// Rozgrzej), each pair adds its part to its contact records. The pairs taking part are kept
  /// apart from the others so that neither loop branches on which a pair is.
  std::size_t Przebieg(const TZderzeniaPunktow<T>& u, std::size_t przebieg, T dt,
                       std::vector<unsigned char>& kontakt, bool zapisuj) {
    const TMacierz<T, D>& r = r_;
    Wyczysc(sPunkty_.size());
    std::size_t liczba = 0;
    const std::size_t biorace = stany_.size();
    for (std::size_t k = 0; k < biorace; ++k) {
      const std::size_t s = przebieg % 2 == 0 ? k : biorace - 1 - k;
      liczba += Para(stany_[s], false, u, dt, kontakt, zapisuj ? &zapisPar_[s] : nullptr);
    }
    // A pair takes part from the pass its spheres first overlap in.
    std::size_t czeka = 0;
    for (std::size_t k = 0; k < czekajace_.size(); ++k) {
      const TPara para = czekajace_[k];
      const T suma = Suma(para);
      if (!((r.col(para.i) - r.col(para.j)).squaredNorm() < suma * suma)) {
        czekajace_[czeka++] = para;
        continue;
      }
      stany_.push_back(NowyStan(para, w_(para.i) + w_(para.j)));
      if (zapisuj) zapisPar_.emplace_back();
      liczba += Para(stany_.back(), true, u, dt, kontakt, zapisuj ? &zapisPar_.back() : nullptr);
    }
    czekajace_.resize(czeka);
    return liczba;
  }
  const std::vector<std::uint32_t>& Ruszone() const { return ruszone_; }

  /// After the step's last pass: appends, for each pair that changed its points, a record for
  /// each point (the passes' pushes and impulses added up, the deepest overlap, the last normal)
  /// when `zapis` is given, and keeps the pairs' impulses for Zatwierdz.
  /// Then the grid's copies of the points go back to `polozenie` and `predkosc`.
  void Zakoncz(std::vector<TKontakt<T, D>>* zapis, TMacierz<T, D>& polozenie,
               TMacierz<T, D>& predkosc) {
    for (std::size_t s = 0; s < stany_.size(); ++s) {
      const TStanPary& stan = stany_[s];
      const std::uint32_t i = sPunkty_[stan.i], j = sPunkty_[stan.j];
      if (stan.normalny > T(0)) nowaPamiec_.push_back({i, j, stan.normalny, stan.styczny});
      if (!zapis || !stan.zmienil) continue;
      const TZapisPary& z = zapisPar_[s];
      zapis->push_back(
          {i, kZadnego, z.normalna, z.glebokosc, z.impuls, z.skokI, z.skokPredkosciI, j});
      zapis->push_back({j, kZadnego, TWektor<T, D>(-z.normalna), z.glebokosc,
                        TWektor<T, D>(-z.impuls), z.skokJ, z.skokPredkosciJ, i});
    }
    if (listowane_ == 0) return;  // the copies of velocities were not taken
    for (std::size_t k = 0; k < sPunkty_.size(); ++k) {
      polozenie.col(sPunkty_[k]) = r_.col(Eigen::Index(k));
      predkosc.col(sPunkty_[k]) = v_.col(Eigen::Index(k));
    }
  }

  /// How near a collider a point's sphere is, in radii, for RozwiazKontakty to note it before the
  /// passes (Bliskie), and how far a relaxation pass's speculative contact reaches.
  static constexpr double kBliskie = 1.2, kSpekulacja = 0.2;
  /// Each point's colliders within kBliskie radii, filled by the colliders' pass before the
  /// passes; then ZapamietajPolozenia.
  std::vector<std::uint64_t>* Bliskie() { return &bliskie_; }
  /// Takes the copies' positions and their colliders near (Bliskie), none for a point marked in
  /// `pomin` (a kinematic one, which the colliders leave alone), in the grid's order.
  void ZapamietajPolozenia(const std::vector<unsigned char>& pomin) {
    const std::size_t n = sPunkty_.size();
    Rosnij(polozenia_, n);
    polozenia_.leftCols(Eigen::Index(n)) = r_.leftCols(Eigen::Index(n));
    sBliskie_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t i = sPunkty_[k];
      sBliskie_[k] = i < bliskie_.size() && !pomin[i] ? bliskie_[i] : 0;
    }
  }
  /// The colliders copy k is resolved against after a pass: those near it before the passes
  /// while it has moved less than its radius since (a collider beyond kBliskie radii is then
  /// still beyond kSpekulacja: signed distances are 1-Lipschitz), or all.
  TWyborZderzaczy Wybor(std::uint32_t k) const {
    TWyborZderzaczy wybor;
    const T promien = sPromienie_[k];
    if ((r_.col(Eigen::Index(k)) - polozenia_.col(Eigen::Index(k))).squaredNorm() <
        promien * promien)
      wybor.sprawdzane = sBliskie_[k];
    return wybor;
  }
  /// Copy k's radius [m].
  T Promien(std::uint32_t k) const { return sPromienie_[k]; }
  /// The points of the passes: the grid's copy k is the set's point Punkt(k).
  std::uint32_t Punkt(std::uint32_t k) const { return sPunkty_[k]; }
  TMacierz<T, D>& Polozenia() { return r_; }
  TMacierz<T, D>& Predkosci() { return v_; }

  /// A step without collisions between points: it keeps no impulse.
  void BezZderzen() {
    czekajace_.clear();
    stany_.clear();
    cieplych_ = listowane_ = 0;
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
  /// The rows of three cells along the first axis that follow a cell's own lexicographically:
  /// half of the other 3^(D-1) - 1.
  static constexpr std::size_t kRzedow = D == 1 ? 0 : D == 2 ? 1 : 4;
  /// Levels of radius (Posortuj): a ratio to the largest of 4^l to 4^(l + 1), the last one's
  /// from there on.
  static constexpr std::size_t kPoziomow = 16;
  using Komorki = Eigen::Matrix<std::int64_t, D, 1, Eigen::DontAlign>;
  /// A listed pair: the grid's copies i and j of two points, the set's index of i's the lower.
  struct TPara {
    std::uint32_t i = 0, j = 0;
  };
  /// r_i + r_j [m]: read from the copies' radii (at hand in the grid's order) rather than kept,
  /// so that a pair waiting to take part is 8 bytes.
  T Suma(const TPara& para) const { return sPromienie_[para.i] + sPromienie_[para.j]; }
  /// A pair taking part in the step's passes (warm-started or touched), apart from the listed
  /// pairs waiting to, which most passes only check, so that those stay small.
  struct TStanPary : TPara {
    bool dotknela = false;  ///< Its spheres overlapped in one of this step's passes.
    bool zmienil = false;   ///< Changed a position or a velocity in this step.
    T odwrotnaW = T(0);     ///< The reduced mass 1 / (w_i + w_j) [kg].
    /// Accumulated impulse on i this step [N s] (on j: minus it); a warm-started pair's starts as
    /// the last committed step's.
    T normalny = T(0);
    TWektor<T, D> styczny = TWektor<T, D>::Zero();
    T odbicie = T(0);  ///< Target relative normal velocity of a touching pair [m/s].
  };
  /// Pair `para` taking part, from no impulse; W = w_i + w_j [1/kg].
  static TStanPary NowyStan(const TPara& para, T W) {
    TStanPary stan;
    static_cast<TPara&>(stan) = para;
    stan.odwrotnaW = T(1) / W;
    return stan;
  }
  /// A pair's part of the contact records, summed over the passes.
  struct TZapisPary {
    TWektor<T, D> normalna = TWektor<T, D>::Zero();
    T glebokosc = T(0);
    TWektor<T, D> impuls = TWektor<T, D>::Zero();  ///< On i [N s].
    TWektor<T, D> skokI = TWektor<T, D>::Zero(), skokJ = TWektor<T, D>::Zero();
    TWektor<T, D> skokPredkosciI = TWektor<T, D>::Zero(), skokPredkosciJ = TWektor<T, D>::Zero();
  };

  /// The points of one level, [od, dokad) of the grid's order, in cells of side bok [m]; the
  /// least and the greatest cell any of them is in.
  struct TPoziom {
    std::size_t od = 0, dokad = 0;
    T bok = T(1), zapas = T(0);  ///< 2.2 and 0.2 times the level's largest radius [m].
    Komorki najmniejsza, najwieksza;
  };
  /// Each pair of one level's points within its margin, each pair of cells once: the own cell's
  /// later points and the next cell along the first axis (one run), then the rows of three cells
  /// that follow the own row lexicographically. The runs are found once a cell, and a row's start
  /// by a cursor that only moves forward.
  template <typename Dodaj>
  void ZnajdzWPoziomie(const TPoziom& poziom, Dodaj& dodaj) const {
    const std::size_t n = poziom.dokad;
    const T zapas = poziom.zapas;
    std::array<std::size_t, kRzedow> kursor, koniecRzedu;
    kursor.fill(poziom.od);
    koniecRzedu.fill(poziom.od);
    // The runs of a cell's points: the own and the next cell's, then each row's.
    std::array<std::size_t, kRzedow + 1> od{}, dokad{};
    for (std::size_t a = poziom.od; a < n;) {
      const Komorki& c = sKomorki_[a];
      std::size_t koniecKomorki = a + 1;
      while (koniecKomorki < n && sKomorki_[koniecKomorki] == c) ++koniecKomorki;
      Komorki nastepna = c;
      nastepna(0) += 1;
      std::size_t koniecWlasnego = koniecKomorki;
      while (koniecWlasnego < n && !Przed(nastepna, sKomorki_[koniecWlasnego])) ++koniecWlasnego;
      dokad[0] = koniecWlasnego;
      for (std::size_t rzad = 0; rzad < kRzedow; ++rzad) {
        Komorki poczatekRzedu, koniec;
        Rzad(c, rzad + kRzedow + 1, poczatekRzedu, koniec);
        std::size_t b = kursor[rzad];
        while (b < n && Przed(sKomorki_[b], poczatekRzedu)) ++b;
        std::size_t e = (std::max)(koniecRzedu[rzad], b);
        while (e < n && !Przed(koniec, sKomorki_[e])) ++e;
        kursor[rzad] = od[rzad + 1] = b;
        koniecRzedu[rzad] = dokad[rzad + 1] = e;
      }
      for (; a < koniecKomorki; ++a) {
        od[0] = a + 1;
        const TWektor<T, D> ra = r_.col(Eigen::Index(a));
        const T promienA = sPromienie_[a];
        for (std::size_t run = 0; run <= kRzedow; ++run)
          for (std::size_t b = od[run]; b < dokad[run]; ++b) {
            const T zasieg = promienA + sPromienie_[b] + zapas;
            if ((ra - r_.col(Eigen::Index(b))).squaredNorm() < zasieg * zasieg) dodaj(a, b);
          }
      }
    }
  }
  /// Each pair of a point of level `drobny` and one of the coarser level `gruby` within the
  /// coarser level's margin. A finer point's radius is below the coarser level's, so its partners
  /// lie in the 3^D cells of the coarser grid around the cell it falls in there: the finer points
  /// that fall near the coarser level's cells (probes) are sorted by that cell, and each row of
  /// three cells around them is then found by a cursor that only moves forward, as in
  /// ZnajdzWPoziomie.
  template <typename Dodaj>
  void ZnajdzMiedzyPoziomami(const TPoziom& drobny, const TPoziom& gruby, Dodaj& dodaj) {
    sondy_.clear();
    komorkiSond_.clear();
    for (std::size_t a = drobny.od; a < drobny.dokad; ++a) {
      const Komorki c =
          (r_.col(Eigen::Index(a)).array() / gruby.bok).floor().template cast<std::int64_t>();
      if (((c.array() + 1) < gruby.najmniejsza.array()).any() ||
          ((c.array() - 1) > gruby.najwieksza.array()).any())
        continue;
      sondy_.push_back(std::uint32_t(a));
      komorkiSond_.push_back(c);
    }
    if (sondy_.empty()) return;
    kolejnoscSond_.resize(sondy_.size());
    std::iota(kolejnoscSond_.begin(), kolejnoscSond_.end(), 0u);
    Komorki najmniejsza, najwieksza;
    Sortuj(kolejnoscSond_.data(), kolejnoscSond_.size(), komorkiSond_, najmniejsza, najwieksza);
    constexpr std::size_t kWszystkichRzedow = 2 * kRzedow + 1;
    std::array<std::size_t, kWszystkichRzedow> kursor;
    kursor.fill(gruby.od);
    const std::size_t n = gruby.dokad;
    for (const std::uint32_t sonda : kolejnoscSond_) {
      const std::size_t a = sondy_[sonda];
      const Komorki& c = komorkiSond_[sonda];
      const TWektor<T, D> ra = r_.col(Eigen::Index(a));
      for (std::size_t rzad = 0; rzad < kWszystkichRzedow; ++rzad) {
        Komorki poczatekRzedu, koniec;
        Rzad(c, rzad, poczatekRzedu, koniec);
        std::size_t b = kursor[rzad];
        while (b < n && Przed(sKomorki_[b], poczatekRzedu)) ++b;
        kursor[rzad] = b;
        for (; b < n && !Przed(koniec, sKomorki_[b]); ++b) {
          const T zasieg = sPromienie_[a] + sPromienie_[b] + gruby.zapas;
          if ((ra - r_.col(Eigen::Index(b))).squaredNorm() < zasieg * zasieg) dodaj(a, b);
        }
      }
    }
  }

  /// The first and the last cell of row `rzad` (0 to 3^(D-1) - 1, lexicographically) of the rows
  /// of three cells along the first axis around c. Both are set from c a coordinate at a time:
  /// Eigen copies a vector changed a coordinate at a time with a 16-byte load of two 8-byte
  /// stores, which the core cannot forward (10^4 balls apart stepped in 0.84 ms with such a copy,
  /// 0.72 ms without).
  static void Rzad(const Komorki& c, std::size_t rzad, Komorki& poczatek, Komorki& koniec) {
    poczatek(0) = c(0) - 1;
    koniec(0) = c(0) + 1;
    for (int d = 1, reszta = int(rzad); d < D; ++d, reszta /= 3)
      poczatek(d) = koniec(d) = c(d) + reszta % 3 - 1;
  }

  /// Lists the points with a radius and a finite cell, and sorts them into the s*_ arrays by
  /// level and, within a level, by cell; false when fewer than two. A point's level is how many
  /// times its radius is 4 times smaller than the largest (below kPoziomow), merged as Scal says,
  /// and each level's cells are 2.2 times its own largest radius.
  bool Posortuj(const std::vector<T>& promienie, const TMacierz<T, D>& r) {
    punkty_.clear();
    sPunkty_.clear();
    poziomy_.clear();
    T najwiekszy = T(0);
    for (std::size_t i = 0; i < promienie.size() && i < std::size_t(r.cols()); ++i)
      if (promienie[i] > T(0) && WszystkieSkonczone(r.col(Eigen::Index(i)))) {
        punkty_.push_back(std::uint32_t(i));
        najwiekszy = (std::max)(najwiekszy, promienie[i]);
      }
    if (punkty_.size() < 2) return false;
    std::array<T, kPoziomow> najwiekszyPoziomu{};
    najwiekszyPoziomu[0] = najwiekszy;
    // Most sets are one level (the finer ones, together under a quarter of the largest radius's
    // level, merge into it): then no radius needs its level worked out.
    std::size_t drobnych = 0;
    for (const std::uint32_t i : punkty_) drobnych += promienie[i] <= najwiekszy / 4;
    bool jedenPoziom = 4 * drobnych < punkty_.size() - drobnych;
    if (!jedenPoziom) {
      std::array<std::size_t, kPoziomow> liczba{};
      poziom_.resize(punkty_.size());
      for (std::size_t a = 0; a < punkty_.size(); ++a) {
        // Divisions by 4 are exact: the levels' bounds are R / 4^l exactly.
        std::size_t l = 0;
        for (T granica = najwiekszy / 4; l + 1 < kPoziomow && promienie[punkty_[a]] <= granica;
             granica /= 4)
          ++l;
        poziom_[a] = std::uint8_t(l);
        ++liczba[l];
      }
      jedenPoziom = Scal(liczba, promienie, najwiekszyPoziomu);
    }
    std::array<T, kPoziomow> boki{};
    for (std::size_t l = 0; l < kPoziomow; ++l)
      boki[l] = T(2) * najwiekszyPoziomu[l] + T(0.2) * najwiekszyPoziomu[l];
    // A cell index must fit in 62 bits: points beyond that collide with nothing.
    const T granica = T(std::int64_t(1) << 62);
    const auto bok = [&](std::size_t a) { return boki[jedenPoziom ? 0 : poziom_[a]]; };
    std::size_t zostaje = 0;
    for (std::size_t a = 0; a < punkty_.size(); ++a)
      if ((r.col(punkty_[a]).array().abs() / bok(a) < granica).all()) {
        if (!jedenPoziom) poziom_[zostaje] = poziom_[a];
        punkty_[zostaje++] = punkty_[a];
      }
    punkty_.resize(zostaje);
    if (punkty_.size() < 2) return false;
    const std::size_t n = punkty_.size();
    komorka_.resize(n);
    for (std::size_t a = 0; a < n; ++a)
      komorka_[a] = (r.col(punkty_[a]).array() / bok(a)).floor().template cast<std::int64_t>();
    // By level (a counting sort, stable), then each level by cell.
    std::array<std::size_t, kPoziomow + 1> poczatek{};
    kolejnosc_.resize(n);
    if (jedenPoziom) {
      poczatek.fill(n);
      poczatek[0] = 0;
      std::iota(kolejnosc_.begin(), kolejnosc_.end(), 0u);
    } else {
      for (std::size_t a = 0; a < n; ++a) ++poczatek[poziom_[a] + 1];
      for (std::size_t l = 0; l < kPoziomow; ++l) poczatek[l + 1] += poczatek[l];
      std::array<std::size_t, kPoziomow> wpis{};
      std::copy(poczatek.begin(), poczatek.end() - 1, wpis.begin());
      for (std::size_t a = 0; a < n; ++a) kolejnosc_[wpis[poziom_[a]]++] = std::uint32_t(a);
    }
    for (std::size_t l = 0; l < kPoziomow; ++l) {
      if (poczatek[l + 1] == poczatek[l]) continue;
      TPoziom poziom;
      poziom.od = poczatek[l];
      poziom.dokad = poczatek[l + 1];
      poziom.bok = boki[l];
      poziom.zapas = T(0.2) * najwiekszyPoziomu[l];
      Sortuj(kolejnosc_.data() + poziom.od, poziom.dokad - poziom.od, komorka_, poziom.najmniejsza,
             poziom.najwieksza);
      poziomy_.push_back(poziom);
    }
    sKomorki_.resize(n);
    sPunkty_.resize(n);
    sPromienie_.resize(n);
    Rosnij(r_, n);
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t a = kolejnosc_[k], i = punkty_[a];
      sKomorki_[k] = komorka_[a];
      sPunkty_[k] = i;
      sPromienie_[k] = promienie[i];
      r_.col(Eigen::Index(k)) = r.col(i);
    }
    return true;
  }
  /// Each level into the next coarser one present when it holds under a quarter of that one's
  /// points (finest first, so that merged levels count together; all the finer ones into the
  /// largest radius's, Posortuj, when together they are): a few grains among boulders
  /// cost less in the boulders' cells than a grid of their own, whose pairs with the boulders
  /// each grain then looks for (a pile of radii from 2 to 10 mm, 6 % of them below 2.5 mm,
  /// stepped in 2.7 ms as one level and 4.4 ms as two). True when one level is left; else each
  /// point's level (poziom_) is its merged one's and each level's largest radius is set.
  bool Scal(std::array<std::size_t, kPoziomow> liczba, const std::vector<T>& promienie,
            std::array<T, kPoziomow>& najwiekszyPoziomu) {
    std::array<std::uint8_t, kPoziomow> cel;
    for (std::size_t l = 0; l < kPoziomow; ++l) cel[l] = std::uint8_t(l);
    for (std::size_t l = kPoziomow - 1; l > 0; --l) {
      if (liczba[l] == 0) continue;
      std::size_t grubszy = l - 1;
      while (grubszy > 0 && liczba[grubszy] == 0) --grubszy;
      if (4 * liczba[l] >= liczba[grubszy]) continue;
      liczba[grubszy] += liczba[l];
      liczba[l] = 0;
      for (std::uint8_t& c : cel)
        if (c == l) c = std::uint8_t(grubszy);
    }
    if (liczba[0] == punkty_.size()) return true;
    najwiekszyPoziomu.fill(T(0));
    for (std::size_t a = 0; a < poziom_.size(); ++a) {
      const std::uint8_t l = poziom_[a] = cel[poziom_[a]];
      najwiekszyPoziomu[l] = (std::max)(najwiekszyPoziomu[l], promienie[punkty_[a]]);
    }
    return false;
  }
  /// Sorts kolejnosc[0, n), indices into komorki, by cell (Przed), a cell's by index, and gives
  /// their least and greatest cell. The cells, offset by one past their least so that a
  /// neighbour's stays in range, are packed into one 64-bit key (the first axis in the low bits)
  /// and sorted by 11 bits at a time (LSD radix, stable), as many passes as the spread needs; a
  /// spread beyond 64 bits sorts by comparison.
  void Sortuj(std::uint32_t* kolejnosc, std::size_t n, const std::vector<Komorki>& komorki,
              Komorki& najmniejsza, Komorki& najwieksza) {
    najmniejsza = najwieksza = komorki[kolejnosc[0]];
    for (std::size_t k = 0; k < n; ++k) {
      najmniejsza = najmniejsza.cwiseMin(komorki[kolejnosc[k]]);
      najwieksza = najwieksza.cwiseMax(komorki[kolejnosc[k]]);
    }
    std::array<int, std::size_t(D)> przesuniecie{};
    int bity = 0;
    for (int d = 0; d < D; ++d) {
      przesuniecie[std::size_t(d)] = bity;
      const std::uint64_t zakres = std::uint64_t(najwieksza(d) - najmniejsza(d)) + 2;
      for (std::uint64_t z = zakres; z > 0; z >>= 1) ++bity;
    }
    if (bity > 64) {
      std::sort(kolejnosc, kolejnosc + n, [&](std::uint32_t a, std::uint32_t b) {
        return Przed(komorki[a], komorki[b]) || (komorki[a] == komorki[b] && a < b);
      });
      return;
    }
    klucze_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const Komorki& c = komorki[kolejnosc[k]];
      std::uint64_t klucz = 0;
      for (int d = 0; d < D; ++d)
        klucz |= (std::uint64_t(c(d) - najmniejsza(d)) + 1) << przesuniecie[std::size_t(d)];
      klucze_[k] = klucz;
    }
    constexpr int kCyfra = 11;
    kluczeBufor_.resize(n);
    kolejnoscBufor_.resize(n);
    std::uint32_t *z = kolejnosc, *cel = kolejnoscBufor_.data();
    for (int przes = 0; przes < bity; przes += kCyfra) {
      std::array<std::uint32_t, (1u << kCyfra) + 1> wpis{};
      const auto cyfra = [&](std::uint64_t k) {
        return std::size_t((k >> przes) & ((1u << kCyfra) - 1));
      };
      for (std::size_t k = 0; k < n; ++k) ++wpis[cyfra(klucze_[k]) + 1];
      for (std::size_t c = 1; c < wpis.size(); ++c) wpis[c] += wpis[c - 1];
      for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t miejsce = wpis[cyfra(klucze_[k])]++;
        kluczeBufor_[miejsce] = klucze_[k];
        cel[miejsce] = z[k];
      }
      klucze_.swap(kluczeBufor_);
      std::swap(z, cel);
    }
    if (z != kolejnosc) std::copy_n(z, n, kolejnosc);
  }
  /// The grid's order: lexicographic, the last axis major.
  static bool Przed(const Komorki& a, const Komorki& b) {
    for (int d = D - 1; d >= 0; --d)
      if (a(d) != b(d)) return a(d) < b(d);
    return false;
  }
  /// One pair in one pass (`nowa`: its first); returns how many of its points were newly marked.
  std::size_t Para(TStanPary& stan, bool nowa, const TZderzeniaPunktow<T>& u, T dt,
                   std::vector<unsigned char>& kontakt, TZapisPary* zapis) {
    const TPara& para = stan;
    TMacierz<T, D>& r = r_;
    TMacierz<T, D>& v = v_;
    const TWiersz<T>& w = w_;
    const std::uint32_t i = para.i, j = para.j;
    const TWektor<T, D> d = r.col(i) - r.col(j);
    const T odleglosc = d.norm(), szczelina = odleglosc - Suma(para);
    const bool nachodza = szczelina < T(0);
    const TWektor<T, D> n = Normalna(d, odleglosc);
    const TWektor<T, D> vWzgledna = v.col(i) - v.col(j);
    if (nowa) stan.odbicie = Odbicie(u, n, vWzgledna);
    const T nachodzenie = nachodza ? -szczelina : T(0);
    const TWektor<T, D> skok = n * (nachodzenie * stan.odwrotnaW);
    const TWektor<T, D> skokI = skok * w(i), skokJ = skok * w(j);
    r.col(i) += skokI;
    r.col(j) -= skokJ;
    // The normal impulse to the target velocity: the bounce for a pair that has touched in this
    // step, a closing speed of the gap over the step for a warm-started one still apart.
    stan.dotknela = stan.dotknela || nachodza;
    const T cel = stan.dotknela ? stan.odbicie : -szczelina / dt;
    const T vn = vWzgledna.dot(n);
    const T normalny = (std::max)(T(0), stan.normalny + (cel - vn) * stan.odwrotnaW);
    const T przyrost = normalny - stan.normalny;
    stan.normalny = normalny;
    // The sliding, stopped within the cone.
    const TWektor<T, D> vStyczna = vWzgledna - vn * n;
    const TWektor<T, D> styczny =
        Styczna(TWektor<T, D>(stan.styczny - vStyczna * stan.odwrotnaW), n, u.tarcie * normalny);
    const TWektor<T, D> impuls = przyrost * n + (styczny - stan.styczny);  // on i [N s]
    stan.styczny = styczny;
    v.col(i) += w(i) * impuls;
    v.col(j) -= w(j) * impuls;
    if (!nachodza && impuls == TWektor<T, D>::Zero()) return 0;
    stan.zmienil = true;
    Zapisz(zapis, n, nachodzenie, impuls, skokI, skokJ, w(i), w(j));
    return Oznacz(i, kontakt) + Oznacz(j, kontakt);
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
  /// pamiec_'s pairs grouped by their lower point (a counting sort, stable) into pamiecPunktow_,
  /// point i's from pierwszaPamieci_[i]: a pair is looked up among its point's few, and a pair
  /// with no memory costs one read of that range. Pairs of points the set no longer has are
  /// dropped.
  void IndeksujPamiec(std::size_t punkty) {
    pierwszaPamieci_.assign(punkty + 1, 0);
    for (const TImpulsPary<T, D>& z : pamiec_)
      if (z.i < z.j && z.j < punkty) ++pierwszaPamieci_[z.i + 1];
    for (std::size_t i = 1; i <= punkty; ++i) pierwszaPamieci_[i] += pierwszaPamieci_[i - 1];
    pamiecPunktow_.resize(pierwszaPamieci_[punkty]);
    for (const TImpulsPary<T, D>& z : pamiec_)
      if (z.i < z.j && z.j < punkty) pamiecPunktow_[pierwszaPamieci_[z.i]++] = z;
    // Each start was moved to the next point's: shift them back.
    for (std::size_t i = punkty; i > 0; --i) pierwszaPamieci_[i] = pierwszaPamieci_[i - 1];
    pierwszaPamieci_[0] = 0;
  }
  const TImpulsPary<T, D>* Zapamietany(std::uint32_t i, std::uint32_t j) const {
    for (std::uint32_t k = pierwszaPamieci_[i]; k < pierwszaPamieci_[i + 1]; ++k)
      if (pamiecPunktow_[k].j == j) return &pamiecPunktow_[k];
    return nullptr;
  }
  /// Empties Ruszone().
  void Wyczysc(std::size_t punkty) {
    for (const std::uint32_t i : ruszone_) ruszony_[i] = 0;
    ruszone_.clear();
    ruszony_.resize(punkty, 0);
  }
  /// Copy k was changed in this pass: lists it in Ruszone() and marks its point's kontakt;
  /// returns 1 when that was newly marked.
  std::size_t Oznacz(std::uint32_t k, std::vector<unsigned char>& kontakt) {
    if (!ruszony_[k]) {
      ruszony_[k] = 1;
      ruszone_.push_back(k);
    }
    unsigned char& oznaczony = kontakt[sPunkty_[k]];
    const std::size_t nowy = !oznaczony;
    oznaczony = 1;
    return nowy;
  }
  /// At least n columns, grown geometrically (a set that gains a point a step reallocates
  /// O(log N) times).
  template <typename M>
  static void Rosnij(M& m, std::size_t n) {
    if (std::size_t(m.cols()) < n)
      m.resize(m.rows(), Eigen::Index((std::max)(n, 2 * std::size_t(m.cols()))));
  }

  static constexpr std::size_t kZadnego = TKontakt<T, D>::kZadnego;
  std::vector<TPoziom> poziomy_;                           ///< The levels present, coarsest first.
  std::vector<std::uint8_t> poziom_;                       ///< Of each listed point.
  std::vector<std::uint32_t> punkty_;                      ///< The points with a radius.
  std::vector<Komorki> komorka_;                           ///< Of each listed point.
  std::vector<std::uint32_t> kolejnosc_, kolejnoscBufor_;  ///< Sorted, as indices into punkty_.
  // ZnajdzMiedzyPoziomami's finer points near the coarser level: copy, cell there, order.
  std::vector<std::uint32_t> sondy_, kolejnoscSond_;
  std::vector<Komorki> komorkiSond_;
  std::vector<std::uint64_t> klucze_, kluczeBufor_;  ///< The packed cells being sorted.
  // The listed points in the grid's order: cell, index, radius, position.
  std::vector<Komorki> sKomorki_;
  std::vector<std::uint32_t> sPunkty_;
  std::vector<T> sPromienie_;
  // The points' copies the passes work on, in the grid's order (grown, never shrunk: columns
  // past sPunkty_.size() are unused): positions, velocities, inverse masses.
  TMacierz<T, D> r_;
  TMacierz<T, D> v_;
  TWiersz<T> w_;
  TMacierz<T, D> normalne_;       ///< Rozgrzej's: of each warm-started pair, its normal.
  std::vector<TStanPary> stany_;  ///< The pairs taking part: the warm-started first.
  std::vector<TPara> czekajace_;  ///< The listed pairs not taking part yet, in the listed order.
  std::size_t cieplych_ = 0;      ///< Of stany_, warm-started.
  std::size_t listowane_ = 0;     ///< The pairs the broadphase listed.
  std::vector<TZapisPary> zapisPar_;           ///< Of each of stany_, when contacts are recorded.
  std::vector<std::uint32_t> ruszone_;         ///< The copies the last pass changed.
  std::vector<unsigned char> ruszony_;         ///< Of each copy: listed in ruszone_.
  std::vector<TImpulsPary<T, D>> pamiec_;      ///< The last committed step's pairs' impulses.
  std::vector<TImpulsPary<T, D>> nowaPamiec_;  ///< The prepared step's, for Zatwierdz.
  std::vector<TImpulsPary<T, D>> pamiecPunktow_;  ///< pamiec_ grouped by lower point.
  std::vector<std::uint32_t> pierwszaPamieci_;    ///< Of each point: its first in pamiecPunktow_.
  std::vector<std::uint64_t> bliskie_;            ///< Of each point: the colliders near it.
  std::vector<std::uint64_t> sBliskie_;           ///< bliskie_ of each copy (Wybor).
  TMacierz<T, D> polozenia_;                      ///< The positions bliskie_ was taken at.
};

}  // namespace pointmass::detail
