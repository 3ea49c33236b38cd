#pragma once
/// \file
/// The frame loop: fixed steps from variable frame times, after Glenn Fiedler's "Fix Your
/// Timestep!" (2004): an accumulator of frame time paid out in whole steps of dt, a cap on the
/// steps of one frame with the time it drops reported, and the render's interpolation between the
/// last two states. docs/game_loop.md shows it in an engine's loop.

#include <cmath>
#include <cstddef>
#include <type_traits>

#include "algorithm.hpp"
#include "types.hpp"
#define POINTMASS_INCLUDING_PUBLIC_HEADER
#include "detail/validation.hpp"

namespace pointmass {

/// Steps a set (TZbiorPunktowMaterialnych<T, D>) by fixed steps of `krok` [s] of one algorithm as
/// frames of any length come. The set is passed to each call, not held: one driver a set.
template <typename T, int D = 3>
class TStalyKrok {
 public:
  using Macierz = TMacierz<T, D>;

  /// krok: the fixed dt [s] > 0; najwiecejKrokow >= 1: the most steps a frame takes (the rest of a
  /// long frame is dropped, so that a slow frame cannot make the next slower: the spiral of
  /// death). Rejected settings leave a driver whose every frame is rejected.
  TStalyKrok(T krok, Algorytm algorytm, std::size_t najwiecejKrokow = 8) {
    constexpr const char* gdzie = "TStalyKrok";
    if (!detail::WymagajSkonczonej(gdzie, "krok", krok) ||
        !detail::WymagajDodatniej(gdzie, "krok", krok) ||
        !detail::WymagajAlgorytmu(gdzie, algorytm) ||
        !detail::WymagajPrzedzialu(gdzie, "najwiecejKrokow", double(najwiecejKrokow), 1.0, 1e18))
      return;
    krok_ = krok;
    algorytm_ = algorytm;
    najwiecejKrokow_ = najwiecejKrokow;
  }

  /// Adds a frame of czasKlatki [s] >= 0 (0: nothing happens) to the accumulator and steps the
  /// set by krok while a whole step is due, at most najwiecejKrokow times; returns the steps
  /// taken. The remainder waits for the next frame (never a short step). Before the frame's last
  /// step the positions are kept for Interpoluj. A step that throws (a user force) leaves the
  /// driver as it was before that step and reaches the caller; its time stays due.
  /// poKroku(zbior), if given, runs after each step the frame takes (an energy ledger's
  /// Aktualizuj, a script that must see every step); if it throws, that step stays taken and
  /// paid for, and the exception reaches the caller. It may edit the set as between frames; a
  /// call of this driver's Klatka from it is rejected (the frame's steps are not done).
  template <typename Zbior, typename PoKroku = void (*)(const Zbior&)>
  std::size_t Klatka(Zbior& zbior, T czasKlatki, PoKroku&& poKroku = nullptr) {
    constexpr const char* gdzie = "TStalyKrok::Klatka";
    if (!(krok_ > T(0))) {
      detail::Odrzuc("pointmass: TStalyKrok::Klatka: the driver's settings were rejected");
      return 0;
    }
    if (wKlatce_.tak) {
      detail::Odrzuc(
          "pointmass: TStalyKrok::Klatka: called from its own poKroku, in the middle of a frame");
      return 0;
    }
    if (!detail::WymagajSkonczonej(gdzie, "czasKlatki", czasKlatki) ||
        !detail::WymagajNieujemnej(gdzie, "czasKlatki", czasKlatki))
      return 0;
    porzuconeWKlatce_ = T(0);
    if (czasKlatki == T(0)) return 0;
    akumulator_ += czasKlatki;
    std::size_t due = 0;
    for (T reszta = akumulator_; reszta >= krok_ && due < najwiecejKrokow_; reszta -= krok_) ++due;
    std::size_t wykonane = 0;
    wKlatce_.tak = true;
    const Odblokuj odblokuj{wKlatce_.tak};
    for (; wykonane < due; ++wykonane) {
      if (wykonane + 1 == due) schowek_ = zbior.Polozenia();
      const std::size_t numer = zbior.NumerKroku();
      zbior.Krok(krok_, algorytm_);
      if (zbior.NumerKroku() == numer) break;  // rejected (a -fno-exceptions handler returned)
      akumulator_ -= krok_;
      if (wykonane + 1 == due) poprzednie_.swap(schowek_);
      if constexpr (std::is_pointer_v<std::decay_t<PoKroku>>) {
        if (poKroku != nullptr) poKroku(zbior);
      } else {
        poKroku(zbior);
      }
    }
    if (wykonane == due && akumulator_ >= krok_) {
      // Over the cap: keep the fraction of a step, drop the whole steps left.
      const T zostaje = std::fmod(akumulator_, krok_);
      porzuconeWKlatce_ = akumulator_ - zostaje;
      porzucone_ += porzuconeWKlatce_;
      akumulator_ = zostaje;
    }
    return wykonane;
  }

  /// How far the render is past the last state, in steps: accumulator / krok, in [0, 1).
  T Alfa() const { return krok_ > T(0) ? akumulator_ / krok_ : T(0); }
  /// The positions to draw this frame, (1 - alpha) r_before + alpha r, into wynik (a D x N
  /// matrix, or a Map of a vertex buffer sized by the caller: then nothing is allocated; its
  /// scalar may differ, e.g. float for a double set): r_before the
  /// positions one step before the set's last, as kept by Klatka. Before the first step, or after
  /// the points changed in number, the set's positions.
  template <typename Zbior, typename Wynik>
  void Interpoluj(const Zbior& zbior, Wynik&& wynik) const {
    const Macierz& r = zbior.Polozenia();
    if (poprzednie_.cols() != r.cols()) {
      wynik = r.template cast<typename std::decay_t<Wynik>::Scalar>();
      return;
    }
    const T alfa = Alfa();
    wynik = (poprzednie_ * (T(1) - alfa) + r * alfa)
                .template cast<typename std::decay_t<Wynik>::Scalar>();
  }
  /// Forgets the state before the last (after a teleport, a restore): the next frames draw the
  /// set's positions until a step is taken.
  void Wyrownaj() { poprzednie_.resize(D, 0); }

  /// The time dropped by the cap [s]: in the last frame, in all.
  T PorzuconeWKlatce() const { return porzuconeWKlatce_; }
  T Porzucone() const { return porzucone_; }
  T Krok() const { return krok_; }

 private:
  /// A frame is taking its steps (Klatka refuses a call from poKroku). Never copied: a copy is
  /// not in a frame.
  struct TWKlatce {
    bool tak = false;
    TWKlatce() = default;
    TWKlatce(const TWKlatce&) noexcept {}
    TWKlatce& operator=(const TWKlatce&) noexcept { return *this; }
  };
  /// Ends the frame (wKlatce_) however Klatka leaves, also by a throw.
  struct Odblokuj {
    bool& wKlatce;
    ~Odblokuj() { wKlatce = false; }
  };

  T krok_ = T(0), akumulator_ = T(0), porzucone_ = T(0), porzuconeWKlatce_ = T(0);
  Algorytm algorytm_ = Algorytm::VelocityVerlet;
  std::size_t najwiecejKrokow_ = 1;
  Macierz poprzednie_, schowek_;
  TWKlatce wKlatce_;
};

}  // namespace pointmass
