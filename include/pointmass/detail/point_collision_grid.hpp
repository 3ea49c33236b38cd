#pragma once
/// \file
/// The resolution of point-point collisions (point_collisions.hpp) on a step's prepared state.
/// Broadphase: every point with a radius goes into the cell floor(r / h) of a uniform grid,
/// h = twice the largest radius, so that two points that overlap lie in the same or adjacent
/// cells; the cells are hashed into a table of a power of two >= 2 N slots and the points sorted
/// by slot with a counting sort (Teschner et al., "Optimized spatial hashing for collision
/// detection of deformable objects", 2003). O(N) a step and no allocation once the arrays have
/// grown to the points. Narrowphase and response: each overlapping pair once, in a fixed order
/// (the same bits on any thread count), one Gauss-Seidel pass.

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

template <typename T, int D>
class TSiatkaZderzen {
 public:
  /// Pushes apart and gives impulses to every pair of points whose spheres overlap, unless
  /// `pomin(i, j)` (joined by a spring, or one body's when those do not collide). Positions: each
  /// moves along the normal n by its share w_i / (w_i + w_j) of the overlap (w = 1/m, 0 for a
  /// pinned point), which keeps the pair's centre of mass. Velocities: a normal impulse
  /// J = -(1 + e) v_n / (w_i + w_j) on an approaching pair (v_n < 0), and friction of at most
  /// mu J against the relative tangential velocity, stopping it rather than reversing it; equal
  /// and opposite, so momentum is kept, and the pair's kinetic energy never rises. Marks kontakt,
  /// appends a record for each point of a pair to `zapis` when given; returns the points newly
  /// marked.
  template <typename Pomin>
  std::size_t Rozwiaz(const TZderzeniaPunktow<T>& u, const std::vector<T>& promienie,
                      const TWiersz<T>& w, TMacierz<T, D>& r, TMacierz<T, D>& v,
                      std::vector<unsigned char>& kontakt, std::vector<TKontakt<T, D>>* zapis,
                      Pomin&& pomin) {
    if (!Posortuj(promienie, r)) return 0;
    std::size_t liczba = 0;
    for (std::size_t a = 0; a < punkty_.size(); ++a) {
      const std::uint32_t i = punkty_[a];
      for (int sasiad = 0; sasiad < kSasiednich; ++sasiad) {
        Komorki c = komorka_[a];
        for (int d = 0, reszta = sasiad; d < D; ++d, reszta /= 3) c(d) += reszta % 3 - 1;
        const std::size_t s = Slot(c);
        // A slot holds the points of every cell hashed to it: only cell c's are its neighbours,
        // so that a pair is met once from each side, whatever collides in the table.
        for (std::uint32_t k = poczatek_[s]; k < poczatek_[s + 1]; ++k) {
          const std::uint32_t b = kolejnosc_[k], j = punkty_[b];
          if (b <= a || komorka_[b] != c) continue;
          const T suma = promienie[i] + promienie[j];
          if (!((r.col(i) - r.col(j)).squaredNorm() < suma * suma) || pomin(i, j)) continue;
          liczba += Para(u, i, j, suma, w, r, v, kontakt, zapis);
        }
      }
    }
    return liczba;
  }

 private:
  static constexpr int kSasiednich = D == 1 ? 3 : D == 2 ? 9 : 27;
  using Komorki = Eigen::Matrix<std::int64_t, D, 1, Eigen::DontAlign>;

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
    bok_ = T(2) * najwiekszy;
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
  /// One pair; returns how many of its points were newly marked.
  static std::size_t Para(const TZderzeniaPunktow<T>& u, std::uint32_t i, std::uint32_t j, T suma,
                          const TWiersz<T>& w, TMacierz<T, D>& r, TMacierz<T, D>& v,
                          std::vector<unsigned char>& kontakt, std::vector<TKontakt<T, D>>* zapis) {
    const TWektor<T, D> d = r.col(i) - r.col(j);
    const T odleglosc = d.norm();
    const T W = w(i) + w(j);
    if (!(odleglosc < suma) || !(W > T(0))) return 0;
    const TWektor<T, D> n =
        odleglosc > T(0) ? TWektor<T, D>(d / odleglosc) : TWektor<T, D>::Unit(D >= 2);
    const T nachodzenie = suma - odleglosc;
    const TWektor<T, D> vWzgledna = v.col(i) - v.col(j);
    // The impulse on i (on j: minus it) [N s]: PoUderzeniu's law on the reduced mass 1 / W.
    const TWektor<T, D> impuls =
        (PoUderzeniu<T, D>(vWzgledna, n, u.restytucja, u.tarcie) - vWzgledna) / W;
    const TWektor<T, D> skokI = n * (nachodzenie * w(i) / W), skokJ = n * (nachodzenie * w(j) / W);
    r.col(i) += skokI;
    r.col(j) -= skokJ;
    v.col(i) += w(i) * impuls;
    v.col(j) -= w(j) * impuls;
    if (zapis) {
      zapis->push_back(
          {i, kZadnego, n, nachodzenie, impuls, skokI, TWektor<T, D>(w(i) * impuls), j});
      zapis->push_back(
          {j, kZadnego, -n, nachodzenie, -impuls, -skokJ, TWektor<T, D>(-w(j) * impuls), i});
    }
    const std::size_t nowe = std::size_t(!kontakt[i]) + std::size_t(!kontakt[j]);
    kontakt[i] = kontakt[j] = 1;
    return nowe;
  }

  static constexpr std::size_t kZadnego = TKontakt<T, D>::kZadnego;
  T bok_ = T(1);
  std::uint64_t maska_ = 0;
  std::vector<std::uint32_t> punkty_;  ///< The points with a radius.
  std::vector<std::size_t> slot_;      ///< Of each listed point.
  std::vector<Komorki> komorka_;       ///< Of each listed point.
  std::vector<std::uint32_t>
      poczatek_;  ///< The listed points of slot s: kolejnosc_[poczatek_[s] ..
  std::vector<std::uint32_t> kolejnosc_;  ///< .. poczatek_[s + 1]), as indices into punkty_.
};

}  // namespace pointmass::detail
