#pragma once
/// \file
/// Kinematic points: pinned where they are, or moved along a path by the game (a hand, a hook, the
/// head a braid hangs from). The one place where such points move during a step.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "forces/force.hpp"
#include "types.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "detail/validation.hpp"

namespace pointmass {

/// The pins of a set. A pinned point follows r(t) = sciezka(t) (or stays where it was pinned);
/// over a step it moves to r(t + dt) with its mean velocity (r(t + dt) - r(t)) / dt. The set gives
/// it zero inverse mass, so that no formula moves it and forces act on it without effect; the
/// forces it exerts on its neighbours are those of its path.
template <typename T, int D = 3>
class TPrzypiecia {
 public:
  using Wektor = TWektor<T, D>;
  using Sciezka = std::function<Wektor(T czas)>;

  /// Room for n points (the new ones free).
  void ZmienLiczbePunktow(std::size_t n) { przypiety_.resize(n, 0); }
  void Rezerwuj(std::size_t n) { przypiety_.reserve(n); }

  bool CzyPrzypiety(std::size_t i) const { return przypiety_[i] != 0; }
  bool Puste() const { return lista_.empty(); }
  /// One flag a point: 1 when pinned.
  const std::vector<unsigned char>& Maska() const { return przypiety_; }
  /// The free points, and the pinned ones, as selections for sums over points.
  TWyborPunktow Wolne() const { return {przypiety_.data(), true}; }
  TWyborPunktow Przypiete() const { return {przypiety_.data(), false}; }
  /// Each pinned point's velocity over the step, (r(t + dt) - r(t)) / dt, into predkosc: the
  /// bits UstawNastepne gave it.
  template <typename M>
  void UstawPredkosci(T dt, const M& polozenie, const M& nastepnePolozenie, M& predkosc) const {
    for (const Przypiecie& p : lista_) {
      const Eigen::Index i = Eigen::Index(p.indeks);
      predkosc.col(i) = (nastepnePolozenie.col(i) - polozenie.col(i)) / dt;
    }
  }
  /// f(i) for each pinned point i, in the order pinned.
  template <typename F>
  void DlaKazdego(F&& f) const {
    for (const Przypiecie& p : lista_) f(p.indeks);
  }
  std::vector<std::size_t> Indeksy() const {
    std::vector<std::size_t> indeksy;
    DlaKazdego([&](std::size_t i) { indeksy.push_back(i); });
    return indeksy;
  }

  /// A pin as a snapshot keeps it: the point, whether it follows a path (the path is code: a
  /// restored set takes its own path of that point), and its fixed position.
  struct TZapisPrzypiecia {
    std::size_t indeks = 0;
    bool sciezka = false;
    Wektor polozenie = Wektor::Zero();

    /// Its fields, in the order of a snapshot (detail/snapshot.hpp).
    template <typename A, typename Ja>
    static void Pola(A& a, Ja& ja) {
      a(ja.indeks);
      a(ja.sciezka);
      a(ja.polozenie);
    }
  };
  std::vector<TZapisPrzypiecia> Zapis() const {
    std::vector<TZapisPrzypiecia> zapis;
    for (const Przypiecie& p : lista_) zapis.push_back({p.indeks, bool(p.sciezka), p.polozenie});
    return zapis;
  }
  /// Replaces the pins by those of zapis over n points, each path taken from `obecne` (the set
  /// being restored): false after reporting a bad index, a repeated point, a non-finite position,
  /// or a path that `obecne` does not have.
  bool Odtworz(const char* gdzie, const std::vector<TZapisPrzypiecia>& zapis, std::size_t n,
               const TPrzypiecia& obecne) {
    lista_.clear();
    przypiety_.assign(n, 0);
    for (const TZapisPrzypiecia& z : zapis) {
      if (!detail::WymagajIndeksu(gdzie, "pin", z.indeks, n) ||
          !detail::WymagajSkonczonej(gdzie, "pin position", z.polozenie))
        return false;
      if (przypiety_[z.indeks]) return detail::Odrzucono(gdzie, "pin", z.indeks, "is pinned twice");
      Sciezka sciezka;
      if (z.sciezka) {
        for (const Przypiecie& p : obecne.lista_)
          if (p.indeks == z.indeks && p.sciezka) sciezka = p.sciezka;
        if (!sciezka)
          return detail::Odrzucono(gdzie, "pin", z.indeks,
                                   "follows a path in the snapshot, and this set has none for it "
                                   "(paths are code: pin the point on its path first)");
      }
      Przypnij(z.indeks, std::move(sciezka), z.polozenie);
    }
    return true;
  }

  /// The pins of the points that stay when point i becomes nowy[i] (kUsuniety: removed), the
  /// flags of the `zostaja` points in order. Strong guarantee: this one is untouched.
  TPrzypiecia Przenumerowane(const std::vector<std::uint32_t>& nowy,
                             const std::vector<std::uint32_t>& zostaja) const {
    TPrzypiecia wynik;
    for (const Przypiecie& p : lista_)
      if (nowy[p.indeks] != kUsuniety)
        wynik.lista_.push_back({nowy[p.indeks], p.sciezka, p.polozenie});
    wynik.przypiety_.reserve(przypiety_.capacity());
    for (const std::uint32_t i : zostaja) wynik.przypiety_.push_back(przypiety_[i]);
    return wynik;
  }

  /// Pins point i at `polozenie`, or on sciezka when it is set (replacing an earlier pin of i).
  void Przypnij(std::size_t i, Sciezka sciezka, const Wektor& polozenie) {
    if (lista_.size() == lista_.capacity()) lista_.reserve(2 * lista_.size() + 1);
    Odepnij(i);
    lista_.push_back({i, std::move(sciezka), polozenie});
    przypiety_[i] = 1;
  }
  /// Whether pinned point i follows a path (false for a fixed pin).
  bool NaSciezce(std::size_t i) const {
    for (const Przypiecie& p : lista_)
      if (p.indeks == i) return bool(p.sciezka);
    return false;
  }
  /// Moves the fixed pin of point i to `polozenie` (i pinned, on no path).
  void PrzesunPrzypiecie(std::size_t i, const Wektor& polozenie) {
    for (Przypiecie& p : lista_)
      if (p.indeks == i) p.polozenie = polozenie;
  }
  void Odepnij(std::size_t i) {
    std::size_t zostaje = 0;
    for (Przypiecie& p : lista_)
      if (p.indeks != i) lista_[zostaje++] = std::move(p);
    lista_.resize(zostaje);
    przypiety_[i] = 0;
  }

  /// The kinematic points' part of a prepared step to time czasNastepny = t + dt [s]: each takes
  /// r(t + dt) on its path and the velocity (r(t + dt) - r(t)) / dt (the set's check of the
  /// prepared state sees them).
  template <typename M>
  void UstawNastepne(T czasNastepny, T dt, const M& polozenie, M& nastepnePolozenie,
                     M& nastepnaPredkosc) const {
    for (const Przypiecie& p : lista_) {
      const Eigen::Index i = Eigen::Index(p.indeks);
      const Wektor cel = p.sciezka ? p.sciezka(czasNastepny) : p.polozenie;
      nastepnePolozenie.col(i) = cel;
    }
    UstawPredkosci(dt, polozenie, nastepnePolozenie, nastepnaPredkosc);
  }

 private:
  struct Przypiecie {
    std::size_t indeks;
    Sciezka sciezka;  ///< Empty: fixed at polozenie.
    Wektor polozenie;
  };
  std::vector<Przypiecie> lista_;
  std::vector<unsigned char> przypiety_;  ///< One flag a point.
};

}  // namespace pointmass
