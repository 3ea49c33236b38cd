#pragma once
/// \file
/// TPunktyZbioru: everything a set keeps per point, one column (or entry) each, as
/// structure-of-arrays Eigen matrices; and TPunktyRosnace, which adds points to them in amortised
/// constant time.

#ifndef POINTMASS_INCLUDING_PUBLIC_HEADER
#error "pointmass/detail headers are internal: include <pointmass/pointmass.hpp>"
#endif

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <utility>
#include <vector>

#include "../types.hpp"

namespace pointmass::detail {

template <typename T, int D>
struct TPunktyZbioru {
  using Macierz = TMacierz<T, D>;
  Macierz polozenie, predkosc, poprzedniePolozenie;  ///< The state: r, v, Verlet's r(t - dt).
  TWiersz<T> masa, odwrotnaMasa;  ///< m, and 1/m or 0 on kinematic points (nothing moves them).
  Macierz nastepnePolozenie, nastepnaPredkosc, predkoscPrzewidywana;  ///< Prepared; scratch.
  Macierz sila, nastepnaSila, silaKroku;  ///< F of the state (kept by the Verlets), the next F.
  Macierz przyrostPredkosci;  ///< dv of the last implicit Euler step (its next warm start), or 0.
  std::vector<unsigned char> kontakt;  ///< Touched a plane in the last step.

  Eigen::Index Liczba() const { return polozenie.cols(); }

  /// A copy of the points `zostaja` lists (old indices, increasing), in that order: every
  /// column and entry, the scratch sized. Strong guarantee.
  TPunktyZbioru Wybrane(const std::vector<std::uint32_t>& zostaja) const {
    TPunktyZbioru p;
    for (auto [z, na] :
         {std::pair{&polozenie, &p.polozenie}, std::pair{&predkosc, &p.predkosc},
          std::pair{&poprzedniePolozenie, &p.poprzedniePolozenie}, std::pair{&sila, &p.sila},
          std::pair{&przyrostPredkosci, &p.przyrostPredkosci}})
      *na = (*z)(Eigen::all, zostaja);
    p.masa = masa(zostaja);
    p.odwrotnaMasa = odwrotnaMasa(zostaja);
    const Eigen::Index n = Eigen::Index(zostaja.size());
    for (Macierz* m : {&p.nastepnePolozenie, &p.nastepnaPredkosc, &p.predkoscPrzewidywana,
                       &p.nastepnaSila, &p.silaKroku})
      m->resize(D, n);
    p.kontakt.assign(zostaja.size(), 0);
    return p;
  }

  /// A copy with the points (masy, r, v) appended (Eigen expressions of k entries, D x k).
  template <typename Masy, typename R, typename V>
  TPunktyZbioru Powiekszone(const Masy& masy, const R& r, const V& v) const {
    const Eigen::Index n = Liczba(), k = masy.size();
    TPunktyZbioru p;
    const auto dolacz = [n, k](Macierz& wynik, const Macierz& stare, const auto& nowe) {
      wynik.resize(D, n + k);
      wynik.leftCols(n) = stare;
      wynik.rightCols(k) = nowe;
    };
    dolacz(p.polozenie, polozenie, r);
    dolacz(p.predkosc, predkosc, v);
    dolacz(p.poprzedniePolozenie, poprzedniePolozenie, r);
    dolacz(p.przyrostPredkosci, przyrostPredkosci, Macierz::Zero(D, k));
    p.masa.resize(n + k);
    p.masa.head(n) = masa;
    p.odwrotnaMasa.resize(n + k);
    p.odwrotnaMasa.head(n) = odwrotnaMasa;
    // The new ones element by element: GCC 12 at -O3 warns (falsely) of packet reads past the
    // end of a one-point array.
    for (Eigen::Index i = 0; i < k; ++i) {
      p.masa(n + i) = masy(i);
      p.odwrotnaMasa(n + i) = T(1) / masy(i);
    }
    for (Macierz* m : {&p.nastepnePolozenie, &p.nastepnaPredkosc, &p.predkoscPrzewidywana, &p.sila,
                       &p.nastepnaSila, &p.silaKroku})
      m->resize(D, n + k);
    p.kontakt = kontakt;
    p.kontakt.resize(std::size_t(n + k), 0);
    return p;
  }
};

/// A set's points: the columns (TPunktyZbioru), and the points added since they were last read,
/// kept aside in growing arrays. Adding a point costs O(1) amortised (a row-major D x N matrix
/// cannot grow in place); the first read of the columns after adding appends all the new points at
/// once, O(N). Reading is const and may run on several threads at once: the merge is then done
/// once, under a lock, and reads of the columns that find nothing aside take no lock.
template <typename T, int D>
class TPunktyRosnace {
 public:
  using Wektor = TWektor<T, D>;

  TPunktyRosnace() = default;
  /// Copies under the source's lock (another thread may be merging it while reading).
  TPunktyRosnace(const TPunktyRosnace& inne) {
    const std::lock_guard<std::mutex> zamek(inne.zamek_);
    kolumny_ = inne.kolumny_;
    masy_ = inne.masy_;
    r_ = inne.r_;
    v_ = inne.v_;
    liczba_ = inne.liczba_;
    oczekuja_.store(inne.oczekuja_.load(std::memory_order_relaxed), std::memory_order_relaxed);
  }
  TPunktyRosnace(TPunktyRosnace&& inne) noexcept { Przejmij(inne); }
  TPunktyRosnace& operator=(const TPunktyRosnace& inne) {
    if (this != &inne) *this = TPunktyRosnace(inne);
    return *this;
  }
  TPunktyRosnace& operator=(TPunktyRosnace&& inne) noexcept {
    if (this != &inne) Przejmij(inne);
    return *this;
  }

  std::size_t Liczba() const { return liczba_; }
  /// The columns, every added point in them. przypiete: a flag a point, 1 on the pinned ones
  /// (their inverse mass is 0); wymiaruj(N) sizes the owner's other per-point storage to the N
  /// merged points (under the lock; if it throws, nothing is merged).
  template <typename Wymiaruj>
  const TPunktyZbioru<T, D>& Kolumny(const std::vector<unsigned char>& przypiete,
                                     Wymiaruj&& wymiaruj) const {
    Scal(przypiete, wymiaruj);
    return kolumny_;
  }
  template <typename Wymiaruj>
  TPunktyZbioru<T, D>& Kolumny(const std::vector<unsigned char>& przypiete, Wymiaruj&& wymiaruj) {
    Scal(przypiete, wymiaruj);
    return kolumny_;
  }
  /// Point i is aside. Only for non-const callers (no read may be merging meanwhile).
  bool NaBoku(std::size_t i) const {
    return oczekuja_.load(std::memory_order_relaxed) && i >= std::size_t(Scalone());
  }
  /// Sets the position (pole = &TPunktyZbioru::polozenie) or the velocity of point i aside.
  void Ustaw(std::size_t i, TMacierz<T, D> TPunktyZbioru<T, D>::*pole, const Wektor& wartosc) {
    std::vector<T>& aside = pole == &TPunktyZbioru<T, D>::polozenie ? r_ : v_;
    Eigen::Map<Wektor>(aside.data() + D * (i - std::size_t(Scalone()))) = wartosc;
  }
  /// Replaces every point by `kolumny` (a restored snapshot).
  void Zastap(TPunktyZbioru<T, D>&& kolumny) noexcept {
    kolumny_ = std::move(kolumny);
    masy_.clear();
    r_.clear();
    v_.clear();
    liczba_ = std::size_t(kolumny_.Liczba());
    oczekuja_.store(false, std::memory_order_relaxed);
  }

  /// Room for `punkty` points in all, so that adding up to them allocates only the columns'
  /// merge. Strong guarantee.
  void Rezerwuj(std::size_t punkty) {
    if (punkty <= liczba_) return;
    const std::size_t aside = punkty - std::size_t(Scalone());
    std::vector<T> masy, r, v;
    if (masy_.capacity() < aside) {
      masy.reserve((std::max)(aside, 2 * masy_.capacity()));
      r.reserve(D * masy.capacity());
      v.reserve(D * masy.capacity());
      masy.assign(masy_.begin(), masy_.end());
      r.assign(r_.begin(), r_.end());
      v.assign(v_.begin(), v_.end());
      masy_.swap(masy);
      r_.swap(r);
      v_.swap(v);
    }
  }
  /// Appends k points: masy(i) [kg], columns i of r [m] and v [m/s]. Strong guarantee.
  template <typename Masy, typename R, typename V>
  void Dodaj(const Masy& masy, const R& r, const V& v) {
    const std::size_t k = std::size_t(masy.size());
    Rezerwuj(liczba_ + k);  // nothing below allocates
    for (std::size_t i = 0; i < k; ++i) {
      masy_.push_back(masy(Eigen::Index(i)));
      for (int w = 0; w < D; ++w) {
        r_.push_back(r(w, Eigen::Index(i)));
        v_.push_back(v(w, Eigen::Index(i)));
      }
    }
    liczba_ += k;
    oczekuja_.store(k > 0 || oczekuja_.load(std::memory_order_relaxed), std::memory_order_relaxed);
  }

  /// Point i's position [m], velocity [m/s], mass [kg] (i < Liczba()), without merging.
  Wektor Polozenie(std::size_t i) const { return Odczytaj(i, r_, &TPunktyZbioru<T, D>::polozenie); }
  Wektor Predkosc(std::size_t i) const { return Odczytaj(i, v_, &TPunktyZbioru<T, D>::predkosc); }
  T Masa(std::size_t i) const {
    if (!oczekuja_.load(std::memory_order_acquire)) return kolumny_.masa(Eigen::Index(i));
    const std::lock_guard<std::mutex> zamek(zamek_);
    const std::size_t n = std::size_t(kolumny_.Liczba());
    return i < n ? kolumny_.masa(Eigen::Index(i)) : masy_[i - n];
  }

 private:
  using Aside = Eigen::Map<const Eigen::Matrix<T, D, Eigen::Dynamic>>;

  /// Points already in the columns. For non-const callers, or under the lock.
  Eigen::Index Scalone() const {
    return oczekuja_.load(std::memory_order_relaxed) ? Eigen::Index(liczba_ - masy_.size())
                                                     : kolumny_.Liczba();
  }
  template <typename Wymiaruj>
  void Scal(const std::vector<unsigned char>& przypiete, Wymiaruj& wymiaruj) const {
    if (!oczekuja_.load(std::memory_order_acquire)) return;
    const std::lock_guard<std::mutex> zamek(zamek_);
    if (!oczekuja_.load(std::memory_order_relaxed)) return;
    const Eigen::Index n = kolumny_.Liczba(), k = Eigen::Index(masy_.size());
    TPunktyZbioru<T, D> nowe = kolumny_.Powiekszone(Eigen::Map<const TWiersz<T>>(masy_.data(), k),
                                                    Aside(r_.data(), D, k), Aside(v_.data(), D, k));
    for (Eigen::Index i = n; i < n + k; ++i)
      if (przypiete[std::size_t(i)]) nowe.odwrotnaMasa(i) = T(0);
    wymiaruj(n + k);
    kolumny_ = std::move(nowe);
    // Gives the room back: a set is mostly built once.
    std::vector<T>().swap(masy_);
    std::vector<T>().swap(r_);
    std::vector<T>().swap(v_);
    oczekuja_.store(false, std::memory_order_release);
  }
  Wektor Odczytaj(std::size_t i, const std::vector<T>& aside,
                  TMacierz<T, D> TPunktyZbioru<T, D>::*macierz) const {
    if (!oczekuja_.load(std::memory_order_acquire)) return (kolumny_.*macierz).col(Eigen::Index(i));
    const std::lock_guard<std::mutex> zamek(zamek_);
    const std::size_t n = std::size_t(kolumny_.Liczba());
    if (i < n) return (kolumny_.*macierz).col(Eigen::Index(i));
    return Eigen::Map<const Wektor>(aside.data() + D * (i - n));
  }
  void Przejmij(TPunktyRosnace& inne) noexcept {
    kolumny_ = std::move(inne.kolumny_);
    masy_ = std::move(inne.masy_);
    r_ = std::move(inne.r_);
    v_ = std::move(inne.v_);
    liczba_ = inne.liczba_;
    oczekuja_.store(inne.oczekuja_.load(std::memory_order_relaxed), std::memory_order_relaxed);
    inne.Zastap({});
  }

  mutable TPunktyZbioru<T, D> kolumny_;
  mutable std::vector<T> masy_, r_, v_;  ///< The points aside: m, and r, v a point after another.
  std::size_t liczba_ = 0;               ///< Columns plus aside; changed only by non-const calls.
  mutable std::atomic<bool> oczekuja_{false};  ///< Points are aside.
  mutable std::mutex zamek_;                   ///< Guards the merge.
};

/// A base of the set that merges the source's points aside before its members are copied (bases
/// are copied first), so that the copy reads nothing that a const read on another thread might be
/// merging at the time.
template <typename Zbior>
struct TScalPrzedKopia {
  TScalPrzedKopia() = default;
  TScalPrzedKopia(const TScalPrzedKopia& zrodlo) { Scal(zrodlo); }
  TScalPrzedKopia(TScalPrzedKopia&&) noexcept = default;
  TScalPrzedKopia& operator=(const TScalPrzedKopia& zrodlo) {
    Scal(zrodlo);
    return *this;
  }
  TScalPrzedKopia& operator=(TScalPrzedKopia&&) noexcept = default;

 private:
  static void Scal(const TScalPrzedKopia& zrodlo) { static_cast<const Zbior&>(zrodlo).P(); }
};

}  // namespace pointmass::detail
